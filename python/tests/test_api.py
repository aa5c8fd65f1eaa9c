"""The API: plan() on paths, dicts and Maps, Results and their numpy arrays, Map's
properties, occupancy grids from numpy, PreparedWorld and check_path()."""

import json
import math
import pathlib

import numpy as np
import pytest

import homotopath
from conftest import MAPS

INDOOR = MAPS / "paper-indoor-1.json"
CORRIDOR = MAPS / "corridor.json"


def test_plan_result_fields():
    result = homotopath.plan(str(INDOOR))
    assert result.success and bool(result)
    assert result.reason == "goal_reached"
    assert isinstance(result.detail, str) and result.detail
    path = result.path
    assert path.dtype == np.float64 and path.ndim == 2 and path.shape[1] == 2 and len(path) > 2
    assert tuple(path[0]) == (3.0, 3.0) and tuple(path[-1]) == (15.5, 3.0)
    assert result.length == pytest.approx(np.sum(np.hypot(*np.diff(path, axis=0).T)), rel=1e-12)
    assert result.min_clearance > 0
    assert result.lambdas.shape == (len(path),)
    stats = result.stats
    assert set(stats) == {"steps", "newton_iterations", "reversals", "rotations", "time_ms", "legs", "phases"}
    assert stats["steps"] > 0 and stats["legs"] >= 1 and "legs" in stats["phases"]
    assert result.attempts and set(result.attempts[0]) == {"what", "reason", "steps", "time_ms"}
    assert result.parameters["mode"] == "auto"
    assert result.model and result.model[0]["type"] in ("circle", "super_ellipse")
    assert result.start == (3.0, 3.0) and result.goal == (15.5, 3.0)
    assert json.loads(result.to_json())["status"] == "success"


def test_path_is_a_view_of_the_result():
    """No copy: the array's memory is the result's vector, and the result owns it."""
    result = homotopath.plan(str(INDOOR))
    a, b = result.path, result.path
    assert a.base is result
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert not a.flags.writeable and a.flags.c_contiguous
    del result
    assert np.isfinite(a).all()  # the array keeps the result alive


def test_plan_takes_path_dict_and_map_alike():
    by_path = homotopath.plan(INDOOR)  # a pathlib.Path
    by_dict = homotopath.plan(json.loads(INDOOR.read_text()))
    by_map = homotopath.plan(homotopath.Map.load(str(INDOOR)))
    assert np.array_equal(by_path.path, by_dict.path) and np.array_equal(by_path.path, by_map.path)
    with pytest.raises(TypeError, match="map: expected"):
        homotopath.plan(42)


def test_mode_none_keeps_the_maps_settings():
    assert homotopath.plan(CORRIDOR).parameters["mode"] == "paper"  # the map's planner block
    assert homotopath.plan(CORRIDOR, mode="auto").parameters["mode"] == "auto"


def test_planner_keys_as_keywords():
    result = homotopath.plan(CORRIDOR, r0=0.015, variable_radius=False, max_steps=100000)
    assert result.parameters["r0"] == 0.015 and result.parameters["variable_radius"] is False
    assert {k["name"] for k in homotopath.planner_keys()} == set(homotopath.Map.load(str(INDOOR)).parameters)


def test_start_goal_and_radius_replace_the_maps():
    result = homotopath.plan(INDOOR, start=(3, 5), goal=np.array([15.5, 3.0]), robot_radius=0.2)
    assert result.success and tuple(result.path[0]) == (3.0, 5.0)
    assert homotopath.Map.load(str(INDOOR), robot_radius=0.2).robot_radius == 0.2


def test_time_limit():
    result = homotopath.plan(MAPS / "random-circles-200.json", r0=1e-5, variable_radius=False,
                             max_steps=10**7, time_limit=0.05)
    assert result.reason == "time_limit" and not result.success
    assert homotopath.plan(INDOOR, time_limit=None).success


def test_map_properties_and_round_trip():
    m = homotopath.Map.load(str(INDOOR))
    assert m.name == "paper-indoor-1" and not m.is_grid and m.source == str(INDOOR)
    assert m.start == (3.0, 3.0) and m.goal == (15.5, 3.0) and m.robot_radius == 0.25
    assert m.bounds == ((0.0, 0.0), (20.0, 20.0))
    assert len(m.obstacles) == 22 and m.obstacles[0]["type"] == "rectangle"
    again = homotopath.Map.from_dict(m.to_dict())
    assert np.array_equal(homotopath.plan(again).path, homotopath.plan(m).path)
    with pytest.raises(AttributeError, match="occupancy grid"):
        m.grid


def wall_grid():
    """A 6 m x 4 m room at 0.1 m: a wall across the middle with a gap at the top."""
    grid = np.zeros((40, 60), dtype=np.int8)
    grid[0:30, 29:31] = 100  # rows 0..29 from the bottom: the gap is at the top
    return grid


def test_from_occupancy_plans_around_the_wall():
    m = homotopath.Map.from_occupancy(wall_grid(), 0.1, (0.0, 0.0), robot_radius=0.15)
    assert m.is_grid and m.grid.shape == (40, 60) and m.resolution == 0.1 and m.origin == (0.0, 0.0)
    assert m.blocked.dtype == np.bool_ and m.blocked.sum() == 60
    result = homotopath.plan(m, (1.0, 1.0), (5.0, 1.0))
    assert result.success and result.grid_check["ok"]
    assert result.path[:, 1].max() > 3.0  # through the gap at the top
    assert homotopath.check_path(m, result.path)
    straight = homotopath.check_path(m, [(1.0, 1.0), (5.0, 1.0)])
    assert not straight and straight.failing_segment == 0 and straight.closest_cell is not None


