#!/usr/bin/env python3
"""Markdown tables of the medians in a homotopath_bench JSON file (docs/benchmarks.md).

Usage: bench/summarise.py BENCH.json
Needs the run to have used --benchmark_repetitions=N (N >= 2) so that medians exist.
"""
import json
import re
import sys


def load(path):
    with open(path) as f:
        data = json.load(f)
    med = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") == "median":
            med[b["run_name"]] = b
    return data["context"], med


def us(b):
    """Real and CPU time of a benchmark in microseconds."""
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
    return b["real_time"] * scale, b["cpu_time"] * scale


def ns(b):
    r, c = us(b)
    return r * 1e3, c * 1e3


def fit(xs, ys):
    """Least-squares line y = a + s x and its R^2."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    s = sxy / sxx
    a = my - s * mx
    ss_res = sum((y - a - s * x) ** 2 for x, y in zip(xs, ys))
    ss_tot = sum((y - my) ** 2 for y in ys)
    return a, s, 1 - ss_res / ss_tot


def ok(v, target):
    return "yes" if v < target else f"**no** ({v:.3g} vs {target:g})"


def main():
    ctx, med = load(sys.argv[1])
    print(f"Run: {ctx.get('date')}, {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
          f"load average {', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}\n")

    print("### Whole plans (homotopath::plan, including the exact path check)\n")
    print("| benchmark | real µs | CPU µs | success | steps | Newton its | CPU µs/step |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    names = ["BM_WorkedExample"] + sorted(k for k in med if k.startswith("BM_Map/"))
    for name in names:
        if name not in med:
            continue
        b = med[name]
        r, c = us(b)
        steps = b.get("steps", 0)
        print(f"| {name} | {r:.1f} | {c:.1f} | {int(b.get('success', 0))} | {int(steps)} | "
              f"{int(b.get('newton', 0))} | {c / steps if steps else 0:.3f} |")
    print()

    print("### Plan time against the number of random circles (Fig. 24a)\n")
    print("| circles | fixed: CPU µs | ok | steps | variable: CPU µs | ok | steps | "
          "variable / fixed (time) | fixed vs n=10 | variable vs n=10 |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    rows = {}
    for k, b in med.items():
        m = re.match(r"BM_RandomCircles/n:(\d+)/variable:(\d)", k)
        if m:
            rows.setdefault(int(m.group(1)), {})[int(m.group(2))] = b
    base = rows.get(10, {})
    succ = [0, 0]
    for n in sorted(rows):
        f, v = rows[n].get(0), rows[n].get(1)
        if not (f and v):
            continue
        fc, vc = us(f)[1], us(v)[1]
        succ[0] += int(f.get("success", 0))
        succ[1] += int(v.get("success", 0))
        lab = lambda b: "yes" if b.get("success") else (b.get("label") or "no")
        print(f"| {n} | {fc:.1f} | {lab(f)} | {int(f['steps'])} | {vc:.1f} | {lab(v)} | "
              f"{int(v['steps'])} | {vc / fc:.2f} | {fc / us(base[0])[1]:.2f} | "
              f"{vc / us(base[1])[1]:.2f} |")
    print(f"\nSuccesses: fixed {succ[0]}/{len(rows)}, variable {succ[1]}/{len(rows)}.\n")

    print("### Time per Newton iteration against the number of obstacles (Fig. 34)\n")
    series = ["BM_FieldEvaluate", "BM_NewtonIteration", "BM_CorrectOneIteration"]
    print("| obstacles | " + " | ".join(f"{s[3:]} CPU ns | vs n=10" for s in series) + " |")
    print("|---:|" + "---:|---:|" * len(series))
    ns_by = {s: {} for s in series}
    for k, b in med.items():
        m = re.match(r"(BM_\w+)/n:(\d+)$", k)
        if m and m.group(1) in ns_by:
            ns_by[m.group(1)][int(m.group(2))] = ns(b)[1]
    for n in sorted(ns_by[series[0]]):
        cells = []
        for s in series:
            t = ns_by[s].get(n)
            cells.append(f"{t:.1f} | {t / ns_by[s][10]:.2f}" if t else " | ")
        print(f"| {n} | " + " | ".join(cells) + " |")
    print()
    for s in series:
        xs = sorted(ns_by[s])
        if len(xs) > 2:
            a, sl, r2 = fit(xs, [ns_by[s][x] for x in xs])
            print(f"- {s}: {a:.1f} ns + {sl:.3f} ns × n (least squares over n = 10…200, "
                  f"R² = {r2:.4f})")
    ell = {int(re.search(r"n:(\d+)", k).group(1)): ns(b)[1] for k, b in med.items()
           if k.startswith("BM_FieldEvaluateSuperEllipses/")}
    if ell:
        print("- BM_FieldEvaluateSuperEllipses (eta = 2): " +
              ", ".join(f"n = {n}: {t:.1f} ns" for n, t in sorted(ell.items())))
    print()

    print("### Targets\n")
    print("| target | measured (median CPU time) | met |")
    print("|---|---:|---|")
    if "BM_WorkedExample" in med:
        c = us(med["BM_WorkedExample"])[1]
        print(f"| worked example < 50 µs per plan | {c:.1f} µs | {ok(c, 50)} |")
    for mode in (0, 1):
        if 200 in rows and mode in rows[200]:
            c = us(rows[200][mode])[1]
            print(f"| 200 random circles < 1 ms per plan ({'variable' if mode else 'fixed'} "
                  f"radius) | {c:.0f} µs | {ok(c, 1000)} |")
    if "BM_Map/random-circles-200" in med:
        c = us(med["BM_Map/random-circles-200"])[1]
        print(f"| maps/random-circles-200.json < 1 ms per plan | {c:.0f} µs | {ok(c, 1000)} |")
    if 200 in ns_by["BM_NewtonIteration"]:
        t = ns_by["BM_NewtonIteration"][200]
        print(f"| one Newton iteration at 200 obstacles < 0.5 µs | {t:.0f} ns | {ok(t, 500)} |")


if __name__ == "__main__":
    main()
