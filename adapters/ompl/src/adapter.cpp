#include "homotopath/ompl/adapter.hpp"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "homotopath/parameter_table.hpp"
#include "homotopath/path_check.hpp"

// OMPL's log macros name ompl::msg unqualified, which inside homotopath::ompl would mean
// this namespace: log from the global namespace.
namespace {
void log_inform(const std::string& text) {
  OMPL_INFORM("%s", text.c_str());
}
void log_warn(const std::string& text) {
  OMPL_WARN("%s", text.c_str());
}
void log_error(const std::string& text) {
  OMPL_ERROR("%s", text.c_str());
}
}  // namespace

namespace homotopath::ompl {

namespace {

// OMPL 1.6 added INFEASIBLE; before it, ABORT is the closest truthful status.
constexpr ob::PlannerStatus::StatusType kInfeasibleStatus =
#if OMPL_VERSION_VALUE >= 1006000
    ob::PlannerStatus::INFEASIBLE;
#else
    ob::PlannerStatus::ABORT;
#endif

void set_point(ob::State* state, Vec2d p) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  s->values[0] = p.x;
  s->values[1] = p.y;
}

// Start and goal of the query: the first valid start and the goal state (or one valid
// sample of a sampleable goal region). Read from the problem definition directly, so
// that repeated solve() calls see the same query.
ob::PlannerStatus::StatusType read_query(const ob::SpaceInformationPtr& si,
                                         const ob::ProblemDefinitionPtr& pdef, Vec2d& start,
                                         Vec2d& goal) {
  bool have_start = false;
  for (unsigned i = 0; i < pdef->getStartStateCount() && !have_start; ++i) {
    if (si->isValid(pdef->getStartState(i))) {
      start = to_point(pdef->getStartState(i));
      have_start = true;
    }
  }
  if (!have_start) return ob::PlannerStatus::INVALID_START;
  const ob::GoalPtr& g = pdef->getGoal();
  if (!g || !g->hasType(ob::GOAL_SAMPLEABLE_REGION))
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  if (const auto* single = dynamic_cast<const ob::GoalState*>(g.get())) {
    if (!si->isValid(single->getState())) return ob::PlannerStatus::INVALID_GOAL;
    goal = to_point(single->getState());
    return ob::PlannerStatus::UNKNOWN;
  }
  const auto* region = g->as<ob::GoalSampleableRegion>();
  ob::State* sample = si->allocState();
  bool found = false;
  for (int attempt = 0; attempt < 100 && !found && region->canSample(); ++attempt) {
    region->sampleGoal(sample);
    found = si->isValid(sample);
  }
  if (found) goal = to_point(sample);
  si->freeState(sample);
  return found ? ob::PlannerStatus::UNKNOWN : ob::PlannerStatus::INVALID_GOAL;
}

// The planned path as OMPL states, in `kept` (the planner's last one when nothing else
// holds it any more: OMPL's harness clears the problem's solutions before every run). Its
// states are reused and only the missing ones allocated (two allocations each, and on a
// new thread's fragmented malloc arena, after other planners' trees, storing 73 new
// states took 32 us against 4 on a fresh heap: docs/ompl-comparison.md, "The harness's
// own costs").
// A path that a caller still holds is left alone and a new one made.
void fill_path(const ob::SpaceInformationPtr& si, const std::vector<Vec2d>& polyline,
               std::shared_ptr<og::PathGeometric>& kept) {
  if (!kept || kept.use_count() > 1) kept = std::make_shared<og::PathGeometric>(si);
  std::vector<ob::State*>& states = kept->getStates();
  while (states.size() > polyline.size()) {
    si->freeState(states.back());
    states.pop_back();
  }
  states.reserve(polyline.size());
  while (states.size() < polyline.size()) states.push_back(si->allocState());
  for (std::size_t i = 0; i < polyline.size(); ++i) set_point(states[i], polyline[i]);
}

// The planned path as the problem's solution when the SpaceInformation accepts it:
// the planners plan in a Problem, which may not be the world the user's checker knows.
// `same_world`: uses_planning_world() for the world the path passed check_path() in.
bool offer_solution(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                    const std::string& name, bool same_world, const std::vector<Vec2d>& polyline,
                    std::shared_ptr<og::PathGeometric>& kept, SpaceInformationCheck& check) {
  fill_path(si, polyline, kept);
  if (same_world) {
    check = SpaceInformationCheck{};
    check.valid = check.same_world = true;
    check.message = "the validators are the planning world's exact checks, which it passed";
  } else {
    check = check_with_space_information(si, *kept);
  }
  if (!check.valid) {
    log_error(name + ": the SpaceInformation rejects the path planned in the given world (" +
              check.message + "); not reported as a solution");
    return false;
  }
  pdef->addSolutionPath(kept, false, 0.0, name);
  return true;
}

std::string point_text(Vec2d p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.9g, %.9g)", p.x, p.y);
  return text;
}

