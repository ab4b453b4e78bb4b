// The periodic cubic spline through counter-clockwise points, and the reader of points
// files.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "text_table.h"

namespace fingergait {
namespace {

// Larger files are not point lists; refusing them bounds the work of a bad input.
constexpr std::size_t kMaxPointsBytes = std::size_t{16} << 20;
// Any coordinate beyond this in magnitude is a typo, not an object (as in scenarios).
constexpr double kMaxCoordinate = 1e6;

// Where an input point came from, for error messages: "points file 'f' line 12" when it
// was read from a file, "object 'points:f' point 5" (counting from 1) otherwise.
class PointLabels {
 public:
  explicit PointLabels(std::string source) : source_(std::move(source)) {}
  PointLabels(std::string source, std::vector<int> lines)
      : source_(std::move(source)), lines_(std::move(lines)) {}

  std::string whole() const {
    return lines_.empty() ? "object 'points:" + source_ + "'" : "points file '" + source_ + "'";
  }
  std::string at(std::size_t i) const {
    return lines_.empty() ? whole() + " point " + std::to_string(i + 1)
                          : whole() + " line " + std::to_string(lines_[i]);
  }
  std::string name(std::size_t i) const {
    return lines_.empty() ? "point " + std::to_string(i + 1)
                          : "the point on line " + std::to_string(lines_[i]);
  }

 private:
  std::string source_;
  std::vector<int> lines_;
};

std::string format_number(double x) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

// Solves the cyclic tridiagonal system
//   sub[i] x[i−1] + diag[i] x[i] + super[i] x[i+1] = rhs[i],  indices modulo n (n ≥ 3),
// by the Thomas algorithm with the Sherman–Morrison correction for the two corners.
// The spline's matrix is strictly diagonally dominant, so no pivoting is needed.
std::vector<Vec2> solve_cyclic_tridiagonal(const std::vector<double>& sub,
                                           const std::vector<double>& diag,
                                           const std::vector<double>& super,
                                           const std::vector<Vec2>& rhs) {
  const std::size_t n = diag.size();
  FINGERGAIT_DEMAND(n >= 3 && sub.size() == n && super.size() == n && rhs.size() == n);
  const double corner_low = super[n - 1];  // row n−1, column 0
  const double corner_high = sub[0];       // row 0, column n−1
  const double gamma = -diag[0];
  std::vector<double> d = diag;
  d[0] -= gamma;
  d[n - 1] -= corner_low * corner_high / gamma;

  // Thomas algorithm for the plain tridiagonal part, solving for rhs and the
  // Sherman–Morrison vector (gamma, 0, ..., 0, corner_low) together.
  std::vector<double> c_prime(n);
  std::vector<Vec2> x(n);
  std::vector<double> z(n, 0.0);
  std::vector<double> w(n, 0.0);
  w[0] = gamma;
  w[n - 1] = corner_low;
  c_prime[0] = super[0] / d[0];
  x[0] = rhs[0] / d[0];
  z[0] = w[0] / d[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double m = d[i] - sub[i] * c_prime[i - 1];
    c_prime[i] = super[i] / m;
    x[i] = (rhs[i] - sub[i] * x[i - 1]) / m;
    z[i] = (w[i] - sub[i] * z[i - 1]) / m;
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    x[i] -= c_prime[i] * x[i + 1];
    z[i] -= c_prime[i] * z[i + 1];
  }

  // Sherman–Morrison correction.
  const double v_last = corner_high / gamma;
  const Vec2 numerator = x[0] + v_last * x[n - 1];
  const double denominator = 1.0 + z[0] + v_last * z[n - 1];
  const Vec2 factor = numerator / denominator;
  for (std::size_t i = 0; i < n; ++i) x[i] -= factor * z[i];
  return x;
}

// A periodic C² cubic through P_0..P_{n−1}: knots t_i = 2π c_i / c_n with c_i the
// cumulative chord length, and on segment i, τ = u − t_i ∈ [0, h_i],
//   p(u) = a_i + b_i τ + c_i τ² + d_i τ³.
// The second derivatives M_i = p''(t_i) solve, cyclically,
//   h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1}
//     = 6 ((P_{i+1} − P_i) / h_i − (P_i − P_{i−1}) / h_{i−1}),
// and a_i = P_i, b_i = (P_{i+1} − P_i)/h_i − h_i (2 M_i + M_{i+1})/6, c_i = M_i/2,
// d_i = (M_{i+1} − M_i)/(6 h_i).
// On a segment p' × p'' = 2 b×c + 6 b×d τ + 6 c×d τ² (the cubic terms cancel), so
// convexity, p' × p'' > 0, is checked exactly on each segment.
class PointSpline final : public Curve {
 public:
  PointSpline(const std::vector<Vec2>& points, const PointLabels& labels, const std::string& source)
      : Curve("points:" + source) {
    check_polygon(points, labels);
    fit(points);
    check_segments(labels);
    finish_construction();
  }

