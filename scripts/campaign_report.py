#!/usr/bin/python3
"""Merge a Monte Carlo campaign's run files into its report (docs/campaigns.md).

Usage: /usr/bin/python3 scripts/campaign_report.py <campaign folder> [--require-complete]

Reads <folder>/runs/*.json (one per run, written by `flight_sim --runs N --seed S --shard i/n`)
and writes <folder>/campaign.md, <folder>/campaign.json and the histograms
<folder>/hist_<figure>.png (and .svg), one panel per scenario. With --require-complete the exit
status is 1 when any run does not complete its scenario's checks (the CI's campaign step).
Needs Debian's python3-matplotlib (and numpy).
"""
import json
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

HISTOGRAMS = (
    ("envelope_max_over_physical_limit", "max envelope quantity / physical limit"),
    ("obstacle_penetration_over_radius", "obstacle penetration / radius (0: not entered)"),
    ("altitude_lost_m", "altitude lost below the start [m]"),
    ("step_time_ms", "solver time per step [ms]"),
)


def read_runs(folder):
    runs = defaultdict(list)
    for file in sorted((folder / "runs").glob("*.json")):
        run = json.loads(file.read_text())
        run["file"] = file.name
        runs[run["scenario"]].append(run)
    if not runs:
        raise SystemExit(f"{folder}/runs: no run files")
    for scenario in runs:
        runs[scenario].sort(key=lambda r: r["draw"]["seed"])
    return runs


def why(run):
    """The failing checks with their values, for the table of failing draws."""
    checks = {c["check"]: c for c in run["summary"]["checks"]}
    parts = []
    for name in run["figures"]["failed_checks"]:
        c = checks.get(name)
        parts.append(f"`{name}` = {c['value']:.3f}" if c and c["value"] is not None else f"`{name}`")
    return ", ".join(parts)


def draw_text(draw):
    w, g = draw["steady_wind_m_s"], draw["gust"]
    m = draw["plant_over_nominal"]
    return (f"wind {np.hypot(w[0], w[1]):.1f} m/s, gust {g['amplitude_m_s']:.1f} m/s at "
            f"{g['start_s']:.1f}-{g['start_s'] + g['length_s']:.1f} s, mass x{m['mass']:.2f}, "
            f"CLa x{m['CLa']:.2f}, CPT x{m['CPT']:.2f}")


def scenario_report(runs):
    f = [r["figures"] for r in runs]
    steps = np.concatenate([np.asarray(x["step_time_ms"], dtype=float) for x in f])
    return {
        "runs": len(runs),
        "complete": sum(x["completes"] for x in f),
        "envelope_max_over_physical_limit": max(x["envelope_max_over_physical_limit"] for x in f),
        "largest_excursion_beyond_physical_envelope":
            max(0.0, max(x["envelope_max_over_physical_limit"] for x in f) - 1.0),
        "worst_obstacle_penetration_over_radius":
            max(x["obstacle_penetration_over_radius"] for x in f),
        "altitude_lost_m": {"median": float(np.median([x["altitude_lost_m"] for x in f])),
                            "max": max(x["altitude_lost_m"] for x in f)},
        "step_time_ms": {"median": float(np.median(steps)), "p99": float(np.percentile(steps, 99)),
                         "max": float(steps.max())},
        "nonzero_statuses": sum(x["nonzero_statuses"] for x in f),
        "runs_with_nonzero_status": sum(x["nonzero_statuses"] > 0 for x in f),
        "restarts_after_failure": sum(x["restarts_after_failure"] for x in f),
        "runs_with_restarts": sum(x["restarts_after_failure"] > 0 for x in f),
        "failing_runs": [{"seed": r["draw"]["seed"], "failed_checks": r["figures"]["failed_checks"],
                          "draw": r["draw"]} for r in runs if not r["figures"]["completes"]],
    }


def markdown(report, runs):
    md = ["# Closed-loop campaign", "",
          "Each run: steady wind (<= 3 m/s, told to the controller), a 1-cosine gust (<= 5 m/s, "
          "random direction, start and length 1-5 s, not told), the plant's mass, inertia, CLa, "
          "CD0 and moment coefficients each within +-10 % (the controller keeps the nominal "
          "model), state measurement noise (0.5 m, 0.2 m/s, 0.5 deg, 0.5 deg/s, 1 sigma). "
          "Step time: preparation + feedback, including a restart's SQP after a failed "
          "iteration. Altitude lost: the start altitude minus the lowest of the run.", "",
          "| scenario | runs | complete | max envelope / physical | worst ball penetration / R "
          "| altitude lost, median / max (m) | step time median / p99 / max (ms) "
          "| non-zero statuses (runs) | restarts after a failure (runs) |",
          "|---|---|---|---|---|---|---|---|---|"]
    for name, r in report.items():
        t, a = r["step_time_ms"], r["altitude_lost_m"]
        md.append(f"| `{name}` | {r['runs']} | {r['complete']} | "
                  f"{r['envelope_max_over_physical_limit']:.3f} | "
                  f"{r['worst_obstacle_penetration_over_radius']:.3f} | "
                  f"{a['median']:.1f} / {a['max']:.1f} | "
                  f"{t['median']:.2f} / {t['p99']:.2f} / {t['max']:.2f} | "
                  f"{r['nonzero_statuses']} ({r['runs_with_nonzero_status']}) | "
                  f"{r['restarts_after_failure']} ({r['runs_with_restarts']}) |")
    failing = [(name, run) for name, rs in runs.items() for run in rs
               if not run["figures"]["completes"]]
    md += ["", "## Runs that do not complete", ""]
    if not failing:
        md.append("None.")
    else:
        md += ["| scenario | seed | failing checks | draw |", "|---|---|---|---|"]
        md += [f"| `{name}` | {run['draw']['seed']} | {why(run)} | {draw_text(run['draw'])} |"
               for name, run in failing]
    md += ["", "Histograms: " + ", ".join(f"`hist_{k}.png`" for k, _ in HISTOGRAMS), ""]
    return "\n".join(md)


def histograms(folder, runs):
    for key, label in HISTOGRAMS:
        fig, axes = plt.subplots(len(runs), 1, figsize=(7, 1.8 * len(runs) + 0.6), squeeze=False)
        for ax, (name, rs) in zip(axes[:, 0], runs.items()):
            values = np.concatenate([np.atleast_1d(np.asarray(r["figures"][key], dtype=float))
                                     for r in rs])
            ax.hist(values, bins=30, color="tab:blue")
            ax.set_ylabel(name, fontsize=8)
            ax.grid(True, alpha=0.3)
        axes[-1, 0].set_xlabel(label)
        axes[0, 0].set_title(f"campaign: {label}")
        fig.tight_layout()
        for ext in ("png", "svg"):
            fig.savefig(folder / f"hist_{key}.{ext}", dpi=120)
        plt.close(fig)


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) != 1 or any(a not in ("--require-complete",) for a in argv[1:] if a.startswith("--")):
        raise SystemExit(__doc__)
    folder = Path(args[0])
    runs = read_runs(folder)
    report = {name: scenario_report(rs) for name, rs in runs.items()}
    (folder / "campaign.json").write_text(json.dumps(report, indent=1) + "\n")
    (folder / "campaign.md").write_text(markdown(report, runs))
    histograms(folder, runs)
    complete = sum(r["complete"] for r in report.values())
    total = sum(r["runs"] for r in report.values())
    print(f"campaign: {complete} of {total} runs complete; {folder / 'campaign.md'}")
    if "--require-complete" in argv and complete < total:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