// The warning of a plan in free space that the user's own checker will judge.
void warn_if_free_space(const std::string& name, const Problem& world,
                        const ob::StateValidityChecker* checker) {
  if (!world.obstacles.empty() || dynamic_cast<const ExactValidityChecker*>(checker) ||
      dynamic_cast<const ob::AllValidStateValidityChecker*>(checker))
    return;
  log_warn(name +
           ": no obstacles given and the validity checker is not homotopath's "
           "ExactValidityChecker: planning in free space, and a path the checker rejects is "
           "not reported as a solution. Give the planner the obstacles as a Problem.");
}

// getPlannerData()'s vertices: the planner's own copies of the path's states (OMPL may
// simplify the solution path in place), made when first asked for, not in solve().
void fill_planner_data(ob::PlannerData& data, const ob::SpaceInformationPtr& si,
                       const std::vector<Vec2d>& polyline, std::vector<ob::State*>& states) {
  if (states.empty()) {
    states.reserve(polyline.size());
    for (const Vec2d& p : polyline) {
      states.push_back(si->allocState());
      set_point(states.back(), p);
    }
  }
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ob::PlannerDataVertex v(states[i]);
    if (i == 0)
      data.addStartVertex(v);
    else if (i + 1 == states.size())
      data.addGoalVertex(v);
    else
      data.addVertex(v);
    if (i > 0) data.addEdge(ob::PlannerDataVertex(states[i - 1]), v);
  }
}

void free_states(const ob::SpaceInformationPtr& si, std::vector<ob::State*>& states) {
  for (ob::State* s : states) si->freeState(s);
  states.clear();
}

// The plane projected onto itself, for KPIECE1 and other projection-based planners.
// (OMPL 1.5.2's RealVectorIdentityProjectionEvaluator trips an Eigen assertion.)
class PlaneProjection : public ob::ProjectionEvaluator {
 public:
  explicit PlaneProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override {
    // 20 cells along each side of the bounds, as OMPL's own default does.
    const ob::RealVectorBounds& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    cellSizes_ = {(b.high[0] - b.low[0]) / 20.0, (b.high[1] - b.low[1]) / 20.0};
  }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const Vec2d p = to_point(state);
    projection(0) = p.x;
    projection(1) = p.y;
  }
};

void require_plane(const ob::SpaceInformationPtr& si, const char* who) {
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
  if (!space || space->getDimension() != 2)
    throw ::ompl::Exception(who, "needs a 2-D RealVectorStateSpace");
}

// OMPL's range suggestion for a key: "low:step:high" from its sweep, the choices
// "a,b" or "0,1" for a boolean.
std::string range_suggestion(const PlannerKey& key) {
  char text[96];
  switch (key.kind) {
    case PlannerKeyKind::number:
      std::snprintf(text, sizeof text, "%g:%g:%g", key.sweep.low, key.sweep.step, key.sweep.high);
      return text;
    case PlannerKeyKind::integer:
      std::snprintf(text, sizeof text, "%lld:%lld:%lld", static_cast<long long>(key.sweep.low),
                    static_cast<long long>(key.sweep.step), static_cast<long long>(key.sweep.high));
      return text;
    case PlannerKeyKind::boolean: return "0,1";
    case PlannerKeyKind::choice: {
      std::string choices;
      for (std::size_t i = 0; i < key.choice_count; ++i)
        choices += std::string(i == 0 ? "" : ",") + key.choices[i];
      return choices;
    }
  }
  return "";
}

}  // namespace

