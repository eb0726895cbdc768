#!/usr/bin/env python3
"""Medians and ratios from ocpgen_bench's JSON output (docs/performance.md).

  ocpgen_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \\
      --benchmark_out=FILE.json --benchmark_out_format=json
  summarise.py FILE.json [FILE2.json ...]

Prints, per file, a Markdown table of each benchmark's median CPU and wall time (microseconds)
with its counters, then the ratios measured within that run: Ipopt's warm solve over the RTI
step, each horizon's step, preparation, feedback and QP over N = 20's, and each standard RTI
phase over the advanced-step scheme's. With several files
(one per instruction set, the same program), also each median over the first file's.
"""
import json
import sys


def medians(path):
    with open(path) as f:
        run = json.load(f)
    rows = {}
    for b in run["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        counters = {k: v for k, v in b.items() if k not in KNOWN}
        if "us_per_iteration" in counters:  # an inverted rate: seconds in the JSON
            counters["us_per_iteration"] *= 1e6
        rows[b["run_name"]] = (b["cpu_time"] * scale, b["real_time"] * scale, counters)
    return run["context"], rows


KNOWN = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
         "threads", "aggregate_name", "aggregate_unit", "iterations", "real_time", "cpu_time",
         "time_unit", "repetition_index"}


def ratio(rows, a, b):
    if a in rows and b in rows:
        print(f"| {a} / {b} | {rows[a][0] / rows[b][0]:.2f} |")


def table(path):
    context, rows = medians(path)
    print(f"## {path}\n")
    print(f"{context.get('num_cpus')} CPUs at {context.get('mhz_per_cpu')} MHz, load average "
          f"{', '.join(f'{x:.2f}' for x in context.get('load_avg', []))}\n")
    print("| benchmark | CPU time, median (us) | wall time, median (us) | counters |")
    print("|---|---|---|---|")
    for name, (cpu, real, counters) in rows.items():
        shown = ", ".join(f"{k} {v:.3g}" for k, v in sorted(counters.items()))
        print(f"| {name} | {cpu:,.1f} | {real:,.1f} | {shown} |")
    print("\n| ratio of CPU-time medians, this run | |")
    print("|---|---|")
    ratio(rows, "BM_Ipopt_Solve/aircraft", "BM_RTI_Step/aircraft")
    for phase in ("Step", "Preparation", "Feedback"):
        for n in ("N50", "N100"):
            ratio(rows, f"BM_RTI_{phase}/aircraft_{n}", f"BM_RTI_{phase}/aircraft")
    for n in ("N50", "N100"):
        ratio(rows, f"BM_QP/aircraft_{n}", "BM_QP/aircraft_N20")
    for phase in ("Step", "Preparation", "Feedback"):
        ratio(rows, f"BM_RTI_{phase}/aircraft", f"BM_RTI_{phase}/aircraft_advanced_step")
    print()
    return rows


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    runs = [(path, table(path)) for path in sys.argv[1:]]
    if len(runs) > 1:
        base_path, base = runs[0]
        print(f"## CPU-time medians over {base_path}'s (separate runs)\n")
        print("| benchmark | " + " | ".join(path for path, _ in runs[1:]) + " |")
        print("|---|" + "---|" * (len(runs) - 1))
        for name in base:
            cells = [f"{rows[name][0] / base[name][0]:.2f}" if name in rows else "-" for _, rows in runs[1:]]
            print(f"| {name} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
