// Bug2 (core) and, when the OMPL adapter is built, EHPPM and Bug2 as OMPL planners and
// the exact validity checker and motion validator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "homotopath/bug2.hpp"
#include "homotopath/io/map_file.hpp"
#include "homotopath/path_check.hpp"

#ifdef HOMOTOPATH_HAVE_OMPL
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "homotopath/ompl/adapter.hpp"
#include "homotopath/parameter_table.hpp"
#include "independent_assertions.hpp"
#endif

namespace homotopath {
namespace {

std::string map_path(const char* name) {
  return std::string(HOMOTOPATH_SOURCE_DIR) + "/maps/" + name + ".json";
}

// The goal inside a closed ring of overlapping circles: no path exists.
Problem enclosed_goal() {
  Problem p;
  p.start = {0.1, 0.1};
  p.goal = {0.6, 0.6};
  p.bounds = Bounds{{0, 0}, {1, 1}};
  for (int i = 0; i < 16; ++i) {
    const double a = 2 * 3.14159265358979 * i / 16;
    p.obstacles.push_back(
        Obstacle::circle({0.6 + 0.2 * std::cos(a), 0.6 + 0.2 * std::sin(a)}, 0.06));
  }
  return p;
}

class Bug2OnMap : public ::testing::TestWithParam<const char*> {};

TEST_P(Bug2OnMap, ReachesTheGoalWithAnExactlyCheckedPathInBothDirections) {
  const io::MapFile map = io::read_map_file(map_path(GetParam()));
  for (bool left : {false, true}) {
    Bug2Options o;
    o.obstacle_on_left = left;
    const Bug2Result r = bug2(map.problem, o);
    ASSERT_TRUE(r.success()) << GetParam() << " left=" << left << ": " << to_string(r.status)
                             << ": " << r.detail;
    EXPECT_TRUE(independent::independently_valid(map.problem, r.path));
    EXPECT_GT(r.hits, 0);
    EXPECT_NEAR(r.length, path_length(r.path), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Maps, Bug2OnMap,
                         ::testing::Values("paper-indoor-1", "paper-indoor-2", "indoor-room",
                                           "corridor", "paper-three-circles",
                                           "random-circles-200"));

TEST(Bug2, FreeLineGoesStraight) {
  Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::circle({0.8, 0.2}, 0.1)};
  const Bug2Result r = bug2(p);
  ASSERT_TRUE(r.success());
  EXPECT_EQ(r.path.size(), 2u);
  EXPECT_EQ(r.hits, 0);
}

TEST(Bug2, ReportsTrappedWhenTheGoalIsEnclosed) {
  const Bug2Result r = bug2(enclosed_goal());
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.status, Bug2Status::trapped) << r.detail;
}

TEST(Bug2, RejectsInvalidInput) {
  Problem p;
  p.start = {0.5, 0.5};
  p.goal = {1, 1};
  p.obstacles = {Obstacle::circle({0.5, 0.5}, 0.1)};  // start inside
  EXPECT_THROW(bug2(p), InvalidInput);
}

#ifdef HOMOTOPATH_HAVE_OMPL

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

TEST(OmplAdapter, ValidatorsAreTheExactChecks) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-1"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  ss->setup();
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ob::ScopedState<> a(si), b(si);
  a[0] = 3;
  a[1] = 3;
  b[0] = 15.5;  // through the wall at x = 10
  b[1] = 3;
  EXPECT_TRUE(si->isValid(a.get()));
  EXPECT_TRUE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
  std::pair<ob::State*, double> last(si->allocState(), 0);
  EXPECT_FALSE(si->getMotionValidator()->checkMotion(a.get(), b.get(), last));
  const Vec2d stop = homotopath::ompl::to_point(last.first);
  // The wall's left face is at x = 9.9, inflated by the robot radius 0.25.
  EXPECT_NEAR(stop.x, 9.65, 1e-6);
  EXPECT_NEAR(last.second, (9.65 - 3) / 12.5, 1e-6);
  si->freeState(last.first);
  ob::ScopedState<> wall(si);
  wall[0] = 10;
  wall[1] = 3;
  EXPECT_FALSE(si->isValid(wall.get()));
}

TEST(OmplAdapter, EhppmSolvesAndFillsPlannerData) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-2"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  auto planner = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), map.problem);
  ss->setPlanner(planner);
  EXPECT_TRUE(planner->params().hasParam("m1"));
  EXPECT_TRUE(planner->params().hasParam("time_limit"));
  EXPECT_FALSE(planner->params()["r0"].getRangeSuggestion().empty());
  EXPECT_TRUE(planner->params().setParam("time_limit", "5"));
  EXPECT_DOUBLE_EQ(planner->getTimeLimit(), 5);
  const ob::PlannerStatus status = ss->solve(5.0);
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << planner->last_result().detail;
  const std::vector<Vec2d> path = homotopath::ompl::to_polyline(ss->getSolutionPath());
  EXPECT_TRUE(independent::independently_valid(map.problem, path));
  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), path.size());
  EXPECT_EQ(data.numEdges(), path.size() - 1);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    const Vec2d q = homotopath::ompl::to_point(data.getVertex(i).getState());
    EXPECT_EQ(q.x, path[i].x) << i;
    EXPECT_EQ(q.y, path[i].y) << i;
  }
  // The data are the planner's own states: simplifying the solution path in place (as
  // OMPL's benchmark does) leaves them as planned.
  ss->simplifySolution();
  ASSERT_LT(ss->getSolutionPath().getStateCount(), path.size());
  ob::PlannerData after(ss->getSpaceInformation());
  planner->getPlannerData(after);
  EXPECT_EQ(after.numVertices(), path.size());
  // clear() drops them with the result.
  planner->clear();
  ob::PlannerData cleared(ss->getSpaceInformation());
  planner->getPlannerData(cleared);
  EXPECT_EQ(cleared.numVertices(), 0u);
}