Vec2d to_point(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

std::vector<Vec2d> to_polyline(const og::PathGeometric& path) {
  std::vector<Vec2d> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(to_point(path.getState(i)));
  return out;
}

SpaceInformationCheck check_with_space_information(const ob::SpaceInformationPtr& si,
                                                   const og::PathGeometric& path) {
  SpaceInformationCheck c;
  const std::size_t n = path.getStateCount();
  if (n == 0) {
    c.message = "the path has no states";
    return c;
  }
  // State i, then the segment that ends there: the first failure along the path.
  for (std::size_t i = 0; i < n; ++i) {
    const ob::State* s = path.getState(i);
    const bool inside = si->satisfiesBounds(s);
    if (!inside || !si->isValid(s)) {
      c.state = static_cast<long>(i);
      c.message =
          "state " + std::to_string(i) + " " + point_text(to_point(s)) +
          (inside ? " is invalid (validity checker)" : " is outside the state space's bounds");
      return c;
    }
    if (i > 0 && !si->checkMotion(path.getState(i - 1), s)) {
      c.segment = static_cast<long>(i - 1);
      c.message = "segment " + std::to_string(i - 1) + " from " +
                  point_text(to_point(path.getState(i - 1))) + " to " + point_text(to_point(s)) +
                  " is invalid (motion validator)";
      return c;
    }
  }
  c.valid = true;
  return c;
}

namespace {
bool same_shapes(const Problem& a, const Problem& b) {
  if (a.robot_radius != b.robot_radius || a.obstacles.size() != b.obstacles.size()) return false;
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle &p = a.obstacles[i], &q = b.obstacles[i];
    if (p.shape != q.shape || p.center.x != q.center.x || p.center.y != q.center.y) return false;
    const bool same_size =
        p.shape == ObstacleShape::circle
            ? p.radius == q.radius
            : p.size.x == q.size.x && p.size.y == q.size.y && p.angle_deg == q.angle_deg;
    if (!same_size) return false;
  }
  return true;
}
}  // namespace

bool uses_planning_world(const ob::SpaceInformationPtr& si, const Problem& world) {
  const auto* checker =
      dynamic_cast<const ExactValidityChecker*>(si->getStateValidityChecker().get());
  const auto* motion = dynamic_cast<const ExactMotionValidator*>(si->getMotionValidator().get());
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
  if (!checker || !motion || !space || space->getDimension() != 2 || !world.bounds) return false;
  // Both validators take their bounds from the state space, check_path() from the world.
  const ob::RealVectorBounds& b = space->getBounds();
  const Bounds& w = *world.bounds;
  if (w.min.x < b.low[0] || w.min.y < b.low[1] || w.max.x > b.high[0] || w.max.y > b.high[1])
    return false;
  return same_shapes(checker->problem(), world) && same_shapes(motion->problem(), world);
}

namespace detail {
bool SameWorldCache::operator()(const ob::SpaceInformationPtr& si, const Problem& world) {
  const ob::StateValidityCheckerPtr& checker = si->getStateValidityChecker();
  const ob::MotionValidatorPtr& motion = si->getMotionValidator();
  std::array<double, 4> bounds{};
  if (const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
      space && space->getDimension() == 2) {
    const ob::RealVectorBounds& b = space->getBounds();
    bounds = {b.low[0], b.low[1], b.high[0], b.high[1]};
  }
  if (!known_ || checker != checker_ || motion != motion_ || bounds != bounds_) {
    checker_ = checker;
    motion_ = motion;
    bounds_ = bounds;
    same_ = uses_planning_world(si, world);
    known_ = true;
  }
  return same_;
}
}  // namespace detail

Problem planning_world(const Problem& given, const ob::SpaceInformationPtr& si) {
  Problem world = given;
  if (given.obstacles.empty()) {
    const auto* exact =
        dynamic_cast<const ExactValidityChecker*>(si->getStateValidityChecker().get());
    if (exact) {
      world.obstacles = exact->problem().obstacles;
      world.robot_radius = exact->problem().robot_radius;
      if (!world.bounds) world.bounds = exact->problem().bounds;
    }
  }
  if (!world.bounds) {
    // The state space's bounds are the world's: a state outside them is never valid.
    const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si->getStateSpace().get());
    if (space && space->getDimension() == 2) {
      const ob::RealVectorBounds& b = space->getBounds();
      world.bounds = Bounds{{b.low[0], b.low[1]}, {b.high[0], b.high[1]}};
    }
  }
  return world;
}

