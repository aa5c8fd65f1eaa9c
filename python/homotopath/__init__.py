"""homotopath: robot path planning by homotopy continuation (EHPPM), from Python.

    >>> import homotopath
    >>> result = homotopath.plan("maps/paper-indoor-1.json")
    >>> result.success, result.path.shape
    (True, (116, 2))

plan() takes a map file (JSON or a map_server grid .yaml), a dict in the map format or a
Map; PreparedWorld plans many queries on one map; Map.from_occupancy() makes a map from
a numpy occupancy grid; check_path() checks any path exactly; plot() draws a map and a
result with matplotlib. Bad input raises InvalidInput, a ValueError whose message names
the file and field as the homotopath CLI does. The planner keys (homotopath.planner_keys())
are keyword arguments of plan() and PreparedWorld.
"""

from __future__ import annotations

import json as _json
import math as _math
import numbers as _numbers
import os as _os

from . import _core
from ._core import InvalidInput, Map, PathCheck, PreparedWorld as _PreparedWorld, Result
from ._core import planner_keys
from .plot import plot

__version__ = _core.__version__

__all__ = [
    "InvalidInput",
    "Map",
    "PathCheck",
    "PreparedWorld",
    "Result",
    "check_path",
    "plan",
    "planner_keys",
    "plot",
]


def _setting(key, value):
    """One planner key as the CLI's --set key=value text."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, str):
        text = value
    elif isinstance(value, _numbers.Integral):
        text = str(int(value))
    elif isinstance(value, _numbers.Real):
        # repr() is the shortest text that reads back as the same double.
        text = repr(float(value))
    else:
        raise _invalid(
            f"planner.{key}: expected a number, a bool or a string, got {type(value).__name__}",
            f"planner.{key}",
        )
    return f"{key}={text}"


def _settings(mode, parameters):
    settings = [] if mode is None else [_setting("mode", mode)]
    settings += [_setting(key, value) for key, value in parameters.items()]
    return settings


def _finite_check(value, field):
    """Names the field of a non-finite number, which JSON cannot hold."""
    if isinstance(value, float) and not _math.isfinite(value):
        raise _invalid(f"{field}: expected a finite number, got {value!r}", field)
    if isinstance(value, dict):
        for key, item in value.items():
            _finite_check(item, f"{field}.{key}" if field else str(key))
    elif isinstance(value, (list, tuple)):
        for index, item in enumerate(value):
            _finite_check(item, f"{field}[{index}]")


def _invalid(message, field, source=""):
    error = InvalidInput(message)
    error.field = field
    error.source = source
    return error


def _json_default(value):
    # numpy scalars and arrays (np.int64 is no int, an array no list).
    if hasattr(value, "tolist"):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} is not a map value")


def _map_from_dict(data, *, source="<dict>", start=None, goal=None, robot_radius=None):
    """A map from a dict in the map format (as a map file's JSON holds it).

    The dict is written as JSON and read by the CLI's reader, so an error names the same
    field the CLI would: '<dict>: obstacles[2].radius: must be > 0'.
    """
    if not isinstance(data, dict):
        raise _invalid(f"{source}: expected a dict in the map format, got {type(data).__name__}", "")
    try:
        text = _json.dumps(data, default=_json_default, allow_nan=True)
    except TypeError as error:
        raise _invalid(f"{source}: {error}", "") from None
    _finite_check(_json.loads(text), "")
    return Map.from_json(text, source, start=start, goal=goal, robot_radius=robot_radius)


def _map_to_dict(self):
    """The map as a dict in the map format (a grid: its rectangles and walls)."""
    return _json.loads(self.to_json())


Map.from_dict = staticmethod(_map_from_dict)
Map.to_dict = _map_to_dict


def _as_map(map, start=None, goal=None, robot_radius=None):
    """A Map from a path, a dict or a Map; start, goal and robot_radius replace the map's
    when it is read (as the CLI's --start, --goal and --robot-radius do)."""
    if isinstance(map, Map):
        return map
    if isinstance(map, (str, _os.PathLike)):
        return Map.load(_os.fspath(map), start=start, goal=goal, robot_radius=robot_radius)
    if isinstance(map, dict):
        return _map_from_dict(map, start=start, goal=goal, robot_radius=robot_radius)
    raise TypeError(
        f"map: expected a file path, a dict in the map format or a homotopath.Map, "
        f"got {type(map).__name__}"
    )


def plan(map, start=None, goal=None, mode=None, time_limit=1.0, *, robot_radius=None,
         **parameters):
    """Plans a path on a map and returns a Result.

    map: a file path (a JSON map, or an occupancy grid's map_server .yaml), a dict in the
      map format, or a Map.
    start, goal: (x, y) in world units; None takes the map's (a grid has none).
    mode: "auto" or "paper"; None takes the map's planner block ("auto" without one), so
      that a map plans as `homotopath plan MAP` plans it.
    time_limit: seconds for the whole plan; 0 or None: no limit (max_steps still ends it).
    robot_radius: replaces the map's (a grid's is 0 unless given).
    **parameters: planner keys (homotopath.planner_keys()), e.g. r0=0.02, max_steps=5000;
      an unknown key raises InvalidInput naming it.

    A file path with start or goal reads the file as `homotopath plan FILE --start X Y
    --goal X Y` does. The plan runs without the GIL. Raises InvalidInput (a ValueError)
    naming the file and field for bad input; every other outcome is a Result, whose
    .success says whether the path reached the goal and passed the exact check.
    """
    settings = _settings(mode, parameters)
    if not isinstance(map, Map):
        map = _as_map(map, start, goal, robot_radius)
    return _core._plan(map, start, goal, robot_radius, settings, time_limit)


class PreparedWorld(_PreparedWorld):
    """A map prepared for many plans: PreparedWorld(map, mode=None, *, robot_radius=None,
    **parameters), then .plan(start, goal, time_limit=1.0).

    map is what plan() takes; the map and the settings are checked, and the obstacle
    models built, once. Each .plan() gives the Result homotopath.plan() gives for the map
    with that start and goal, bit for bit, and releases the GIL: several threads may plan
    on one PreparedWorld at once. For an occupancy grid each plan checks the start and
    goal against the cells and the path against the cells.
    """

    def __init__(self, map, mode=None, *, robot_radius=None, **parameters):
        super().__init__(_as_map(map), _settings(mode, parameters), robot_radius)


def check_path(map, path, *, robot_radius=None):
    """Checks a path exactly against a map: a PathCheck (truthy when ok).

    path: an (N, 2) array of points (or a list of (x, y)). On a JSON map the path must
    run from the map's start to its goal (a map without them: from the path's own ends),
    keep a clearance >= 0 from every true obstacle and stay inside the bounds; on a grid it
    must keep more than the robot radius from every blocked cell and the grid's outside.
    The check is exact (closed-form distances, nothing sampled), as `homotopath validate`.
    """
    return _core._check_path(_as_map(map), path, robot_radius)
