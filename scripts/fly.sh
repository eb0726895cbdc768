#!/usr/bin/env bash
# The main job: installs what is missing, builds ocpgen, generates the aircraft solver from
# models/aircraft.ocp, flies the four scenarios in closed loop and writes figures and a summary.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target ocpgen
# Regenerate into a scratch folder and build the simulator against it, so the run always uses the
# model file as it is now (generated/aircraft is the committed copy; a test keeps the two equal).
./build/generator/ocpgen generate models/aircraft.ocp -o build/generated/aircraft
cmake -S . -B build -DOCPGEN_GENERATED_DIR="$PWD/build/generated"
cmake --build build -j"$(nproc)" --target flight_sim
./build/examples/flight/flight_sim --scenario all --scenarios-dir examples/scenarios --out "$out"
for run in "$out"/*/; do
  /usr/bin/python3 scripts/plot_scenario.py "$run"
done
echo "figures: $out/<scenario>/*.png; summary: $out/summary.md and $out/summary.json"
