// Shapes in pixels turned into triangles: the tile mask and the tessellator (tessellator.h).
#include "tessellator.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fingergait::render::internal {

Color clamped(const Color& c) {
  return {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f),
          std::clamp(c.a, 0.0f, 1.0f)};
}

int disk_segments(double r_px) {
  const double n = r_px > kDiskTolerance ? kPi / std::acos(1.0 - kDiskTolerance / r_px) : 24.0;
  return static_cast<int>(std::clamp(std::ceil(n), 24.0, double{kMaxSegments}));
}

bool is_convex(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  int sign = 0;
  double total_turn = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = p[(i + 1) % n] - p[i];
    const Vec2 e1 = p[(i + 2) % n] - p[(i + 1) % n];
    const double c = cross2(e0, e1);
    const double scale = e0.squaredNorm() + e1.squaredNorm();
    if (std::abs(c) > 1e-12 * scale) {
      const int si = c > 0.0 ? 1 : -1;
      if (sign != 0 && si != sign) return false;
      sign = si;
    }
    if (scale > 0.0) total_turn += std::atan2(c, e0.dot(e1));
  }
  return sign != 0 && std::abs(std::abs(total_turn) - 2.0 * kPi) < 1e-6;
}

// --- TileMask ---

void TileMask::reset(int width, int height) {
  width_ = width;
  height_ = height;
  nx_ = (width + kTile - 1) / kTile;
  ny_ = (height + kTile - 1) / kTile;
  dirty_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
}

void TileMask::mark(double x_min, double y_min, double x_max, double y_max) {
  if (!(x_max >= -1.0 && y_max >= -1.0 && x_min <= width_ + 1.0 && y_min <= height_ + 1.0)) {
    return;
  }
  const int tx0 = tile(x_min - 1.0, nx_), tx1 = tile(x_max + 1.0, nx_);
  const int ty0 = tile(y_min - 1.0, ny_), ty1 = tile(y_max + 1.0, ny_);
  for (int ty = ty0; ty <= ty1; ++ty) {
    std::uint8_t* row = dirty_.data() + static_cast<std::ptrdiff_t>(ty) * nx_;
    std::fill(row + tx0, row + tx1 + 1, std::uint8_t{1});
  }
}

void TileMask::rects(std::vector<Rect>& out) {
  out.clear();
  open_.clear();
  for (int ty = 0; ty < ny_; ++ty) {
    next_.clear();
    const std::uint8_t* row = dirty_.data() + static_cast<std::ptrdiff_t>(ty) * nx_;
    for (int tx = 0; tx < nx_; ++tx) {
      if (!row[tx]) continue;
      int end = tx;
      while (end < nx_ && row[end]) ++end;
      Rect r{tx * kTile, ty * kTile, std::min(end * kTile, width_),
             std::min((ty + 1) * kTile, height_)};
      for (Rect& above : open_) {
        if (above.x0 == r.x0 && above.x1 == r.x1) {
          r.y0 = above.y0;
          above.x1 = above.x0;  // taken
          break;
        }
      }
      next_.push_back(r);
      tx = end;
    }
    // Rectangles of the row above that were not extended are complete.
    for (const Rect& above : open_) {
      if (above.x1 > above.x0) out.push_back(above);
    }
    std::swap(open_, next_);
  }
  out.insert(out.end(), open_.begin(), open_.end());
}

int TileMask::tile(double v, int n) const {
  return std::clamp(static_cast<int>(std::floor(v / kTile)), 0, n - 1);
}

// --- Tessellator ---

bool Tessellator::begin(const Color& colour, bool stroke) {
  colour_ = clamped(colour);
  if (!(colour_.a > 0.0f)) return false;
  const bool blend = colour_.a < 1.0f;
  const bool depth = blend && stroke;
  const bool overflow = depth && layer_ == kLayersPerBatch;
  if (runs_.empty() || runs_.back().blend != blend || runs_.back().depth != depth || overflow) {
    runs_.push_back(Run{static_cast<int>(out_.size()), 0, blend, depth, overflow});
  }
  if (overflow) layer_ = 0;
  z_ = 0.0f;
  if (depth) z_ = static_cast<float>(1.0 - (++layer_) * kLayerStep);
  return true;
}

void Tessellator::end() {
  if (!runs_.empty()) runs_.back().count = static_cast<int>(out_.size()) - runs_.back().first;
}

void Tessellator::triangle(const Vec2& a, const Vec2& b, const Vec2& c) {
  vertex(a);
  vertex(b);
  vertex(c);
  mask_.mark(std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}),
             std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()}));
}

void Tessellator::polygon(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  if (n < 3) return;
  if (!is_convex(p)) {
    for (int i = 1; i + 1 < n; ++i) triangle(p[0], p[i], p[i + 1]);
    return;
  }
  const int a = n / 3, b = (2 * n) / 3;
  triangle(p[0], p[a], p[b]);
  bisect(p, 0, a);
  bisect(p, a, b);
  bisect(p, b, n);
}

void Tessellator::circle(const Vec2& c, double r, int n, std::vector<Vec2>& ring) {
  const double step = 2.0 * kPi / n;
  const double big_r = r * std::sqrt(step / std::sin(step));
  ring.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    ring[static_cast<std::size_t>(k)] = c + big_r * Vec2(std::cos(k * step), std::sin(k * step));
  }
}

