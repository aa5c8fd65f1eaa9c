// homotopath inside OMPL: the exact world of a homotopath Problem as OMPL's state
// validity checker and motion validator, and EHPPM and Bug2 as ompl::base::Planner
// subclasses for 2-D RealVectorStateSpace problems.
//
// The SpaceInformation is the world. EHPPM and Bug2 plan in a homotopath Problem (the
// obstacles as shapes, which the homotopy needs), but a path is reported as a solution
// only when the SpaceInformation accepts it: every state inside the state space's bounds
// and valid by si->isValid(), every segment valid by si->checkMotion(), the conditions of
// PathGeometric::check(). A world that does not describe the user's checker therefore
// costs a failed query, never a path through the user's obstacles. (Where the
// validators are the adapter's exact checks of the planning world itself, the
// check_path() that the plan passed is their verdict: uses_planning_world().)
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "homotopath/bug2.hpp"
#include "homotopath/path_check.hpp"
#include "homotopath/planner.hpp"
#include "homotopath/problem.hpp"

namespace homotopath::ompl {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

/// The (x, y) of a 2-D RealVectorStateSpace state.
Vec2d to_point(const ob::State* state);
/// The vertices of an OMPL path.
std::vector<Vec2d> to_polyline(const og::PathGeometric& path);

/// The bounds the robot's centre must stay inside: problem.bounds, or without them the
/// box of start, goal and obstacles.
Bounds planning_bounds(const Problem& problem);

/// Valid when the robot's centre is inside the bounds and the exact distance to every
/// true shape (point_distance) is at least the robot radius: the conditions of
/// check_path() for a single point.
class ExactValidityChecker : public ob::StateValidityChecker {
 public:
  ExactValidityChecker(const ob::SpaceInformationPtr& si, Problem problem);
  bool isValid(const ob::State* state) const override;
  /// Distance to the nearest true shape minus the robot radius (negative inside).
  double clearance(const ob::State* state) const override;
  /// The world checked: obstacles, robot radius, bounds (start and goal as given).
  const Problem& problem() const { return problem_; }

 private:
  Problem problem_;
  std::vector<PreparedObstacle> obstacles_;
};

/// A motion is valid when the exact segment distance (segment_distance) to every true
/// shape is at least the robot radius, and both ends are inside the (convex) bounds:
/// no discretisation, so a path OMPL accepts passes check_path().
class ExactMotionValidator : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, Problem problem);
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override;
  /// The last valid state is found by bisection on the exact check (a prefix of a
  /// valid segment is valid), to 1e-9 of the segment.
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override;
  /// The world checked, as ExactValidityChecker::problem().
  const Problem& problem() const { return problem_; }

 private:
  bool free_segment(Vec2d a, Vec2d b) const;
  Problem problem_;
  std::vector<PreparedObstacle> obstacles_;
};

/// The plane projected onto itself (20 cells per side), for KPIECE1 and other
/// projection-based planners: pass it to their setProjectionEvaluator(). OMPL 1.5.2's
/// default for RealVectorStateSpace (RealVectorIdentityProjectionEvaluator) trips an
/// Eigen assertion with Debian's Eigen 3.4.
ob::ProjectionEvaluatorPtr plane_projection(const ob::StateSpacePtr& space);

/// A SimpleSetup for `problem`: a 2-D RealVectorStateSpace over planning_bounds(), the
/// exact validity checker and motion validator, start and goal (a GoalState).
std::shared_ptr<og::SimpleSetup> make_simple_setup(const Problem& problem);

/// What the SpaceInformation says of a path: the first state it rejects (outside the
/// state space's bounds or not si->isValid()) or the first segment si->checkMotion()
/// rejects, walking from the start. valid is PathGeometric::check()'s verdict, with the
/// bounds of every state checked as well.
struct SpaceInformationCheck {
  bool valid = false;
  long state = -1;      ///< index of the rejected state, -1 when every state passed
  long segment = -1;    ///< index i of the rejected segment [i, i + 1], -1 when none was
  std::string message;  ///< names the state or segment and its end points
  /// The planners: the SpaceInformation's validators are the exact checks of the
  /// planning world (uses_planning_world()), so check_path(), which the plan passed, was
  /// their verdict and the states and segments were not walked again.
  bool same_world = false;
};
SpaceInformationCheck check_with_space_information(const ob::SpaceInformationPtr& si,
                                                   const og::PathGeometric& path);

/// True when si's validity checker is an ExactValidityChecker and its motion validator an
/// ExactMotionValidator, both over the obstacles and robot radius of `world`, and
/// world.bounds lie inside the state space's bounds: then the SpaceInformation accepts
/// exactly the paths that pass check_path(world, ...) (apart from start and goal).
bool uses_planning_world(const ob::SpaceInformationPtr& si, const Problem& world);

