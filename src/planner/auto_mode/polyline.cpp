// Auto mode's polyline questions (polyline.hpp): nearest point, point at a fraction of
// the length, farthest vertex from the chord.
#include "planner/auto_mode/polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/scratch_paths.hpp"

namespace homotopath::auto_mode {

NearestOnPolyline::NearestOnPolyline(const Polyline& line) : line_(line) {
  for (std::size_t i = 0; i + 1 < line.size(); i += kRun) {
    Vec2d lo = line[i], hi = line[i];
    for (std::size_t k = i + 1; k <= std::min(i + kRun, line.size() - 1); ++k) {
      lo = {std::min(lo.x, line[k].x), std::min(lo.y, line[k].y)};
      hi = {std::max(hi.x, line[k].x), std::max(hi.y, line[k].y)};
    }
    runs_.push_back({lo, hi});
  }
}

Vec2d NearestOnPolyline::operator()(Vec2d p, Vec2d& direction) const {
  Vec2d best = line_.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const Vec2d lo = runs_[r].first, hi = runs_[r].second;
    const double bx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
    const double by = std::max({lo.y - p.y, 0.0, p.y - hi.y});
    if (bx * bx + by * by > best_d) continue;
    const std::size_t end = std::min(r * kRun + kRun, line_.size() - 1);
    for (std::size_t i = r * kRun; i < end; ++i) {
      const Vec2d a = line_[i], ab = line_[i + 1] - a;
      const double l2 = ab.x * ab.x + ab.y * ab.y;
      double t = l2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / l2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const Vec2d q{a.x + t * ab.x, a.y + t * ab.y};
      const double d = dot(p - q, p - q);  // squared: the same nearest point, no root
      if (d < best_d) {
        best_d = d;
        best = q;
        direction = ab;
      }
    }
  }
  return best;
}

Vec2d point_at_fraction(const Polyline& line, double fraction, std::size_t& before) {
  double want = path_length(line) * fraction;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double l = norm(line[i + 1] - line[i]);
    if (want <= l || i + 2 == line.size()) {
      const double t = l > 0 ? std::clamp(want / l, 0.0, 1.0) : 0;
      before = i;
      return {line[i].x + t * (line[i + 1].x - line[i].x),
              line[i].y + t * (line[i + 1].y - line[i].y)};
    }
    want -= l;
  }
  before = 0;
  return line.front();
}

std::size_t farthest_from_chord(const Polyline& line) {
  const Vec2d a = line.front(), ab = line.back() - a;
  const double chord = norm(ab);
  const double total = path_length(line);
  double farthest = 0.1 * chord, along = 0, farthest_along = 0;
  std::size_t index = 0;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    along += norm(line[i] - line[i - 1]);
    const Vec2d ap = line[i] - a;
    const double d = chord > 0 ? std::fabs(ab.x * ap.y - ab.y * ap.x) / chord : norm(ap);
    if (d > farthest) {
      farthest = d;
      index = i;
      farthest_along = along;
    }
  }
  return farthest_along > 0.15 * total && farthest_along < 0.85 * total ? index : 0;
}

}  // namespace homotopath::auto_mode