Bounds planning_bounds(const Problem& problem) {
  if (problem.bounds) return *problem.bounds;
  Bounds b{problem.start, problem.start};
  auto grow = [&b](Vec2d p, double r) {
    b.min = {std::min(b.min.x, p.x - r), std::min(b.min.y, p.y - r)};
    b.max = {std::max(b.max.x, p.x + r), std::max(b.max.y, p.y + r)};
  };
  grow(problem.goal, 0);
  for (const Obstacle& o : problem.obstacles) {
    const double r =
        o.shape == ObstacleShape::circle ? o.radius : 0.5 * std::hypot(o.size.x, o.size.y);
    grow(o.center, r + problem.robot_radius);
  }
  return b;
}

// ---- the exact world -------------------------------------------------------------

ExactValidityChecker::ExactValidityChecker(const ob::SpaceInformationPtr& si, Problem problem)
    : ob::StateValidityChecker(si),
      problem_(std::move(problem)),
      obstacles_(prepare_obstacles(problem_.obstacles)) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool ExactValidityChecker::isValid(const ob::State* state) const {
  return si_->satisfiesBounds(state) && clearance(state) >= 0;
}

double ExactValidityChecker::clearance(const ob::State* state) const {
  const Vec2d p = to_point(state);
  double best = std::numeric_limits<double>::infinity();
  for (const PreparedObstacle& o : obstacles_)
    best = std::min(best, point_distance(p, o) - problem_.robot_radius);
  return best;
}

ExactMotionValidator::ExactMotionValidator(const ob::SpaceInformationPtr& si, Problem problem)
    : ob::MotionValidator(si),
      problem_(std::move(problem)),
      obstacles_(prepare_obstacles(problem_.obstacles)) {}

bool ExactMotionValidator::free_segment(Vec2d a, Vec2d b) const {
  for (const PreparedObstacle& o : obstacles_)
    if (segment_distance(a, b, o) - problem_.robot_radius < 0) return false;
  return true;
}

bool ExactMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  // The bounds are convex: a segment between two inside points stays inside.
  const bool ok = si_->satisfiesBounds(s1) && si_->satisfiesBounds(s2) &&
                  free_segment(to_point(s1), to_point(s2));
  (ok ? valid_ : invalid_)++;
  return ok;
}

bool ExactMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                       std::pair<ob::State*, double>& last_valid) const {
  if (checkMotion(s1, s2)) return true;
  const Vec2d a = to_point(s1), b = to_point(s2);
  auto at = [&](double t) { return Vec2d{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; };
  auto inside = [&](Vec2d p) {
    const auto* space = si_->getStateSpace()->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& bb = space->getBounds();
    return p.x >= bb.low[0] && p.x <= bb.high[0] && p.y >= bb.low[1] && p.y <= bb.high[1];
  };
  // Invariant: [a, at(lo)] is valid and [a, at(hi)] is not.
  double lo = 0, hi = 1;
  while (hi - lo > 1e-9) {
    const double mid = 0.5 * (lo + hi);
    const Vec2d m = at(mid);
    if (inside(m) && free_segment(a, m))
      lo = mid;
    else
      hi = mid;
  }
  if (last_valid.first) {
    si_->copyState(last_valid.first, s1);
    set_point(last_valid.first, at(lo));
  }
  last_valid.second = lo;
  return false;
}

ob::ProjectionEvaluatorPtr plane_projection(const ob::StateSpacePtr& space) {
  return std::make_shared<PlaneProjection>(space.get());
}

std::shared_ptr<og::SimpleSetup> make_simple_setup(const Problem& problem) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  const Bounds b = planning_bounds(problem);
  ob::RealVectorBounds rb(2);
  rb.setLow(0, b.min.x);
  rb.setHigh(0, b.max.x);
  rb.setLow(1, b.min.y);
  rb.setHigh(1, b.max.y);
  space->setBounds(rb);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<ExactValidityChecker>(si, problem));
  si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, problem));
  ob::ScopedState<> start(space), goal(space);
  start[0] = problem.start.x;
  start[1] = problem.start.y;
  goal[0] = problem.goal.x;
  goal[1] = problem.goal.y;
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

// ---- EHPPM -----------------------------------------------------------------------

EHPPM::EHPPM(const ob::SpaceInformationPtr& si, PlannerParameters parameters)
    : EHPPM(si, Problem{}, parameters) {}

