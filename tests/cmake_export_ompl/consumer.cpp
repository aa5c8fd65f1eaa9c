// An OMPL user's program against the installed adapter: a SimpleSetup with the user's
// own StateValidityChecker (OMPL's default, sampling motion validator), solved with
// EHPPM and Bug2. The SpaceInformation is the world: whenever a planner says
// EXACT_SOLUTION, PathGeometric::check() must hold. Exits 0 only when it always did, and
// when the planners, given the world's obstacles, did find checked paths.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "homotopath/ompl/adapter.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// A world as its user knows it: a predicate on the unit square for the checker, and the
// same obstacles as homotopath shapes.
struct World {
  std::string name;
  std::function<bool(double, double)> free;
  std::vector<homotopath::Obstacle> obstacles;
};

class UserChecker : public ob::StateValidityChecker {
 public:
  UserChecker(const ob::SpaceInformationPtr& si, std::function<bool(double, double)> free)
      : ob::StateValidityChecker(si), free_(std::move(free)) {}
  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    return si_->satisfiesBounds(state) && free_(s->values[0], s->values[1]);
  }

 private:
  std::function<bool(double, double)> free_;
};

std::vector<World> worlds() {
  const auto outside_disc = [](double x, double y, double cx, double cy, double r) {
    return std::hypot(x - cx, y - cy) > r;
  };
  using homotopath::Obstacle;
  return {
      {"disc r=0.2 at (0.5, 0.5)",
       [=](double x, double y) { return outside_disc(x, y, 0.5, 0.5, 0.2); },
       {Obstacle::circle({0.5, 0.5}, 0.2)}},
      // A wall at x in [0.45, 0.55] with a gap for y in (0.4, 0.6).
      {"wall with a gap",
       [](double x, double y) { return std::fabs(x - 0.5) > 0.05 || (y > 0.4 && y < 0.6); },
       {Obstacle::rectangle({0.5, 0.2}, {0.1, 0.4}), Obstacle::rectangle({0.5, 0.8}, {0.1, 0.4})}},
      {"three discs",
       [=](double x, double y) {
         return outside_disc(x, y, 0.3, 0.3, 0.12) && outside_disc(x, y, 0.5, 0.55, 0.12) &&
                outside_disc(x, y, 0.72, 0.75, 0.12);
       },
       {Obstacle::circle({0.3, 0.3}, 0.12), Obstacle::circle({0.5, 0.55}, 0.12),
        Obstacle::circle({0.72, 0.75}, 0.12)}},
  };
}

std::shared_ptr<og::SimpleSetup> user_setup(const World& world, double sx, double sy, double gx,
                                            double gy) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker(std::make_shared<UserChecker>(ss->getSpaceInformation(), world.free));
  ob::ScopedState<> start(space), goal(space);
  start[0] = sx;
  start[1] = sy;
  goal[0] = gx;
  goal[1] = gy;
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

int failures = 0;

// Solves and checks the one rule; returns whether the answer was an exact solution.
bool solve_and_check(const std::string& what, og::SimpleSetup& ss) {
  const ob::PlannerStatus status = ss.solve(2.0);
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (exact && !ss.getSolutionPath().check()) {
    std::printf("FAIL %s: EXACT_SOLUTION for a path the SpaceInformation rejects\n", what.c_str());
    ++failures;
  }
  if (!exact && ss.haveExactSolutionPath()) {
    std::printf("FAIL %s: status %s with an exact solution path stored\n", what.c_str(),
                status.asString().c_str());
    ++failures;
  }
  return exact;
}

}  // namespace

int main() {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  // Start and goal pairs on either side of the obstacles; the last two cross the wall
  // away from its gap.
  const double queries[][4] = {{0.1, 0.1, 0.9, 0.9},  {0.1, 0.5, 0.9, 0.5}, {0.05, 0.9, 0.95, 0.1},
                               {0.2, 0.1, 0.8, 0.95}, {0.9, 0.3, 0.1, 0.6}, {0.1, 0.2, 0.9, 0.2},
                               {0.1, 0.85, 0.9, 0.75}};
  homotopath::Problem bounds_only;
  bounds_only.bounds = homotopath::Bounds{{0, 0}, {1, 1}};
  for (const World& world : worlds()) {
    int exact_blind = 0, exact_given = 0, queries_run = 0;
    for (const auto& q : queries) {
      if (!world.free(q[0], q[1]) || !world.free(q[2], q[3])) continue;
      ++queries_run;
      homotopath::Problem given = bounds_only;
      given.obstacles = world.obstacles;
      for (const bool with_obstacles : {false, true}) {
        const homotopath::Problem& problem = with_obstacles ? given : bounds_only;
        const std::string label =
            world.name + (with_obstacles ? ", obstacles given" : ", bounds only");
        auto ss = user_setup(world, q[0], q[1], q[2], q[3]);
        ss->setPlanner(
            std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation(), problem));
        const bool exact = solve_and_check("EHPPM, " + label, *ss);
        (with_obstacles ? exact_given : exact_blind) += exact;
        ss->clear();
        ss->setPlanner(
            std::make_shared<homotopath::ompl::Bug2Planner>(ss->getSpaceInformation(), problem));
        solve_and_check("Bug2, " + label, *ss);
      }
    }
    std::printf("%s: %d queries; EHPPM exact with the bounds only %d, with the obstacles %d\n",
                world.name.c_str(), queries_run, exact_blind, exact_given);
    // Given the obstacles, EHPPM must solve these open worlds: the rule above is not
    // met by failing every query.
    if (exact_given != queries_run) {
      std::printf("FAIL %s: EHPPM solved %d of %d queries with the obstacles given\n",
                  world.name.c_str(), exact_given, queries_run);
      ++failures;
    }
  }
  // The adapter's own SimpleSetup: the world is taken from its checker.
  homotopath::Problem p = bounds_only;
  p.start = {0.1, 0.1};
  p.goal = {0.9, 0.9};
  p.obstacles = worlds().front().obstacles;
  auto ss = homotopath::ompl::make_simple_setup(p);
  ss->setPlanner(std::make_shared<homotopath::ompl::EHPPM>(ss->getSpaceInformation()));
  if (!solve_and_check("EHPPM, make_simple_setup", *ss)) {
    std::printf("FAIL EHPPM, make_simple_setup: no exact solution\n");
    ++failures;
  }
  std::printf("%s\n", failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? 0 : 1;
}