namespace detail {
/// uses_planning_world() for a planner's world, worked out again only when the
/// SpaceInformation's validators or state space bounds change, or reset() says the world
/// did (the validators' worlds are fixed when they are made).
class SameWorldCache {
 public:
  bool operator()(const ob::SpaceInformationPtr& si, const Problem& world);
  void reset() { known_ = false; }

 private:
  ob::StateValidityCheckerPtr checker_;
  ob::MotionValidatorPtr motion_;
  std::array<double, 4> bounds_{};
  bool known_ = false;
  bool same_ = false;
};
}  // namespace detail

/// The world a planner plans in, for the SpaceInformation `si`: `given`, with
///  - the obstacles, robot radius and (when `given` has none) bounds of si's validity
///    checker when that is an ExactValidityChecker and `given` has no obstacles;
///  - otherwise, when `given` has no bounds, the state space's bounds (a 2-D
///    RealVectorStateSpace, checked by the planners).
/// Start and goal are left as given: the planners read them from the problem definition.
Problem planning_world(const Problem& given, const ob::SpaceInformationPtr& si);

/// EHPPM as an OMPL planner. The obstacles come from planning_world(world, si): `world`,
/// or, when it has none, si's ExactValidityChecker; checked and modelled once
/// (homotopath::PreparedWorld, in setup() or the first solve()). Start and goal come from
/// the problem definition (the first valid start; a GoalState, or one sample of a
/// sampleable goal region). With a validity checker of the user's own and no obstacles
/// given, EHPPM plans in free space and setup() warns: the paths it finds are then
/// reported only where the user's checker accepts them.
///
/// Termination: OMPL's condition cannot tell its remaining time, so plan() gets the
/// budget of the parameter "time_limit" (seconds; set it to your solve time), and the
/// condition itself is checked before planning and every 8 tracking steps (in auto mode
/// counted over all its legs, failed ones included). Status: EXACT_SOLUTION for a path
/// that passed check_path() in the planning world and check_with_space_information();
/// INFEASIBLE (OMPL >= 1.6; ABORT before, with infeasible() true) when the exact reference
/// proves that no path exists in the planning world and that world is the
/// SpaceInformation's (uses_planning_world(); otherwise ABORT, infeasible() true); TIMEOUT when the
/// budget or the termination condition ended the plan; ABORT for any other failure (see
/// last_result()), among them a path that the SpaceInformation rejects (last_check() says where;
/// the result's reason is then PlanReason::collision, its path the rejected one). ABORT rather than
/// TIMEOUT, because more time would plan the same path again, and rather than APPROXIMATE_SOLUTION,
/// which OMPL gives for valid paths that stop short of the goal. The SpaceInformation's check walks
/// every state and segment unless uses_planning_world() holds (make_simple_setup() with the same
/// Problem), where it is the check_path() the plan passed: walking the path again through the
/// validators would add 25% (corridor) to 70% (random-circles-200) to a solve.
class EHPPM : public ob::Planner {
 public:
  EHPPM(const ob::SpaceInformationPtr& si, Problem world, PlannerParameters parameters = {});
  /// The world from si's validity checker (an ExactValidityChecker; see planning_world).
  explicit EHPPM(const ob::SpaceInformationPtr& si, PlannerParameters parameters = {});
  ~EHPPM() override;

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ob::PlannerData& data) const override;

  const PlanResult& last_result() const { return result_; }
  /// The SpaceInformation's verdict on the last path planned (valid false and no state
  /// or segment named when no path was planned).
  const SpaceInformationCheck& last_check() const { return check_; }
  /// The world planned in (planning_world() of the given one), as of the last setup()
  /// or solve(); start and goal those of the last query.
  const Problem& world() const { return query_; }
  bool infeasible() const { return result_.reason == PlanReason::no_path_exists; }
  /// The parameters, to change: the prepared map is made again at the next solve().
  PlannerParameters& parameters() {
    prepared_.reset();
    return parameters_;
  }

  // Parameter accessors for callers; OMPL's parameters are declared from kPlannerKeys
  // (adapter.cpp).
  void setPaperMode(bool paper) {
    set_parameter(parameters_.mode, paper ? PlannerMode::paper : PlannerMode::automatic);
  }
  bool getPaperMode() const { return parameters_.mode == PlannerMode::paper; }
  void setTimeLimit(double seconds) { time_limit_s_ = seconds; }
  double getTimeLimit() const { return time_limit_s_; }
  void setM1(double v) { set_parameter(parameters_.m1, v); }
  double getM1() const { return parameters_.m1; }
  void setM2(double v) { set_parameter(parameters_.m2, v); }
  double getM2() const { return parameters_.m2; }
  void setR0(double v) { set_parameter(parameters_.r0, v); }
  double getR0() const { return parameters_.r0; }
  void setDelta(double v) { set_parameter(parameters_.delta, v); }
  double getDelta() const { return parameters_.delta; }
  void setTolerance(double v) { set_parameter(parameters_.tolerance, v); }
  double getTolerance() const { return parameters_.tolerance; }
  void setMaxNewton(int v) { set_parameter(parameters_.max_newton, v); }
  int getMaxNewton() const { return parameters_.max_newton; }
  void setEta(int v) { set_parameter(parameters_.eta, v); }
  int getEta() const { return parameters_.eta; }
  void setClearance(double v) { set_parameter(parameters_.clearance, v); }
  double getClearance() const { return parameters_.clearance; }
  void setLargeMapRouteWeight(double v) { set_parameter(parameters_.large_map_route_weight, v); }
  double getLargeMapRouteWeight() const { return parameters_.large_map_route_weight; }
  void setMaxSteps(long v) { set_parameter(parameters_.max_steps, v); }
  long getMaxSteps() const { return parameters_.max_steps; }

 private:
  void free_path_states();
  // query_ = planning_world(given_, si_) when si_'s validity checker changed since the
  // last call (a new checker may bring a new world), and the warning of a free-space plan.
  void update_world();
  template <class T>
  void set_parameter(T& field, T value) {
    field = value;
    prepared_.reset();
  }
  Problem given_;  // the world as the constructor got it
  // The planning world, with the start and goal of the last query: made in setup() or
  // the first solve() for a validity checker, not in every solve().
  Problem query_;
  ob::StateValidityCheckerPtr world_checker_;  // the one query_ was made for
  bool world_made_ = false;
  PlannerParameters parameters_;
  // The map checked and its obstacle models built for parameters_ (homotopath::
  // PreparedWorld), in setup() or the first solve(), as OMPL's other planners get their
  // world through a validity checker made beforehand; empty after a parameter changed.
  std::optional<PreparedWorld> prepared_;
  double time_limit_s_ = 10;
  PlanResult result_;
  SpaceInformationCheck check_;
  detail::SameWorldCache same_world_;
  // The last solution's states for getPlannerData, made when it is first called.
  mutable std::vector<ob::State*> path_states_;
  // The last solution path, its states reused by the next solve() when no one else
  // holds it (adapter.cpp, store_solution()).
  std::shared_ptr<og::PathGeometric> solution_;
};

