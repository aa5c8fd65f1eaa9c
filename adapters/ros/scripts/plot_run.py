#!/usr/bin/python3
"""A picture of a run of the ROS world: the grid (map_server YAML + PGM), the plan the
planner published, the trajectory the simulated robot drove (from odom) with its disc
every few seconds, and v(t), omega(t) below. The CSV files come from
`ros_world_test.py --keep DIR` (ros-plan.csv: x,y; ros-trajectory.csv: t,x,y,v,omega).

  plot_run.py maps/grids/office.yaml DIR/ros-plan.csv DIR/ros-trajectory.csv out.png"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def read_yaml_keys(path):
    keys = {}
    with open(path) as f:
        for line in f:
            if ":" in line and not line.lstrip().startswith("#"):
                key, value = line.split(":", 1)
                keys[key.strip()] = value.strip()
    return keys


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, i = [], 0
    while len(fields) < 4:  # magic, width, height, maxval, with comments skipped
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] not in (b"\n", b""):
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    if fields[0] != b"P5" or int(fields[3]) > 255:
        raise SystemExit("%s: only 8-bit binary PGM (P5) is drawn" % path)
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(data[i + 1:i + 1 + w * h], dtype=np.uint8).reshape(h, w)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    if len(sys.argv) != 6 and len(sys.argv) != 5:
        raise SystemExit(__doc__)
    grid_yaml, plan_csv, trajectory_csv, out = sys.argv[1:5]
    radius = float(sys.argv[5]) if len(sys.argv) == 6 else 0.25
    keys = read_yaml_keys(grid_yaml)
    image = read_pgm(os.path.join(os.path.dirname(grid_yaml), keys["image"]))
    resolution = float(keys["resolution"])
    ox, oy = [float(v) for v in keys["origin"].strip("[]").split(",")[:2]]
    plan = read_csv(plan_csv)
    run = read_csv(trajectory_csv)
    t = run["t"] - run["t"][0]
    moving = np.nonzero(np.hypot(run["v"], run["omega"]) > 1e-6)[0]
    t0 = t[moving[0]] if len(moving) else 0.0

    fig = plt.figure(figsize=(9, 9.5))
    ax = fig.add_axes([0.08, 0.36, 0.88, 0.6])
    h, w = image.shape
    ax.imshow(image, cmap="gray", vmin=0, vmax=255, origin="upper",
              extent=[ox, ox + w * resolution, oy, oy + h * resolution], interpolation="nearest")
    ax.plot(plan["x"], plan["y"], "--", color="tab:orange", lw=1.5, label="plan (~plan)")
    ax.plot(run["x"], run["y"], "-", color="tab:blue", lw=1.5, label="driven (odom)")
    step = max(1, int(round(2.0 / max(np.median(np.diff(t)), 1e-3))))  # a disc every 2 s
    for k in range(moving[0] if len(moving) else 0, len(t), step):
        ax.add_patch(Circle((run["x"][k], run["y"][k]), radius, fill=False, color="tab:blue",
                            lw=0.6, alpha=0.6))
    ax.add_patch(Circle((run["x"][-1], run["y"][-1]), radius, fill=False, color="tab:blue", lw=1))
    ax.plot(plan["x"][0], plan["y"][0], "o", color="tab:green", label="start")
    ax.plot(plan["x"][-1], plan["y"][-1], "D", color="tab:red", label="goal")
    pad = 2.0
    xs = np.concatenate([plan["x"], run["x"]])
    ys = np.concatenate([plan["y"], run["y"]])
    ax.set_xlim(xs.min() - pad, xs.max() + pad)
    ax.set_ylim(ys.min() - pad, ys.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, map frame)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1), fontsize=8)
    ax.set_title("homotopath_planner + homotopath_follower + homotopath_p3dx_sim on %s"
                 % os.path.basename(grid_yaml), fontsize=10)
    for i, (key, label) in enumerate([("v", "v (m/s)"), ("omega", "ω (rad/s)")]):
        a = fig.add_axes([0.08, 0.19 - i * 0.14, 0.88, 0.11])
        a.plot(t - t0, run[key], color="tab:blue", lw=1)
        a.set_ylabel(label)
        a.set_xlim(0, t[-1] - t0)
        a.grid(alpha=0.3)
        if i == 1:
            a.set_xlabel("t (s) since the robot started moving")
    fig.savefig(out, dpi=100)
    print("wrote", out)


main()
