#!/usr/bin/env python3
"""CI's benchmark smoke run: every Google Benchmark of homotopath_bench for a minimal time,
then the checks that make it a test: every benchmark ran without an error, the families
that must be there are there, and every plan the benchmarks time that must succeed did
(its `success` counter is 1).

    scripts/check-bench-smoke.py build/bin/homotopath_bench

BM_RandomCircles is exempt from the success check: it times paper mode with the paper's
fixed repulsions on random maps (Fig. 24a), where some maps fail by design; its time is
the measurement. Exit code 0 when every check passes, 1 otherwise.
"""
import json
import subprocess
import sys

REQUIRED_FAMILIES = ["BM_FieldEvaluate", "BM_NewtonIteration", "BM_WorkedExample",
                     "BM_RandomCircles", "BM_AutoCrowded", "BM_ComparisonMap"]
SUCCESS_EXEMPT = ["BM_RandomCircles"]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run = subprocess.run([argv[1], "--benchmark_min_time=0.01", "--benchmark_format=json"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stderr, file=sys.stderr)
        print(f"bench smoke: {argv[1]} exited with {run.returncode}", file=sys.stderr)
        return 1
    benchmarks = json.loads(run.stdout)["benchmarks"]
    faults = []
    families = {b["name"].split("/")[0] for b in benchmarks}
    for family in REQUIRED_FAMILIES:
        if family not in families:
            faults.append(f"no benchmark of the family {family} ran")
    checked = 0
    for b in benchmarks:
        if b.get("error_occurred"):
            faults.append(f"{b['name']}: {b.get('error_message', 'error')}")
        family = b["name"].split("/")[0]
        if "success" in b and family not in SUCCESS_EXEMPT:
            checked += 1
            if b["success"] != 1:
                faults.append(f"{b['name']}: success counter {b['success']}")
    for f in faults:
        print("bench smoke: " + f, file=sys.stderr)
    print(f"bench smoke: {len(benchmarks)} benchmarks ran, {checked} success counters checked, "
          f"{len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