  Vec2 point(double u) const override {
    const auto [i, tau] = locate(u);
    return a_[i] + tau * (b_[i] + tau * (c_[i] + tau * d_[i]));
  }
  Vec2 d1(double u) const override {
    const auto [i, tau] = locate(u);
    return b_[i] + tau * (2.0 * c_[i] + tau * 3.0 * d_[i]);
  }
  Vec2 d2(double u) const override {
    const auto [i, tau] = locate(u);
    return 2.0 * c_[i] + tau * 6.0 * d_[i];
  }

  // The points, a_i = P_i.
  std::vector<double> definition() const override {
    std::vector<double> xy;
    xy.reserve(2 * a_.size());
    for (const Vec2& p : a_) {
      xy.push_back(p.x());
      xy.push_back(p.y());
    }
    return xy;
  }

 protected:
  std::vector<double> breakpoints() const override {
    return std::vector<double>(knots_.begin(), knots_.end() - 1);
  }

 private:
  struct Location {
    std::size_t segment;
    double tau;
  };

  Location locate(double u) const {
    const double w = wrap_parameter(u);
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), w);
    std::size_t i = static_cast<std::size_t>(std::distance(knots_.begin(), it));
    i = std::clamp<std::size_t>(i, 1, a_.size()) - 1;
    FINGERGAIT_ASSERT(knots_.size() == a_.size() + 1 && w >= knots_[i]);
    return {i, w - knots_[i]};
  }

  // Refuses too few, non-finite or repeated points, clockwise order and polygons that
  // are not strictly convex or wind more than once.
  static void check_polygon(const std::vector<Vec2>& points, const PointLabels& labels) {
    const std::size_t n = points.size();
    if (n < 4) {
      throw InputError(labels.whole() + ": " + std::to_string(n) +
                       " points; at least 4 are needed");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!points[i].allFinite()) throw InputError(labels.at(i) + ": non-finite coordinate");
      if (points[i].cwiseAbs().maxCoeff() > kMaxCoordinate) {
        throw InputError(labels.at(i) + ": coordinate magnitude above 1e6 is absurd (" +
                         format_number(points[i].x()) + ", " + format_number(points[i].y()) + ")");
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t next = (i + 1) % n;
      if (points[i] == points[next]) {
        if (next == 0) {
          throw InputError(labels.at(i) + ": the last point repeats the first; the curve " +
                           "closes by itself, leave the closing point out");
        }
        throw InputError(labels.at(next) + ": repeats " + labels.name(i));
      }
    }
    // Orientation from the signed area (shoelace formula).
    double twice_area = 0.0;
    for (std::size_t i = 0; i < n; ++i) twice_area += cross2(points[i], points[(i + 1) % n]);
    if (twice_area < 0.0) {
      throw InputError(labels.whole() +
                       ": the points run clockwise; they must be counter-clockwise");
    }
    if (!(twice_area > 0.0)) throw InputError(labels.whole() + ": the points enclose no area");
    // Every turn to the left, and the turns adding up to one full turn.
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 in = points[i] - points[(i + n - 1) % n];
      const Vec2 out = points[(i + 1) % n] - points[i];
      const double turn = cross2(in, out);
      if (!(turn > 0.0)) {
        throw InputError(labels.at(i) + ": the points do not form a convex polygon (the " +
                         "boundary does not turn left at this point)");
      }
      turning += std::atan2(turn, in.dot(out));
    }
    if (std::abs(turning - kTwoPi) > 1e-6) {
      throw InputError(labels.whole() + ": the points wind around " +
                       format_number(std::round(turning / kTwoPi)) +
                       " times; a convex curve winds once");
    }
  }

  void fit(const std::vector<Vec2>& points) {
    const std::size_t n = points.size();
    // Knots proportional to the cumulative chord length, ending exactly at 2π.
    std::vector<double> cumulative(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      cumulative[i + 1] = cumulative[i] + (points[(i + 1) % n] - points[i]).norm();
    }
    knots_.resize(n + 1);
    for (std::size_t i = 0; i < n; ++i) knots_[i] = kTwoPi * (cumulative[i] / cumulative[n]);
    knots_[n] = kTwoPi;
    std::vector<double> h(n);
    for (std::size_t i = 0; i < n; ++i) h[i] = knots_[i + 1] - knots_[i];

    // The cyclic system for the second derivatives M_i.
    std::vector<double> sub(n), diag(n), super(n);
    std::vector<Vec2> rhs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t prev = (i + n - 1) % n;
      const std::size_t next = (i + 1) % n;
      sub[i] = h[prev];
      diag[i] = 2.0 * (h[prev] + h[i]);
      super[i] = h[i];
      rhs[i] = 6.0 * ((points[next] - points[i]) / h[i] - (points[i] - points[prev]) / h[prev]);
    }
    const std::vector<Vec2> m = solve_cyclic_tridiagonal(sub, diag, super, rhs);

    // Polynomial coefficients per segment.
    a_.resize(n);
    b_.resize(n);
    c_.resize(n);
    d_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t next = (i + 1) % n;
      a_[i] = points[i];
      b_[i] = (points[next] - points[i]) / h[i] - h[i] * (2.0 * m[i] + m[next]) / 6.0;
      c_[i] = 0.5 * m[i];
      d_[i] = (m[next] - m[i]) / (6.0 * h[i]);
    }
  }

  // p' × p'' > 0 on every segment: the quadratic q(τ) = 2 b×c + 6 b×d τ + 6 c×d τ² is
  // positive at both ends and at its vertex when that lies inside [0, h].
  void check_segments(const PointLabels& labels) const {
    const std::size_t n = a_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double q0 = 2.0 * cross2(b_[i], c_[i]);
      const double q1 = 6.0 * cross2(b_[i], d_[i]);
      const double q2 = 6.0 * cross2(c_[i], d_[i]);
      const double h = knots_[i + 1] - knots_[i];
      const auto q = [&](double tau) { return q0 + tau * (q1 + tau * q2); };
      double lowest = std::min(q(0.0), q(h));
      if (q2 != 0.0) {
        const double vertex = -q1 / (2.0 * q2);
        if (vertex > 0.0 && vertex < h) lowest = std::min(lowest, q(vertex));
      }
      if (!(lowest > 0.0)) {
        throw InputError(labels.at(i) + ": the spline from this point to the next is not " +
                         "convex (x'y'' − y'x'' reaches " + format_number(lowest) +
                         "); add points there or smooth the corner");
      }
    }
  }

  std::vector<double> knots_;
  std::vector<Vec2> a_;
  std::vector<Vec2> b_;
  std::vector<Vec2> c_;
  std::vector<Vec2> d_;
};

