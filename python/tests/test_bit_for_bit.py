"""The module's paths equal the C++ library's bit for bit: each shipped map and each grid
query planned by the module and by the homotopath CLI (its result file).

The result file writes doubles with nlohmann-json's shortest round-trip text (Grisu2) and
Python's float() reads decimal text correctly rounded, so json.loads() gives back the very
doubles the CLI computed; test_result_json_round_trips checks that on the module's own
result files, which the same writer writes."""

import json

import numpy as np
import pytest

import homotopath
from conftest import GRID_QUERIES, JSON_MAPS, MAPS, run_cli


def hex_path(path):
    return [(float(x).hex(), float(y).hex()) for x, y in path]


def assert_same_plan(result, cli_result):
    cli_path = np.array(cli_result["path"], dtype=np.float64).reshape(-1, 2)
    assert result.path.shape == cli_path.shape
    # Bit for bit: the hex text of every coordinate, so a failure shows the last bits.
    assert hex_path(result.path) == hex_path(cli_path)
    assert np.array_equal(result.lambdas, np.array(cli_result["lambda"], dtype=np.float64))
    assert result.reason == cli_result["reason"]
    assert result.length.hex() == float(cli_result["length"]).hex()
    for key in ("steps", "newton_iterations", "reversals", "rotations", "legs"):
        assert result.stats[key] == cli_result["stats"][key], key
    assert [a["what"] for a in result.attempts] == [a["what"] for a in cli_result["attempts"]]


@pytest.mark.parametrize("map_file", JSON_MAPS, ids=lambda p: p.name)
def test_shipped_map_equals_cli(cli, tmp_path, map_file):
    out = tmp_path / "result.json"
    code, _, err = run_cli(cli, "plan", map_file, "-o", out, "--time-limit", "0")
    assert code == 0, err
    cli_result = json.loads(out.read_text())
    result = homotopath.plan(str(map_file), time_limit=0)
    assert result.success
    assert_same_plan(result, cli_result)
    # The same map through a dict, a Map and a PreparedWorld.
    as_dict = json.loads(map_file.read_text())
    assert_same_plan(homotopath.plan(as_dict, time_limit=0), cli_result)
    loaded = homotopath.Map.load(str(map_file))
    assert_same_plan(homotopath.plan(loaded, time_limit=0), cli_result)
    world = homotopath.PreparedWorld(loaded)
    assert_same_plan(world.plan(loaded.start, loaded.goal, time_limit=0), cli_result)


@pytest.mark.parametrize("map_file", JSON_MAPS, ids=lambda p: p.name)
def test_shipped_map_in_auto_mode_equals_cli(cli, tmp_path, map_file):
    out = tmp_path / "result.json"
    code, _, err = run_cli(cli, "plan", map_file, "-o", out, "--time-limit", "0", "--set", "mode=auto")
    cli_result = json.loads(out.read_text())
    result = homotopath.plan(str(map_file), mode="auto", time_limit=0)
    assert result.success == (code == 0), err
    assert_same_plan(result, cli_result)


GRID_CASES = [(name, i, q) for name, queries in GRID_QUERIES["maps"].items() for i, q in enumerate(queries)]


@pytest.mark.parametrize("name,index,query", GRID_CASES, ids=[f"{n}-{i}" for n, i, _ in GRID_CASES])
def test_grid_query_equals_cli(cli, tmp_path, name, index, query):
    grid = MAPS / "grids" / name
    radius = GRID_QUERIES["robot_radius"]
    out = tmp_path / "result.json"
    code, _, err = run_cli(cli, "plan", grid, "--start", *query["start"], "--goal", *query["goal"],
                           "--robot-radius", radius, "-o", out, "--time-limit", "0")
    cli_result = json.loads(out.read_text())
    result = homotopath.plan(str(grid), query["start"], query["goal"], robot_radius=radius, time_limit=0)
    assert result.success == (code == 0), err
    assert_same_plan(result, cli_result)
    assert result.grid_check["ok"] == cli_result["grid"]["check"]["ok"]
    world = homotopath.PreparedWorld(homotopath.Map.load(str(grid), robot_radius=radius))
    assert_same_plan(world.plan(query["start"], query["goal"], time_limit=0), cli_result)


def test_map_without_query_equals_cli(cli, tmp_path):
    """A map with no start or goal (read here past the CLI's reader, which needs them)
    plans as the CLI plans it with --start and --goal."""
    document = json.loads((MAPS / "paper-indoor-1.json").read_text())
    start, goal = document.pop("start"), document.pop("goal")
    map_file = tmp_path / "no-query.json"
    map_file.write_text(json.dumps(document))
    out = tmp_path / "result.json"
    code, _, err = run_cli(cli, "plan", map_file, "--start", *start, "--goal", *goal, "-o", out)
    assert code == 0, err
    cli_result = json.loads(out.read_text())
    loaded = homotopath.Map.from_dict(document)
    assert loaded.start is None and loaded.goal is None
    assert_same_plan(homotopath.plan(loaded, start, goal), cli_result)
    assert_same_plan(homotopath.PreparedWorld(loaded).plan(start, goal), cli_result)
    assert_same_plan(homotopath.plan(str(map_file), start, goal), cli_result)


@pytest.mark.parametrize("map_file", JSON_MAPS, ids=lambda p: p.name)
def test_result_json_round_trips(map_file):
    """The result file's writer (the CLI's) prints each double so that it reads back exactly."""
    result = homotopath.plan(str(map_file), time_limit=0)
    written = json.loads(result.to_json())
    assert hex_path(np.array(written["path"])) == hex_path(result.path)
    assert np.array_equal(np.array(written["lambda"]), result.lambdas)
    assert float(written["length"]).hex() == result.length.hex()
