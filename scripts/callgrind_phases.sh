#!/usr/bin/env bash
# Callgrind instruction counts per phase of the aircraft's real-time iteration (N = 20) at
# ocpgen_bench's representative points of the U-turn (bench/ocpgen_bench): preparation, feedback,
# shift, the feedback's QP solved alone, one integrator interval, and the preparation and feedback
# of the advanced-step scheme (RtiScheme::advanced_step); the mean per call over the
# points, with the smallest and largest. For the build folder given, so that the same count can
# be read for each instruction set (one folder per OCPGEN_ISA: docs/building.md).
#   scripts/callgrind_phases.sh [BUILD_DIR]          (default: build)
# Valgrind has no AVX-512: a build for it (OCPGEN_ISA=avx512, or native on an AVX-512 machine)
# stops at the first AVX-512 instruction; generic, sse2 and avx2 builds run.
set -euo pipefail

build=${1:-build}
bench=$build/bench/ocpgen_bench/ocpgen_bench
if [[ ! -x $bench ]]; then
  echo "callgrind_phases.sh: no $bench (cmake --build $build --target ocpgen_bench)" >&2
  exit 2
fi
isa=$(sed -n 's/^OCPGEN_ISA:[A-Z]*=//p' "$build/CMakeCache.txt")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Instrumentation starts at the phases (the flight and the replays before them run natively
# fast); each phase is one dump between client requests (callgrind_phases.cpp).
if ! valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out/callgrind.out" \
    "$bench" --callgrind-phases >"$out/log" 2>&1; then
  cat "$out/log" >&2
  echo "callgrind_phases.sh: the run failed (an AVX-512 build? see above)" >&2
  exit 1
fi

python3 - "$out" "$build" "${isa:-generic}" <<'PY'
import glob
import os
import sys

out, build, isa = sys.argv[1:4]
phases = {}  # label -> list of instructions per call, one entry per point
for path in sorted(glob.glob(os.path.join(out, "callgrind.out*"))):
    label, total = None, None
    with open(path) as f:
        for line in f:
            prefix = "desc: Trigger: Client Request: "
            if line.startswith(prefix):
                label = line[len(prefix):].strip()
            elif line.startswith(("totals:", "summary:")):
                total = int(line.split()[1])
    if label is None or total is None:
        continue  # the dump at the program's end
    name, calls = label.rsplit(" ", 1)
    phases.setdefault(name, []).append(total / int(calls))

order = ["preparation", "feedback", "shift", "qp", "integrator", "advanced_step_preparation",
         "advanced_step_feedback"]
if sorted(phases) != sorted(order):
    sys.exit(f"callgrind_phases.sh: expected the phases {order}, found {sorted(phases)}")
points = len(phases["preparation"])
print(f"callgrind instructions per call, aircraft N = 20, {points} representative points of the U-turn")
print(f"build {build}, OCPGEN_ISA={isa}")
print()
print("| phase | mean | min | max |")
print("|---|---|---|---|")
for name in order:
    v = phases[name]
    print(f"| {name} | {sum(v) / len(v):,.0f} | {min(v):,.0f} | {max(v):,.0f} |")
PY
