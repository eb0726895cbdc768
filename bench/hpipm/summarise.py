#!/usr/bin/env python3
"""One line per horizon from hpipm_compare's JSON (--benchmark_format=json with repetitions):
ocpgen's median CPU time and iterations, then each HPIPM case's, its ratio ocpgen / HPIPM and its
largest first-control difference from ocpgen's solution.

Usage: summarise.py RESULT.json
"""
import json
import sys

CASES = ("speed_abs", "robust", "speed_abs_N/4", "speed_abs_N/2")


def main():
    runs = json.load(open(sys.argv[1]))["benchmarks"]
    median = {r["run_name"]: r for r in runs if r.get("aggregate_name") == "median"}
    for n in sorted({int(name.split("_N")[1].split("/")[0]) for name in median}):
        ours = median[f"BM_QP/aircraft_N{n}"]
        line = f"N = {n}: ocpgen {ours['cpu_time']:.0f} us ({ours['qp_iterations']:.0f} it)"
        for case in CASES:
            h = median[f"BM_HPIPM/aircraft_N{n}/{case}"]
            line += (f" | HPIPM {case} {h['cpu_time']:.0f} us ({h['qp_iterations']:.0f} it,"
                     f" ocpgen/HPIPM {ours['cpu_time'] / h['cpu_time']:.2f}, u0 diff {h['u0_difference']:.1e})")
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
