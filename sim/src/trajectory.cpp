#include "fingergait/sim/trajectory.h"

#include "fingergait/core/io.h"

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

std::string modes_string(const std::vector<ContactMask>& modes) {
  std::string s;
  for (const ContactMask m : modes) {
    if (!s.empty()) s += ' ';
    for (const int i : contacts_of(m)) s += std::to_string(i + 1);
  }
  return s;
}

std::string trajectory_csv(const Trajectory& trajectory, int fingers) {
  std::string out = "t,phase,kind,x,y,theta";
  for (int i = 1; i <= fingers; ++i)
    for (int j = 1; j <= 3; ++j) out += ",q" + std::to_string(i) + "_" + std::to_string(j);
  for (int i = 1; i <= fingers; ++i) out += ",contact" + std::to_string(i);
  for (int i = 1; i <= fingers; ++i) out += ",u" + std::to_string(i);
  for (int i = 1; i <= fingers; ++i) out += ",vt" + std::to_string(i);
  out += ",fc,modes,epsilon,clearance,residual,holding_force\n";
  for (const TrajectoryRow& r : trajectory.rows) {
    out +=
        format_double(r.t) + ',' + std::to_string(r.phase) + ',' + std::string(to_string(r.kind));
    out += ',' + format_double(r.X_WO.p.x()) + ',' + format_double(r.X_WO.p.y()) + ',' +
           format_double(r.X_WO.theta);
    for (const auto& q : r.q)
      for (const double v : q) out += ',' + format_double(v);
    for (const Contact& c : r.contacts) out += c.touching ? ",1" : ",0";
    for (const Contact& c : r.contacts) out += ',' + (c.touching ? format_double(c.u) : "");
    for (std::size_t i = 0; i < r.contacts.size(); ++i)
      out +=
          ',' + (r.contacts[i].touching ? format_double(i < r.slip.size() ? r.slip[i] : 0.0) : "");
    out += r.fc ? ",1," : ",0,";
    out += modes_string(r.modes);
    out += ',' + format_double(r.epsilon) + ',' + format_double(r.clearance) + ',' +
           format_double(r.residual) + ',' +
           (r.holding_force ? format_double(*r.holding_force) : std::string()) + '\n';
  }
  return out;
}

}  // namespace fingergait::sim
