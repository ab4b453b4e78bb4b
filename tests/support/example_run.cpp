#include "support/example_run.h"

#include <string>

#include "fingergait/record/scenario_yaml.h"
#include "support/test_paths.h"

namespace fingergait::test_support {

const ExampleRun& example_run() {
  static const ExampleRun e = [] {
    ExampleRun x{record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) +
                                       "/scenarios/ellipse_rotate_120.yaml"),
                 {}};
    x.result = sim::run_scenario(x.scenario);
    return x;
  }();
  return e;
}

}  // namespace fingergait::test_support