TEST(OmplAdapter, EhppmReportsInfeasibleWhenNoPathExists) {
  const Problem p = enclosed_goal();
  auto ss = homotopath::ompl::make_simple_setup(p);
  auto planner = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), p);
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(5.0);
  EXPECT_FALSE(ss->haveExactSolutionPath());
  EXPECT_TRUE(planner->infeasible()) << to_string(planner->last_result().reason);
#if OMPL_VERSION_VALUE >= 1006000
  EXPECT_EQ(status, ob::PlannerStatus::INFEASIBLE);
#else
  EXPECT_EQ(status, ob::PlannerStatus::ABORT);
#endif
}

// A SimpleSetup on a shipped map with EHPPM (auto mode) as its planner, set up.
struct EhppmOnMap {
  io::MapFile map;
  std::shared_ptr<og::SimpleSetup> ss;
  std::shared_ptr<homotopath::ompl::EHPPM> planner;

  explicit EhppmOnMap(const char* name)
      : map(io::read_map_file(map_path(name))),
        ss(homotopath::ompl::make_simple_setup(map.problem)),
        planner(std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), map.problem)) {
    ss->setPlanner(planner);
    ss->setup();
  }
};

TEST(OmplAdapter, EhppmHonoursAnExpiredTerminationCondition) {
  EhppmOnMap t("paper-indoor-1");
  const ob::PlannerStatus status = t.planner->solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
}

// A condition that turns true during the plan stops it, in auto mode (paper-indoor-1,
// about 300 steps) and in paper mode (indoor-room's settings, 100 steps): the third
// evaluation, before planning and then every 8 tracking steps, ends it at step 16.
TEST(OmplAdapter, EhppmStopsWhenTheConditionTurnsTrue) {
  for (const char* name : {"paper-indoor-1", "indoor-room"}) {
    const io::MapFile map = io::read_map_file(map_path(name));
    auto ss = homotopath::ompl::make_simple_setup(map.problem);
    auto planner = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), map.problem,
                                                             map.parameters);
    ss->setPlanner(planner);
    ss->setup();
    int evaluations = 0;
    const ob::PlannerTerminationCondition third([&evaluations] { return ++evaluations >= 3; });
    const ob::PlannerStatus status = planner->solve(third);
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << name;
    EXPECT_EQ(evaluations, 3) << name;
    EXPECT_EQ(planner->last_result().reason, PlanReason::time_limit) << name;
    EXPECT_FALSE(ss->getProblemDefinition()->hasSolution()) << name;
  }
}

