#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {

std::string_view to_string(PhaseKind k) {
  switch (k) {
    case PhaseKind::roll:
      return "roll";
    case PhaseKind::gait:
      return "gait";
    case PhaseKind::slide:
      return "slide";
  }
  return "?";
}

std::string stopped_by_text(const PhaseRecord& phase) {
  if (phase.stopped_by) return to_string(*phase.stopped_by);
  return phase.failed ? std::string(to_string(*phase.failed)) : std::string();
}

std::string modes_string(const std::vector<ContactMask>& modes) {
  std::string s;
  for (const ContactMask m : modes) {
    if (!s.empty()) s += ' ';
    for (const int i : contacts_of(m)) s += std::to_string(i + 1);
  }
  return s;
}

}  // namespace fingergait::sim
