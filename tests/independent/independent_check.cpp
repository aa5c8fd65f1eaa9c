#include "independent_check.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>

namespace homotopath::independent {
namespace {

using LD = long double;

struct P {
  LD x = 0, y = 0;
};

P sub(P a, P b) {
  return {a.x - b.x, a.y - b.y};
}
LD dotp(P a, P b) {
  return a.x * b.x + a.y * b.y;
}
LD length(P a) {
  return std::sqrt(a.x * a.x + a.y * a.y);
}

// Distance from point q to the segment [a, b]; every length here is about 1 or less
// (the caller scaled them), so the squares neither overflow nor underflow.
LD point_segment_distance(P q, P a, P b) {
  const P d = sub(b, a);
  const LD dd = dotp(d, d);
  LD t = 0;
  if (dd > 0) t = std::clamp(dotp(sub(q, a), d) / dd, LD(0), LD(1));
  const P closest{a.x + t * d.x, a.y + t * d.y};
  return length(sub(q, closest));
}

// Distance from point q to the axis-aligned box [-hw, hw] x [-hh, hh] (0 inside).
LD point_box_distance(P q, LD hw, LD hh) {
  const LD du = std::max(std::fabs(q.x) - hw, LD(0));
  const LD dv = std::max(std::fabs(q.y) - hh, LD(0));
  return std::sqrt(du * du + dv * dv);
}

// The smallest value over t in [0, 1] of max(|u(t)| - hw, |v(t)| - hh), the segment
// from a to b: the maximum of four affine functions of t is convex and piecewise
// affine, so its minimum is at t = 0, t = 1 or where two of the four are equal. It is
// <= 0 exactly when the segment meets the closed box, and then it is the signed
// distance of the segment's deepest point (inside the box the signed distance is
// max(|u| - hw, |v| - hh)).
LD box_envelope_minimum(P a, P b, LD hw, LD hh) {
  const P d = sub(b, a);
  // l_k(t) = c_k + s_k t
  const LD c[4] = {a.x - hw, -a.x - hw, a.y - hh, -a.y - hh};
  const LD s[4] = {d.x, -d.x, d.y, -d.y};
  const auto envelope = [&](LD t) {
    LD m = -std::numeric_limits<LD>::infinity();
    for (int k = 0; k < 4; ++k) m = std::max(m, c[k] + s[k] * t);
    return m;
  };
  LD best = std::min(envelope(0), envelope(1));
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const LD ds = s[i] - s[j];
      if (ds == 0) continue;
      const LD t = (c[j] - c[i]) / ds;
      if (t > 0 && t < 1) best = std::min(best, envelope(t));
    }
  return best;
}

// cos and sin of a rotation by `degrees`, exact at multiples of 90 degrees.
void rotation(double degrees, LD& cosine, LD& sine) {
  const LD reduced = std::fmod(static_cast<LD>(degrees), LD(360));  // exact
  if (reduced == 0) {
    cosine = 1, sine = 0;
  } else if (reduced == 90 || reduced == -270) {
    cosine = 0, sine = 1;
  } else if (reduced == 180 || reduced == -180) {
    cosine = -1, sine = 0;
  } else if (reduced == 270 || reduced == -90) {
    cosine = 0, sine = -1;
  } else {
    const LD pi = 3.141592653589793238462643383279502884L;
    const LD radians = reduced * (pi / 180);
    cosine = std::cos(radians);
    sine = std::sin(radians);
  }
}

int rank(Verdict v) {
  return v == Verdict::clear ? 0 : v == Verdict::too_close_to_call ? 1 : 2;
}

}  // namespace

long double relative_error_bound() {
  return 256 * LDBL_EPSILON;
}

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::clear: return "clear";
    case Verdict::collides: return "collides";
    case Verdict::too_close_to_call: return "too_close_to_call";
  }
  return "unknown";
}

SegmentMargin segment_margin(Vec2d a, Vec2d b, const Obstacle& obstacle, double robot_radius) {
  const bool circle = obstacle.shape == ObstacleShape::circle;
  // Relative to the obstacle's centre, in long double.
  P pa{LD(a.x) - LD(obstacle.center.x), LD(a.y) - LD(obstacle.center.y)};
  P pb{LD(b.x) - LD(obstacle.center.x), LD(b.y) - LD(obstacle.center.y)};
  LD radius = circle ? LD(obstacle.radius) : 0;
  LD hw = circle ? 0 : LD(obstacle.size.x) / 2, hh = circle ? 0 : LD(obstacle.size.y) / 2;
  LD rr = robot_radius;
  // M: twice the largest component bounds every Euclidean length of the pair.
  const LD largest = 2 * std::max({std::fabs(pa.x), std::fabs(pa.y), std::fabs(pb.x),
                                   std::fabs(pb.y), radius, hw, hh, rr});
  SegmentMargin out;
  out.error_bound = relative_error_bound() * largest;
  // Scale by 2^-e (exact) so that the largest length is about 1.
  const int e = largest > 0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  const auto scaled = [e](LD v) { return std::ldexp(v, -e); };
  pa = {scaled(pa.x), scaled(pa.y)};
  pb = {scaled(pb.x), scaled(pb.y)};
  radius = scaled(radius), hw = scaled(hw), hh = scaled(hh), rr = scaled(rr);

  LD signed_distance;
  if (circle) {
    signed_distance = point_segment_distance({0, 0}, pa, pb) - radius;
  } else {
    // Into the rectangle's frame: rotate by minus its angle (it is turned
    // counter-clockwise by angle_deg).
    LD cs, sn;
    rotation(obstacle.angle_deg, cs, sn);
    const auto to_local = [cs, sn](P q) { return P{cs * q.x + sn * q.y, -sn * q.x + cs * q.y}; };
    const P la = to_local(pa), lb = to_local(pb);
    const LD envelope = box_envelope_minimum(la, lb, hw, hh);
    if (envelope <= 0) {
      signed_distance = envelope;
    } else {
      // Apart: the distance between a segment and a convex polygon that it does not
      // meet is attained at an end of the segment or at a corner of the polygon.
      signed_distance = std::min(point_box_distance(la, hw, hh), point_box_distance(lb, hw, hh));
      for (const LD su : {LD(-1), LD(1)})
        for (const LD sv : {LD(-1), LD(1)})
          signed_distance =
              std::min(signed_distance, point_segment_distance({su * hw, sv * hh}, la, lb));
    }
  }
  out.signed_distance = std::ldexp(signed_distance, e);
  out.margin = std::ldexp(signed_distance - rr, e);
  if (!std::isfinite(out.margin) || !std::isfinite(out.error_bound))
    out.verdict = Verdict::too_close_to_call;
  else if (out.margin > out.error_bound)
    out.verdict = Verdict::clear;
  else if (out.margin < -out.error_bound)
    out.verdict = Verdict::collides;
  else
    out.verdict = Verdict::too_close_to_call;
  return out;
}

