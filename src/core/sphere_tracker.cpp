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
CorrectorResult<T> newton_correct(const NewtonCorrector<T>& corrector,
                                  const HomotopySystem<T>& system, const Point3<T>& centre,
                                  T radius, const Point3<T>& guess, StopEarly&& stop_early) {
  const T relative_tolerance = corrector.relative_tolerance, tolerance = corrector.tolerance;
  const int max_iterations = corrector.max_iterations;
  const bool scale_sphere = corrector.scale_sphere;
  CorrectorResult<T> result;
  Point3<T> x = guess;
  const T relative = relative_tolerance * radius;
  const T tol = relative_tolerance > T(0) && relative < tolerance ? relative : tolerance;
  T previous_res = std::numeric_limits<T>::infinity();
  for (int j = 0;; ++j) {
    const HomotopyValue<T> value = system.evaluate(x);
    const Point3<T> s = x - centre;
    // Scaled, S / (2r) ~ |x - c| - r near the sphere, with Jacobian row (x - c) / r.
    const T sphere_scale = scale_sphere ? T(1) / (T(2) * radius) : T(1);
    const T sphere = (dot(s, s) - radius * radius) * sphere_scale;
    const T res = std::sqrt(value.h1 * value.h1 + value.h2 * value.h2 + sphere * sphere);
    result.point = x;
    result.iterations = j;
    result.residual = res;
    result.value = value;
    if (!std::isfinite(res)) return result;
    if (res < tol) {
      result.converged = true;
      return result;
    }
    if (j == max_iterations) return result;
    // An update that shrank the residual by less than `contraction` is not converging
    // as Newton does near its root: give up now instead of after max_iterations.
    if (corrector.contraction > T(0) && j >= 1 && res > corrector.contraction * previous_res)
      return result;
    previous_res = res;
    if (j >= 1 && stop_early(x, value, res)) {
      result.stopped_early = true;
      return result;
    }
    // Rows a, b, c of the 3x3 Jacobian of HS; its inverse has columns
    // (b x c, c x a, a x b) / det.
    const Point3<T>& a = value.dh1;
    const Point3<T>& b = value.dh2;
    const Point3<T> c = s * (T(2) * sphere_scale);
    const Point3<T> bc = cross(b, c);
    const T det = dot(a, bc);
    const T scale = norm(a) * norm(b) * norm(c);
    if (!(std::fabs(det) > scale * T(1e-13))) return result;
    const Point3<T> step =
        (bc * value.h1 + cross(c, a) * value.h2 + cross(a, b) * sphere) * (T(1) / det);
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
  const HomotopyValue<T> value = system_->evaluate(a);
  // The paper orients the tangent by sg (eq. 20). An obstacle near the start can
  // flip the determinant's sign and send the curve to lambda < 0; adaptive step
  // control instead orients it so that lambda grows at the start, and keeps that
  // orientation by continuity (the cross product is continuous along the curve).
  orientation_ = system_->sg();
  Point3<T> t = EulerPredictor<T>::tangent(value, orientation_);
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
  const TrackerState<T>& current = state_;
  c2 = system_->field().clearance(x.x, x.y);
  if (!(c2 > T(0))) return false;
  const T dx = x.x - current.point.x, dy = x.y - current.point.y;
  const T reach = options_.clearance_fraction * (current.clearance + c2);
  return dx * dx + dy * dy < reach * reach;
}

template <class T>
bool SphereTracker<T>::attempt(const Point3<T>& guess, StepRecord<T>& rec, Point3<T>& out,
                               HomotopyValue<T>& value, T& clearance) {
  // An iterate already near the curve (within kEarlyTurnResidual of the radius) whose
  // chord turns by early_turn_factor times the limit will be refused once it converges.
  constexpr T kEarlyTurnResidual = T(0.3);
  const bool early_turns = options_.early_turn_factor > T(0);
  const CorrectorResult<T> result = newton_correct(
      corrector_, *system_, state_.centre, state_.radius, guess,
      [this, early_turns](const Point3<T>& x, const HomotopyValue<T>& iterate_value, T residual) {
        return early_turns && residual < kEarlyTurnResidual * state_.radius &&
               turns_too_sharply(x, iterate_value, cos_turn_early_, cos_half_turn_early_);
      });
  rec.newton_iterations += result.iterations;
  // A point refused for its turn or its chord lies on (or, stopped early, near) the curve
  // one radius away: the retry at half the radius aims between it and the tangent.
  const auto refuse = [&](bool& flag) {
    flag = true;
    refused_point_ = result.point;
    has_refused_point_ = true;
    return false;
  };
  if (result.stopped_early) return refuse(rec.too_sharp);
  if (!result.converged) return false;
  if (reversal_guard_.is_reversal(state_.centre, result.point, back_normal())) {
    rec.reversal = true;
    return false;
  }
  if (turns_too_sharply(result.point, result.value, cos_turn_, cos_half_turn_))
    return refuse(rec.too_sharp);
  if (chord_rule() && !chord_stays_free(result.point, clearance)) return refuse(rec.too_close);
  out = result.point;
  value = result.value;
  return true;
}

template <class T>
bool SphereTracker<T>::turns_too_sharply(const Point3<T>& x, const HomotopyValue<T>& value,
                                         T cos_turn, T cos_half_turn) const {
  const TrackerState<T>& current = state_;
  if (!turn_limit_applies(current.radius)) return false;
  const T bx = x.x - current.point.x, by = x.y - current.point.y;
  const T lb = std::sqrt(bx * bx + by * by);
  if (!(lb > T(0))) return false;
  // The chord against the curve's tangent at its end: on an arc that angle is half the
  // turn to the next chord of the same length, so a chord longer than the curve's bend
  // allows is refused before a short one has to turn sharply after it.
  const Point3<T> t = EulerPredictor<T>::tangent(value, orientation_);
  const T lt = std::sqrt(t.x * t.x + t.y * t.y);
  if (lt > T(0) && (bx * t.x + by * t.y) < cos_half_turn * lb * lt) return true;
  return turns_from_last_chord(bx, by, lb, cos_turn);
}

template <class T>
bool SphereTracker<T>::turns_from_last_chord(T bx, T by, T lb, T cos_turn) const {
  const TrackerState<T>& current = state_;
  if (!current.has_previous) return false;
  const T ax = current.point.x - current.previous.x, ay = current.point.y - current.previous.y;
  const T la = std::sqrt(ax * ax + ay * ay);
  if (!(la > T(0))) return false;
  return (ax * bx + ay * by) < cos_turn * la * lb;
}

template <class T>
bool SphereTracker<T>::may_finish_at_goal() {
  TrackerState<T>& current = state_;
  const Point3<T> goal = system_->goal_point();
  const T d = norm(goal - current.centre);
  if (!(d <= current.radius)) return false;
  // Chord rule: the chord to B keeps off the models too.
  if (chord_rule()) {
    const T gx = goal.x - current.point.x, gy = goal.y - current.point.y;
    const T reach = options_.clearance_fraction * (current.clearance + goal_clearance_);
    if (!(gx * gx + gy * gy < reach * reach)) {
      current.radius = T(0.5) * d;
      return false;
    }
  }
  // The chord to B obeys the turn limit too: a sphere that holds B far off the
  // curve's last direction (the curve bends just before B) is shrunk to half the
  // distance, so the last chords follow the bend.
  if (!turn_limit_applies(T(0.5) * d)) return true;
  const T bx = goal.x - current.point.x, by = goal.y - current.point.y;
  const T lb = std::sqrt(bx * bx + by * by);
  if (!(lb > T(0)) || !turns_from_last_chord(bx, by, lb, cos_turn_)) return true;
  current.radius = T(0.5) * d;
  return false;
}

template <class T>
void SphereTracker<T>::accept(const Point3<T>& x, const HomotopyValue<T>& value, T clearance,
                              int iterations) {
  TrackerState<T>& current = state_;
  const Point3<T> t = EulerPredictor<T>::tangent(value, orientation_);
  const T len = norm(t);
  Point3<T> centre = x;
  T r_new;
  if (options_.step_control == StepControl::adaptive) {
    // Grow after an easy step, shrink after a laboured one; the clearance bound
    // is applied before the next prediction.
    const int its = iterations;
    const T factor = its <= 2 ? options_.growth : its <= 4 ? T(1) : T(0.7);
    r_new = std::fmin(options_.r_max, current.radius * factor);
  } else {
    r_new = radius_policy_.next(current.mu, t.lambda);
    // Eq. 38: move the centre along the last chord by the change of radius.
    const Point3<T> chord = x - current.point;
    const T chord_len = norm(chord);
    if (radius_policy_.variable && chord_len > T(0))
      centre = x + chord * ((r_new - current.radius) / chord_len);
  }
  current.previous = current.point;
  current.has_previous = true;
  current.point = x;
  current.centre = centre;
  current.radius = r_new;
  current.clearance = clearance;
  current.mu = t.lambda;
  if (!(len > T(0)) || !std::isfinite(len)) {
    current.status = TrackStatus::singular_point;
    return;
  }
  current.unit_tangent = t * (T(1) / len);
}

template <class T>
void SphereTracker<T>::finish_at_goal(StepRecord<T>& rec) {
  TrackerState<T>& current = state_;
  const Point3<T> goal = system_->goal_point();
  rec.predictor = goal;
  rec.point = goal;
  rec.accepted = true;
  current.previous = current.point;
  current.has_previous = true;
  current.point = goal;
  current.status = TrackStatus::success;
}

template <class T>
bool SphereTracker<T>::correct_with_rotations(StepRecord<T>& rec, Point3<T>& x,
                                              HomotopyValue<T>& value_at_x, T& clearance,
                                              int& iterations) {
  const TrackerState<T>& current = state_;
  Point3<T> predictor =
      EulerPredictor<T>::predict(current.centre, current.radius, current.unit_tangent);
  if (has_refused_point_) {
    // The retry after a refusal, at half the radius: on an arc the point half as far
    // lies at half the angle between the tangent and the refused point's chord, so the
    // predictor takes the mean of the two directions instead of the tangent, nearer the
    // curve, so Newton needs fewer updates (docs/auto-mode.md, § 4).
    const Point3<T> d = refused_point_ - current.centre;
    const T ld = norm(d);
    if (ld > T(0)) {
      const Point3<T> bent = current.unit_tangent + d * (T(1) / ld);
      const T lb = norm(bent);
      if (lb > T(0)) predictor = current.centre + bent * (current.radius / lb);
    }
    has_refused_point_ = false;
  }
  rec.predictor = predictor;  // of the radius tried last
  const int before = rec.newton_iterations;
  const bool sharp_before = rec.too_sharp, close_before = rec.too_close;
  rec.too_sharp = rec.too_close = false;
  bool ok = attempt(predictor, rec, x, value_at_x, clearance);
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
    const T dx = predictor.x - current.centre.x;
    const T dy = predictor.y - current.centre.y;
    Point3<T> rotated{current.centre.x + ca * dx - sa * dy, current.centre.y + sa * dx + ca * dy,
                      T(0)};
    rotated.lambda = system_->lambda_on_plane(rotated.x, rotated.y);
    ++rec.rotations;
    ok = attempt(rotated, rec, x, value_at_x, clearance);
  }
  iterations = rec.newton_iterations - before;
  return ok;
}

