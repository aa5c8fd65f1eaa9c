"""Bad input raises InvalidInput (a ValueError) whose message names the field, and, for a
map file, says what the CLI says about the same file."""

import json

import numpy as np
import pytest

import homotopath
from conftest import MAPS, run_cli

INDOOR = MAPS / "paper-indoor-1.json"
GOOD = {"start": [0.1, 0.1], "goal": [0.9, 0.9], "robot_radius": 0.0,
        "bounds": {"min": [0, 0], "max": [1, 1]},
        "obstacles": [{"type": "circle", "center": [0.5, 0.5], "radius": 0.1}]}


def raises_field(field, call, *args, **kwargs):
    with pytest.raises(homotopath.InvalidInput) as caught:
        call(*args, **kwargs)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.field == field, str(error)
    assert field in str(error)
    return error


def with_(change):
    document = json.loads(json.dumps(GOOD))
    change(document)
    return document


@pytest.mark.parametrize("field,change", [
    ("obstacles[0].radius", lambda d: d["obstacles"][0].update(radius=-1)),
    ("obstacles[0].type", lambda d: d["obstacles"][0].update(type="triangle")),
    ("obstacles[0].size", lambda d: d["obstacles"].__setitem__(0, {"type": "rectangle", "center": [0.5, 0.5]})),
    ("obstacles[0].center", lambda d: d["obstacles"][0].update(center=[1])),
    ("bounds", lambda d: d.update(bounds={"min": [1, 1], "max": [0, 0]})),
    ("robot_radius", lambda d: d.update(robot_radius=-0.5)),
    ("start", lambda d: d.update(start=[0.5, 0.5])),
    ("goal", lambda d: d.update(goal=[0.1, 0.1])),
    ("planner.r0", lambda d: d.update(planner={"r0": 0})),
    ("planner.mode", lambda d: d.update(planner={"mode": "fast"})),
    ("colour", lambda d: d.update(colour="red")),
])
def test_dict_errors_name_the_field_as_the_cli(cli, tmp_path, field, change):
    document = with_(change)
    error = raises_field(field, homotopath.plan, document)
    assert str(error).startswith("<dict>: ")
    # The same map as a file: the message is the CLI's, word for word.
    map_file = tmp_path / "bad.json"
    map_file.write_text(json.dumps(document))
    code, _, err = run_cli(cli, "plan", map_file)
    assert code == 2
    with pytest.raises(homotopath.InvalidInput) as caught:
        homotopath.plan(str(map_file))
    assert err.strip() == f"homotopath: error: {caught.value}"
    assert caught.value.source == str(map_file)


def test_syntax_error_names_line_and_column(cli, tmp_path):
    map_file = tmp_path / "broken.json"
    map_file.write_text('{"start": [0, 0],\n "goal": [1, 1,\n}')
    code, _, err = run_cli(cli, "plan", map_file)
    with pytest.raises(homotopath.InvalidInput) as caught:
        homotopath.Map.load(str(map_file))
    assert code == 2 and err.strip() == f"homotopath: error: {caught.value}"
    assert str(caught.value).startswith(f"{map_file}:3:")


def test_missing_file():
    error = raises_field("", homotopath.plan, str(MAPS / "no-such-map.json"))
    assert "no-such-map.json" in str(error)


def test_non_finite_number_in_a_dict():
    raises_field("obstacles[0].center[1]", homotopath.plan,
                 with_(lambda d: d["obstacles"][0].update(center=[0.5, float("nan")])))


def test_unknown_planner_keyword_is_named():
    error = raises_field("planner.foo", homotopath.plan, INDOOR, foo=1)
    assert "unknown planner key 'foo'" in str(error)
    raises_field("planner.r00", homotopath.PreparedWorld, INDOOR, r00=0.1)


@pytest.mark.parametrize("field,kwargs", [
    ("planner.r0", {"r0": -1.0}),
    ("planner.r0", {"r0": "abc"}),
    ("planner.r0", {"r0": [1]}),
    ("planner.max_steps", {"max_steps": 0}),
    ("planner.variable_radius", {"variable_radius": 2.5}),
    ("planner.mode", {"mode": "fast"}),
    ("planner.m2", {"m1": 2.0, "m2": 2.0}),
])
def test_bad_planner_values_are_named(field, kwargs):
    raises_field(field, homotopath.plan, INDOOR, **kwargs)


