#include "fingergait/core/error.h"

#include <string>
#include <string_view>

#include "fingergait/core/io.h"

namespace fingergait {

InputError::InputError(const std::string& what) : std::runtime_error(escape_control(what)) {}

}  // namespace fingergait

namespace fingergait::internal {

void demand_failed(const char* condition, const char* file, int line) {
  // __FILE__ is the path the compiler was given: relative to the build directory under
  // ccache's base_dir ("../../sim/src/simulator.cpp"), else absolute, which
  // -fmacro-prefix-map makes relative to the source tree (cmake/FingergaitOptions.cmake).
  std::string_view path(file);
  while (path.starts_with("../") || path.starts_with("./"))
    path.remove_prefix(path.starts_with("./") ? 2 : 3);
  throw InternalError(std::string(path) + ":" + std::to_string(line) +
                      ": invariant failed: " + condition);
}

}  // namespace fingergait::internal