void Tessellator::stroke(const std::vector<Vec2>& points, double width, bool closed) {
  if (!(width > 0.0)) return;
  distinct_points(points, closed);
  const std::size_t n = pts_.size();
  if (n < 2) return;
  const bool loop = closed && n > 2;
  const std::size_t segments = loop ? n : n - 1;
  const double h = 0.5 * width;
  segment_directions(segments);
  joints(segments, loop, h);
  quads(segments, h);
  round_joins(segments, h);
}

// The points without repeats (and without a closing point equal to the first), into pts_.
void Tessellator::distinct_points(const std::vector<Vec2>& points, bool closed) {
  pts_.clear();
  for (const Vec2& p : points) {
    if (pts_.empty() || (p - pts_.back()).squaredNorm() > 1e-18) pts_.push_back(p);
  }
  if (closed && pts_.size() > 2 && (pts_.front() - pts_.back()).squaredNorm() <= 1e-18) {
    pts_.pop_back();
  }
}

// Unit directions and lengths of the segments, segment i from point i to point i + 1 (mod n).
void Tessellator::segment_directions(std::size_t segments) {
  const std::size_t n = pts_.size();
  dirs_.resize(segments);
  lengths_.resize(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 d = pts_[(i + 1) % n] - pts_[i];
    lengths_[i] = d.norm();
    dirs_[i] = d / lengths_[i];
  }
}

// Each point's turn and left offset: the miter at a mitred joint, else the normal of the
// segment that leaves it (ends and round joints have no shared offset). A joint of turn θ
// between normals n_in and n_out is mitred when the miter passes the round join by at most
// kJoinTolerance (cos(θ/2) >= h / (h + kJoinTolerance)) and its inner corner h |tan(θ/2)|
// stays within half of each segment; its offset is (n_in + n_out) h / (1 + n_in·n_out).
void Tessellator::joints(std::size_t segments, bool loop, double h) {
  const std::size_t n = pts_.size();
  turns_.assign(n, 0.0);
  mitred_.assign(n, 0);
  offsets_.resize(n);
  const double min_cos_half = h / (h + kJoinTolerance);
  for (std::size_t j = 0; j < n; ++j) {
    const bool joint = loop || (j > 0 && j + 1 < n);
    if (!joint) continue;
    const std::size_t in = (j + segments - 1) % segments, out = j % segments;
    const Vec2 n_in = left_normal(dirs_[in]), n_out = left_normal(dirs_[out]);
    turns_[j] = std::atan2(cross2(dirs_[in], dirs_[out]), dirs_[in].dot(dirs_[out]));
    const double cos_half = std::cos(0.5 * turns_[j]);
    const double inner = h * std::abs(std::tan(0.5 * turns_[j]));
    if (cos_half >= min_cos_half && inner <= 0.5 * std::min(lengths_[in], lengths_[out])) {
      mitred_[j] = 1;
      offsets_[j] = (n_in + n_out) * (h / (1.0 + n_in.dot(n_out)));
    }
  }
}

// One quad per segment, from its start's offset to its end's.
void Tessellator::quads(std::size_t segments, double h) {
  const std::size_t n = pts_.size();
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j0 = i, j1 = (i + 1) % n;
    const Vec2 off = h * left_normal(dirs_[i]);
    const Vec2 o0 = mitred_[j0] ? offsets_[j0] : off;
    const Vec2 o1 = mitred_[j1] ? offsets_[j1] : off;
    const Vec2& a = pts_[j0];
    const Vec2& b = pts_[j1];
    triangle(a + o0, b + o1, b - o1);
    triangle(a + o0, b - o1, a - o0);
  }
}

// Round joins: a fan about the joint from one segment's outer corner to the next's, in steps
// of at most 2 acos(1 - kJoinTolerance / h) (each chord within kJoinTolerance of the arc)
// and at most π/2.
void Tessellator::round_joins(std::size_t segments, double h) {
  const std::size_t n = pts_.size();
  const double max_step =
      std::min(h > kJoinTolerance ? 2.0 * std::acos(1.0 - kJoinTolerance / h) : kPi, kPi / 2);
  for (std::size_t j = 0; j < n; ++j) {
    const double turn = turns_[j];
    if (mitred_[j] || std::abs(turn) < 1e-12) continue;
    // A left turn (positive) opens the right side, a right turn the left side.
    const Vec2 start = (turn > 0.0 ? -h : h) * left_normal(dirs_[(j + segments - 1) % segments]);
    const int k = static_cast<int>(std::ceil(std::abs(turn) / max_step));
    const double step = turn / k;
    const Vec2& p = pts_[j];
    Vec2 prev = p + start;
    for (int i = 1; i <= k; ++i) {
      const double c = std::cos(i * step), s = std::sin(i * step);
      const Vec2 next = p + Vec2(c * start.x() - s * start.y(), s * start.x() + c * start.y());
      triangle(p, prev, next);
      prev = next;
    }
  }
}

void Tessellator::bisect(const std::vector<Vec2>& p, int i, int j) {
  if (j - i < 2) return;
  const int n = static_cast<int>(p.size());
  const int m = (i + j) / 2;
  triangle(p[static_cast<std::size_t>(i % n)], p[static_cast<std::size_t>(m % n)],
           p[static_cast<std::size_t>(j % n)]);
  bisect(p, i, m);
  bisect(p, m, j);
}

void Tessellator::vertex(const Vec2& p) {
  out_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), z_, colour_.r, colour_.g,
                  colour_.b, colour_.a});
}

}  // namespace fingergait::render::internal
