// Spherical predictor-corrector tracking of the homotopy curve (Sections IV-VI).
//
// Each step intersects the curve H = 0 with a sphere S (eqs. 14, 15): an Euler
// predictor along the tangent (eqs. 18-24), a Newton-Raphson corrector on
// HS = (H1, H2, S) (eqs. 25, 26), reversal detection by the sphere's normals
// (eqs. 27, 28), correction by rotating the predictor in the plane H1 = 0
// (eqs. 29-36) and a variable radius (eq. 37) with the centre shift (eq. 38).
//
// The tracker is made of small parts (predictor, corrector, radius policy,
// reversal guard) with a step-by-step API. It performs no I/O, throws nothing
// and allocates nothing.
#pragma once

#include <cstdint>

#include "homotopath/homotopy_system.hpp"
#include "homotopath/point.hpp"

namespace homotopath {

/// How a trace ended, or `tracking` while it runs.
enum class TrackStatus : std::uint8_t {
  tracking,             ///< still running
  success,              ///< the sphere reached the goal B
  corrector_failed,     ///< Newton failed, and so did both rotated predictors
  max_steps,            ///< the step budget ran out
  left_workspace,       ///< an accepted point left the workspace box
  closed_curve,         ///< the curve came back to the start (an isolated closed curve)
  collision,            ///< an accepted point lies inside an obstacle model (the step jumped)
  singular_point,       ///< the tangent vanished (J has rank < 2 at the accepted point)
  time_limit,           ///< stopped by the caller's stop condition
  step_size_too_small,  ///< adaptive step control: the radius fell below r_min
};

/// How the sphere radius is chosen.
enum class StepControl : std::uint8_t {
  /// The paper: eq. 37 (or a fixed r0) with the centre shift of eq. 38; a failed
  /// corrector ends the trace.
  paper,
  /// Never jumps: the sphere around the last point stays inside the free space
  /// (r <= clearance_fraction * clearance; with chord_reach, the chord to the next
  /// point does, see TrackerOptions::chord_reach), the radius halves when the corrector
  /// fails and grows when Newton converges fast; r < r_min ends the trace.
  adaptive,
};

/// The name used in result files and messages, e.g. "corrector_failed".
const char* to_string(TrackStatus status);

/// Parameters of the tracker, with the paper's values as defaults (Section VII-A).
template <class T>
struct TrackerOptions {
  T r0 = T(0.01);               ///< initial (and minimum) sphere radius
  T delta = T(2);               ///< maximum growth factor Delta of eq. 37
  bool variable_radius = true;  ///< eq. 37 and eq. 38; false keeps r = r0
  T tolerance = T(1e-6);        ///< err of eq. 26 on ||HS||
  /// When > 0, err is at most this times the sphere radius: a point's error stays a
  /// small fraction of its chord, so chord directions (the turn limit) stay true on
  /// small spheres while large ones stop at `tolerance`.
  T relative_tolerance = T(0);
  int max_newton = 40;     ///< jmax of the corrector
  T rotation_deg = T(45);  ///< theta of the reversal correction (eq. 34)
  /// Newton's point counts as a reversal when its sphere normal is within this
  /// angle of the normal at the previous point (eq. 28: "equal angles").
  T reversal_angle_deg = T(60);
  long max_steps = 100000;
  StepControl step_control = StepControl::paper;
  // Adaptive step control only:
  T r_min = T(1e-7);  ///< smallest radius before step_size_too_small
  T r_max = T(0.05);  ///< largest radius
  /// r <= this times the clearance of the last point; below 1 no accepted point can
  /// lie in a model, and the tracker skips the collision test of each point.
  T clearance_fraction = T(0.5);
  /// 0: off. Otherwise the chord rule replaces the sphere rule above: the radius is
  /// held to chord_reach times the clearance c1 of the last point, and a corrected
  /// point x is accepted only when its chord is shorter than clearance_fraction times
  /// (c1 + c2), c2 the clearance of x (else the radius halves). The distance to the
  /// models is 1-Lipschitz and the clearance a lower bound of it, so every point of
  /// such a chord keeps at least (c1 + c2 - |chord|) / 2 > 0 (with clearance_fraction
  /// <= 1; below 1 the tracker skips the collision test, as with the sphere rule): the
  /// chord and x stay outside every model while spheres may reach past c1 (along a
  /// wall, chords of nearly 2 c1 instead of c1).
  T chord_reach = T(0);
  T growth = T(1.5);  ///< radius factor after an easy step (<= 2 Newton updates)
  /// A corrected point whose chord turns from the last chord by more than this
  /// (degrees, in the x-y plane), or meets the curve's tangent at the point at more
  /// than half of it, is retried at half the radius, so that the path's polyline
  /// follows the curve's bends (0: no limit). The radius does not go below 8 r_min
  /// for it. The last chord, to B, is held to the same limit against the chord before.
  T max_turn_deg = T(0);
  /// The corrector gives up (not converged) when a Newton update shrinks the residual
  /// by less than this factor, instead of after max_newton updates: near its root Newton
  /// shrinks it far more (0: off).
  T newton_contraction = T(0);
  /// With max_turn_deg: a Newton iterate within 0.3 r of the curve whose chord turns by
  /// more than this times max_turn_deg (or meets the tangent at more than half that) is
  /// refused before Newton converges, as the converged point would be (0: off).
  T early_turn_factor = T(0);
};

/// The box the accepted points must stay in (normalised coordinates).
template <class T>
struct Workspace {
  T x_min = T(-1e30), y_min = T(-1e30), x_max = T(1e30), y_max = T(1e30);
  bool contains(T x, T y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
};

/// Euler predictor (eqs. 18-24). The tangent is the kernel of the 2x3 Jacobian,
/// written as -sg (dH1 x dH2): it equals (dx/drho, dy/drho, mu) of eqs. 20 and 23
/// without dividing by the determinant, so it stays defined at turning points.
template <class T>
struct EulerPredictor {
  static Point3<T> tangent(const HomotopyValue<T>& value, T sg) {
    return cross(value.dh1, value.dh2) * (-sg);
  }
  /// p = c + r t/|t| (eq. 24).
  static Point3<T> predict(const Point3<T>& centre, T radius, const Point3<T>& unit_tangent) {
    return centre + unit_tangent * radius;
  }
};

template <class T>
struct CorrectorResult {
  Point3<T> point{};
  int iterations = 0;  ///< Newton updates performed
  T residual{};        ///< ||HS|| at `point`
  bool converged = false;
  bool stopped_early = false;  ///< the caller's early test refused an iterate (not converged)
  HomotopyValue<T> value{};    ///< H and its Jacobian at `point` (saves the caller an evaluation)
};

/// Newton-Raphson on HS = (H1, H2, S) (eqs. 25, 26).
template <class T>
struct NewtonCorrector {
  T tolerance = T(1e-6);
  T relative_tolerance = T(0);  ///< see TrackerOptions::relative_tolerance
  int max_iterations = 40;
  T contraction = T(0);  ///< see TrackerOptions::newton_contraction
  /// Divide S by 2r, so that its residual is a distance like H's and the
  /// tolerance means the same for every radius (the paper uses S as it is).
  bool scale_sphere = false;
  CorrectorResult<T> correct(const HomotopySystem<T>& system, const Point3<T>& centre, T radius,
                             const Point3<T>& guess) const;
};

/// Sphere radius policy: eq. 37 or a fixed radius.
template <class T>
struct RadiusPolicy {
  T r0 = T(0.01);
  T delta = T(2);
  bool variable = true;
  /// r_{i+1} = r0 (1 - (1 - Delta) exp(-|mu_i| / |mu_{i+1}|)) (eq. 37).
  T next(T mu_previous, T mu_new) const;
};

/// Reversal detection by the sphere's normal vectors (eqs. 27, 28).
template <class T>
struct ReversalGuard {
  T cos_angle = T(0.5);
  /// `back` is the unit normal of the sphere towards the previous point.
  bool is_reversal(const Point3<T>& centre, const Point3<T>& point, const Point3<T>& back) const;
};

/// Where the tracker is: the last accepted point and the next sphere.
template <class T>
struct TrackerState {
  Point3<T> point{};     ///< last accepted point on the curve
  Point3<T> previous{};  ///< the accepted point before it
  bool has_previous = false;
  Point3<T> centre{};        ///< centre of the next sphere (eq. 38)
  T radius{};                ///< radius of the next sphere (eq. 37)
  Point3<T> unit_tangent{};  ///< oriented unit tangent at `point`
  T mu{};                    ///< dlambda/drho of the unnormalised tangent at `point`
  T clearance{};             ///< chord rule: the field's clearance() at `point`
  long steps = 0;
  long newton_iterations = 0;
  long reversals = 0;
  long rotations = 0;
  long shrinks = 0;
  TrackStatus status = TrackStatus::tracking;
};

/// One row of the per-step trace.
template <class T>
struct StepRecord {
  long step = 0;
  Point3<T> centre{};
  T radius{};
  /// The predictor (before any rotation) at the last radius tried: the Euler predictor, or
  /// after a refused point, one bent towards that point.
  Point3<T> predictor{};
  Point3<T> point{};          ///< the accepted point (meaningful when `accepted`)
  int newton_iterations = 0;  ///< summed over the predictor and any rotations
  bool reversal = false;      ///< a reversal was detected in this step
  bool too_sharp = false;  ///< a point was refused in this step for turning more than max_turn_deg
  /// Chord rule: a point was refused in this step for a chord too near a model.
  bool too_close = false;
  int rotations = 0;  ///< rotated predictors tried in this step
  int shrinks = 0;    ///< adaptive step control: radius halvings in this step
  T mu{};             ///< mu at the step's base point (the one the predictor used)
  bool accepted = false;
};

template <class T>
class SphereTracker {
 public:
  /// The system must outlive the tracker.
  SphereTracker(const HomotopySystem<T>& system, const TrackerOptions<T>& options,
                const Workspace<T>& workspace = {});

