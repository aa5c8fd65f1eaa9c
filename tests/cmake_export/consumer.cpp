// Plans the worked example through the installed library and prints the result file.
#include <iostream>

#include "homotopath/io/map_file.hpp"
#include "homotopath/planner.hpp"

int main() {
  homotopath::Problem p;
  p.start = {0, 0};
  p.goal = {1, 1};
  p.obstacles = {homotopath::Obstacle::circle({0.2, 0.2}, 0.1, 1e-3),
                 homotopath::Obstacle::circle({0.5, 0.5}, 0.1, -1e-3),
                 homotopath::Obstacle::circle({0.8, 0.8}, 0.1, 1e-3)};
  homotopath::PlannerParameters k;
  k.m1 = 4;
  k.m2 = 1;
  const homotopath::PlanResult r = homotopath::plan(p, k);
  std::cout << homotopath::io::result_to_json(r) << "\n";
  return r.success() ? 0 : 1;
}