void expect_same_result(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.stats.steps, b.stats.steps);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x) << i;
    EXPECT_EQ(a.path[i].y, b.path[i].y) << i;
  }
}

// The planner prepares its map once (PreparedWorld); a parameter set afterwards, through
// OMPL's parameter set or parameters(), is used by the next solve().
TEST(OmplAdapter, EhppmPlansWithParametersChangedAfterSetup) {
  EhppmOnMap t("paper-indoor-2");
  const io::MapFile& map = t.map;
  auto& ss = t.ss;
  auto& planner = t.planner;
  const auto solve_and_check = [&](const PlannerParameters& expected) {
    planner->clear();
    ss->getProblemDefinition()->clearSolutionPaths();
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(5.0)),
              ob::PlannerStatus::EXACT_SOLUTION)
        << planner->last_result().detail;
    const PlanResult& r = planner->last_result();
    EXPECT_EQ(r.parameters.eta, expected.resolved_eta());
    expect_same_result(r, plan(map.problem, expected));
  };
  PlannerParameters expected;  // auto mode, eta 8
  solve_and_check(expected);
  EXPECT_TRUE(planner->params().setParam("eta", "4"));
  expected.eta = 4;
  solve_and_check(expected);
  planner->parameters().clearance = 0.02;
  expected.clearance = 0.02;
  solve_and_check(expected);
  EXPECT_TRUE(planner->params().setParam("paper_mode", "1"));
  expected.mode = PlannerMode::paper;
  const PlanResult paper = plan(map.problem, expected);
  planner->clear();
  EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(5.0)) ==
                ob::PlannerStatus::EXACT_SOLUTION,
            paper.success());
  EXPECT_EQ(planner->last_result().parameters.mode, PlannerMode::paper);
  expect_same_result(planner->last_result(), paper);
}

// Every planner key of kPlannerKeys is an OMPL parameter of its name, its sweep the
// range suggestion; setParam() changes the planner's parameters and refuses values the
// key cannot hold.
TEST(OmplAdapter, EhppmDeclaresEveryPlannerKey) {
  EhppmOnMap t("paper-indoor-2");
  auto& planner = t.planner;
  const PlannerParameters defaults{};
  for (const PlannerKey& key : kPlannerKeys) {
    SCOPED_TRACE(key.name);
    ASSERT_TRUE(planner->params().hasParam(key.name));
    const std::string range = planner->params()[key.name].getRangeSuggestion();
    std::string value;  // the new value as text
    switch (key.kind) {
      case PlannerKeyKind::number: {
        double low = 0, step = 0, high = 0;
        ASSERT_EQ(std::sscanf(range.c_str(), "%lf:%lf:%lf", &low, &step, &high), 3) << range;
        EXPECT_EQ(low, key.sweep.low);
        EXPECT_EQ(step, key.sweep.step);
        EXPECT_EQ(high, key.sweep.high);
        value = "0.03125";
        ASSERT_TRUE(planner->params().setParam(key.name, value));
        EXPECT_EQ(planner->parameters().*key.number, 0.03125);
        break;
      }
      case PlannerKeyKind::integer: {
        long long low = 0, step = 0, high = 0;
        ASSERT_EQ(std::sscanf(range.c_str(), "%lld:%lld:%lld", &low, &step, &high), 3) << range;
        EXPECT_EQ(low, static_cast<long long>(key.sweep.low));
        EXPECT_EQ(high, static_cast<long long>(key.sweep.high));
        ASSERT_TRUE(planner->params().setParam(key.name, "7"));
        EXPECT_EQ(key.integer_value(planner->parameters()), 7);
        if (key.int_member != nullptr) {  // beyond an int: refused, the value kept
          EXPECT_FALSE(planner->params().setParam(key.name, "3000000000"));
          EXPECT_EQ(key.integer_value(planner->parameters()), 7);
        }
        break;
      }
      case PlannerKeyKind::boolean:
        EXPECT_EQ(range, "0,1");
        ASSERT_TRUE(planner->params().setParam(key.name, defaults.*key.boolean ? "0" : "1"));
        EXPECT_NE(planner->parameters().*key.boolean, defaults.*key.boolean);
        break;
      case PlannerKeyKind::choice: {
        std::string choices;
        for (std::size_t i = 0; i < key.choice_count; ++i)
          choices += std::string(i == 0 ? "" : ",") + key.choices[i];
        EXPECT_EQ(range, choices);
        const int other = (key.get_choice(defaults) + 1) % static_cast<int>(key.choice_count);
        ASSERT_TRUE(planner->params().setParam(key.name, key.choices[other]));
        EXPECT_EQ(key.get_choice(planner->parameters()), other);
        EXPECT_FALSE(planner->params().setParam(key.name, "neither"));
        EXPECT_EQ(key.get_choice(planner->parameters()), other);
        std::string read;
        ASSERT_TRUE(planner->params().getParam(key.name, read));
        EXPECT_EQ(read, key.choices[other]);
        break;
      }
    }
  }
  // The adapter's own: the time budget, and the mode as a flag.
  EXPECT_TRUE(planner->params().hasParam("time_limit"));
  EXPECT_TRUE(planner->params().setParam("paper_mode", "0"));
  EXPECT_EQ(planner->parameters().mode, PlannerMode::automatic);
}

