// libFuzzer target: the wrench-file reader (parse_wrenches, wrench_io.h) on arbitrary text.
// Every input is read or refused with one InputError line naming the source; the wrenches
// that are read are finite and get the same verdict from both force-closure tests.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench_io.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<fingergait::Wrench> w;
  try {
    w = fingergait::parse_wrenches(text, "wrench file 'fuzz.w'");
  } catch (const fingergait::InputError& e) {
    fingergait::fuzz::check_one_line(e.what(), "wrench file 'fuzz.w'");
    return 0;
  }
  if (w.empty()) fingergait::fuzz::fail("no wrenches and no error");
  for (const fingergait::Wrench& v : w)
    if (!v.allFinite()) fingergait::fuzz::fail("a non-finite wrench was read");
  // Definition 3.1 is O(m³): compared on the smaller sets only.
  if (w.size() <= 64 && fingergait::force_closure_fast(w) != fingergait::force_closure_def31(w)) {
    fingergait::fuzz::fail("force_closure_fast and force_closure_def31 disagree");
  }
  return 0;
}
