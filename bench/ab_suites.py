#!/usr/bin/env python3
"""Compare builds of homotopath_suite_bench on the same maps, robustly to machine noise.

Runs each given bench binary in turn, RUNS times, each with --csv; every map keeps its
smallest time_ms over the runs (the time a slow phase of the machine did not spoil), and
the script prints, per build, the solved count and the median / p95 of those times for
every suite, all maps and the 181-200-circle paper-random maps.

    bench/ab_suites.py RUNS BENCH[|ARG...] BENCH[|ARG...] ... [-- ARGS FOR ALL]

The column compared is time_ms (PlanResult::stats.time_ms), or the one the environment
variable AB_COLUMN names (wall_ms: the steady clock around plan(), the same span for
builds whose time_ms covered different phases).

A build is a path with optional arguments of its own after '|', e.g.
    bench/ab_suites.py 3 /tmp/old/homotopath_suite_bench \\
        'build/bin/homotopath_suite_bench|--repeat|1' -- --variants 1-3
"""
import csv
import os
import statistics
import subprocess
import sys
import tempfile


def percentile(values, p):
    """Nearest rank, as the suite bench prints it."""
    ordered = sorted(values)
    return ordered[max(0, min(len(ordered) - 1, int(p / 100 * (len(ordered) - 1) + 0.5)))]


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    runs = int(argv[1])
    column = os.environ.get('AB_COLUMN', 'time_ms')
    rest = argv[2:]
    common = []
    if '--' in rest:
        common = rest[rest.index('--') + 1:]
        rest = rest[:rest.index('--')]
    builds = rest
    best = {b: {} for b in builds}
    rows = {b: {} for b in builds}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, 'run.csv')
        for _ in range(runs):
            for b in builds:
                parts = b.split('|')
                subprocess.run([parts[0], '--csv', out] + parts[1:] + common,
                               stdout=subprocess.DEVNULL, check=True)
                with open(out) as f:
                    for row in csv.DictReader(f):
                        key = row['name']
                        best[b][key] = min(best[b].get(key, float('inf')), float(row[column]))
                        rows[b][key] = row
    groups = [('all', lambda r: True)]
    for suite in ['paper-random', 'dense-overlap', 'rooms', 'corridors', 'mixed']:
        groups.append((suite, lambda r, s=suite: r['suite'] == s))
    groups.append(('181-200 circles', lambda r: r['suite'] == 'paper-random' and
                   int(r['obstacles']) >= 181))
    for b in builds:
        r = rows[b]
        solved = sum(1 for k in r if r[k]['verified'] == '1')
        solvable = sum(1 for k in r if r[k]['solvable'] == '1')
        print('%s: solved %d of %d solvable' % (b, solved, solvable))
        for name, keep in groups:
            times = [best[b][k] for k in best[b] if keep(r[k])]
            if times:
                print('  %-16s median %8.3f ms  p95 %8.3f ms  (%d maps)' %
                      (name, statistics.median(times), percentile(times, 95), len(times)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
