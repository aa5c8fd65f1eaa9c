"""homotopath.plot(): a map and a plan drawn with matplotlib, in the colours and marks of
the CLI's pictures (`homotopath plan --png`): grey obstacles, the planner's models dashed
in orange, the bounds, the path in blue (a failed plan's partial path dashed in purple),
a no-path barrier in red, the start A as a green disc and the goal B as a red diamond.
matplotlib is imported only when plot() is called.
"""

from __future__ import annotations

import math

import numpy as np

# The CLI's colours (adapters/render): colour-blind safe, the obstacles neutral.
BLACK = (0.10, 0.10, 0.10)
TEXT = (0.15, 0.15, 0.15)
OUTSIDE = (0.95, 0.95, 0.95)
GRID = (0.89, 0.89, 0.89)
OBSTACLE_FILL = (0.62, 0.62, 0.62)
OBSTACLE_EDGE = (0.42, 0.42, 0.42)
MODEL = (0.90, 0.55, 0.00)
PATH = (0.00, 0.45, 0.70)
PARTIAL_PATH = (0.62, 0.20, 0.70)
BARRIER = (0.80, 0.10, 0.15)
START = (0.00, 0.62, 0.45)
GOAL = (0.84, 0.15, 0.16)
BOUNDS = (0.25, 0.25, 0.25)
# The CLI's widths are in pixels of a 900 px picture; a point here is about 1.33 of them.
U = 0.75


def _rectangle_corners(rectangles):
    """(M, 4, 2) corners of rectangles given as (M, 5) cx, cy, width, height, angle_deg."""
    if len(rectangles) == 0:
        return np.zeros((0, 4, 2))
    cx, cy, w, h, angle = (rectangles[:, k] for k in range(5))
    a = np.radians(angle)
    c, s = np.cos(a), np.sin(a)
    local = np.array([[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]])
    u = local[None, :, 0] * w[:, None]
    v = local[None, :, 1] * h[:, None]
    x = cx[:, None] + c[:, None] * u - s[:, None] * v
    y = cy[:, None] + s[:, None] * u + c[:, None] * v
    return np.stack([x, y], axis=2)


def _circle_points(circles, count=96):
    t = np.linspace(0, 2 * math.pi, count, endpoint=False)
    return np.stack(
        [circles[:, 0:1] + circles[:, 2:3] * np.cos(t), circles[:, 1:2] + circles[:, 2:3] * np.sin(t)],
        axis=2,
    )


def _super_ellipse_points(model, count=240):
    """Points of |u/alpha|^(2 eta) + |v/beta|^(2 eta) = 1 (eq. 6), rotated and shifted."""
    t = np.linspace(0, 2 * math.pi, count, endpoint=False)
    inv_eta = 1.0 / max(1, model["eta"])
    u = model["alpha"] * np.sign(np.cos(t)) * np.abs(np.cos(t)) ** inv_eta
    v = model["beta"] * np.sign(np.sin(t)) * np.abs(np.sin(t)) ** inv_eta
    a = math.radians(model["angle_deg"])
    cx, cy = model["center"]
    return np.stack([cx + math.cos(a) * u - math.sin(a) * v, cy + math.sin(a) * u + math.cos(a) * v], axis=1)


def _grid_shades(cells):
    """The CLI's grey levels of occupancy values: unknown 215, else 255 - 1.9 * value."""
    shade = 255 - np.minimum(cells.astype(np.int32), 100) * 190 // 100
    shade = np.where(cells < 0, 215, shade)
    return shade.astype(np.uint8)