def test_from_occupancy_row_order():
    grid = wall_grid()
    bottom = homotopath.Map.from_occupancy(grid, 0.1)
    top = homotopath.Map.from_occupancy(np.flipud(grid), 0.1, row0="top")
    assert np.array_equal(bottom.blocked, top.blocked)
    assert np.array_equal(bottom.grid, grid)
    # An image's row 0 is its top: read as the bottom, the gap moves to the bottom.
    flipped = homotopath.Map.from_occupancy(grid, 0.1, row0="top", robot_radius=0.15)
    assert flipped.blocked[39, 29] and not flipped.blocked[0, 29]
    assert homotopath.plan(flipped, (1.0, 3.5), (5.0, 3.5)).path[:, 1].min() < 1.0


def test_from_occupancy_dtypes_agree():
    grid = wall_grid()
    grid[35, 5] = -1  # unknown
    as_int8 = homotopath.Map.from_occupancy(grid, 0.1)
    as_uint8 = homotopath.Map.from_occupancy(grid.view(np.uint8), 0.1)  # -1 reads 255
    as_int64 = homotopath.Map.from_occupancy(grid.astype(np.int64), 0.1)
    as_bool = homotopath.Map.from_occupancy((grid == 100) | (grid == -1), 0.1)
    for other in (as_uint8, as_int64, as_bool):
        assert np.array_equal(as_int8.blocked, other.blocked)
    assert as_int8.blocked[35, 5]  # unknown is blocked ...
    assert not homotopath.Map.from_occupancy(grid, 0.1, unknown_is_free=True).blocked[35, 5]  # ... unless free
    assert not homotopath.Map.from_occupancy(grid * 0 + 50, 0.1).blocked.any()  # below 65
    assert homotopath.Map.from_occupancy(grid * 0 + 50, 0.1, occupied_threshold=50).blocked.all()


def test_rotated_grid_origin():
    m = homotopath.Map.from_occupancy(wall_grid(), 0.1, (10.0, 5.0), math.pi / 2, robot_radius=0.15)
    # Cell (x, y) lies at origin + R(90 deg) (x, y) * resolution: the room runs up from x = 10.
    result = homotopath.plan(m, (9.0, 6.0), (9.0, 10.0))
    assert result.success and homotopath.check_path(m, result.path)


def test_map_server_origin_with_yaw():
    # map_server writes origin: [x, y, yaw]; taken as it is, it plans as the yaw argument does.
    with_yaw = homotopath.Map.from_occupancy(wall_grid(), 0.1, (10.0, 5.0), math.pi / 2, robot_radius=0.15)
    triple = homotopath.Map.from_occupancy(wall_grid(), 0.1, (10.0, 5.0, math.pi / 2), robot_radius=0.15)
    a = homotopath.plan(with_yaw, (9.0, 6.0), (9.0, 10.0))
    b = homotopath.plan(triple, (9.0, 6.0), (9.0, 10.0))
    assert a.success and np.array_equal(a.path, b.path)
    with pytest.raises(homotopath.InvalidInput, match="yaw: given twice"):
        homotopath.Map.from_occupancy(wall_grid(), 0.1, (10.0, 5.0, 1.0), 1.0)
    with pytest.raises(homotopath.InvalidInput, match=r"origin\[2\]: expected a number"):
        homotopath.Map.from_occupancy(wall_grid(), 0.1, (10.0, 5.0, "north"))


def test_grid_file_and_options():
    m = homotopath.Map.load(str(MAPS / "grids" / "maze.yaml"), robot_radius=0.25)
    assert m.is_grid and m.grid.shape == (401, 401) and m.rectangles.shape[1] == 4
    speckle_free = homotopath.Map.load(str(MAPS / "grids" / "office.yaml"), min_obstacle_cells=50)
    assert speckle_free.removed_cells >= 0


def test_prepared_world_equals_plan():
    world = homotopath.PreparedWorld(INDOOR)
    for start, goal in [((3, 3), (15.5, 3)), ((3, 5), (17, 13)), ((12, 18), (2, 2))]:
        a = world.plan(start, goal)
        b = homotopath.plan(INDOOR, start, goal)
        assert a.success == b.success and np.array_equal(a.path, b.path)
    assert world.parameters["mode"] == "auto" and world.model and world.robot_radius == 0.25
    paper = homotopath.PreparedWorld(CORRIDOR, mode="auto", clearance=0.02)
    assert paper.parameters["clearance"] == 0.02


def test_check_path():
    result = homotopath.plan(INDOOR)
    check = homotopath.check_path(INDOOR, result.path)
    assert check.ok and check.min_clearance == result.min_clearance
    cut = homotopath.check_path(INDOOR, [(3, 3), (15.5, 3)])
    assert not cut.ok and not cut.collision_free and cut.closest_obstacle >= 0 and cut.message
    assert not homotopath.check_path(INDOOR, [(3, 4), (15.5, 3)]).starts_at_start


def test_public_names():
    for name in homotopath.__all__:
        assert getattr(homotopath, name).__doc__, name
    assert issubclass(homotopath.InvalidInput, ValueError)
    assert homotopath.__version__