// Once the problem's solutions are cleared (as OMPL's harness does before every run), the
// next solution reuses the last path and its states; a path someone still holds is
// left as it was.
TEST(OmplAdapter, EhppmReusesItsLastSolutionPathOnlyWhenNoOneHoldsIt) {
  EhppmOnMap t("paper-indoor-2");
  auto& ss = t.ss;
  auto& planner = t.planner;
  const ob::ProblemDefinitionPtr& pdef = ss->getProblemDefinition();
  const auto solve = [&] {
    planner->clear();
    return planner->solve(ob::timedPlannerTerminationCondition(5.0));
  };
  ASSERT_EQ(solve(), ob::PlannerStatus::EXACT_SOLUTION);
  const ob::Path* first = pdef->getSolutionPath().get();
  // Simplified in place, as the harness's post-run step does: fewer states.
  ss->simplifySolution();
  pdef->clearSolutionPaths();
  ASSERT_EQ(solve(), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(pdef->getSolutionPath().get(), first);
  const std::vector<Vec2d> path = homotopath::ompl::to_polyline(ss->getSolutionPath());
  ASSERT_EQ(path.size(), planner->last_result().path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(path[i].x, planner->last_result().path[i].x) << i;
    EXPECT_EQ(path[i].y, planner->last_result().path[i].y) << i;
  }
  // A caller holds the solution: the next solve makes a new path.
  const ob::PathPtr held = pdef->getSolutionPath();
  const std::vector<Vec2d> held_points =
      homotopath::ompl::to_polyline(*held->as<og::PathGeometric>());
  pdef->clearSolutionPaths();
  ASSERT_EQ(solve(), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(pdef->getSolutionPath().get(), held.get());
  const std::vector<Vec2d> after = homotopath::ompl::to_polyline(*held->as<og::PathGeometric>());
  ASSERT_EQ(after.size(), held_points.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].x, held_points[i].x) << i;
    EXPECT_EQ(after[i].y, held_points[i].y) << i;
  }
}

// A map the planner cannot accept: setup() leaves it to solve(), which says ABORT.
TEST(OmplAdapter, EhppmReportsAnInvalidMapFromSolve) {
  io::MapFile map = io::read_map_file(map_path("paper-indoor-2"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  map.problem.obstacles[2].center.x = std::nan("");
  auto planner = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), map.problem);
  ss->setPlanner(planner);
  EXPECT_NO_THROW(ss->setup());
  EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(1.0)), ob::PlannerStatus::ABORT);
  EXPECT_FALSE(ss->getProblemDefinition()->hasSolution());
}

