"""The overhead benchmark runs, and its C++ loops time the plans the module gives."""

import os
import pathlib
import subprocess
import sys

import numpy as np

import homotopath
from homotopath import _core
from conftest import MAPS

BENCH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench_overhead.py"


def test_cpp_loops_time_each_plan():
    m = homotopath.Map.load(str(MAPS / "paper-three-circles.json"))
    world = homotopath.PreparedWorld(m)
    for times in (_core._time_world_plans(world, m.start, m.goal, 5), _core._time_map_plans(m, m.start, m.goal, 5)):
        assert times.shape == (5,) and np.all(times > 0)
    # A plan of ~0.1 s is timed as such: the loop does run the plans.
    slow = homotopath.PreparedWorld(MAPS / "random-circles-200.json", r0=1e-6, variable_radius=False, max_steps=10**7)
    assert _core._time_world_plans(slow, (0, 0), (1, 1), 1, 0.1)[0] >= 0.1


def test_bench_script_runs():
    done = subprocess.run([sys.executable, str(BENCH), "--plans", "3", "--rounds", "1"],
                          capture_output=True, text=True, timeout=120, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert sum("PreparedWorld.plan" in line for line in lines) == 5
