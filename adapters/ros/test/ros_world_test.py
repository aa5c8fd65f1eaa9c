#!/usr/bin/python3
"""The ROS nodes end to end: roscore on a free port, the world of homotopath_world.launch
(map publisher, planner, and with --robot the follower and the simulated Pioneer 3-DX),
then ~make_plan on the office floor's queries (each path checked on the cells with
`homotopath validate`), bad input (goal in an obstacle, outside the map, a malformed
grid, a grid without a free cell) answered with an empty plan and a log line while the
node keeps running, and with --robot a goal on move_base_simple/goal that the robot
must reach within 0.1 m, its driven trajectory checked with `homotopath validate`.
Exit 0 when every check passes."""

import argparse
import json
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

parser = argparse.ArgumentParser(description=__doc__)
parser.add_argument("--source-dir", required=True, help="the homotopath source tree")
parser.add_argument("--package-dir", required=True, help="<build>/adapters/ros (package.xml, bin/)")
parser.add_argument("--cli", required=True, help="the homotopath command")
parser.add_argument("--robot", action="store_true", help="also drive the simulated robot")
parser.add_argument("--follower-mode", default="smooth", help="rotate or smooth")
parser.add_argument("--pose-source", default="tf", help="the planner's ~pose_source: tf or odom")
parser.add_argument("--drive-goal", type=float, nargs=2, default=(-14.0, 0.0), metavar=("X", "Y"),
                    help="where the robot drives (default: out of its room into the corridor)")
parser.add_argument("--keep", help="copy the recorded trajectory and plan (CSV) to this folder")
args = parser.parse_args()

ROBOT_RADIUS = 0.25
GRID = os.path.join(args.source_dir, "maps", "grids", "office.yaml")
LAUNCH = os.path.join(args.source_dir, "adapters", "ros", "launch", "homotopath_world.launch")
# Where the simulated robot starts (the first office query's start, facing +y) and the
# goal it drives to.
START = (-15.975, -17.475, math.pi / 2)
DRIVE_GOAL = tuple(args.drive_goal)
ARRIVAL_TOLERANCE = 0.1
DRIVE_TIMEOUT_S = 60

work = tempfile.mkdtemp(prefix="homotopath-ros-test-")
port = None
with socket.socket() as s:
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
os.environ.update({
    "ROS_MASTER_URI": "http://127.0.0.1:%d" % port,
    "ROS_IP": "127.0.0.1",
    "ROS_HOME": os.path.join(work, "ros_home"),
    "ROS_LOG_DIR": os.path.join(work, "log"),
    "ROS_PACKAGE_PATH": args.package_dir + ":" + os.environ.get("ROS_PACKAGE_PATH", ""),
})
os.environ.pop("ROS_HOSTNAME", None)

import rospy  # noqa: E402  (after the environment: rospy reads it)
from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import OccupancyGrid, Odometry, Path  # noqa: E402
from nav_msgs.srv import GetMap, GetPlan, GetPlanRequest  # noqa: E402
from rosgraph_msgs.msg import Log  # noqa: E402
import rosgraph  # noqa: E402

failures = []
processes = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what, flush=True)
    if not condition:
        failures.append(what)
    return condition


def start(name, command):
    log = open(os.path.join(work, name + ".log"), "w")
    process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    processes.append((name, process, log.name))
    return process


def stop_all():
    for name, process, _ in reversed(processes):
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()


def show_logs():
    for name, _, path in processes:
        print("---- %s (%s), last lines" % (name, path))
        with open(path) as f:
            print("".join(f.readlines()[-40:]))


def wait_for(predicate, timeout_s, step_s=0.05):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(step_s)
    return predicate()


# The planner's log lines (rosout), to check that each refusal says why.
log_lines = []
log_lock = threading.Lock()


def on_log(message):
    if message.name == "/homotopath_planner":
        with log_lock:
            log_lines.append(message.msg)


def logged_since(mark, text, timeout_s=5):
    def found():
        with log_lock:
            return any(text in line for line in log_lines[mark:])
    return wait_for(found, timeout_s)


def log_mark():
    with log_lock:
        return len(log_lines)