TEST(OmplAdapter, Bug2PlannerSolvesAndReportsTrapped) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-1"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  auto planner =
      std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(), map.problem);
  ss->setPlanner(planner);
  EXPECT_TRUE(planner->params().hasParam("obstacle_on_left"));
  ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(independent::independently_valid(
      map.problem, homotopath::ompl::to_polyline(ss->getSolutionPath())));

  const Problem trapped = enclosed_goal();
  auto ss2 = homotopath::ompl::make_simple_setup(trapped);
  auto bug = std::make_shared<homotopath::ompl::Bug2Planner>(ss2->getSpaceInformation(), trapped);
  ss2->setPlanner(bug);
  const ob::PlannerStatus status = ss2->solve(5.0);
  EXPECT_EQ(bug->last_result().status, Bug2Status::trapped);
#if OMPL_VERSION_VALUE >= 1006000
  EXPECT_EQ(status, ob::PlannerStatus::INFEASIBLE);
#else
  EXPECT_EQ(status, ob::PlannerStatus::ABORT);
#endif
}

TEST(OmplAdapter, SamplingPlannersSeeTheSameExactWorld) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-1"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
  ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(independent::independently_valid(
      map.problem, homotopath::ompl::to_polyline(ss->getSolutionPath())));
  ss->simplifySolution();
  EXPECT_TRUE(independent::independently_valid(
      map.problem, homotopath::ompl::to_polyline(ss->getSolutionPath())));
}

// ---- the SpaceInformation is the world ---------------------------------------------

// An OMPL user's own world, known only to their validity checker: a disc of radius 0.2
// at (0.5, 0.5) in the unit square (OMPL's default, sampling motion validator).
class DiscChecker : public ob::StateValidityChecker {
 public:
  explicit DiscChecker(const ob::SpaceInformationPtr& si) : ob::StateValidityChecker(si) {}
  bool isValid(const ob::State* state) const override {
    const Vec2d p = homotopath::ompl::to_point(state);
    return si_->satisfiesBounds(state) && std::hypot(p.x - 0.5, p.y - 0.5) > 0.2;
  }
};

// A SimpleSetup over the unit square with the user's DiscChecker, from (0.1, 0.1) to
// (0.9, 0.9): the straight line crosses the disc.
std::shared_ptr<og::SimpleSetup> user_disc_setup() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker(std::make_shared<DiscChecker>(ss->getSpaceInformation()));
  ob::ScopedState<> start(space), goal(space);
  start[0] = start[1] = 0.1;
  goal[0] = goal[1] = 0.9;
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

// The world the user hands the planner: the bounds only, their obstacles being in the
// checker.
Problem bounds_only_world() {
  Problem p;
  p.bounds = Bounds{{0, 0}, {1, 1}};
  return p;
}

TEST(OmplAdapter, EhppmNeverReportsAPathTheUsersCheckerRejects) {
  auto ss = user_disc_setup();
  auto planner =
      std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), bounds_only_world());
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(1.0);
  EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_FALSE(ss->getProblemDefinition()->hasSolution());
  EXPECT_FALSE(planner->last_result().success());
}

TEST(OmplAdapter, Bug2NeverReportsAPathTheUsersCheckerRejects) {
  auto ss = user_disc_setup();
  auto planner = std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(),
                                                                 bounds_only_world());
  ss->setPlanner(planner);
  const ob::PlannerStatus status = ss->solve(1.0);
  EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_FALSE(ss->getProblemDefinition()->hasSolution());
  EXPECT_FALSE(planner->last_result().success());
}