template <class T>
TrackStatus SphereTracker<T>::step(StepRecord<T>* record) {
  TrackerState<T>& current = state_;
  if (record) *record = StepRecord<T>{};  // step == 0: no step was taken
  if (current.status != TrackStatus::tracking) return current.status;
  if (current.steps >= options_.max_steps) return current.status = TrackStatus::max_steps;
  ++current.steps;

  has_refused_point_ = false;
  StepRecord<T> rec;
  rec.step = current.steps;
  rec.mu = current.mu;
  if (options_.step_control == StepControl::adaptive && !fit_radius_to_free_space()) {
    current.status = TrackStatus::step_size_too_small;
    rec.centre = current.centre;
    rec.radius = current.radius;
    return end_step(rec, record);
  }
  // The path ends when the sphere reaches B.
  const bool at_goal = may_finish_at_goal();
  rec.centre = current.centre;
  rec.radius = current.radius;
  if (at_goal) {
    finish_at_goal(rec);
    return end_step(rec, record);
  }

  CorrectedPoint corrected;
  const Correction outcome = correct_or_shrink(rec, corrected);
  current.shrinks += rec.shrinks;
  current.newton_iterations += rec.newton_iterations;
  current.rotations += rec.rotations;
  if (outcome == Correction::reached_goal) return end_step(rec, record);
  if (rec.reversal) ++current.reversals;
  if (outcome == Correction::failed) {
    current.status = options_.step_control == StepControl::adaptive
                         ? TrackStatus::step_size_too_small
                         : TrackStatus::corrector_failed;
    return end_step(rec, record);
  }

  rec.point = corrected.point;
  rec.accepted = true;
  accept(corrected.point, corrected.value, corrected.clearance, corrected.iterations);
  if (current.status == TrackStatus::tracking) current.status = status_after(corrected.point);
  return end_step(rec, record);
}

