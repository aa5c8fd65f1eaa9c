"""Type stubs of homotopath: robot path planning by homotopy continuation (EHPPM)."""

import os
from typing import Any, Literal, Mapping, Sequence, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str
__all__: list[str]

Point = Union[tuple[float, float], Sequence[float], npt.NDArray[np.floating[Any]]]
PathLike = Union[str, os.PathLike[str]]
MapLike = Union[PathLike, Mapping[str, Any], "Map"]
PlannerValue = Union[float, int, bool, str]

class InvalidInput(ValueError):
    """Bad input; the message names the file (if any) and the field, as the CLI does."""

    field: str
    source: str

class PlannerKey(TypedDict):
    name: str
    default: str
    meaning: str
    unit: str
    range: str

class Stats(TypedDict):
    steps: int
    newton_iterations: int
    reversals: int
    rotations: int
    time_ms: float
    legs: int
    phases: dict[str, float]

class Attempt(TypedDict):
    what: str
    reason: str
    steps: int
    time_ms: float

class GridCheck(TypedDict):
    ok: bool
    min_clearance: float
    message: str
    time_ms: float

class Map:
    """A JSON map or an occupancy grid to plan on. Immutable."""

    @staticmethod
    def load(
        path: str,
        *,
        start: Point | None = None,
        goal: Point | None = None,
        robot_radius: float | None = None,
        unknown_is_free: bool = False,
        min_obstacle_cells: int = 0,
    ) -> Map:
        """Reads a JSON map or a map_server grid (.yaml)."""
    @staticmethod
    def from_json(
        text: str,
        source: str = "<map>",
        *,
        start: Point | None = None,
        goal: Point | None = None,
        robot_radius: float | None = None,
    ) -> Map:
        """A map from JSON text in the map format."""
    @staticmethod
    def from_dict(
        data: Mapping[str, Any],
        *,
        source: str = "<dict>",
        start: Point | None = None,
        goal: Point | None = None,
        robot_radius: float | None = None,
    ) -> Map:
        """A map from a dict in the map format."""
    @staticmethod
    def from_occupancy(
        grid: npt.NDArray[np.integer[Any]] | npt.NDArray[np.bool_],
        resolution: float,
        origin: Point = (0.0, 0.0),
        yaw: float = 0.0,
        *,
        robot_radius: float | None = None,
        row0: Literal["bottom", "top"] = "bottom",
        occupied_threshold: int = 65,
        unknown_is_free: bool = False,
        min_obstacle_cells: int = 0,
        name: str = "",
    ) -> Map:
        """A map from a (height, width) occupancy array; row0='bottom': grid[y, x] is cell (x, y);
        origin is (x, y), or map_server's (x, y, yaw)."""
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def is_grid(self) -> bool: ...
    @property
    def start(self) -> tuple[float, float] | None: ...
    @property
    def goal(self) -> tuple[float, float] | None: ...
    @property
    def robot_radius(self) -> float: ...
    @property
    def bounds(self) -> tuple[tuple[float, float], tuple[float, float]] | None: ...
    @property
    def obstacles(self) -> list[dict[str, Any]]: ...
    @property
    def parameters(self) -> dict[str, PlannerValue]: ...
    def model(self, settings: Sequence[str] = ...) -> list[dict[str, Any]]:
        """The planner's obstacle models for settings 'key=value'."""
    def to_json(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...
    # Occupancy grids only (AttributeError otherwise).
    @property
    def grid(self) -> npt.NDArray[np.int8]: ...
    @property
    def blocked(self) -> npt.NDArray[np.bool_]: ...
    @property
    def resolution(self) -> float: ...
    @property
    def origin(self) -> tuple[float, float]: ...
    @property
    def yaw(self) -> float: ...
    @property
    def rectangles(self) -> npt.NDArray[np.int32]: ...
    @property
    def removed_cells(self) -> int: ...

class Result:
    """What a plan gives; truthy when it succeeded."""

    @property
    def success(self) -> bool: ...
    @property
    def reason(self) -> str: ...
    @property
    def detail(self) -> str: ...
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """(N, 2) float64, read-only, over the result's own memory."""
    @property
    def lambdas(self) -> npt.NDArray[np.float64]: ...
    @property
    def length(self) -> float: ...
    @property
    def min_clearance(self) -> float: ...
    @property
    def stats(self) -> Stats: ...
    @property
    def attempts(self) -> list[Attempt]: ...
    @property
    def barrier(self) -> list[dict[str, Any]]: ...
    @property
    def parameters(self) -> dict[str, PlannerValue]: ...
    @property
    def model(self) -> list[dict[str, Any]]: ...
    @property
    def start(self) -> tuple[float, float]: ...
    @property
    def goal(self) -> tuple[float, float]: ...
    @property
    def grid_check(self) -> GridCheck | None: ...
    def to_json(self) -> str: ...
    def __bool__(self) -> bool: ...

class PathCheck:
    """The exact check of a path; truthy when ok."""

    ok: bool
    min_clearance: float
    closest_segment: int
    message: str
    starts_at_start: bool
    ends_at_goal: bool
    collision_free: bool
    inside_bounds: bool
    closest_obstacle: int
    failing_segment: int | None
    closest_cell: tuple[int, int] | None
    outside_closest: bool
    def __bool__(self) -> bool: ...

class PreparedWorld:
    """A map prepared for many plans; thread-safe, releases the GIL while planning."""

    def __init__(
        self,
        map: MapLike,
        mode: Literal["auto", "paper"] | None = None,
        *,
        robot_radius: float | None = None,
        **parameters: PlannerValue,
    ) -> None: ...
    def plan(self, start: Point, goal: Point, time_limit: float | None = 1.0) -> Result: ...
    @property
    def map(self) -> Map: ...
    @property
    def parameters(self) -> dict[str, PlannerValue]: ...
    @property
    def robot_radius(self) -> float: ...
    @property
    def model(self) -> list[dict[str, Any]]: ...

def plan(
    map: MapLike,
    start: Point | None = None,
    goal: Point | None = None,
    mode: Literal["auto", "paper"] | None = None,
    time_limit: float | None = 1.0,
    *,
    robot_radius: float | None = None,
    **parameters: PlannerValue,
) -> Result:
    """Plans a path on a map (file path, dict or Map) and returns a Result."""

def check_path(map: MapLike, path: npt.ArrayLike, *, robot_radius: float | None = None) -> PathCheck:
    """Checks a path exactly against a map."""

def planner_keys() -> list[PlannerKey]:
    """The planner keys plan() and PreparedWorld take as keywords."""

def plot(
    map: MapLike,
    result: Result | None = None,
    ax: Any = None,
    *,
    show_model: bool = True,
    legend: bool = True,
    title: str | None = None,
) -> Any:
    """Draws the map and the result with matplotlib, as the CLI's pictures; returns the Axes."""
