"""Plan a shipped map, check the path exactly and draw it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_shipped_map.py [--png out.png]
"""

import argparse
import pathlib
import sys

import homotopath

MAPS = pathlib.Path(__file__).resolve().parents[2] / "maps"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("map", nargs="?", default=str(MAPS / "paper-indoor-1.json"))
    parser.add_argument("--png", help="draw the plan into this PNG file")
    args = parser.parse_args()

    result = homotopath.plan(args.map)  # the map's own start, goal and planner settings
    print(f"{args.map}: {result.reason}, {len(result.path)} points, length {result.length:.3f}, "
          f"clearance {result.min_clearance:.3f}, {result.stats['steps']} steps in "
          f"{result.stats['legs']} legs, {result.stats['time_ms']:.2f} ms")
    check = homotopath.check_path(args.map, result.path)  # exact, against the true shapes
    print(f"check_path: {'ok' if check.ok else check.message}")

    # The same map with another query, and in the paper's mode with its own repulsions.
    other = homotopath.plan(args.map, start=(3, 5), goal=(17, 13))
    print(f"from (3, 5) to (17, 13): {other.reason}, length {other.length:.3f}")

    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        ax = homotopath.plot(args.map, result)
        ax.figure.savefig(args.png, dpi=110, bbox_inches="tight")
        print(f"wrote {args.png}")
    return 0 if result.success and check.ok and other.success else 1


if __name__ == "__main__":
    sys.exit(main())