// What the planners say of the rejected path: the state or segment, the reason.
TEST(OmplAdapter, PlannersNameWhereTheSpaceInformationRejectedThePath) {
  auto ss = user_disc_setup();
  auto ehppm =
      std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), bounds_only_world());
  ss->setPlanner(ehppm);
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::ABORT);
  const homotopath::ompl::SpaceInformationCheck& c = ehppm->last_check();
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(c.state >= 0 || c.segment >= 0);
  EXPECT_FALSE(c.message.empty());
  EXPECT_EQ(ehppm->last_result().reason, PlanReason::collision);
  EXPECT_NE(ehppm->last_result().detail.find(c.message), std::string::npos);
  EXPECT_GE(ehppm->last_result().path.size(), 2u);  // the rejected path, for inspection
  ob::PlannerData data(ss->getSpaceInformation());
  ehppm->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), 0u);

  auto bug = std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(),
                                                             bounds_only_world());
  ss->setPlanner(bug);
  ss->getProblemDefinition()->clearSolutionPaths();
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::ABORT);
  EXPECT_EQ(bug->last_result().status, Bug2Status::check_failed);
  // Bug2 in free space goes straight: the one segment crosses the disc.
  EXPECT_EQ(bug->last_check().segment, 0);
  EXPECT_EQ(bug->last_check().state, -1);
}

// Given the world that the user's checker knows, both planners find a path that the
// SpaceInformation accepts.
TEST(OmplAdapter, PlannersSolveTheUsersWorldWhenGivenItsObstacles) {
  Problem world = bounds_only_world();
  world.obstacles = {Obstacle::circle({0.5, 0.5}, 0.2)};
  auto ss = user_disc_setup();
  ss->setPlanner(std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), world));
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss->getSolutionPath().check());
  ss->clear();
  ss->setPlanner(std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(), world));
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss->getSolutionPath().check());
}

TEST(OmplAdapter, CheckWithSpaceInformationNamesTheFirstFailure) {
  auto ss = user_disc_setup();
  ss->setup();
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  const auto path_of = [&si](std::initializer_list<Vec2d> points) {
    og::PathGeometric path(si);
    ob::ScopedState<> s(si);
    for (const Vec2d& p : points) {
      s[0] = p.x;
      s[1] = p.y;
      path.append(s.get());
    }
    return path;
  };
  using homotopath::ompl::check_with_space_information;
  const auto around =
      check_with_space_information(si, path_of({{0.1, 0.1}, {0.9, 0.1}, {0.9, 0.9}}));
  EXPECT_TRUE(around.valid) << around.message;
  EXPECT_EQ(around.state, -1);
  EXPECT_EQ(around.segment, -1);
  const auto inside =
      check_with_space_information(si, path_of({{0.1, 0.1}, {0.5, 0.5}, {0.9, 0.9}}));
  EXPECT_FALSE(inside.valid);
  EXPECT_EQ(inside.state, 1);
  EXPECT_EQ(inside.segment, -1);
  EXPECT_NE(inside.message.find("state 1"), std::string::npos) << inside.message;
  const auto across =
      check_with_space_information(si, path_of({{0.1, 0.1}, {0.1, 0.9}, {0.9, 0.1}}));
  EXPECT_FALSE(across.valid);
  EXPECT_EQ(across.state, -1);
  EXPECT_EQ(across.segment, 1);
  EXPECT_NE(across.message.find("segment 1"), std::string::npos) << across.message;
  const auto outside = check_with_space_information(si, path_of({{0.1, 0.1}, {1.5, 0.1}}));
  EXPECT_FALSE(outside.valid);
  EXPECT_EQ(outside.state, 1);
  EXPECT_NE(outside.message.find("bounds"), std::string::npos) << outside.message;
  EXPECT_FALSE(check_with_space_information(si, og::PathGeometric(si)).valid);
}

