// Postures that put a fingertip on the object, and the one the engine takes (placement.h).
#include "fingergait/sim/placement.h"

#include <cmath>
#include <limits>

#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {

std::vector<double> placement_phi3_candidates(const FingerPlacement& p, double normal) {
  if (!p.choose_phi3) return {p.phi3};
  constexpr int kSteps = 12;  // 5° steps up to ±60°
  std::vector<double> out;
  out.reserve(2 * kSteps + 1);
  for (int k = -kSteps; k <= kSteps; ++k) out.push_back(normal + k * (kTwoPi / 72.0));
  return out;
}

std::vector<Posture> reachable_postures(const Model& model, int finger, const Pose2& X_WO, double u,
                                        const FingerPlacement& p, const Approach& approach,
                                        std::size_t at_most) {
  const FingerModel& f = model.fingers[static_cast<std::size_t>(finger)];
  const Vec2 n_W = rotate(X_WO.theta, model.curve->inward_normal(u));
  const Vec2 c_W = transform(X_WO, model.curve->point(u)) - f.tip_radius * n_W;
  const double normal = std::atan2(n_W.y(), n_W.x());
  const Vec2 above = c_W - approach.lift * n_W;
  std::vector<Posture> out;
  for (const int elbow : {p.elbow, -p.elbow}) {
    if (elbow != p.elbow && !p.choose_elbow) continue;
    for (const double phi3 : placement_phi3_candidates(p, normal)) {
      auto q = inverse_kinematics(f, c_W, phi3, elbow);
      if (!q || !into_limits(f, *q)) continue;
      Posture posture;
      posture.q = *q;
      posture.q_above = *q;
      posture.contact = Contact{true, u, std::remainder(normal - phi3, kTwoPi)};
      posture.phi3 = phi3;
      posture.elbow = elbow;
      if (approach.lift > 0.0) {
        // The approach: from the point above down to the contact with link 3 at the angle
        // the contact posture really has, and the elbow, fixed.
        const double phi3_q = forward_kinematics(f, *q).phi[2];
        auto q_above = inverse_kinematics(f, above, phi3_q, elbow);
        if (!q_above || !into_limits(f, *q_above)) continue;
        posture.q_above = *q_above;
        bool reached = true;
        for (int k = 1; k <= approach.samples && reached; ++k) {
          const Vec2 c = above + (c_W - above) * (static_cast<double>(k) / approach.samples);
          auto qk = inverse_kinematics(f, c, phi3_q, elbow);
          if (!qk || !into_limits(f, *qk))
            reached = false;
          else
            posture.approach.push_back(*qk);
        }
        if (!reached) continue;
      }
      out.push_back(std::move(posture));
      if (out.size() >= at_most) return out;
    }
  }
  return out;
}

std::optional<PostureChoice> choose_posture(const Model& model, const InterferenceChecker& checker,
                                            const Pose2& X_WO,
                                            std::span<const std::array<double, 3>> q,
                                            const std::vector<bool>& touching, int finger, double u,
                                            const FingerPlacement& p, const Approach& approach) {
  std::vector<Posture> postures = reachable_postures(model, finger, X_WO, u, p, approach);
  if (postures.empty()) return std::nullopt;
  const auto i = static_cast<std::size_t>(finger);
  std::vector<std::array<double, 3>> qs(q.begin(), q.end());
  std::vector<bool> t = touching;
  // The finger's clearance at the contact (its tip touches) and above it (in the air).
  const auto judge = [&](const Posture& posture) {
    PostureChoice c{posture, 0.0, {}};
    qs[i] = posture.q;
    t[i] = true;
    const ClearanceReport at = checker.check_finger(finger, X_WO, qs, t);
    c.clearance = at.clearance;
    c.closest = at.closest;
    if (approach.lift > 0.0) {
      qs[i] = posture.q_above;
      t[i] = false;
      const ClearanceReport up = checker.check_finger(finger, X_WO, qs, t);
      if (up.clearance < c.clearance) {
        c.clearance = up.clearance;
        c.closest = up.closest;
      }
    }
    return c;
  };
  if (!p.choose_phi3 && !p.choose_elbow) return judge(postures.front());
  std::optional<PostureChoice> best;
  for (const Posture& posture : postures) {
    PostureChoice c = judge(posture);
    if (!best || c.clearance > best->clearance) best = std::move(c);
  }
  return best;
}

std::string posture_words(const FingerPlacement& p) {
  if (p.choose_phi3) {
    return p.choose_elbow
               ? "in any posture the engine tries"
               : "with elbow " + std::to_string(p.elbow) + " and any link 3 angle the engine tries";
  }
  return "with link 3 at " + format_significant(p.phi3 / kDeg, 6) + "° and elbow " +
         std::to_string(p.elbow);
}

std::string unreachable_target_message(int finger, double u, const FingerPlacement& p, double lift,
                                       const Pose2& X_WO) {
  return "finger " + std::to_string(finger + 1) +
         " cannot reach its target u = " + format_double(u) + " " + posture_words(p) +
         ", or the approach point " + format_double(lift) +
         " above it, with the object at (x = " + format_significant(X_WO.p.x(), 6) +
         ", y = " + format_significant(X_WO.p.y(), 6) +
         ", theta = " + format_significant(X_WO.theta / kDeg, 6) + "°)";
}

}  // namespace fingergait::sim
