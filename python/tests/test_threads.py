"""Several Python threads planning on one PreparedWorld at once, and the GIL released
while a plan runs."""

import threading
import time

import numpy as np

import homotopath
from conftest import MAPS

QUERIES = [((3, 3), (15.5, 3)), ((3, 5), (17, 13)), ((12, 18), (2, 2)), ((18, 18), (4, 13))]


def plan_in_threads(world, queries, threads=4, rounds=5):
    results = [[None] * (len(queries) * rounds) for _ in range(threads)]
    errors = []
    barrier = threading.Barrier(threads)

    def work(t):
        try:
            barrier.wait()
            for k in range(rounds * len(queries)):
                start, goal = queries[(k + t) % len(queries)]
                results[t][k] = ((k + t) % len(queries), world.plan(start, goal, time_limit=0))
        except Exception as error:  # pragma: no cover - reported below
            errors.append(error)

    workers = [threading.Thread(target=work, args=(t,)) for t in range(threads)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert not errors, errors
    return [item for per_thread in results for item in per_thread]


def test_threads_on_one_prepared_world_give_the_sequential_paths():
    world = homotopath.PreparedWorld(MAPS / "paper-indoor-1.json")
    alone = [world.plan(s, g, time_limit=0) for s, g in QUERIES]
    for index, result in plan_in_threads(world, QUERIES):
        assert result.reason == alone[index].reason
        assert np.array_equal(result.path, alone[index].path)


def test_threads_on_one_grid_world():
    radius = 0.25
    world = homotopath.PreparedWorld(homotopath.Map.load(str(MAPS / "grids" / "maze.yaml"), robot_radius=radius))
    queries = [((1.05, 1.05), (39.05, 39.05)), ((39.05, 1.05), (1.05, 39.05))]
    alone = [world.plan(s, g, time_limit=0) for s, g in queries]
    for index, result in plan_in_threads(world, queries, threads=3, rounds=1):
        assert np.array_equal(result.path, alone[index].path)


def test_plan_releases_the_gil():
    """While a plan of ~0.3 s runs in one thread, the main thread keeps running Python: with
    the GIL held through the plan it could not run between the plan's first 0.05 s and its
    end."""
    world = homotopath.PreparedWorld(MAPS / "random-circles-200.json", r0=1e-6,
                                     variable_radius=False, max_steps=10**7)
    times = {}

    def slow_plan():
        times["enter"] = time.perf_counter()
        result = world.plan((0, 0), (1, 1), time_limit=0.3)
        times["exit"] = time.perf_counter()
        times["reason"] = result.reason

    worker = threading.Thread(target=slow_plan)
    samples = []
    worker.start()
    while worker.is_alive():
        samples.append(time.perf_counter())
    worker.join()
    assert times["reason"] == "time_limit"
    inside = [t for t in samples if times["enter"] + 0.05 < t < times["exit"] - 0.01]
    assert len(inside) > 100, f"{len(inside)} main-thread samples during the plan"
