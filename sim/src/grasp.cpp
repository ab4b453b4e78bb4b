// The grasp of the fingers in touch (grasp.h).
#include "fingergait/sim/grasp.h"

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"

namespace fingergait::sim {

std::vector<int> touching_fingers(const State& s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (s.contacts[i].touching) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<bool> touching_mask(const State& s) {
  std::vector<bool> out;
  out.reserve(s.contacts.size());
  for (const Contact& c : s.contacts) out.push_back(c.touching);
  return out;
}

GraspReport grasp_report(const Model& model, const State& s) {
  const std::vector<int> t = touching_fingers(s);
  GraspReport g;
  if (t.size() < 2) return g;
  std::vector<double> u;
  for (const int i : t) u.push_back(s.contacts[static_cast<std::size_t>(i)].u);
  const std::vector<Wrench> w = grasp_map(*model.curve, u, model.mu);
  g.fc = force_closure(w);
  if (!g.fc) return g;
  for (const ContactMask m : fc_grasp_id(w)) {
    ContactMask fingers = 0;
    for (const int k : contacts_of(m)) {
      FINGERGAIT_DEMAND(k >= 0 && static_cast<std::size_t>(k) < t.size());
      fingers |= ContactMask{1} << t[static_cast<std::size_t>(k)];
    }
    g.modes.push_back(fingers);
  }
  g.epsilon = epsilon_l1(w, model.curve->max_radius());
  return g;
}

std::string finger_list(const std::vector<int>& fingers) {
  std::string s = "{";
  for (std::size_t k = 0; k < fingers.size(); ++k)
    s += (k ? "," : "") + std::to_string(fingers[k] + 1);
  return s + "}";
}

std::string contact_list(const State& s, const std::vector<int>& fingers) {
  std::string out = "{";
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    FINGERGAIT_DEMAND(fingers[k] >= 0 && static_cast<std::size_t>(fingers[k]) < s.contacts.size());
    out += (k ? ", " : "") + std::to_string(fingers[k] + 1) +
           ": u = " + format_significant(s.contacts[static_cast<std::size_t>(fingers[k])].u, 4);
  }
  return out + "}";
}

}  // namespace fingergait::sim