  /// Starts again from (A, 0) with r = r0.
  void reset();

  /// One sphere step. Returns `tracking` while the curve continues; when the
  /// step accepted a point (see `record->accepted`), it is `state().point`.
  /// When no step was taken (the trace had ended), `record->step` is 0.
  TrackStatus step(StepRecord<T>* record = nullptr);

  /// Ends the trace with `time_limit` (for the caller's stop condition).
  void stop() {
    if (state_.status == TrackStatus::tracking) state_.status = TrackStatus::time_limit;
  }

  const TrackerState<T>& state() const { return state_; }
  const TrackerOptions<T>& options() const { return options_; }
  const HomotopySystem<T>& system() const { return *system_; }

 private:
  bool attempt(const Point3<T>& guess, StepRecord<T>& rec, Point3<T>& out, HomotopyValue<T>& value,
               T& clearance);
  // The turn limit holds for spheres of this radius: set, adaptive steps, and the
  // radius above 8 r_min.
  bool turn_limit_applies(T radius) const {
    return options_.max_turn_deg > T(0) && options_.step_control == StepControl::adaptive &&
           radius > T(8) * options_.r_min;
  }
  bool turns_too_sharply(const Point3<T>& x, const HomotopyValue<T>& value, T cos_turn,
                         T cos_half_turn) const;
  bool turns_from_last_chord(T bx, T by, T lb, T cos_turn) const;
  // B lies in the sphere and the chord to it keeps to the turn limit (else the
  // radius shrinks to half the distance to B).
  bool may_finish_at_goal();
  // Adaptive steps keep each chord inside the free space (the sphere rule: r <=
  // clearance_fraction times a lower bound of the distance to every model; or the chord
  // rule), and with the fraction < 1 an accepted point cannot lie in a model and needs
  // no collision test.
  bool chords_stay_free() const {
    return options_.step_control == StepControl::adaptive && options_.clearance_fraction < T(1);
  }
  bool chord_rule() const {
    return options_.step_control == StepControl::adaptive && options_.chord_reach > T(0);
  }
  // Chord rule: the point x and the chord to it keep outside every model; c2 is the
  // clearance at x.
  bool chord_stays_free(const Point3<T>& x, T& c2) const;
  bool correct_with_rotations(StepRecord<T>& rec, Point3<T>& x, HomotopyValue<T>& value_at_x,
                              T& clearance, int& iterations);
  void finish_at_goal(StepRecord<T>& rec);
  Point3<T> back_normal() const;
  void accept(const Point3<T>& x, const HomotopyValue<T>& value, T clearance, int iterations);
  // The corrector's accepted point, H there, its clearance (chord rule) and the Newton
  // updates of the run that found it (for the adaptive radius).
  struct CorrectedPoint {
    Point3<T> point{};
    HomotopyValue<T> value{};
    T clearance{};
    int iterations = 0;
  };
  // How the corrector with radius halvings ended: a point, the sphere reaching B, or no
  // point (a paper step failed, or the adaptive radius fell below r_min).
  enum class Correction : std::uint8_t { corrected, reached_goal, failed };
  // The steps of step(): the adaptive radius held to the free space (false when it
  // falls below r_min), the corrector with radius halvings, the status an accepted
  // point x leaves (left_workspace, collision, closed_curve or tracking), and the
  // record handed back.
  bool fit_radius_to_free_space();
  Correction correct_or_shrink(StepRecord<T>& rec, CorrectedPoint& corrected);
  TrackStatus status_after(const Point3<T>& x) const;
  TrackStatus end_step(const StepRecord<T>& rec, StepRecord<T>* record) const;

  const HomotopySystem<T>* system_;
  TrackerOptions<T> options_;
  Workspace<T> workspace_;
  NewtonCorrector<T> corrector_;
  RadiusPolicy<T> radius_policy_;
  ReversalGuard<T> reversal_guard_;
  T cos_turn_ = T(1), cos_half_turn_ = T(1);              // of max_turn_deg and half of it
  T cos_turn_early_ = T(1), cos_half_turn_early_ = T(1);  // of early_turn_factor times them
  TrackerState<T> state_;
  T orientation_ = T(1);       // the sg the tangent is computed with
  T goal_clearance_ = T(0);    // chord rule: the clearance at B
  Point3<T> refused_point_{};  // the last point refused for its turn or chord, in this step
  bool has_refused_point_ = false;
};

extern template struct NewtonCorrector<float>;
extern template struct NewtonCorrector<double>;
extern template struct RadiusPolicy<float>;
extern template struct RadiusPolicy<double>;
extern template struct ReversalGuard<float>;
extern template struct ReversalGuard<double>;
extern template class SphereTracker<float>;
extern template class SphereTracker<double>;

}  // namespace homotopath
