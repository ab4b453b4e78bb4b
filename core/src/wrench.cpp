#include "fingergait/core/wrench.h"

namespace fingergait {

EdgeWrenches edge_wrenches(const Vec2& p, const Vec2& t, const Vec2& n, double mu) {
  // f± = n ± μ t,  w± = [f±; p ⊗ f±]
  const Vec2 f_plus = n + mu * t;
  const Vec2 f_minus = n - mu * t;
  return {Wrench(f_plus.x(), f_plus.y(), cross2(p, f_plus)),
          Wrench(f_minus.x(), f_minus.y(), cross2(p, f_minus))};
}

EdgeWrenches edge_wrenches(const Curve& curve, double u, double mu) {
  const CurveJet j = curve.jet(u);
  const Vec2 t = j.d1.normalized();  // curve.tangent(u)
  return edge_wrenches(j.p, t, Vec2(-t.y(), t.x()), mu);
}

std::vector<Wrench> grasp_map(const Curve& curve, std::span<const double> q, double mu) {
  std::vector<Wrench> w;
  w.reserve(2 * q.size());
  for (const double u : q) {
    const EdgeWrenches e = edge_wrenches(curve, u, mu);
    w.push_back(e.plus);
    w.push_back(e.minus);
  }
  return w;
}

}  // namespace fingergait