EHPPM::EHPPM(const ob::SpaceInformationPtr& si, Problem world, PlannerParameters parameters)
    : ob::Planner(si, "EHPPM"), given_(std::move(world)), parameters_(parameters) {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  specs_.multithreaded = false;
  declareParam<bool>("paper_mode", this, &EHPPM::setPaperMode, &EHPPM::getPaperMode, "0,1");
  declareParam<double>("time_limit", this, &EHPPM::setTimeLimit, &EHPPM::getTimeLimit,
                       "0.001:0.001:600.");
  // Every planner key under its map-file name, with its sweep as the range suggestion.
  // A value the key cannot hold throws std::invalid_argument, which makes setParam() false.
  for (const PlannerKey& key : kPlannerKeys) {
    const PlannerKey* k = &key;
    switch (key.kind) {
      case PlannerKeyKind::number:
        params_.declareParam<double>(
            key.name, [this, k](double v) { set_parameter(parameters_.*k->number, v); },
            [this, k] { return parameters_.*k->number; });
        break;
      case PlannerKeyKind::integer:
        params_.declareParam<long long>(
            key.name,
            [this, k](long long v) {
              if (v < k->integer_lowest() || v > k->integer_highest())
                throw std::invalid_argument(std::string(k->name) + ": out of range");
              k->set_integer(parameters_, v);
              prepared_.reset();
            },
            [this, k] { return k->integer_value(parameters_); });
        break;
      case PlannerKeyKind::boolean:
        params_.declareParam<bool>(
            key.name, [this, k](bool v) { set_parameter(parameters_.*k->boolean, v); },
            [this, k] { return parameters_.*k->boolean; });
        break;
      case PlannerKeyKind::choice:
        params_.declareParam<std::string>(
            key.name,
            [this, k](const std::string& v) {
              if (!k->choose(parameters_, v))
                throw std::invalid_argument(std::string(k->name) + ": unknown choice '" + v + "'");
              prepared_.reset();
            },
            [this, k] { return std::string(k->choice_name(parameters_)); });
        break;
    }
    params_[key.name].setRangeSuggestion(range_suggestion(key));
  }
}

EHPPM::~EHPPM() {
  free_path_states();
}

void EHPPM::free_path_states() {
  free_states(si_, path_states_);
}

void EHPPM::update_world() {
  const ob::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (world_made_ && checker == world_checker_) return;
  query_ = planning_world(given_, si_);
  world_checker_ = checker;
  world_made_ = true;
  prepared_.reset();
  same_world_.reset();
  warn_if_free_space(getName(), query_, checker.get());
}

void EHPPM::setup() {
  require_plane(si_, "EHPPM");
  ob::Planner::setup();
  update_world();
  // An invalid map is reported by solve(), which tries again.
  try {
    if (!prepared_) prepared_.emplace(query_, parameters_);
  } catch (const InvalidInput&) {
  }
}

void EHPPM::clear() {
  ob::Planner::clear();
  free_path_states();
  result_ = PlanResult{};
  check_ = SpaceInformationCheck{};
}

ob::PlannerStatus EHPPM::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  require_plane(si_, "EHPPM");
  update_world();
  free_path_states();
  result_ = PlanResult{};
  check_ = SpaceInformationCheck{};
  Problem& query = query_;  // the world with this query's start and goal
  const ob::PlannerStatus::StatusType query_status =
      read_query(si_, pdef_, query.start, query.goal);
  if (query_status != ob::PlannerStatus::UNKNOWN) return query_status;
  if (ptc()) return ob::PlannerStatus::TIMEOUT;

  PlanOptions options;
  options.time_limit_s = time_limit_s_;
  // The condition is asked wherever the plan reads its clock, in every phase.
  options.should_stop = [&ptc] { return ptc(); };
  try {
    if (!prepared_) prepared_.emplace(query, parameters_);
    result_ = prepared_->plan(query.start, query.goal, options);
  } catch (const InvalidInput& e) {
    log_error(getName() + ": " + e.what());
    const std::string& field = e.field();
    if (field.rfind("start", 0) == 0) return ob::PlannerStatus::INVALID_START;
    if (field.rfind("goal", 0) == 0) return ob::PlannerStatus::INVALID_GOAL;
    return ob::PlannerStatus::ABORT;
  }
  if (result_.success()) {
    if (offer_solution(si_, pdef_, getName(), same_world_(si_, query), result_.path, solution_,
                       check_))
      return ob::PlannerStatus::EXACT_SOLUTION;
    result_.reason = PlanReason::collision;
    result_.detail = "the SpaceInformation rejects the path: " + check_.message;
    return ob::PlannerStatus::ABORT;
  }
  log_inform(getName() + ": no path: " + to_string(result_.reason) + " (" + result_.detail + ")");
  // Proved for the planning world; the SpaceInformation's, when it is that world.
  if (result_.reason == PlanReason::no_path_exists)
    return same_world_(si_, query) ? kInfeasibleStatus : ob::PlannerStatus::ABORT;
  if (result_.reason == PlanReason::time_limit || ptc()) return ob::PlannerStatus::TIMEOUT;
  return ob::PlannerStatus::ABORT;
}