def pose_stamped(x, y, yaw=0.0, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x = x
    p.pose.position.y = y
    p.pose.orientation.z = math.sin(yaw / 2)
    p.pose.orientation.w = math.cos(yaw / 2)
    return p


def validate(points, name):
    """`homotopath validate` on the grid: the robot's disc along the polyline keeps off
    every blocked cell (exit code 0)."""
    path = os.path.join(work, name + ".csv")
    with open(path, "w") as f:
        f.write("x,y\n")
        for x, y in points:
            f.write("%.17g,%.17g\n" % (x, y))
    run = subprocess.run([args.cli, "validate", GRID, path, "--robot-radius", str(ROBOT_RADIUS)],
                         capture_output=True, text=True)
    return run.returncode, (run.stdout + run.stderr).strip()


try:
    start("roscore", ["roscore", "-p", str(port)])
    master = rosgraph.Master("/homotopath_ros_test")
    if not wait_for(lambda: master.is_online(), 30, 0.2):
        raise RuntimeError("roscore did not come up on port %d" % port)
    launch_args = ["robot:=%s" % ("true" if args.robot else "false"),
                   "follower_mode:=" + args.follower_mode,
                   "pose_source:=" + args.pose_source,
                   "x:=%r" % START[0], "y:=%r" % START[1], "theta:=%r" % START[2],
                   "robot_radius:=%r" % ROBOT_RADIUS]
    start("roslaunch", ["roslaunch", LAUNCH] + launch_args)
    rospy.init_node("homotopath_ros_test", anonymous=True, disable_signals=True)
    rospy.Subscriber("/rosout", Log, on_log, queue_size=100)

    rospy.wait_for_service("/homotopath_planner/make_plan", timeout=30)
    make_plan = rospy.ServiceProxy("/homotopath_planner/make_plan", GetPlan)

    def plan(start_xy, goal_xy, frame="map", tolerance=0.0):
        request = GetPlanRequest()
        request.start = pose_stamped(start_xy[0], start_xy[1], frame=frame)
        request.goal = pose_stamped(goal_xy[0], goal_xy[1], frame=frame)
        request.tolerance = tolerance
        return make_plan(request).plan

    with open(os.path.join(args.source_dir, "maps", "grids", "queries.json")) as f:
        queries = json.load(f)["maps"]["office.yaml"]
    first = queries[0]
    # The planner has the map once a good query gets a path.
    check(wait_for(lambda: len(plan(first["start"], first["goal"]).poses) > 0, 20, 0.2),
          "make_plan answers with a path once the map is in")
    grid = rospy.wait_for_message("/map", OccupancyGrid, timeout=10)
    check((grid.info.width, grid.info.height, grid.header.frame_id) == (1000, 1000, "map"),
          "map: the office grid, 1000 x 1000 cells in frame map")
    rospy.wait_for_service("/static_map", timeout=10)
    served = rospy.ServiceProxy("/static_map", GetMap)().map
    check(served.info == grid.info and served.data == grid.data,
          "static_map serves the same grid as map")

    # ---- make_plan on the office floor's queries
    for i, q in enumerate(queries):
        t = time.monotonic()
        path = plan(q["start"], q["goal"])
        ms = (time.monotonic() - t) * 1000
        points = [(p.pose.position.x, p.pose.position.y) for p in path.poses]
        if not check(len(points) >= 2, "query %d: a path (%d poses, %.0f ms)" % (i, len(points), ms)):
            continue
        check(path.header.frame_id == "map", "query %d: the path is in frame map" % i)
        check(math.dist(points[0], q["start"]) < 1e-9 and math.dist(points[-1], q["goal"]) < 1e-9,
              "query %d: from the start to the goal" % i)
        code, text = validate(points, "query-%d" % i)
        check(code == 0, "query %d: homotopath validate: %s" % (i, text))

    # ---- bad input: an empty plan and a log line that says why
    res = grid.info.resolution
    ox, oy = grid.info.origin.position.x, grid.info.origin.position.y
    w, h = grid.info.width, grid.info.height

    def blocked_point():
        # A cell whose 9 x 9 neighbourhood is occupied: well inside an obstacle.
        for y in range(5, h - 5, 3):
            for x in range(5, w - 5, 3):
                if all(grid.data[(y + dy) * w + x + dx] == 100
                       for dy in range(-4, 5) for dx in range(-4, 5)):
                    # Not an unknown region's wall: the point's cell itself is occupied.
                    return ox + (x + 0.5) * res, oy + (y + 0.5) * res
        return None

    inside = blocked_point()
    check(inside is not None, "the office map has an obstacle to aim at")
    cases = [
        ("goal in an obstacle", first["start"], inside, "goal blocked"),
        ("goal outside the map", first["start"], (40.0, 40.0), "goal outside the map"),
        ("start outside the map", (-30.0, 0.0), first["goal"], "start outside the map"),
        ("goal in another frame without a transform", first["start"], first["goal"], "no transform"),
        ("goal with a NaN coordinate", first["start"], (float("nan"), 0.0), "not a finite number"),
    ]
    for what, s, g, text in cases:
        mark = log_mark()
        frame = "elsewhere" if "frame" in what else "map"
        if frame == "map":
            path = plan(s, g)
        else:
            request = GetPlanRequest()
            request.start = pose_stamped(s[0], s[1])
            request.goal = pose_stamped(g[0], g[1], frame=frame)
            path = make_plan(request).plan
        check(len(path.poses) == 0, what + ": empty plan")
        check(logged_since(mark, text), what + ": the planner logs '%s'" % text)

    # GetPlan's tolerance: with the goal in an obstacle, a path to the nearest free point.
    mark = log_mark()
    path = plan(first["start"], inside, tolerance=1.5)
    points = [(p.pose.position.x, p.pose.position.y) for p in path.poses]
    if check(len(points) >= 2, "goal in an obstacle, tolerance 1.5 m: a path"):
        check(math.dist(points[-1], inside) <= 1.5, "... ending within 1.5 m of the goal")
        code, text = validate(points, "tolerance")
        check(code == 0, "... that passes homotopath validate: %s" % text)
        check(logged_since(mark, "within the tolerance"), "... and the planner says it moved the goal")

    map_publisher = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
    check(wait_for(lambda: map_publisher.get_num_connections() > 0, 10),
          "the test's map publisher reaches the planner")

    def publish_map(message, text):
        mark = log_mark()
        map_publisher.publish(message)
        return logged_since(mark, text)

    malformed = OccupancyGrid()
    malformed.header.frame_id = "map"
    malformed.info.width, malformed.info.height, malformed.info.resolution = 10, 10, 0.1
    malformed.info.origin.orientation.w = 1
    malformed.data = [0] * 99
    check(publish_map(malformed, "map refused: cells"),
          "malformed grid (width * height != data size): the planner logs 'map refused: cells'")
    mark = log_mark()
    check(len(plan(first["start"], first["goal"]).poses) == 0
          and logged_since(mark, "no map"), "after a malformed grid: empty plan, 'no map'")

    full = OccupancyGrid()
    full.header.frame_id = "map"
    full.info.width, full.info.height, full.info.resolution = 20, 20, 0.5
    full.info.origin.position.x, full.info.origin.position.y = -5, -5
    full.info.origin.orientation.w = 1
    full.data = [100] * 400
    check(publish_map(full, "no free cell"), "a grid without a free cell: logged")
    mark = log_mark()
    check(len(plan((0, 0), (1, 1)).poses) == 0 and logged_since(mark, "no free cell"),
          "a grid without a free cell: empty plan, 'no free cell'")

    check(publish_map(grid, "rectangles"), "the office map again: modelled")
    check(len(plan(first["start"], first["goal"]).poses) > 0,
          "the planner kept running: a path on the office map again")
    ping = subprocess.run(["rosnode", "ping", "-c", "1", "/homotopath_planner"],
                          capture_output=True, text=True)
    check(ping.returncode == 0 and "reply from" in ping.stdout,
          "rosnode ping /homotopath_planner answers")

    # ---- the robot: a goal on move_base_simple/goal, driven by the follower
    if args.robot:
        odometry = []
        odom_lock = threading.Lock()

        def on_odom(message):
            p = message.pose.pose.position
            v = message.twist.twist
            with odom_lock:
                odometry.append((message.header.stamp.to_sec(), p.x, p.y, v.linear.x, v.angular.z))

        plans = []
        rospy.Subscriber("/odom", Odometry, on_odom, queue_size=100)
        rospy.Subscriber("/homotopath_planner/plan", Path, lambda m: plans.append(m), queue_size=10)
        check(wait_for(lambda: len(odometry) > 0, 10), "the simulator publishes odom")
        goal_publisher = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1)
        check(wait_for(lambda: goal_publisher.get_num_connections() > 0, 10),
              "the planner listens on move_base_simple/goal")

        # A goal in an obstacle: an empty plan, and the robot does not move.
        plans.clear()
        with odom_lock:
            before = odometry[-1]
        goal_publisher.publish(pose_stamped(*inside))
        check(wait_for(lambda: len(plans) > 0, 10) and len(plans[-1].poses) == 0,
              "goal in an obstacle on move_base_simple/goal: an empty plan on ~plan")
        time.sleep(1)
        with odom_lock:
            after = odometry[-1]
        check(math.dist(before[1:3], after[1:3]) < 1e-6, "the robot stays where it was")

        plans.clear()
        t0 = time.monotonic()
        goal_publisher.publish(pose_stamped(*DRIVE_GOAL))
        check(wait_for(lambda: len(plans) > 0, 10) and len(plans[-1].poses) >= 2,
              "goal on move_base_simple/goal: a path on ~plan")

        def distance_to_goal():
            with odom_lock:
                return math.dist(odometry[-1][1:3], DRIVE_GOAL)

        def stopped():  # the last half second of odometry (25 poses at 50 Hz) at rest
            with odom_lock:
                last = odometry[-25:]
            return len(last) == 25 and all(abs(v) < 1e-9 and abs(w) < 1e-9 for *_, v, w in last)

        arrived = wait_for(lambda: distance_to_goal() < ARRIVAL_TOLERANCE and stopped(),
                           DRIVE_TIMEOUT_S, 0.1)
        drive_s = time.monotonic() - t0
        check(arrived, "the robot stops within %.2f m of the goal (%.3f m away after %.1f s)"
              % (ARRIVAL_TOLERANCE, distance_to_goal(), drive_s))
        time.sleep(1)
        with odom_lock:
            trajectory = [(x, y) for _, x, y, _, _ in odometry]
            recorded = list(odometry)
        check(math.dist(trajectory[-1], DRIVE_GOAL) < ARRIVAL_TOLERANCE,
              "the robot stays within %.2f m of the goal" % ARRIVAL_TOLERANCE)
        # The trajectory's polyline through the odometry at 50 Hz.
        code, text = validate(trajectory, "trajectory")
        check(code == 0, "driven trajectory (%d odometry poses): homotopath validate: %s"
              % (len(trajectory), text))
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            with open(os.path.join(args.keep, "ros-trajectory.csv"), "w") as f:
                f.write("t,x,y,v,omega\n")
                for t, x, y, v, w in recorded:
                    f.write("%.6f,%.6f,%.6f,%.6f,%.6f\n" % (t, x, y, v, w))
            with open(os.path.join(args.keep, "ros-plan.csv"), "w") as f:
                f.write("x,y\n")
                for p in plans[-1].poses:
                    f.write("%.6f,%.6f\n" % (p.pose.position.x, p.pose.position.y))
        print("drive: %.1f s to the goal, %d odometry poses" % (drive_s, len(trajectory)))

    for name, process, _ in processes:
        check(process.poll() is None, "%s still running" % name)
except Exception as e:  # the test's own failure: report it as one
    check(False, "test aborted: %r" % e)
finally:
    print("---- the planner's log lines")
    with log_lock:
        print("\n".join(log_lines))
    if failures:
        show_logs()
    stop_all()

print("%d failure(s)" % len(failures))
if failures:
    print("logs kept in", work)
else:
    shutil.rmtree(work, ignore_errors=True)
sys.exit(1 if failures else 0)
