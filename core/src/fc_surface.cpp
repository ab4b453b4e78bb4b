#include "fingergait/core/fc_surface.h"

#include "fingergait/core/error.h"
#include "fingergait/core/wrench.h"

namespace fingergait {
namespace {

double tsp(const Wrench& a, const Wrench& b, const Wrench& c) { return a.cross(b).dot(c); }

// The third contact's wrenches of a 2-contact equation, which 4.1 and 4.2 never read.
const EdgeWrenches kUnused{Wrench::Zero(), Wrench::Zero()};

}  // namespace

std::string_view equation_number(BaseEquation e) {
  switch (e) {
    case BaseEquation::k4_1:
      return "4.1";
    case BaseEquation::k4_2:
      return "4.2";
    case BaseEquation::k4_5:
      return "4.5";
    case BaseEquation::k4_6:
      return "4.6";
    case BaseEquation::k4_8:
      return "4.8";
    case BaseEquation::k4_12:
      return "4.12";
  }
  return "?";
}

namespace {

double base_equation(BaseEquation e, const EdgeWrenches& wi, const EdgeWrenches& wj,
                     const EdgeWrenches& wk) {
  switch (e) {
    case BaseEquation::k4_1:
      return tsp(wi.plus, wi.minus, wj.plus);
    case BaseEquation::k4_2:
      return tsp(wi.plus, wi.minus, wj.minus);
    case BaseEquation::k4_5:
      return tsp(wi.plus, wj.plus, wk.plus);
    case BaseEquation::k4_6:
      return tsp(wi.plus, wj.plus, wk.minus);
    case BaseEquation::k4_8:
      return tsp(wi.plus, wj.minus, wk.minus);
    case BaseEquation::k4_12:
      return tsp(wi.minus, wj.minus, wk.minus);
  }
  FINGERGAIT_UNREACHABLE("a base equation of section 4");
}

bool two_contact(BaseEquation e) { return e == BaseEquation::k4_1 || e == BaseEquation::k4_2; }

}  // namespace

double base_equation(BaseEquation e, const Curve& curve, double mu, double u_i, double u_j,
                     double u_k) {
  const EdgeWrenches wi = edge_wrenches(curve, u_i, mu);
  const EdgeWrenches wj = edge_wrenches(curve, u_j, mu);
  const EdgeWrenches wk = two_contact(e) ? kUnused : edge_wrenches(curve, u_k, mu);
  return base_equation(e, wi, wj, wk);
}

std::vector<FcSurface> fc_surfaces(int n) {
  std::vector<FcSurface> surfaces;
  const int m = 2 * n;
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      for (int c = b + 1; c < m; ++c) {
        FcSurface s;
        s.columns = {a, b, c};
        const int ca = a / 2, cb = b / 2, cc = c / 2;
        if (ca == cb || cb == cc) {
          // 2-contact: (w_i^+, w_i^-, w_j^±) up to a cyclic rotation.   (4.1), (4.2)
          const int i = ca == cb ? ca : cb;
          const int other = ca == cb ? c : a;
          s.base = other % 2 == 0 ? BaseEquation::k4_1 : BaseEquation::k4_2;
          s.contacts = {i, other / 2, -1};
        } else {
          // 3-contact: rotate the edge signs (+ first, − last) into 4.5, 4.6, 4.8, 4.12.
          const std::array<int, 3> col{a, b, c};
          const int minus_count = a % 2 + b % 2 + c % 2;
          int r = 0;  // the rotation: contacts (col[r], col[r+1], col[r+2]) mod 3
          switch (minus_count) {
            case 0:
              s.base = BaseEquation::k4_5;
              break;
            case 3:
              s.base = BaseEquation::k4_12;
              break;
            case 1:  // (+, +, −): the − last
              s.base = BaseEquation::k4_6;
              while (col[(r + 2) % 3] % 2 == 0) ++r;
              break;
            case 2:  // (+, −, −): the + first
              s.base = BaseEquation::k4_8;
              while (col[r] % 2 == 1) ++r;
              break;
          }
          s.contacts = {col[r] / 2, col[(r + 1) % 3] / 2, col[(r + 2) % 3] / 2};
          FINGERGAIT_DEMAND(s.contacts[0] != s.contacts[2] && s.contacts[1] != s.contacts[2]);
        }
        FINGERGAIT_DEMAND(s.contacts[0] != s.contacts[1] && s.contacts[1] < n);
        surfaces.push_back(s);
      }
    }
  }
  return surfaces;
}

double evaluate(const FcSurface& s, const Curve& curve, double mu, std::span<const double> q) {
  FINGERGAIT_ASSERT(s.contacts[0] >= 0 && static_cast<std::size_t>(s.contacts[0]) < q.size() &&
                    s.contacts[1] >= 0 && static_cast<std::size_t>(s.contacts[1]) < q.size());
  FINGERGAIT_ASSERT(s.two_contact() || static_cast<std::size_t>(s.contacts[2]) < q.size());
  const double u_k = s.two_contact() ? 0.0 : q[static_cast<std::size_t>(s.contacts[2])];
  return base_equation(s.base, curve, mu, q[static_cast<std::size_t>(s.contacts[0])],
                       q[static_cast<std::size_t>(s.contacts[1])], u_k);
}

double evaluate(const FcSurface& s, std::span<const EdgeWrenches> w) {
  const auto at = [&](int i) -> const EdgeWrenches& { return w[static_cast<std::size_t>(i)]; };
  return base_equation(s.base, at(s.contacts[0]), at(s.contacts[1]),
                       s.two_contact() ? kUnused : at(s.contacts[2]));
}

}  // namespace fingergait