void EHPPM::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (result_.success()) fill_planner_data(data, si_, result_.path, path_states_);
}

// ---- Bug2 ------------------------------------------------------------------------

Bug2Planner::Bug2Planner(const ob::SpaceInformationPtr& si, Bug2Options options)
    : Bug2Planner(si, Problem{}, options) {}

Bug2Planner::Bug2Planner(const ob::SpaceInformationPtr& si, Problem world, Bug2Options options)
    : ob::Planner(si, "Bug2"), given_(std::move(world)), options_(options) {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = false;
  declareParam<bool>("obstacle_on_left", this, &Bug2Planner::setObstacleOnLeft,
                     &Bug2Planner::getObstacleOnLeft, "0,1");
  declareParam<double>("relative_offset", this, &Bug2Planner::setRelativeOffset,
                       &Bug2Planner::getRelativeOffset, "1e-7:1e-5:1e-2");
  declareParam<double>("relative_max_step", this, &Bug2Planner::setRelativeMaxStep,
                       &Bug2Planner::getRelativeMaxStep, "1e-4:1e-3:0.1");
  declareParam<double>("time_limit", this, &Bug2Planner::setTimeLimit, &Bug2Planner::getTimeLimit,
                       "0.001:0.001:600.");
}

Bug2Planner::~Bug2Planner() {
  free_path_states();
}

void Bug2Planner::free_path_states() {
  free_states(si_, path_states_);
}

void Bug2Planner::clear() {
  ob::Planner::clear();
  free_path_states();
  result_ = Bug2Result{};
  check_ = SpaceInformationCheck{};
}

void Bug2Planner::update_world() {
  const ob::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (world_made_ && checker == world_checker_) return;
  query_ = planning_world(given_, si_);
  world_checker_ = checker;
  world_made_ = true;
  same_world_.reset();
  warn_if_free_space(getName(), query_, checker.get());
}

void Bug2Planner::setup() {
  require_plane(si_, "Bug2");
  ob::Planner::setup();
  update_world();
}

ob::PlannerStatus Bug2Planner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  require_plane(si_, "Bug2");
  update_world();
  free_path_states();
  result_ = Bug2Result{};
  check_ = SpaceInformationCheck{};
  Problem& query = query_;  // the world with this query's start and goal
  const ob::PlannerStatus::StatusType query_status =
      read_query(si_, pdef_, query.start, query.goal);
  if (query_status != ob::PlannerStatus::UNKNOWN) return query_status;
  if (ptc()) return ob::PlannerStatus::TIMEOUT;
  Bug2Options options = options_;
  options.should_stop = [&ptc] { return ptc(); };
  try {
    result_ = bug2(query, options);
  } catch (const InvalidInput& e) {
    log_error(getName() + ": " + e.what());
    return ob::PlannerStatus::ABORT;
  }
  if (result_.success()) {
    if (offer_solution(si_, pdef_, getName(), same_world_(si_, query), result_.path, solution_,
                       check_))
      return ob::PlannerStatus::EXACT_SOLUTION;
    result_.status = Bug2Status::check_failed;
    result_.detail = "the SpaceInformation rejects the path: " + check_.message;
    return ob::PlannerStatus::ABORT;
  }
  log_inform(getName() + ": no path: " + to_string(result_.status) + " (" + result_.detail + ")");
  switch (result_.status) {
    case Bug2Status::trapped:
      return same_world_(si_, query) ? kInfeasibleStatus : ob::PlannerStatus::ABORT;
    case Bug2Status::time_limit:
    case Bug2Status::step_limit: return ob::PlannerStatus::TIMEOUT;
    default: return ob::PlannerStatus::ABORT;
  }
}

void Bug2Planner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (result_.success()) fill_planner_data(data, si_, result_.path, path_states_);
}

}  // namespace homotopath::ompl
