"""Plan on an occupancy grid made in numpy: a 12 m x 8 m room at 5 cm with two shelves
and a wall with a door, as nav_msgs/OccupancyGrid values (row 0 at the origin).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_numpy_grid.py [--png out.png]
"""

import argparse
import sys

import numpy as np

import homotopath

RESOLUTION = 0.05  # metres per cell


def room():
    grid = np.zeros((160, 240), dtype=np.int8)  # (height, width): 8 m x 12 m, all free
    cells = lambda metres: int(round(metres / RESOLUTION))  # noqa: E731
    grid[:, cells(6.0):cells(6.2)] = 100      # a wall across the room at x = 6 m ...
    grid[cells(5.0):cells(6.0), cells(6.0):cells(6.2)] = 0  # ... with a 1 m door at y = 5..6 m
    grid[cells(1.0):cells(4.0), cells(2.0):cells(2.6)] = 100  # shelves
    grid[cells(4.5):cells(7.5), cells(9.0):cells(9.6)] = 100
    grid[cells(7.6):, cells(0.0):cells(3.0)] = -1  # an unknown corner (blocked by default)
    return grid


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--png", help="draw the plan into this PNG file")
    args = parser.parse_args()

    grid = room()
    world_map = homotopath.Map.from_occupancy(grid, RESOLUTION, origin=(0.0, 0.0), robot_radius=0.3,
                                              name="numpy room")
    print(f"{world_map}: {int(world_map.blocked.sum())} blocked cells")
    result = homotopath.plan(world_map, start=(1.0, 1.0), goal=(11.0, 1.0))
    print(f"{result.reason}, length {result.length:.2f} m, {result.stats['time_ms']:.2f} ms, "
          f"exact check against the cells: {result.grid_check}")
    # The door is the only way through: the path goes through y = 5..6 m at x = 6 m.
    at_wall = result.path[np.argmin(np.abs(result.path[:, 0] - 6.1))]
    print(f"crosses the wall at y = {at_wall[1]:.2f} m")
    check = homotopath.check_path(world_map, result.path)

    # An image's row 0 is its top: the same room as a picture (np.flipud) reads the same.
    as_image = homotopath.Map.from_occupancy(np.flipud(grid), RESOLUTION, row0="top", robot_radius=0.3)
    same = np.array_equal(homotopath.plan(as_image, (1.0, 1.0), (11.0, 1.0)).path, result.path)
    print(f"the flipped image plans the same path: {same}")

    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        ax = homotopath.plot(world_map, result)
        ax.figure.savefig(args.png, dpi=110, bbox_inches="tight")
        print(f"wrote {args.png}")
    ok = result.success and check.ok and 5.0 < at_wall[1] < 6.0 and same
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
