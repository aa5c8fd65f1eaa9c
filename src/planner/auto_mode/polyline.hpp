// Internal to auto mode: the polylines a plan works with (routes and legs' routes, in
// scratch memory) and the questions the legs ask of them: the nearest point to an
// obstacle, the point at a fraction of the length, and where a route bends most.
#pragma once

#include <cstddef>
#include <utility>

#include "homotopath/problem.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath::auto_mode {

// A plan's working containers live in its scratch arena (scratch_memory.hpp).
using detail::ScratchVector;
using Polyline = ScratchVector<Vec2d>;

// The nearest point of a polyline to p, and the direction of its segment. Runs of
// kRun segments have bounding boxes: a run whose box is farther than the best point
// so far is skipped (the answer is that of a scan of every segment).
class NearestOnPolyline {
 public:
  explicit NearestOnPolyline(const Polyline& line);

  Vec2d operator()(Vec2d p, Vec2d& direction) const;

 private:
  static constexpr std::size_t kRun = 8;
  const Polyline& line_;
  ScratchVector<std::pair<Vec2d, Vec2d>> runs_;  // bounding boxes (lo, hi)
};

// The point at a fraction of the polyline's arc length, and the index of the
// vertex before it.
Vec2d point_at_fraction(const Polyline& line, double fraction, std::size_t& before);

// The index of the polyline's inner vertex farthest from its chord (Douglas-Peucker's
// split point) when that is more than a tenth of the chord from it and within the
// middle 70 % of the polyline's length; else 0.
std::size_t farthest_from_chord(const Polyline& line);

}  // namespace homotopath::auto_mode
