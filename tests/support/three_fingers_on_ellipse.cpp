#include "support/three_fingers_on_ellipse.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "support/test_paths.h"

namespace fingergait::test_support {
namespace {

const std::string& prefix() {
  static const std::string text = [] {
    const std::string path =
        std::string(FINGERGAIT_SOURCE_DIR) + "/tests/support/three_fingers_on_ellipse.yaml";
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  return text;
}

}  // namespace

std::string three_fingers_on_ellipse(const std::string& phases) {
  return prefix() + "phases:\n" + phases;
}

int three_fingers_on_ellipse_phase_line() {
  return static_cast<int>(std::count(prefix().begin(), prefix().end(), '\n')) + 2;
}

}  // namespace fingergait::test_support
