#!/usr/bin/env bash
# The main job: installs what is missing, builds ocpgen, generates the aircraft solver from
# models/aircraft.ocp into generated/aircraft, flies the five scenarios in closed loop against the
# simulated plant and writes figures and a summary.  Usage: scripts/fly.sh [output folder]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target ocpgen
# Regenerate in place: identical bytes when generated/aircraft is in sync with the model (a test
# checks that), so the build below only recompiles what the model changed.
./build/generator/ocpgen generate models/aircraft.ocp -o generated/aircraft
cmake --build build -j"$(nproc)" --target flight_sim
./build/apps/flight_sim/flight_sim --scenario all --scenarios-dir sim/scenarios --out "$out"
/usr/bin/python3 scripts/plot_scenario.py "$out"/*/
echo "figures: $out/<scenario>/*.png (and .svg); summary: $out/summary.md and $out/summary.json"