// Without obstacles of its own, a planner takes the world of the adapter's own checker;
// without bounds, the state space's.
TEST(OmplAdapter, PlannersTakeTheWorldFromTheExactValidityChecker) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-1"));
  auto ss = homotopath::ompl::make_simple_setup(map.problem);
  auto ehppm = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation());
  ss->setPlanner(ehppm);
  ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << ehppm->last_result().detail;
  EXPECT_EQ(ehppm->world().obstacles.size(), map.problem.obstacles.size());
  EXPECT_EQ(ehppm->world().robot_radius, map.problem.robot_radius);
  EXPECT_TRUE(independent::independently_valid(
      map.problem, homotopath::ompl::to_polyline(ss->getSolutionPath())));
  EXPECT_TRUE(ss->getSolutionPath().check());

  ss->clear();
  auto bug = std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation());
  ss->setPlanner(bug);
  ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << bug->last_result().detail;
  EXPECT_EQ(bug->world().obstacles.size(), map.problem.obstacles.size());
  EXPECT_TRUE(ss->getSolutionPath().check());

  // A new checker brings its world to the next solve. With the old world's motion
  // validator left in place, the path through the walls that only the new world lacks
  // is rejected; with the new world's, it is the solution.
  Problem one = map.problem;
  one.obstacles.resize(1);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<homotopath::ompl::ExactValidityChecker>(si, one));
  ss->setPlanner(ehppm);
  ss->clear();
  EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT);
  EXPECT_EQ(ehppm->world().obstacles.size(), 1u);
  EXPECT_GE(ehppm->last_check().segment, 0);
  si->setMotionValidator(std::make_shared<homotopath::ompl::ExactMotionValidator>(si, one));
  ss->clear();
  ASSERT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << ehppm->last_result().detail;
  EXPECT_TRUE(ss->getSolutionPath().check());
  EXPECT_TRUE(ehppm->last_check().same_world);

  // A world without bounds gets the state space's.
  Problem unbounded;
  unbounded.obstacles = {Obstacle::circle({0.5, 0.5}, 0.2)};
  auto user = user_disc_setup();
  auto planner = std::make_shared<homotopath::ompl::EHPPM>(user->getSpaceInformation(), unbounded);
  user->setPlanner(planner);
  user->setup();
  ASSERT_TRUE(planner->world().bounds.has_value());
  EXPECT_EQ(planner->world().bounds->min.x, 0);
  EXPECT_EQ(planner->world().bounds->min.y, 0);
  EXPECT_EQ(planner->world().bounds->max.x, 1);
  EXPECT_EQ(planner->world().bounds->max.y, 1);
  EXPECT_EQ(planner->world().obstacles.size(), 1u);
}

// make_simple_setup() with the planner's own Problem: the validators are the planning
// world's exact checks, so the plan's check_path() is their verdict (same_world), and
// OMPL's own check agrees on every shipped map.
class EhppmOnShippedMap : public ::testing::TestWithParam<const char*> {};

TEST_P(EhppmOnShippedMap, SameWorldPathsPassPathGeometricCheck) {
  EhppmOnMap t(GetParam());
  ASSERT_EQ(t.planner->solve(ob::timedPlannerTerminationCondition(5.0)),
            ob::PlannerStatus::EXACT_SOLUTION)
      << t.planner->last_result().detail;
  EXPECT_TRUE(t.planner->last_check().same_world);
  EXPECT_TRUE(t.planner->last_check().valid);
  EXPECT_TRUE(t.ss->getSolutionPath().check());
  // The walk through the validators, which same_world skipped, agrees.
  EXPECT_TRUE(homotopath::ompl::check_with_space_information(t.ss->getSpaceInformation(),
                                                             t.ss->getSolutionPath())
                  .valid);
}

INSTANTIATE_TEST_SUITE_P(Maps, EhppmOnShippedMap,
                         ::testing::Values("paper-indoor-1", "paper-indoor-2", "indoor-room",
                                           "corridor", "paper-three-circles",
                                           "random-circles-200"));

