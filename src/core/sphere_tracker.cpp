#include "homotopath/sphere_tracker.hpp"

#include <cmath>
#include <limits>

namespace homotopath {

const char* to_string(TrackStatus status) {
  switch (status) {
    case TrackStatus::tracking: return "tracking";
    case TrackStatus::success: return "success";
    case TrackStatus::corrector_failed: return "corrector_failed";
    case TrackStatus::max_steps: return "max_steps";
    case TrackStatus::left_workspace: return "left_workspace";
    case TrackStatus::closed_curve: return "closed_curve";
    case TrackStatus::collision: return "collision";
    case TrackStatus::singular_point: return "singular_point";
    case TrackStatus::time_limit: return "time_limit";
    case TrackStatus::step_size_too_small: return "step_size_too_small";
  }
  return "unknown";
}

namespace {

template <class T, class StopEarly>
CorrectorResult<T> newton_correct(const NewtonCorrector<T>& nc, const HomotopySystem<T>& system,
                                  const Point3<T>& centre, T radius, const Point3<T>& guess,
                                  StopEarly&& stop_early) {
  const T relative_tolerance = nc.relative_tolerance, tolerance = nc.tolerance;
  const int max_iterations = nc.max_iterations;
  const bool scale_sphere = nc.scale_sphere;
  CorrectorResult<T> r;
  Point3<T> x = guess;
  const T relative = relative_tolerance * radius;
  const T tol = relative_tolerance > T(0) && relative < tolerance ? relative : tolerance;
  T previous_res = std::numeric_limits<T>::infinity();
  for (int j = 0;; ++j) {
    const HomotopyValue<T> v = system.evaluate(x);
    const Point3<T> s = x - centre;
    // Scaled, S / (2r) ~ |x - c| - r near the sphere, with Jacobian row (x - c) / r.
    const T sphere_scale = scale_sphere ? T(1) / (T(2) * radius) : T(1);
    const T sphere = (dot(s, s) - radius * radius) * sphere_scale;
    const T res = std::sqrt(v.h1 * v.h1 + v.h2 * v.h2 + sphere * sphere);
    r.point = x;
    r.iterations = j;
    r.residual = res;
    r.value = v;
    if (!std::isfinite(res)) return r;
    if (res < tol) {
      r.converged = true;
      return r;
    }
    if (j == max_iterations) return r;
    // An update that shrank the residual by less than `contraction` is not converging
    // as Newton does near its root: give up now instead of after max_iterations.
    if (nc.contraction > T(0) && j >= 1 && res > nc.contraction * previous_res) return r;
    previous_res = res;
    if (j >= 1 && stop_early(x, v, res)) {
      r.stopped_early = true;
      return r;
    }
    // Rows a, b, c of the 3x3 Jacobian of HS; its inverse has columns
    // (b x c, c x a, a x b) / det.
    const Point3<T>& a = v.dh1;
    const Point3<T>& b = v.dh2;
    const Point3<T> c = s * (T(2) * sphere_scale);
    const Point3<T> bc = cross(b, c);
    const T det = dot(a, bc);
    const T scale = norm(a) * norm(b) * norm(c);
    if (!(std::fabs(det) > scale * T(1e-13))) return r;
    const Point3<T> step = (bc * v.h1 + cross(c, a) * v.h2 + cross(a, b) * sphere) * (T(1) / det);
    x = x - step;
  }
}

}  // namespace

template <class T>
CorrectorResult<T> NewtonCorrector<T>::correct(const HomotopySystem<T>& system,
                                               const Point3<T>& centre, T radius,
                                               const Point3<T>& guess) const {
  return newton_correct(*this, system, centre, radius, guess,
                        [](const Point3<T>&, const HomotopyValue<T>&, T) { return false; });
}

template <class T>
T RadiusPolicy<T>::next(T mu_previous, T mu_new) const {
  if (!variable) return r0;
  const T den = std::fabs(mu_new);
  if (!(den > T(0))) return r0;  // exp(-inf) = 0
  return r0 * (T(1) - (T(1) - delta) * std::exp(-std::fabs(mu_previous) / den));
}

template <class T>
bool ReversalGuard<T>::is_reversal(const Point3<T>& centre, const Point3<T>& point,
                                   const Point3<T>& back) const {
  // Eq. 28 compares the direction angles of the two normals; equal angles
  // (within the guard's angle) mean Newton found the point behind.
  const Point3<T> n = point - centre;
  const T len = norm(n);
  if (!(len > T(0))) return true;
  return dot(n, back) > cos_angle * len;
}

template <class T>
SphereTracker<T>::SphereTracker(const HomotopySystem<T>& system, const TrackerOptions<T>& options,
                                const Workspace<T>& workspace)
    : system_(&system), options_(options), workspace_(workspace) {
  corrector_.tolerance = options.tolerance;
  corrector_.relative_tolerance = options.relative_tolerance;
  corrector_.max_iterations = options.max_newton;
  corrector_.scale_sphere = options.step_control == StepControl::adaptive;
  radius_policy_.r0 = options.r0;
  radius_policy_.delta = options.delta;
  radius_policy_.variable = options.variable_radius;
  const T pi = T(3.14159265358979323846);
  reversal_guard_.cos_angle = std::cos(options.reversal_angle_deg * pi / T(180));
  cos_turn_ = std::cos(options.max_turn_deg * pi / T(180));
  cos_half_turn_ = std::cos(options.max_turn_deg * pi / T(360));
  corrector_.contraction = options.newton_contraction;
  const T early = options.early_turn_factor * options.max_turn_deg;
  cos_turn_early_ = std::cos(early * pi / T(180));
  cos_half_turn_early_ = std::cos(early * pi / T(360));
  reset();
}

template <class T>
void SphereTracker<T>::reset() {
  state_ = TrackerState<T>{};
  has_refused_point_ = false;
  const Point3<T> a = system_->start_point();
  state_.point = a;
  state_.centre = a;
  state_.radius = options_.r0;
  const HomotopyValue<T> v = system_->evaluate(a);
  // The paper orients the tangent by sg (eq. 20). An obstacle near the start can
  // flip the determinant's sign and send the curve to lambda < 0; adaptive step
  // control instead orients it so that lambda grows at the start, and keeps that
  // orientation by continuity (the cross product is continuous along the curve).
  orientation_ = system_->sg();
  Point3<T> t = EulerPredictor<T>::tangent(v, orientation_);
  if (options_.step_control == StepControl::adaptive && t.lambda < T(0)) {
    orientation_ = -orientation_;
    t = t * T(-1);
  }
  const T len = norm(t);
  state_.mu = t.lambda;
  if (!(len > T(0)) || !std::isfinite(len)) {
    state_.status = TrackStatus::singular_point;
    return;
  }
  state_.unit_tangent = t * (T(1) / len);
  if (chord_rule()) {
    state_.clearance = system_->field().clearance(a.x, a.y);
    const Point3<T> b = system_->goal_point();
    goal_clearance_ = system_->field().clearance(b.x, b.y);
  }
}

template <class T>
Point3<T> SphereTracker<T>::back_normal() const {
  // At the first step there is no previous point: the point behind lies
  // against the tangent.
  if (state_.has_previous) {
    const Point3<T> d = state_.previous - state_.centre;
    const T len = norm(d);
    if (len > T(0)) return d * (T(1) / len);
  }
  return state_.unit_tangent * T(-1);
}

template <class T>
bool SphereTracker<T>::chord_stays_free(const Point3<T>& x, T& c2) const {
  const TrackerState<T>& s = state_;
  c2 = system_->field().clearance(x.x, x.y);
  if (!(c2 > T(0))) return false;
  const T dx = x.x - s.point.x, dy = x.y - s.point.y;
  const T reach = options_.clearance_fraction * (s.clearance + c2);
  return dx * dx + dy * dy < reach * reach;
}

template <class T>
bool SphereTracker<T>::attempt(const Point3<T>& guess, StepRecord<T>& rec, Point3<T>& out,
                               HomotopyValue<T>& value, T& clearance) {
  // An iterate already near the curve (within kEarlyTurnResidual of the radius) whose
  // chord turns by early_turn_factor times the limit will be refused once it converges.
  constexpr T kEarlyTurnResidual = T(0.3);
  const bool early_turns = options_.early_turn_factor > T(0);
  const CorrectorResult<T> c = newton_correct(
      corrector_, *system_, state_.centre, state_.radius, guess,
      [this, early_turns](const Point3<T>& x, const HomotopyValue<T>& v, T residual) {
        return early_turns && residual < kEarlyTurnResidual * state_.radius &&
               turns_too_sharply(x, v, cos_turn_early_, cos_half_turn_early_);
      });
  rec.newton_iterations += c.iterations;
  // A point refused for its turn or its chord lies on (or, stopped early, near) the curve
  // one radius away: the retry at half the radius aims between it and the tangent.
  const auto refuse = [&](bool& flag) {
    flag = true;
    refused_point_ = c.point;
    has_refused_point_ = true;
    return false;
  };
  if (c.stopped_early) return refuse(rec.too_sharp);
  if (!c.converged) return false;
  if (reversal_guard_.is_reversal(state_.centre, c.point, back_normal())) {
    rec.reversal = true;
    return false;
  }
  if (turns_too_sharply(c.point, c.value, cos_turn_, cos_half_turn_)) return refuse(rec.too_sharp);
  if (chord_rule() && !chord_stays_free(c.point, clearance)) return refuse(rec.too_close);
  out = c.point;
  value = c.value;
  return true;
}

template <class T>
bool SphereTracker<T>::turns_too_sharply(const Point3<T>& x, const HomotopyValue<T>& v, T cos_turn,
                                         T cos_half_turn) const {
  const TrackerState<T>& s = state_;
  if (!turn_limit_applies(s.radius)) return false;
  const T bx = x.x - s.point.x, by = x.y - s.point.y;
  const T lb = std::sqrt(bx * bx + by * by);
  if (!(lb > T(0))) return false;
  // The chord against the curve's tangent at its end: on an arc that angle is half the
  // turn to the next chord of the same length, so a chord longer than the curve's bend
  // allows is refused before a short one has to turn sharply after it.
  const Point3<T> t = EulerPredictor<T>::tangent(v, orientation_);
  const T lt = std::sqrt(t.x * t.x + t.y * t.y);
  if (lt > T(0) && (bx * t.x + by * t.y) < cos_half_turn * lb * lt) return true;
  return turns_from_last_chord(bx, by, lb, cos_turn);
}

template <class T>
bool SphereTracker<T>::turns_from_last_chord(T bx, T by, T lb, T cos_turn) const {
  const TrackerState<T>& s = state_;
  if (!s.has_previous) return false;
  const T ax = s.point.x - s.previous.x, ay = s.point.y - s.previous.y;
  const T la = std::sqrt(ax * ax + ay * ay);
  if (!(la > T(0))) return false;
  return (ax * bx + ay * by) < cos_turn * la * lb;
}

template <class T>
bool SphereTracker<T>::may_finish_at_goal() {
  TrackerState<T>& s = state_;
  const Point3<T> goal = system_->goal_point();
  const T d = norm(goal - s.centre);
  if (!(d <= s.radius)) return false;
  // Chord rule: the chord to B keeps off the models too.
  if (chord_rule()) {
    const T gx = goal.x - s.point.x, gy = goal.y - s.point.y;
    const T reach = options_.clearance_fraction * (s.clearance + goal_clearance_);
    if (!(gx * gx + gy * gy < reach * reach)) {
      s.radius = T(0.5) * d;
      return false;
    }
  }
  // The chord to B obeys the turn limit too: a sphere that holds B far off the
  // curve's last direction (the curve bends just before B) is shrunk to half the
  // distance, so the last chords follow the bend.
  if (!turn_limit_applies(T(0.5) * d)) return true;
  const T bx = goal.x - s.point.x, by = goal.y - s.point.y;
  const T lb = std::sqrt(bx * bx + by * by);
  if (!(lb > T(0)) || !turns_from_last_chord(bx, by, lb, cos_turn_)) return true;
  s.radius = T(0.5) * d;
  return false;
}

template <class T>
void SphereTracker<T>::accept(const Point3<T>& x, const HomotopyValue<T>& v, T clearance,
                              int iterations) {
  TrackerState<T>& s = state_;
  const Point3<T> t = EulerPredictor<T>::tangent(v, orientation_);
  const T len = norm(t);
  Point3<T> centre = x;
  T r_new;
  if (options_.step_control == StepControl::adaptive) {
    // Grow after an easy step, shrink after a laboured one; the clearance bound
    // is applied before the next prediction.
    const int its = iterations;
    const T factor = its <= 2 ? options_.growth : its <= 4 ? T(1) : T(0.7);
    r_new = std::fmin(options_.r_max, s.radius * factor);
  } else {
    r_new = radius_policy_.next(s.mu, t.lambda);
    // Eq. 38: move the centre along the last chord by the change of radius.
    const Point3<T> chord = x - s.point;
    const T chord_len = norm(chord);
    if (radius_policy_.variable && chord_len > T(0))
      centre = x + chord * ((r_new - s.radius) / chord_len);
  }
  s.previous = s.point;
  s.has_previous = true;
  s.point = x;
  s.centre = centre;
  s.radius = r_new;
  s.clearance = clearance;
  s.mu = t.lambda;
  if (!(len > T(0)) || !std::isfinite(len)) {
    s.status = TrackStatus::singular_point;
    return;
  }
  s.unit_tangent = t * (T(1) / len);
}

template <class T>
void SphereTracker<T>::finish_at_goal(StepRecord<T>& rec) {
  TrackerState<T>& s = state_;
  const Point3<T> goal = system_->goal_point();
  rec.predictor = goal;
  rec.point = goal;
  rec.accepted = true;
  s.previous = s.point;
  s.has_previous = true;
  s.point = goal;
  s.status = TrackStatus::success;
}

template <class T>
bool SphereTracker<T>::correct_with_rotations(StepRecord<T>& rec, Point3<T>& x,
                                              HomotopyValue<T>& vx, T& clearance, int& iterations) {
  const TrackerState<T>& s = state_;
  Point3<T> predictor = EulerPredictor<T>::predict(s.centre, s.radius, s.unit_tangent);
  if (has_refused_point_) {
    // The retry after a refusal, at half the radius: on an arc the point half as far
    // lies at half the angle between the tangent and the refused point's chord, so the
    // predictor takes the mean of the two directions instead of the tangent, nearer the
    // curve, so Newton needs fewer updates (docs/auto-mode.md, § 4).
    const Point3<T> d = refused_point_ - s.centre;
    const T ld = norm(d);
    if (ld > T(0)) {
      const Point3<T> bent = s.unit_tangent + d * (T(1) / ld);
      const T lb = norm(bent);
      if (lb > T(0)) predictor = s.centre + bent * (s.radius / lb);
    }
    has_refused_point_ = false;
  }
  rec.predictor = predictor;  // of the radius tried last
  const int before = rec.newton_iterations;
  const bool sharp_before = rec.too_sharp, close_before = rec.too_close;
  rec.too_sharp = rec.too_close = false;
  bool ok = attempt(predictor, rec, x, vx, clearance);
  const bool refused = rec.too_sharp || rec.too_close;
  rec.too_sharp = rec.too_sharp || sharp_before;
  rec.too_close = rec.too_close || close_before;
  // Too sharp a turn, or a chord too near a model, wants a smaller sphere, not a
  // rotated predictor.
  if (refused) {
    iterations = rec.newton_iterations - before;
    return false;
  }
  // Correction (eqs. 29-36): rotate the predictor about the centre in the
  // (x, y) plane, clockwise first, and put it back on H1 = 0 with eq. 30.
  const T pi = T(3.14159265358979323846);
  const T theta = options_.rotation_deg * pi / T(180);
  for (int k = 0; !ok && k < 2; ++k) {
    const T angle = k == 0 ? -theta : theta;
    const T ca = std::cos(angle), sa = std::sin(angle);
    const T dx = predictor.x - s.centre.x;
    const T dy = predictor.y - s.centre.y;
    Point3<T> rotated{s.centre.x + ca * dx - sa * dy, s.centre.y + sa * dx + ca * dy, T(0)};
    rotated.lambda = system_->lambda_on_plane(rotated.x, rotated.y);
    ++rec.rotations;
    ok = attempt(rotated, rec, x, vx, clearance);
  }
  iterations = rec.newton_iterations - before;
  return ok;
}

template <class T>
TrackStatus SphereTracker<T>::step(StepRecord<T>* record) {
  TrackerState<T>& s = state_;
  if (record) *record = StepRecord<T>{};  // step == 0: no step was taken
  if (s.status != TrackStatus::tracking) return s.status;
  if (s.steps >= options_.max_steps) return s.status = TrackStatus::max_steps;
  ++s.steps;

  has_refused_point_ = false;
  StepRecord<T> rec;
  rec.step = s.steps;
  rec.mu = s.mu;
  if (options_.step_control == StepControl::adaptive && !fit_radius_to_free_space()) {
    s.status = TrackStatus::step_size_too_small;
    rec.centre = s.centre;
    rec.radius = s.radius;
    return end_step(rec, record);
  }
  // The path ends when the sphere reaches B.
  const bool at_goal = may_finish_at_goal();
  rec.centre = s.centre;
  rec.radius = s.radius;
  if (at_goal) {
    finish_at_goal(rec);
    return end_step(rec, record);
  }

  CorrectedPoint corrected;
  const Correction outcome = correct_or_shrink(rec, corrected);
  s.shrinks += rec.shrinks;
  s.newton_iterations += rec.newton_iterations;
  s.rotations += rec.rotations;
  if (outcome == Correction::reached_goal) return end_step(rec, record);
  if (rec.reversal) ++s.reversals;
  if (outcome == Correction::failed) {
    s.status = options_.step_control == StepControl::adaptive ? TrackStatus::step_size_too_small
                                                              : TrackStatus::corrector_failed;
    return end_step(rec, record);
  }

  rec.point = corrected.point;
  rec.accepted = true;
  accept(corrected.point, corrected.value, corrected.clearance, corrected.iterations);
  if (s.status == TrackStatus::tracking) s.status = status_after(corrected.point);
  return end_step(rec, record);
}

template <class T>
bool SphereTracker<T>::fit_radius_to_free_space() {
  TrackerState<T>& s = state_;
  // The sphere (or with the chord rule, the chord to the next point) must stay inside
  // the free space, so that neither the accepted point nor the chord to it can cross
  // an obstacle.
  const T room =
      chord_rule() ? options_.chord_reach * s.clearance
                   : options_.clearance_fraction * system_->field().clearance(s.point.x, s.point.y);
  // A NaN clearance ends the trace below (the radius turns NaN) instead of leaving
  // the radius unbounded.
  if (!(room >= s.radius)) s.radius = room;
  return s.radius >= options_.r_min;
}

template <class T>
typename SphereTracker<T>::Correction SphereTracker<T>::correct_or_shrink(
    StepRecord<T>& rec, CorrectedPoint& corrected) {
  TrackerState<T>& s = state_;
  bool ok = correct_with_rotations(rec, corrected.point, corrected.value, corrected.clearance,
                                   corrected.iterations);
  // Adaptive: halve the radius and try again from the same point.
  while (!ok && options_.step_control == StepControl::adaptive) {
    s.radius *= T(0.5);
    ++rec.shrinks;
    if (!(s.radius >= options_.r_min)) break;
    const bool reached = may_finish_at_goal();
    rec.radius = s.radius;
    if (reached) {
      finish_at_goal(rec);
      return Correction::reached_goal;
    }
    ok = correct_with_rotations(rec, corrected.point, corrected.value, corrected.clearance,
                                corrected.iterations);
  }
  return ok ? Correction::corrected : Correction::failed;
}

template <class T>
TrackStatus SphereTracker<T>::status_after(const Point3<T>& x) const {
  const TrackerState<T>& s = state_;
  const Point3<T> start = system_->start_point();
  if (!workspace_.contains(x.x, x.y)) return TrackStatus::left_workspace;
  if (!chords_stay_free() && system_->field().first_containing(x.x, x.y).inside)
    return TrackStatus::collision;
  if (s.steps > 2 && norm(x - start) < s.radius) return TrackStatus::closed_curve;
  return TrackStatus::tracking;
}

template <class T>
TrackStatus SphereTracker<T>::end_step(const StepRecord<T>& rec, StepRecord<T>* record) const {
  if (record) *record = rec;
  return state_.status;
}

template struct NewtonCorrector<float>;
template struct NewtonCorrector<double>;
template struct RadiusPolicy<float>;
template struct RadiusPolicy<double>;
template struct ReversalGuard<float>;
template struct ReversalGuard<double>;
template class SphereTracker<float>;
template class SphereTracker<double>;

}  // namespace homotopath
