// fingergait_mujoco_replay OUT RUNDIR: replays OUT (an export of RUNDIR) in MuJoCo by the
// protocol of mjcf/mujoco_export.h and prints the object's pose error at every phase end.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "fingergait/record/run_record.h"
#include "replay.h"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: fingergait_mujoco_replay OUT RUNDIR\n");
    return 2;
  }
  try {
    const auto run = fingergait::record::read_run_record(argv[2]);
    const auto r =
        fingergait::mujoco_test::replay(argv[1], run.rows, argc == 4 ? std::atol(argv[3]) : 0);
    for (std::size_t p = 0; p < r.phase_ends.size(); ++p)
      std::printf("phase %zu end t %.3f: dtheta %+.4f deg, dxy %.5f\n", p, r.phase_ends[p].t,
                  r.phase_ends[p].dtheta * 180.0 / M_PI, r.phase_ends[p].dxy);
    std::printf("%s; %ld steps\n", fingergait::mujoco_test::describe(r).c_str(), r.steps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fingergait_mujoco_replay: %s\n", e.what());
    return 1;
  }
}
