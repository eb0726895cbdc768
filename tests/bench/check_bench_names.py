#!/usr/bin/env python3
"""Checks that ocpgen_bench registers every benchmark name that docs/performance.md and the
scripts reading its output rely on (issue 18's list), by its --benchmark_list_tests output.

Usage: check_bench_names.py OCPGEN_BENCH
"""
import subprocess
import sys

REQUIRED = [
    "BM_RTI_Preparation/aircraft",
    "BM_RTI_Feedback/aircraft",
    "BM_RTI_Step/aircraft",
    "BM_QP/aircraft_N20",
    "BM_QP/aircraft_N50",
    "BM_Integrator/aircraft",
    "BM_Ipopt_Solve/aircraft",
    "BM_RTI_Step/aircraft_N50",
    "BM_RTI_Step/aircraft_N100",
    "BM_RTI_Preparation/aircraft_advanced_step",
    "BM_RTI_Feedback/aircraft_advanced_step",
    "BM_RTI_Step/aircraft_advanced_step",
]


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    listed = subprocess.run([sys.argv[1], "--benchmark_list_tests"], check=True, capture_output=True,
                            text=True).stdout.split()
    missing = [name for name in REQUIRED if name not in listed]
    for name in missing:
        print(f"ocpgen_bench does not list {name}")
    duplicated = sorted({name for name in listed if listed.count(name) > 1})
    for name in duplicated:
        print(f"ocpgen_bench lists {name} more than once")
    print(f"{len(listed)} benchmarks listed, {len(REQUIRED) - len(missing)} of {len(REQUIRED)} required names")
    return 1 if missing or duplicated else 0


if __name__ == "__main__":
    sys.exit(main())