@pytest.mark.parametrize("field,kwargs", [
    ("start", {"start": (10, 6.6)}),     # inside obstacle 4
    ("goal", {"goal": (3, 3)}),          # equals the start
    ("start", {"start": (1, 2, 3)}),
    ("start", {"start": "a"}),
    ("goal", {"goal": (float("inf"), 1)}),
    ("start", {"start": (-5, 3)}),       # outside the bounds
    ("time_limit", {"time_limit": -1}),
    ("robot_radius", {"robot_radius": -1}),
])
def test_bad_query_is_named(field, kwargs):
    raises_field(field, homotopath.plan, INDOOR, **kwargs)


def test_prepared_world_query_errors():
    world = homotopath.PreparedWorld(INDOOR)
    raises_field("start", world.plan, (10, 6.6), (15.5, 3))
    raises_field("goal", world.plan, (3, 3), (3, 3))
    raises_field("goal", world.plan, (3, 3), None)


def test_map_without_a_query_needs_one():
    document = dict(GOOD)
    del document["start"], document["goal"]
    loaded = homotopath.Map.from_dict(document)
    raises_field("start", homotopath.plan, loaded)
    raises_field("goal", homotopath.plan, loaded, (0.1, 0.1))
    assert homotopath.plan(loaded, (0.1, 0.1), (0.9, 0.9)).success
    # The map itself is still checked in full.
    document["obstacles"][0]["radius"] = 0
    raises_field("obstacles[0].radius", homotopath.Map.from_dict, document)


@pytest.mark.parametrize("field,args,kwargs", [
    ("grid", (np.zeros((2, 2, 2), np.int8), 0.1), {}),
    ("grid", (np.zeros((4, 4), np.float64), 0.1), {}),
    ("grid", (np.zeros((0, 4), np.int8), 0.1), {}),
    ("grid[2, 3]", (np.where(np.arange(16).reshape(4, 4) == 11, 120, 0), 0.1), {}),
    ("grid[0, 1]", (np.array([[0, 254], [0, 0]], np.uint8), 0.1), {}),
    ("resolution", (np.zeros((4, 4), np.int8), -0.1), {}),
    ("resolution", (np.zeros((4, 4), np.int8), float("nan")), {}),
    ("origin[0]", (np.zeros((4, 4), np.int8), 0.1, (float("inf"), 0)), {}),
    ("origin", (np.zeros((4, 4), np.int8), 0.1, (1, 2, 3, 4)), {}),
    ("yaw", (np.zeros((4, 4), np.int8), 0.1, (0, 0), float("nan")), {}),
    ("row0", (np.zeros((4, 4), np.int8), 0.1), {"row0": "left"}),
    ("occupied_threshold", (np.zeros((4, 4), np.int8), 0.1), {"occupied_threshold": 0}),
    ("robot_radius", (np.zeros((4, 4), np.int8), 0.1), {"robot_radius": -1}),
    ("min_obstacle_cells", (np.zeros((4, 4), np.int8), 0.1), {"min_obstacle_cells": -1}),
])
def test_occupancy_errors_are_named(field, args, kwargs):
    raises_field(field, homotopath.Map.from_occupancy, *args, **kwargs)


def test_grid_query_errors_name_the_field(cli):
    grid = MAPS / "grids" / "maze.yaml"
    error = raises_field("start", homotopath.plan, grid, (0.0, 0.0), (39.05, 39.05), robot_radius=0.25)
    code, _, err = run_cli(cli, "plan", grid, "--start", 0, 0, "--goal", 39.05, 39.05, "--robot-radius", 0.25)
    # The CLI names its option where Python names the argument.
    assert code == 2 and err.strip() == f"homotopath: error: {error}".replace(": start: ", ": --start: ")
    raises_field("start", homotopath.plan, grid, None, (39.05, 39.05))
    raises_field("unknown_is_free", homotopath.Map.load, str(INDOOR), unknown_is_free=True)


def test_check_path_errors():
    raises_field("path", homotopath.check_path, INDOOR, np.zeros((3, 3)))
    raises_field("path", homotopath.check_path, INDOOR, "path")
    raises_field("path", homotopath.check_path, INDOOR, np.zeros((0, 2)))
