// libFuzzer target: the scenario loader (record/scenario_yaml.h) on arbitrary text. Every input is
// read or refused with one InputError line naming the source and a line; any other
// exception, a crash or undefined behaviour is a finding. A scenario that is read must
// write back to YAML that reads back to the same YAML (scenario_to_yaml's promise), and
// the simulator must accept its initial state (the loader's reach pre-flight agrees with
// the simulator's inverse kinematics).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sim = fingergait::sim;
  namespace record = fingergait::record;
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::Scenario s;
  try {
    s = record::parse_scenario(text, "fuzz.yaml");
  } catch (const fingergait::InputError& e) {
    fingergait::fuzz::check_one_line(e.what(), "fuzz.yaml line ");
    return 0;
  }
  const std::string yaml = record::scenario_to_yaml(s);
  std::string again;
  try {
    again = record::scenario_to_yaml(record::parse_scenario(yaml, s.source));
  } catch (const fingergait::InputError& e) {
    fingergait::fuzz::fail("the written-back scenario is refused", e.what());
  }
  if (again != yaml)
    fingergait::fuzz::fail("writing back is not idempotent", yaml + "\n---\n" + again);
  // The pre-flight passed every initial contact as reachable: the simulator must place
  // the fingers there without refusing one.
  try {
    (void)sim::initial_state(s);
  } catch (const fingergait::InputError& e) {
    fingergait::fuzz::fail("the simulator refuses the initial state the loader accepted", e.what());
  }
  return 0;
}