PathVerdict verify_path(const Problem& problem, const std::vector<Vec2d>& path,
                        const VerifyOptions& options) {
  PathVerdict v;
  const auto fail = [&](const std::string& what) {
    if (v.message.empty()) v.message = what;
  };
  v.nonempty = !path.empty();
  if (!v.nonempty) {
    v.message = "empty path";
    return v;
  }
  v.finite = true;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (!std::isfinite(path[i].x) || !std::isfinite(path[i].y)) {
      v.finite = false;
      fail("vertex " + std::to_string(i) + " is not finite");
    }
  if (!v.finite) return v;
  const auto at = [&](Vec2d p, Vec2d q) {
    if (options.endpoint_tolerance <= 0) return p.x == q.x && p.y == q.y;
    return std::hypot(LD(p.x) - LD(q.x), LD(p.y) - LD(q.y)) <= LD(options.endpoint_tolerance);
  };
  v.starts_at_start = at(path.front(), problem.start);
  if (!v.starts_at_start) fail("the path does not begin at the start");
  v.ends_at_goal = at(path.back(), problem.goal);
  if (!v.ends_at_goal) fail("the path does not end at the goal");
  v.inside_bounds = true;
  if (problem.bounds) {
    const Bounds& bx = *problem.bounds;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Vec2d q = path[i];
      if (!(q.x >= bx.min.x && q.x <= bx.max.x && q.y >= bx.min.y && q.y <= bx.max.y)) {
        if (v.inside_bounds) fail("vertex " + std::to_string(i) + " lies outside the bounds");
        v.inside_bounds = false;
      }
    }
  }
  v.obstacles = Verdict::clear;
  std::string obstacle_message;
  v.min_margin = std::numeric_limits<LD>::infinity();
  const std::size_t segments = path.size() == 1 ? 1 : path.size() - 1;
  for (std::size_t o = 0; o < problem.obstacles.size(); ++o) {
    const Obstacle& ob = problem.obstacles[o];
    // A box around the inflated shape: half-side R + r, or hw + hh + r (at least half
    // the rectangle's diagonal) at any angle.
    const LD extent = (ob.shape == ObstacleShape::circle ? LD(ob.radius)
                                                         : LD(ob.size.x) / 2 + LD(ob.size.y) / 2) +
                      LD(problem.robot_radius);
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec2d a = path[i], b = path[std::min(i + 1, path.size() - 1)];
      if (options.cull) {
        const LD ax = LD(a.x) - LD(ob.center.x), ay = LD(a.y) - LD(ob.center.y);
        const LD bx = LD(b.x) - LD(ob.center.x), by = LD(b.y) - LD(ob.center.y);
        const LD gap = std::max({std::min(ax, bx) - extent, -extent - std::max(ax, bx),
                                 std::min(ay, by) - extent, -extent - std::max(ay, by)});
        const LD size =
            std::max({std::fabs(ax), std::fabs(bx), std::fabs(ay), std::fabs(by), extent});
        // The segment is at least `gap` beyond the inflated box, so its margin is at
        // least `gap`; 1e-6 of the pair's size is far above the rounding of `gap`
        // and of the bound.
        if (gap > LD(1e-6) * size) continue;
      }
      ++v.pairs_checked;
      const SegmentMargin m = segment_margin(a, b, ob, problem.robot_radius);
      if (m.margin < v.min_margin || v.worst_obstacle < 0) {
        v.min_margin = m.margin;
        v.worst_segment = i;
        v.worst_obstacle = static_cast<long>(o);
      }
      if (rank(m.verdict) > rank(v.obstacles)) {
        v.obstacles = m.verdict;
        std::ostringstream s;
        s.precision(17);
        s << "segment " << i << " against obstacle " << o << ": " << to_string(m.verdict)
          << " (margin " << static_cast<double>(m.margin) << ", error bound "
          << static_cast<double>(m.error_bound) << ")";
        obstacle_message = s.str();
      }
    }
  }
  fail(obstacle_message);  // the first pair of the worst verdict
  return v;
}

}  // namespace homotopath::independent