/// Bug2 (homotopath::bug2) as an OMPL planner, on the same terms as EHPPM (the world
/// from planning_world(), the SpaceInformation's check before EXACT_SOLUTION). Status:
/// EXACT_SOLUTION; INFEASIBLE (ABORT before OMPL 1.6) when trapped in the
/// SpaceInformation's own world (uses_planning_world(); otherwise ABORT); TIMEOUT for the
/// time or step budget or the termination condition; ABORT for a failed exact check,
/// and for a path the SpaceInformation rejects (the result's status is then
/// Bug2Status::check_failed, last_check() says where).
class Bug2Planner : public ob::Planner {
 public:
  Bug2Planner(const ob::SpaceInformationPtr& si, Problem world, Bug2Options options = {});
  /// The world from si's validity checker, as EHPPM's.
  explicit Bug2Planner(const ob::SpaceInformationPtr& si, Bug2Options options = {});
  ~Bug2Planner() override;

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ob::PlannerData& data) const override;

  const Bug2Result& last_result() const { return result_; }
  const SpaceInformationCheck& last_check() const { return check_; }
  /// The world planned in, as of the last setup() or solve().
  const Problem& world() const { return query_; }

  void setObstacleOnLeft(bool v) { options_.obstacle_on_left = v; }
  bool getObstacleOnLeft() const { return options_.obstacle_on_left; }
  void setRelativeOffset(double v) { options_.relative_offset = v; }
  double getRelativeOffset() const { return options_.relative_offset; }
  void setRelativeMaxStep(double v) { options_.relative_max_step = v; }
  double getRelativeMaxStep() const { return options_.relative_max_step; }
  void setTimeLimit(double v) { options_.time_limit_s = v; }
  double getTimeLimit() const { return options_.time_limit_s; }

 private:
  void free_path_states();
  void update_world();  // as EHPPM's
  Problem given_;       // as EHPPM's
  Problem query_;
  ob::StateValidityCheckerPtr world_checker_;
  bool world_made_ = false;
  Bug2Options options_;
  Bug2Result result_;
  SpaceInformationCheck check_;
  detail::SameWorldCache same_world_;
  mutable std::vector<ob::State*> path_states_;
  std::shared_ptr<og::PathGeometric> solution_;  // as EHPPM's
};

}  // namespace homotopath::ompl
