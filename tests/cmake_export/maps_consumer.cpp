// A generated map (homotopath::maps) solved by Bug2 (homotopath::baselines) through the
// installed libraries.
#include <cstdio>

#include "homotopath/bug2.hpp"
#include "homotopath/generators.hpp"

int main() {
  homotopath::RandomCirclesOptions options;
  options.count = 20;
  options.seed = 7;
  const homotopath::Problem map = homotopath::random_circles(options);
  const homotopath::Bug2Result r = homotopath::bug2(map);
  std::printf("%zu obstacles, Bug2: %s, %zu points, length %.6f\n", map.obstacles.size(),
              homotopath::to_string(r.status), r.path.size(), r.length);
  return map.obstacles.size() == 20 && r.success() ? 0 : 1;
}
