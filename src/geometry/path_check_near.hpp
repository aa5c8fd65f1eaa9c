// Internal: path_check.hpp's tests on a large map, among the obstacles near the path.
// A uniform grid of the obstacles' holding boxes finds them; the answers are those of
// check_path() and path_is_clear() on the whole map.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "geometry/box_grid.hpp"
#include "homotopath/path_check.hpp"
#include "scratch/scratch_memory.hpp"

namespace homotopath::detail {

// A check that stops when `asked` (when set) says so, read every 64 obstacles: then
// `stopped` is set and the PathCheck returned is the default one (not ok).
struct CheckStop {
  const std::function<bool()>* asked = nullptr;
  mutable bool stopped = false;
};

// check_path() that stops when asked.
PathCheck check_path(const Problem& problem, const std::vector<Vec2d>& path,
                     double endpoint_tolerance, const CheckStop& stop);

class NearPathChecks {
 public:
  // Maps with at most this many obstacles are checked whole: the grid would cost more.
  static constexpr std::size_t kWholeMapObstacles = 256;

  explicit NearPathChecks(const Problem& problem);

  // path_is_clear(problem, path).
  bool path_is_clear(const ScratchVector<Vec2d>& path);
  bool path_is_clear(const std::vector<Vec2d>& path);
  // check_path(problem, path): found among the obstacles within a margin of the path,
  // which is the whole answer when the path's clearance is below that margin and no
  // segment cuts an obstacle (else the whole map is checked).
  PathCheck check_path(const std::vector<Vec2d>& path, const CheckStop& stop = {});

 private:
  template <class Path>
  void select_near(const Path& path, double pad);
  template <class Path>
  bool clear_of_near(const Path& path);

  const Problem& problem_;
  bool whole_map_ = true;
  BoxGrid grid_;
  ScratchVector<AxisBox> holding_;         // each obstacle's holding box
  Problem near_;                           // the problem with only the selected obstacles
  ScratchVector<std::uint32_t> selected_;  // their indices, ascending
  ScratchVector<char> marked_;
};

// NearPathChecks(problem).check_path(path, stop), for one path.
PathCheck check_path_near(const Problem& problem, const std::vector<Vec2d>& path,
                          const CheckStop& stop = {});

}  // namespace homotopath::detail
