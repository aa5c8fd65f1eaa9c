#!/usr/bin/env python3
"""Whole-process wall time of homotopath commands against an empty C program's.

    bench/process_start.py [--runs N] [--cli build/bin/homotopath] [--map maps/indoor-room.json]

Compiles `int main(void){return 0;}` with cc, then runs, interleaved N times each: the
empty program, `homotopath --version`, `homotopath plan MAP -o FILE` (no pictures) and
`homotopath plan MAP -o FILE --png FILE` (the render module loaded). Prints each
command's median wall time and its median excess over the empty program (the excess of
each round, so that a drift of the machine's speed moves both alike).
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def wall_ms(command):
    begin = time.perf_counter()
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return (time.perf_counter() - begin) * 1000


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=300)
    parser.add_argument("--cli", default="build/bin/homotopath")
    parser.add_argument("--map", default="maps/indoor-room.json")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be >= 1")
    if not os.access(args.cli, os.X_OK):
        parser.error(args.cli + " is not an executable")
    with tempfile.TemporaryDirectory() as tmp:
        empty = os.path.join(tmp, "empty")
        source = empty + ".c"
        with open(source, "w") as f:
            f.write("int main(void) { return 0; }\n")
        subprocess.run(["cc", "-O2", source, "-o", empty], check=True)
        result, picture = os.path.join(tmp, "r.json"), os.path.join(tmp, "p.png")
        commands = {
            "empty C program": [empty],
            "homotopath --version": [args.cli, "--version"],
            "homotopath plan (no pictures)": [args.cli, "plan", args.map, "-o", result],
            "homotopath plan --png": [args.cli, "plan", args.map, "-o", result, "--png", picture],
        }
        for command in commands.values():  # one untimed run each: the files in the page cache
            wall_ms(command)
        times = {name: [] for name in commands}
        for _ in range(args.runs):
            for name, command in commands.items():
                times[name].append(wall_ms(command))
    base = times["empty C program"]
    print("%-32s %10s %14s" % ("command", "median ms", "excess ms"))
    for name, t in times.items():
        excess = statistics.median(a - b for a, b in zip(t, base))
        print("%-32s %10.2f %14.2f" % (name, statistics.median(t), excess))
    return 0


if __name__ == "__main__":
    sys.exit(main())