// Parses a whole token as a number: std::errc() on success, result_out_of_range when
// its magnitude exceeds a double's, invalid_argument when it is not a number at all.
std::errc parse_number(std::string_view token, double& value) {
  const char* last = token.data() + token.size();
  const auto result = std::from_chars(token.data(), last, value);
  if (result.ptr != last) return std::errc::invalid_argument;
  return result.ec;
}

}  // namespace

std::shared_ptr<const Curve> make_point_spline(const std::vector<Vec2>& points,
                                               const std::string& source) {
  return std::make_shared<const PointSpline>(points, PointLabels(source), source);
}

std::shared_ptr<const Curve> read_point_spline(const std::string& path) {
  const std::string file = "points file '" + path + "'";
  std::string text;
  switch (read_bounded(path, kMaxPointsBytes, text)) {
    case ReadStatus::ok:
      break;
    case ReadStatus::is_directory:
      throw InputError(file + ": is a directory");
    case ReadStatus::cannot_open:
      throw InputError(file + ": cannot be opened");
    case ReadStatus::read_error:
      throw InputError(file + ": cannot be read");
  }
  return parse_point_spline(text, path);
}

std::shared_ptr<const Curve> parse_point_spline(std::string_view text, const std::string& source) {
  const std::string file = "points file '" + source + "'";
  if (text.size() > kMaxPointsBytes) {
    throw InputError(file + ": larger than " + std::to_string(kMaxPointsBytes >> 20) +
                     " MiB; not a points file");
  }

  internal::require_text(text, file);

  // Every line with fields holds exactly two finite numbers.
  std::vector<Vec2> points;
  std::vector<int> lines;
  internal::for_each_row(text, [&](int line_number, const std::vector<std::string_view>& tokens) {
    const std::string where = file + " line " + std::to_string(line_number);
    if (tokens.size() != 2) throw InputError(where + ": expected two numbers 'x y'");
    std::array<double, 2> xy = {0.0, 0.0};
    for (std::size_t k = 0; k < 2; ++k) {
      const std::errc status = parse_number(tokens[k], xy[k]);
      if (status == std::errc::result_out_of_range) {
        throw InputError(where + ": number '" + std::string(tokens[k]) + "' is out of range");
      }
      if (status != std::errc()) throw InputError(where + ": expected two numbers 'x y'");
      if (!std::isfinite(xy[k])) {
        throw InputError(where + ": non-finite number '" + std::string(tokens[k]) + "'");
      }
    }
    points.emplace_back(xy[0], xy[1]);
    lines.push_back(line_number);
  });
  if (points.empty())
    throw InputError(file + ": no points (the file is empty or holds only comments)");
  return std::make_shared<const PointSpline>(points, PointLabels(source, std::move(lines)), source);
}

}  // namespace fingergait
