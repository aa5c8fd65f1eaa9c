"""Replan as a robot moves: one PreparedWorld (the map checked and modelled once), and a
robot that drives 1 m along its path, then plans again from where it stands; halfway
its goal changes. Several robots share the world from threads.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/replan_moving_robot.py [--png out.png]
"""

import argparse
import pathlib
import sys
import threading
import time

import numpy as np

import homotopath

MAPS = pathlib.Path(__file__).resolve().parents[2] / "maps"


def drive_along(path, distance):
    """The first `distance` of a polyline (all of it when it is shorter): the vertices the
    robot passes, ending where it stops."""
    steps = np.hypot(*np.diff(path, axis=0).T)
    done = np.concatenate([[0.0], np.cumsum(steps)])
    if distance >= done[-1]:
        return path[1:]
    i = int(np.searchsorted(done, distance, side="right")) - 1
    t = (distance - done[i]) / steps[i]
    return np.vstack([path[1 : i + 1], path[i] + t * (path[i + 1] - path[i])])


def drive(world, start, goals, step=1.0):
    """Drives from start through each goal in turn, replanning after every `step` metres."""
    position, trail, plans, times = start, [np.array([start])], 0, []
    for goal in goals:
        for _ in range(1000):
            if np.hypot(position[0] - goal[0], position[1] - goal[1]) < 1e-9:
                break
            t0 = time.perf_counter()
            result = world.plan(position, goal)
            times.append(time.perf_counter() - t0)
            plans += 1
            if not result.success:
                raise RuntimeError(f"replanning from {position} failed: {result.reason}: {result.detail}")
            driven = drive_along(result.path, step)
            position = tuple(driven[-1])
            trail.append(driven)
    return np.vstack(trail), plans, times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--png", help="draw the robot's trail into this PNG file")
    args = parser.parse_args()

    world = homotopath.PreparedWorld(MAPS / "paper-indoor-1.json")
    trail, plans, times = drive(world, (3.0, 3.0), [(15.5, 3.0), (17.0, 13.0)])
    print(f"one robot: {plans} plans, {len(trail)} points driven, median plan "
          f"{1e3 * np.median(times):.2f} ms; reached {tuple(np.round(trail[-1], 6))}")
    check = homotopath.check_path(world.map, trail)  # what it drove is collision free
    print(f"the trail keeps clear of every obstacle: {check.collision_free and check.inside_bounds}")

    # Three robots replanning on the same world from threads (plan() releases the GIL).
    starts = [(3.0, 5.0), (12.0, 18.0), (18.0, 18.0)]
    trails = [None] * len(starts)

    def robot(k):
        trails[k] = drive(world, starts[k], [(4.0, 13.0)])[0]

    threads = [threading.Thread(target=robot, args=(k,)) for k in range(len(starts))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    arrived = all(t is not None and np.allclose(t[-1], (4.0, 13.0)) for t in trails)
    print(f"three robots in threads reached (4, 13): {arrived}")

    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        ax = homotopath.plot(world.map, world.plan((3.0, 3.0), (15.5, 3.0)))
        ax.plot(trail[:, 0], trail[:, 1], color="black", linewidth=1.0, zorder=9, label="driven")
        ax.figure.savefig(args.png, dpi=110, bbox_inches="tight")
        print(f"wrote {args.png}")
    return 0 if np.allclose(trail[-1], (17.0, 13.0)) and arrived and check.collision_free and check.inside_bounds else 1


if __name__ == "__main__":
    sys.exit(main())
