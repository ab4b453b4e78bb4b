// libFuzzer target: force closure of arbitrary wrench sets decoded from the bytes. No
// crash, no undefined behaviour, and one verdict from every test: force_closure_fast, the
// Definition 3.1 test, force_closure, the exact rational oracle of tests/support (on small
// sets), and the fast test again on the set reversed and with every wrench scaled by its
// own power of two (force closure is invariant under both, exactly).
//
// The bytes: the first chooses the encoding, the rest are wrenches, 3 numbers each:
//   0: raw little-endian doubles (non-finite ones read as 0), 8 bytes a number;
//   1: small integers −8 … 7, one nibble a number (parallel, coplanar and zero wrenches);
//   2: a signed byte times 2^e, e from a second byte in −600 … 600, two bytes a number
//      (the floating-point filter's range edges and the exact fallback);
//   3: the edge wrenches of an ellipse grasp: A, B, μ and the contacts u from bytes (the
//      wrenches of the application, near FC-surfaces).
// At most 24 wrenches (12 contacts) are decoded.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "fuzz_check.h"
#include "support/exact_oracle.h"

namespace {

using fingergait::Wrench;

// Definition 3.1 is O(m³) and sets of small integers send most signs to the exact path.
constexpr std::size_t kMaxWrenches = 24;
// The exact oracle is O(m³) in rationals.
constexpr std::size_t kMaxOracleWrenches = 12;

std::vector<Wrench> decode(const std::uint8_t* data, std::size_t size) {
  std::vector<Wrench> w;
  if (size == 0) return w;
  const int mode = data[0] % 4;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  if (mode == 0) {
    for (std::size_t at = 0; at + 24 <= n && w.size() < kMaxWrenches; at += 24) {
      Wrench v;
      for (int k = 0; k < 3; ++k) {
        double x = 0.0;
        std::memcpy(&x, p + at + 8 * static_cast<std::size_t>(k), sizeof x);
        v[k] = std::isfinite(x) ? x : 0.0;
      }
      w.push_back(v);
    }
  } else if (mode == 1) {
    for (std::size_t at = 0; at + 2 <= n && w.size() < kMaxWrenches; at += 2) {
      const int a = p[at] & 0xf, b = p[at] >> 4, c = p[at + 1] & 0xf;
      w.emplace_back(a - 8, b - 8, c - 8);
    }
  } else if (mode == 2) {
    for (std::size_t at = 0; at + 6 <= n && w.size() < kMaxWrenches; at += 6) {
      Wrench v;
      for (int k = 0; k < 3; ++k) {
        const auto mantissa = static_cast<std::int8_t>(p[at + 2 * static_cast<std::size_t>(k)]);
        const int e =
            static_cast<int>(p[at + 2 * static_cast<std::size_t>(k) + 1] * 1201 / 255) - 600;
        v[k] = std::ldexp(static_cast<double>(mantissa), e);
      }
      w.push_back(v);
    }
  } else {
    if (n < 3) return w;
    // A = 0.5 + i/2 and B = 0.5 + j/2, i, j = 0 … 15 (each ellipse built once), μ ∈ (0, 2].
    const int i = p[0] % 16, j = p[1] % 16;
    const double mu = 0.01 + p[2] / 128.0;
    static std::map<int, std::shared_ptr<const fingergait::Curve>> ellipses;
    std::shared_ptr<const fingergait::Curve>& curve = ellipses[16 * i + j];
    if (!curve) curve = fingergait::make_ellipse(0.5 + i / 2.0, 0.5 + j / 2.0);
    std::vector<double> u;
    for (std::size_t at = 3; at + 2 <= n && u.size() < kMaxWrenches / 2; at += 2) {
      u.push_back(fingergait::kTwoPi * (p[at] | p[at + 1] << 8) / 65536.0);
    }
    w = fingergait::grasp_map(*curve, u, mu);
  }
  return w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using fingergait::fuzz::fail;
  const std::vector<Wrench> w = decode(data, size);
  const bool fast = fingergait::force_closure_fast(w);
  const bool def31 = fingergait::force_closure_def31(w);
  if (fast != def31) fail("force_closure_fast and force_closure_def31 disagree");
  if (fingergait::force_closure(w) != fast) fail("force_closure disagrees with both tests");
  if (w.size() <= kMaxOracleWrenches && fingergait::test_support::exact_force_closure(w) != fast) {
    fail("the exact rational oracle disagrees");
  }
  // Reversed (the fast test's pseudo-random order visits them differently) and scaled by
  // powers of two, which is exact unless it overflows or underflows.
  std::vector<Wrench> other(w.rbegin(), w.rend());
  bool exact_scaling = true;
  for (std::size_t i = 0; i < other.size(); ++i) {
    const int e = static_cast<int>(i % 7) * 3 - 9;
    for (int k = 0; k < 3; ++k) {
      const double x = std::ldexp(other[i][k], e);
      exact_scaling &= std::ldexp(x, -e) == other[i][k] && std::isfinite(x);
      other[i][k] = x;
    }
  }
  if (exact_scaling && fingergait::force_closure_fast(other) != fast) {
    fail("the verdict changes when the wrenches are reversed and scaled by powers of two");
  }
  return 0;
}
