"""The cost of planning through Python: the same plans timed in C++ (a loop inside the
module, no Python between the plans) and from Python (a loop calling the module), in one
process, interleaved in rounds so that both see the same machine load.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_overhead.py [--plans 200] [--rounds 15]

For each map it prints the median time per plan of
  PreparedWorld.plan(start, goal)         against C++ PreparedWorld::plan()
  homotopath.plan(Map, start, goal)       against C++ homotopath::plan(problem, parameters)
and the overhead (Python median - C++ median) in microseconds and as a ratio.
"""

import argparse
import pathlib
import statistics
import time

import homotopath
from homotopath import _core

MAPS = pathlib.Path(__file__).resolve().parents[2] / "maps"
# "open" is a square without obstacles: its plans take a few microseconds, so the
# overhead stands out of the machine's noise; the shipped maps show it against real plans.
OPEN = {"name": "open", "start": [0.1, 0.1], "goal": [0.9, 0.7], "bounds": {"min": [0, 0], "max": [1, 1]}}
CASES = ["open", "paper-three-circles.json", "corridor.json", "paper-indoor-1.json", "random-circles-200.json"]


def python_times(call, count):
    times = []
    clock = time.perf_counter
    for _ in range(count):
        t0 = clock()
        call()
        times.append(clock() - t0)
    return times


def measure(name, plans, rounds):
    world_map = homotopath.Map.from_dict(OPEN) if name == "open" else homotopath.Map.load(str(MAPS / name))
    world = homotopath.PreparedWorld(world_map)
    start, goal = world_map.start, world_map.goal
    cpp_world, py_world, cpp_plan, py_plan = [], [], [], []
    for _ in range(rounds):
        cpp_world += list(_core._time_world_plans(world, start, goal, plans))
        py_world += python_times(lambda: world.plan(start, goal), plans)
        cpp_plan += list(_core._time_map_plans(world_map, start, goal, plans))
        py_plan += python_times(lambda: homotopath.plan(world_map, start, goal), plans)
    return [("PreparedWorld.plan", statistics.median(cpp_world), statistics.median(py_world)),
            ("homotopath.plan(Map)", statistics.median(cpp_plan), statistics.median(py_plan))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plans", type=int, default=200, help="plans per loop and round")
    parser.add_argument("--rounds", type=int, default=15, help="rounds of the four loops")
    parser.add_argument("--maps", nargs="*", default=CASES)
    args = parser.parse_args()
    print(f"{args.rounds} rounds x {args.plans} plans per loop; medians per plan")
    print(f"{'map':26} {'call':22} {'C++ us':>9} {'Python us':>10} {'overhead us':>12} {'ratio':>7}")
    for name in args.maps:
        for call, cpp, py in measure(name, args.plans, args.rounds):
            print(f"{name:26} {call:22} {1e6 * cpp:9.2f} {1e6 * py:10.2f} {1e6 * (py - cpp):12.2f} {py / cpp:7.3f}")


if __name__ == "__main__":
    main()
