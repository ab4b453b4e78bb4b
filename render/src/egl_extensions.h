// Private to render/: EGL extension-string lookup shared by the EGL probe and context.
#pragma once

#include <sstream>
#include <string>

namespace fingergait::render::internal {

// Whether the space-separated extension list names ext exactly.
inline bool has_extension(const char* list, const char* ext) {
  if (list == nullptr) return false;
  std::istringstream words(list);
  std::string word;
  while (words >> word) {
    if (word == ext) return true;
  }
  return false;
}

}  // namespace fingergait::render::internal
