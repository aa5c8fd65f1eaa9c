// Tracks the worked example with the installed core alone (homotopath::core: field,
// homotopy, tracker, as the firmware uses them) and prints the last accepted point.
#include <cstdio>

#include "homotopath/homotopy_system.hpp"
#include "homotopath/obstacle_store.hpp"
#include "homotopath/sphere_tracker.hpp"

int main() {
  homotopath::StaticObstacleStore<double, 3, 0> store;
  homotopath::ObstacleField<double> field = store.field();
  field.add_circle(0.2, 0.2, 0.1, 1e-3);
  field.add_circle(0.5, 0.5, 0.1, -1e-3);
  field.add_circle(0.8, 0.8, 0.1, 1e-3);
  homotopath::HomotopySystem<double> system(field, {0, 0}, {1, 1}, 4, 1);
  homotopath::SphereTracker<double> tracker(system, homotopath::TrackerOptions<double>{});
  homotopath::TrackStatus status;
  int accepted = 0;
  while ((status = tracker.step()) == homotopath::TrackStatus::tracking) ++accepted;
  const auto& p = tracker.state().point;
  std::printf("%d steps, last point (%.6f, %.6f, lambda %.6f)\n", accepted, p.x, p.y, p.lambda);
  return status == homotopath::TrackStatus::success ? 0 : 1;
}