def _view_box(map, result, start, goal):
    points = [p for p in (start, goal) if p is not None]
    if map.is_grid:
        h, w = map.grid.shape
        r, (ox, oy), yaw = map.resolution, map.origin, map.yaw
        c, s = math.cos(yaw), math.sin(yaw)
        for gx, gy in ((0, 0), (w, 0), (w, h), (0, h)):
            points.append((ox + r * (c * gx - s * gy), oy + r * (s * gx + c * gy)))
        margin_factor = 0.06
    elif map.bounds is not None:
        points = list(map.bounds)
        margin_factor = 0.03
    else:
        circles, rectangles = map._obstacle_arrays()
        for x, y, radius in circles:
            points += [(x - radius, y - radius), (x + radius, y + radius)]
        points += [tuple(p) for p in _rectangle_corners(rectangles).reshape(-1, 2)]
        if result is not None:
            points += [tuple(p) for p in np.asarray(result.path)]
        margin_factor = 0.06
    xy = np.asarray(points, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if len(xy) == 0:
        return 0.0, 0.0, 1.0, 1.0
    x0, y0 = xy.min(axis=0)
    x1, y1 = xy.max(axis=0)
    extent = max(x1 - x0, y1 - y0, 1e-9)
    margin = margin_factor * extent
    return x0 - margin, y0 - margin, x1 + margin, y1 + margin


def plot(map, result=None, ax=None, *, show_model=True, legend=True, title=None):
    """Draws a map and optionally a plan's result on a matplotlib Axes; returns the Axes.

    map: what homotopath.plan() takes (a file path, a dict or a Map).
    result: a Result, drawn with its path, its obstacle models and its start and goal.
    ax: the Axes to draw on; None makes a new figure.
    show_model: outline the planner's obstacle models (dashed orange), as the CLI does.
    legend: a legend under the plot; title: defaults to the map's name, with the
      result's status, length, steps and time under it.
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.transforms import Affine2D

    from . import _as_map

    map = _as_map(map)
    start = result.start if result is not None else map.start
    goal = result.goal if result is not None else map.goal
    x0, y0, x1, y1 = _view_box(map, result, start, goal)
    if ax is None:
        aspect = (y1 - y0) / max(x1 - x0, 1e-300)
        _, ax = plt.subplots(figsize=(7.5, min(7.5 * aspect, 11.0) + 1.6))

    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    ax.set_axisbelow(True)
    ax.grid(True, color=GRID, linewidth=0.6 * U)
    ax.set_xlabel("x", style="italic")
    ax.set_ylabel("y", style="italic", rotation=0, labelpad=10)
    handles = [Patch(facecolor=OBSTACLE_FILL, edgecolor=OBSTACLE_EDGE, label="obstacle")]

    bounds = map.bounds
    if bounds is not None:
        # What lies outside the bounds, where the robot's centre may not go, is shaded.
        (bx0, by0), (bx1, by1) = bounds
        ax.set_facecolor(OUTSIDE)
        ax.add_patch(Rectangle((bx0, by0), bx1 - bx0, by1 - by0, facecolor="white", edgecolor="none", zorder=0.5))

    circles, rectangles = map._obstacle_arrays()
    polygons = list(_rectangle_corners(rectangles)) + list(_circle_points(circles))
    if map.is_grid:
        cells = np.asarray(map.grid)
        h, w = cells.shape
        r, (ox, oy), yaw = map.resolution, map.origin, map.yaw
        image = ax.imshow(_grid_shades(cells), cmap="gray", vmin=0, vmax=255, origin="lower",
                          extent=(0, w * r, 0, h * r), interpolation="nearest", zorder=1)
        image.set_transform(Affine2D().rotate(yaw).translate(ox, oy) + ax.transData)
        ax.add_collection(PolyCollection(polygons, facecolors="none", edgecolors=[OBSTACLE_EDGE], linewidths=0.4 * U, zorder=2))
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    else:
        ax.add_collection(PolyCollection(polygons, facecolors=[OBSTACLE_FILL], edgecolors=[OBSTACLE_EDGE], linewidths=0.8 * U, zorder=2))

    if show_model:
        models = result.model if result is not None else map.model()
        outlines = []
        for m in models:
            if m["type"] == "circle":
                outlines.append(_circle_points(np.array([[*m["center"], m["radius"]]]))[0])
            else:
                outlines.append(_super_ellipse_points(m))
        if outlines:
            ax.add_collection(PolyCollection(outlines, facecolors="none", edgecolors=[MODEL], linewidths=1.3 * U, linestyles=(0, (5 / 1.3, 3.5 / 1.3)), zorder=3))
            handles.append(Line2D([], [], color=MODEL, linewidth=1.3 * U, linestyle=(0, (5 / 1.3, 3.5 / 1.3)), label="planning model"))

    if bounds is not None:
        (bx0, by0), (bx1, by1) = bounds
        ax.add_patch(Rectangle((bx0, by0), bx1 - bx0, by1 - by0, facecolor="none", edgecolor=BOUNDS, linewidth=1.2 * U, zorder=4))
        handles.append(Patch(facecolor="none", edgecolor=BOUNDS, linewidth=1.2 * U, label="bounds"))

    if result is not None and result.barrier:
        # The certificate of no_path_exists: the obstacles that wall the start off, and
        # the closed curve through the witnesses that turns at each obstacle's centre.
        obstacles = map.obstacles
        walls, curve = [], []
        links = result.barrier
        for i, link in enumerate(links):
            if "obstacle" not in link:
                continue
            o = obstacles[link["obstacle"]]
            if o["type"] == "circle":
                walls.append(_circle_points(np.array([[*o["center"], o["radius"]]]))[0])
            else:
                walls.append(_rectangle_corners(np.array([[*o["center"], *o["size"], o["angle_deg"]]]))[0])
            curve.append([links[i - 1]["witness"], o["center"], link["witness"]])
        ax.add_collection(PolyCollection(walls, facecolors="none", edgecolors=[BARRIER], linewidths=1.8 * U, zorder=5))
        ax.add_collection(LineCollection(curve, colors=[BARRIER], linewidths=1.4 * U, linestyles=(0, (3 / 1.4, 2.5 / 1.4)), zorder=5))
        handles.append(Line2D([], [], color=BARRIER, linewidth=1.4 * U, linestyle=(0, (3 / 1.4, 2.5 / 1.4)), label="barrier (no path)"))

    if result is not None and len(result.path) >= 2:
        path = np.asarray(result.path)
        if result.success:
            style = dict(color=PATH, linewidth=2.2 * U, label="path")
        else:
            style = dict(color=PARTIAL_PATH, linewidth=2.0 * U, linestyle=(0, (7 / 2.0, 4 / 2.0)), label="partial path")
        ax.plot(path[:, 0], path[:, 1], solid_joinstyle="round", solid_capstyle="round", zorder=6, **style)
        handles.append(Line2D([], [], **style))

    for point, label, marker, colour, size, name in (
        (start, "A", "o", START, 11 * U, "start (A)"),
        (goal, "B", "D", GOAL, 10 * U, "goal (B)"),
    ):
        if point is None:
            continue
        ax.plot([point[0]], [point[1]], marker=marker, markersize=size, markerfacecolor=colour,
                markeredgecolor=BLACK, markeredgewidth=1.0 * U, linestyle="none", zorder=7)
        ax.annotate(label, point, xytext=(-11, 11), textcoords="offset points", ha="center",
                    va="center", fontweight="bold", color=BLACK, zorder=8)
        handles.append(Line2D([], [], marker=marker, markersize=size * 0.8, markerfacecolor=colour,
                              markeredgecolor=BLACK, linestyle="none", label=name))

    heading = title if title is not None else map.name
    if result is not None:
        status = "success" if result.success else "failed"
        stats = result.stats
        line = (f"{status} ({result.reason.replace('_', ' ')})   ·   length {result.length:.3f}"
                f"   ·   {stats['steps']} steps   ·   {stats['time_ms']:.3g} ms")
        heading = f"{heading}\n{line}" if heading else line
    if heading:
        ax.set_title(heading, color=TEXT, fontsize=10.5)
    if legend:
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.1),
                  ncol=min(len(handles), 4), frameon=False, fontsize=9)
    return ax