// Anything short of both exact validators over the planning world's shapes and within
// the state space's bounds is walked state by state and segment by segment.
TEST(OmplAdapter, TheSpaceInformationIsWalkedUnlessItsValidatorsAreThePlanningWorld) {
  const io::MapFile map = io::read_map_file(map_path("paper-indoor-2"));
  const auto solve_with = [&](const std::shared_ptr<og::SimpleSetup>& ss, const Problem& world) {
    auto planner = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), world);
    ss->setPlanner(planner);
    const ob::PlannerStatus status = ss->solve(5.0);
    return std::make_pair(status, planner->last_check());
  };
  {  // the exact checker over the same world, OMPL's sampling motion validator
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    const Bounds b = homotopath::ompl::planning_bounds(map.problem);
    space->setBounds(b.min.x, b.max.x);  // a square map
    ASSERT_EQ(b.min.x, b.min.y);
    ASSERT_EQ(b.max.x, b.max.y);
    auto ss = std::make_shared<og::SimpleSetup>(space);
    ss->setStateValidityChecker(std::make_shared<homotopath::ompl::ExactValidityChecker>(
        ss->getSpaceInformation(), map.problem));
    ss->setStartAndGoalStates(
        [&] {
          ob::ScopedState<> s(space);
          s[0] = map.problem.start.x;
          s[1] = map.problem.start.y;
          return s;
        }(),
        [&] {
          ob::ScopedState<> s(space);
          s[0] = map.problem.goal.x;
          s[1] = map.problem.goal.y;
          return s;
        }());
    const auto [status, check] = solve_with(ss, map.problem);
    EXPECT_FALSE(check.same_world);
    EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, check.valid) << check.message;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      EXPECT_TRUE(ss->getSolutionPath().check());
    }
  }
  {  // the planner's world one obstacle smaller than the validators'
    Problem fewer = map.problem;
    fewer.obstacles.pop_back();
    const auto [status, check] =
        solve_with(homotopath::ompl::make_simple_setup(map.problem), fewer);
    EXPECT_FALSE(check.same_world);
    EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, check.valid) << check.message;
  }
  {  // the planner's bounds wider than the state space's
    Problem wider = map.problem;
    wider.bounds->max.x += 1;
    const auto [status, check] =
        solve_with(homotopath::ompl::make_simple_setup(map.problem), wider);
    EXPECT_FALSE(check.same_world);
    EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, check.valid) << check.message;
  }
  {  // the same world: no second walk, until the state space shrinks below the world
    auto ss = homotopath::ompl::make_simple_setup(map.problem);
    const auto [status, check] = solve_with(ss, map.problem);
    EXPECT_TRUE(check.same_world);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    auto* space = ss->getStateSpace()->as<ob::RealVectorStateSpace>();
    ob::RealVectorBounds smaller = space->getBounds();
    smaller.high[0] -= 0.01;
    space->setBounds(smaller);
    ss->clear();
    EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* planner = ss->getPlanner()->as<homotopath::ompl::EHPPM>();
    EXPECT_FALSE(planner->last_check().same_world);
    EXPECT_TRUE(planner->last_check().valid);
  }
}

// No path in the planning world proves nothing about a SpaceInformation with another
// world: INFEASIBLE (OMPL >= 1.6) only when the validators are the planning world's.
// With OMPL 1.5 both statuses are ABORT, and this test cannot tell them apart.
TEST(OmplAdapter, InfeasibleOnlyForTheSpaceInformationsOwnWorld) {
  const Problem enclosed = enclosed_goal();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker([](const ob::State*) { return true; });  // no obstacles
  ob::ScopedState<> start(space), goal(space);
  start[0] = enclosed.start.x;
  start[1] = enclosed.start.y;
  goal[0] = enclosed.goal.x;
  goal[1] = enclosed.goal.y;
  ss->setStartAndGoalStates(start, goal);
  auto ehppm = std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), enclosed);
  ss->setPlanner(ehppm);
  EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT);
  EXPECT_TRUE(ehppm->infeasible());
  auto bug = std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(), enclosed);
  ss->setPlanner(bug);
  ss->clear();
  EXPECT_EQ(ss->solve(5.0), ob::PlannerStatus::ABORT);
  EXPECT_EQ(bug->last_result().status, Bug2Status::trapped);
}

#else

TEST(OmplAdapter, NotBuilt) {
  GTEST_SKIP() << "built without OMPL (libompl-dev): the adapter's tests did not run";
}

#endif  // HOMOTOPATH_HAVE_OMPL

}  // namespace
}  // namespace homotopath
