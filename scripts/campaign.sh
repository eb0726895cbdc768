#!/usr/bin/env bash
# A seeded Monte Carlo campaign on this machine (docs/campaigns.md): the shards of
# `flight_sim --runs N --seed S --shard i/n` in parallel with GNU parallel, then the merge into
# <out>/campaign.md, campaign.json and the histograms.
# Usage: scripts/campaign.sh [--runs N] [--seed S] [--shards n] [--jobs j]
#                            [--scenario name[,name...]|all] [--out folder] [--require-complete]
# N runs of each scenario (seeds S..S+N-1), each scenario split into n shards; the jobs are the
# (scenario, shard) pairs, j at a time.
# Needs a built flight_sim (cmake --build build --target flight_sim), GNU parallel, /usr/bin/python3.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=8 seed=1 shards=2 jobs=$(nproc) scenario=all out=out/campaign require=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --require-complete) require=--require-complete; shift ;;
    *) echo "campaign.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
sim=${FLIGHT_SIM:-build/apps/flight_sim/flight_sim}
[[ -x $sim ]] || { echo "campaign.sh: no $sim (build the flight_sim target first)" >&2; exit 2; }
rm -rf "$out/runs"
mkdir -p "$out"
# A failing shard (a crash, not a failing run) stops the campaign (parallel's exit status).
[[ $scenario == all ]] && scenario=uturn,flip,aileron-failure,obstacles,obstacles-late
parallel --jobs "$jobs" --halt now,fail=1 --line-buffer \
  "$sim" --scenario {1} --scenarios-dir sim/scenarios --out "$out" \
  --runs "$runs" --seed "$seed" --shard {2}/"$shards" ::: ${scenario//,/ } ::: $(seq 1 "$shards")
/usr/bin/python3 scripts/campaign_report.py "$out" $require
