// homotopath inside OMPL: the exact world of a homotopath Problem as OMPL's state
// validity checker and motion validator, and EHPPM and Bug2 as ompl::base::Planner
// subclasses for 2-D RealVectorStateSpace problems.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <optional>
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

/// EHPPM as an OMPL planner. The obstacles come from `world`, checked and modelled once
/// (homotopath::PreparedWorld, in setup() or the first solve()); start and goal from the
/// problem definition (the first valid start; a GoalState, or one sample of a sampleable
/// goal region).
///
/// Termination: OMPL's condition cannot tell its remaining time, so plan() gets the
/// budget of the parameter "time_limit" (seconds; set it to your solve time), and the
/// condition itself is checked before planning and every 8 tracking steps (in auto mode
/// counted over all its legs, failed ones included). Status: EXACT_SOLUTION
/// for a path that passed check_path(); INFEASIBLE (OMPL >= 1.6; ABORT before, with infeasible()
/// true) when the exact reference proves that no path exists; TIMEOUT when the budget or the
/// termination condition ended the plan; ABORT for any other failure (see last_result()).
class EHPPM : public ob::Planner {
 public:
  EHPPM(const ob::SpaceInformationPtr& si, Problem world, PlannerParameters parameters = {});
  ~EHPPM() override;

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ob::PlannerData& data) const override;

  const PlanResult& last_result() const { return result_; }
  bool infeasible() const { return result_.reason == PlanReason::no_path_exists; }
  /// The parameters, to change: the prepared map is made again at the next solve().
  PlannerParameters& parameters() {
    prepared_.reset();
    return parameters_;
  }

  // Parameter accessors (declared with declareParam, so ParamSet and benchmarks see them).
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
  void setMaxSteps(long v) { set_parameter(parameters_.max_steps, v); }
  long getMaxSteps() const { return parameters_.max_steps; }

 private:
  void free_path_states();
  template <class T>
  void set_parameter(T& field, T value) {
    field = value;
    prepared_.reset();
  }
  // The world's obstacles, with the start and goal of the last query: copied once, not
  // in every solve().
  Problem query_;
  PlannerParameters parameters_;
  // The map checked and its obstacle models built for parameters_ (homotopath::
  // PreparedWorld), in setup() or the first solve(), as OMPL's other planners get their
  // world through a validity checker made beforehand; empty after a parameter changed.
  std::optional<PreparedWorld> prepared_;
  double time_limit_s_ = 10;
  PlanResult result_;
  // The last solution's states for getPlannerData, made when it is first called.
  mutable std::vector<ob::State*> path_states_;
  // The last solution path, its states reused by the next solve() when no one else
  // holds it (adapter.cpp, store_solution()).
  std::shared_ptr<og::PathGeometric> solution_;
};

/// Bug2 (homotopath::bug2) as an OMPL planner, on the same terms as EHPPM. Status:
/// EXACT_SOLUTION; INFEASIBLE (ABORT before OMPL 1.6) when trapped; TIMEOUT for the
/// time or step budget or the termination condition; ABORT for a failed exact check.
class Bug2Planner : public ob::Planner {
 public:
  Bug2Planner(const ob::SpaceInformationPtr& si, Problem world, Bug2Options options = {});
  ~Bug2Planner() override;

  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void getPlannerData(ob::PlannerData& data) const override;

  const Bug2Result& last_result() const { return result_; }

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
  Problem query_;  // as EHPPM's
  Bug2Options options_;
  Bug2Result result_;
  mutable std::vector<ob::State*> path_states_;
  std::shared_ptr<og::PathGeometric> solution_;  // as EHPPM's
};

}  // namespace homotopath::ompl
