"""plot(): the CLI's colours and marks for obstacles, models, bounds, path and endpoints."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import homotopath  # noqa: E402
import importlib  # noqa: E402

plot_module = importlib.import_module("homotopath.plot")  # the module; homotopath.plot is the function
from conftest import MAPS  # noqa: E402


def colours_of(collection, attribute):
    return [tuple(np.round(c[:3], 2)) for c in getattr(collection, attribute)()]


def lines_with_colour(ax, colour):
    return [line for line in ax.get_lines() if np.allclose(mcolors.to_rgb(line.get_color()), colour)]


def test_plot_draws_obstacles_models_bounds_path_and_ends(tmp_path):
    result = homotopath.plan(MAPS / "paper-indoor-1.json")
    ax = homotopath.plot(MAPS / "paper-indoor-1.json", result)
    fills = [c for c in ax.collections if plot_module.OBSTACLE_FILL in colours_of(c, "get_facecolor")]
    assert fills and len(fills[0].get_paths()) == 22
    models = [c for c in ax.collections if plot_module.MODEL in colours_of(c, "get_edgecolor")]
    assert models and len(models[0].get_paths()) == len(result.model)
    path_lines = lines_with_colour(ax, plot_module.PATH)
    assert len(path_lines) == 1 and np.array_equal(path_lines[0].get_xydata(), result.path)
    markers = {line.get_marker() for line in ax.get_lines()}
    assert {"o", "D"} <= markers
    assert any(np.allclose(p.get_edgecolor()[:3], plot_module.BOUNDS) for p in ax.patches)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["obstacle", "planning model", "bounds", "path", "start (A)", "goal (B)"]
    ax.figure.savefig(tmp_path / "indoor.png", dpi=60)
    plt.close(ax.figure)


def test_failed_plan_is_dashed_purple():
    result = homotopath.plan(MAPS / "random-circles-200.json", r0=1e-5, variable_radius=False,
                             max_steps=50)
    assert not result.success
    ax = homotopath.plot(MAPS / "random-circles-200.json", result)
    partial = lines_with_colour(ax, plot_module.PARTIAL_PATH)
    assert len(partial) == 1 and partial[0].get_linestyle() == "--"
    assert not lines_with_colour(ax, plot_module.PATH)
    plt.close(ax.figure)


def test_no_path_shows_the_barrier():
    walled = {"start": [0.2, 0.5], "goal": [0.8, 0.5], "robot_radius": 0.0,
              "bounds": {"min": [0, 0], "max": [1, 1]},
              "obstacles": [{"type": "rectangle", "center": [0.5, 0.5], "size": [0.1, 1.2]}]}
    result = homotopath.plan(walled)
    assert result.reason == "no_path_exists" and result.barrier
    ax = homotopath.plot(walled, result)
    assert [c for c in ax.collections if plot_module.BARRIER in colours_of(c, "get_edgecolor")]
    plt.close(ax.figure)


def test_grid_is_drawn_as_an_image_on_the_given_axes(tmp_path):
    m = homotopath.Map.load(str(MAPS / "grids" / "warehouse.yaml"), robot_radius=0.25)
    result = homotopath.plan(m, (11.336128, 7.532985), (38.044716, 43.010461))
    fig, ax = plt.subplots()
    assert homotopath.plot(m, result, ax=ax, show_model=False) is ax
    assert len(ax.images) == 1 and ax.images[0].get_array().shape == m.grid.shape
    assert not [c for c in ax.collections if plot_module.MODEL in colours_of(c, "get_edgecolor")]
    fig.savefig(tmp_path / "warehouse.png", dpi=60)
    plt.close(fig)


def test_map_alone():
    ax = homotopath.plot(MAPS / "corridor.json")
    assert not lines_with_colour(ax, plot_module.PATH)
    assert [c for c in ax.collections if plot_module.MODEL in colours_of(c, "get_edgecolor")]
    plt.close(ax.figure)


@pytest.mark.parametrize("cells", [0, -1, 50, 100])
def test_grid_shades_are_the_clis(cells):
    shade = plot_module._grid_shades(np.array([[cells]], np.int8))[0, 0]
    assert shade == (215 if cells < 0 else 255 - cells * 190 // 100)