template <class T>
bool SphereTracker<T>::fit_radius_to_free_space() {
  TrackerState<T>& current = state_;
  // The sphere (or with the chord rule, the chord to the next point) must stay inside
  // the free space, so that neither the accepted point nor the chord to it can cross
  // an obstacle.
  const T room = chord_rule() ? options_.chord_reach * current.clearance
                              : options_.clearance_fraction *
                                    system_->field().clearance(current.point.x, current.point.y);
  // A NaN clearance ends the trace below (the radius turns NaN) instead of leaving
  // the radius unbounded.
  if (!(room >= current.radius)) current.radius = room;
  return current.radius >= options_.r_min;
}

template <class T>
typename SphereTracker<T>::Correction SphereTracker<T>::correct_or_shrink(
    StepRecord<T>& rec, CorrectedPoint& corrected) {
  TrackerState<T>& current = state_;
  bool ok = correct_with_rotations(rec, corrected.point, corrected.value, corrected.clearance,
                                   corrected.iterations);
  // Adaptive: halve the radius and try again from the same point.
  while (!ok && options_.step_control == StepControl::adaptive) {
    current.radius *= T(0.5);
    ++rec.shrinks;
    if (!(current.radius >= options_.r_min)) break;
    const bool reached = may_finish_at_goal();
    rec.radius = current.radius;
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
  const TrackerState<T>& current = state_;
  const Point3<T> start = system_->start_point();
  if (!workspace_.contains(x.x, x.y)) return TrackStatus::left_workspace;
  if (!chords_stay_free() && system_->field().first_containing(x.x, x.y).inside)
    return TrackStatus::collision;
  if (current.steps > 2 && norm(x - start) < current.radius) return TrackStatus::closed_curve;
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
