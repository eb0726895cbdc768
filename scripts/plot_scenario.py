#!/usr/bin/python3
"""Figures of one closed-loop run, like the paper's (Gros, Quirynen, Diehl 2012, Figs. 2-10).

Usage: /usr/bin/python3 scripts/plot_scenario.py <run folder> [<run folder> ...]

A run folder is what flight_sim writes per scenario (time_series.csv, run.json). Writes, as PNG
and SVG into the same folder:
  trajectory  the 3D path with its reference, the obstacles and attitude markers
  manoeuvre   top (x-y) and side (x-z) projections with equal axes, zoomed on the manoeuvre, the
              balls drawn to scale with the closest approach marked
  envelope    CL, e3'F, TR and |V| against time; physical limits solid, backed-off limits dashed
  actuator    (runs with a failure) the failed surface's rate and position with the shrinking bound
Needs Debian's python3-matplotlib (and numpy); no other package.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

MARKER_EVERY_S = 1.0  # attitude markers along the path
MARKER_SIZE_M = 12.0  # half-span of a marker's wing, fuselage length scales with it


def read_series(run_dir):
    with open(run_dir / "time_series.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{run_dir}/time_series.csv: no rows")
    return {key: np.array([float(r[key]) for r in rows]) for key in rows[0]}


def vec(series, prefix, axes=("x", "y", "z")):
    return np.stack([series[f"{prefix}_{a}"] for a in axes], axis=1)


def save(fig, run_dir, name):
    for ext in ("png", "svg"):
        fig.savefig(run_dir / f"{name}.{ext}", dpi=150, bbox_inches="tight")
    plt.close(fig)


def draw_sphere(ax, centre, radius, colour):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 30), np.linspace(0, np.pi, 16))
    ax.plot_surface(centre[0] + radius * np.cos(u) * np.sin(v),
                    centre[1] + radius * np.sin(u) * np.sin(v),
                    centre[2] + radius * np.cos(v), color=colour, alpha=0.25, linewidth=0)


def draw_attitude(ax, p, e1, e2, e3):
    """A stick aircraft: fuselage along e1, wing along e2, a fin along e3."""
    s = MARKER_SIZE_M
    for a, b, colour in ((p - 0.8 * s * e1, p + 0.8 * s * e1, "k"),
                         (p - s * e2, p + s * e2, "tab:red"),
                         (p - 0.8 * s * e1, p - 0.8 * s * e1 + 0.4 * s * e3, "tab:green")):
        ax.plot(*zip(a, b), color=colour, linewidth=1.2)


def plot_trajectory(run_dir, series, run):
    p = vec(series, "p")
    ref = vec(series, "ref_p")
    tracked = (series["position_weight"] > 0) & (series["level_flight"] == 0)
    fig = plt.figure(figsize=(9, 7))
    ax = fig.add_subplot(projection="3d")
    ax.plot(*p.T, color="tab:blue", label="aircraft")
    ref_masked = np.where(tracked[:, None], ref, np.nan)
    ax.plot(*ref_masked.T, color="tab:orange", linestyle="--", label="reference (tracked)")
    for k, obstacle in enumerate(run["obstacles"]):
        draw_sphere(ax, obstacle["centre"], obstacle["radius"], "tab:gray")
        ax.text(*obstacle["centre"], f"O{k + 1}")
    t = series["t"]
    next_marker = 0.0
    e1, e2, e3 = vec(series, "e1"), vec(series, "e2"), vec(series, "e3")
    for i in range(len(t)):
        if t[i] >= next_marker - 1e-9:
            draw_attitude(ax, p[i], e1[i], e2[i], e3[i])
            next_marker += MARKER_EVERY_S
    points = np.vstack([p, ref[tracked]] + [np.array(o["centre"]) for o in run["obstacles"]])
    lo, hi = np.nanmin(points, axis=0), np.nanmax(points, axis=0)
    centre, half = (lo + hi) / 2, max(np.max(hi - lo) / 2, 30.0)
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z (up) [m]")
    ax.set_title(f"{run['scenario']}: trajectory ({run['controller']})")
    ax.legend(loc="upper left")
    save(fig, run_dir, "trajectory")


def manoeuvre_window(series, run):
    """Samples of the manoeuvre: with obstacles, within 4 radii of a ball; otherwise where the
    attitude leaves straight and level flight along the initial heading (|e1 - e1(0)| or
    |e3 - 1z| above 0.2), padded by 1 s."""
    t = series["t"]
    p, e1, e3 = vec(series, "p"), vec(series, "e1"), vec(series, "e3")
    away = np.zeros_like(t, dtype=bool)
    for o in run["obstacles"]:
        away |= np.linalg.norm(p - np.array(o["centre"]), axis=1) < 4.0 * o["radius"]
    if not run["obstacles"]:
        away = (np.linalg.norm(e1 - e1[0], axis=1) > 0.2) | \
            (np.linalg.norm(e3 - np.array([0.0, 0.0, 1.0]), axis=1) > 0.2)
    if not away.any():
        return np.ones_like(t, dtype=bool)
    t0, t1 = t[away].min() - 1.0, t[away].max() + 1.0
    return (t >= t0) & (t <= t1)


def draw_projection(ax, series, run, window, axes, labels):
    """One projection (axes: the two coordinate indices) of the path in the window."""
    p, ref = vec(series, "p"), vec(series, "ref_p")
    a, b = axes
    tracked = (series["position_weight"] > 0) & (series["level_flight"] == 0) & window
    ax.plot(p[window, a], p[window, b], color="tab:blue", label="aircraft")
    ax.plot(np.where(tracked, ref[:, a], np.nan), np.where(tracked, ref[:, b], np.nan),
            color="tab:orange", linestyle="--", label="reference (tracked)")
    t = series["t"]
    for s in np.arange(np.ceil(t[window].min()), t[window].max() + 1e-9, 1.0):
        i = int(np.argmin(np.abs(t - s)))
        ax.plot(p[i, a], p[i, b], "k.", markersize=4)
        ax.annotate(f"{s:g} s", (p[i, a], p[i, b]), fontsize=6, xytext=(2, 2),
                    textcoords="offset points")
    for k, o in enumerate(run["obstacles"]):
        c = np.array(o["centre"])
        ax.add_patch(plt.Circle((c[a], c[b]), o["radius"], color="tab:gray", alpha=0.3))
        ax.add_patch(plt.Circle((c[a], c[b]), o["radius"], fill=False, color="tab:gray"))
        ax.annotate(f"O{k + 1}", (c[a], c[b]), ha="center", va="center", fontsize=8)
        d = np.linalg.norm(p - c, axis=1)
        i = int(np.argmin(d))
        ax.plot(p[i, a], p[i, b], "x", color="tab:red")
        ax.annotate(f"{d[i] / o['radius']:.2f} R", (p[i, a], p[i, b]), color="tab:red",
                    fontsize=7, xytext=(4, -10), textcoords="offset points")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.grid(True, alpha=0.3)


def plot_manoeuvre(run_dir, series, run):
    window = manoeuvre_window(series, run)
    fig, (top, side) = plt.subplots(2, 1, figsize=(9, 9))
    draw_projection(top, series, run, window, (0, 1), ("x [m]", "y [m]"))
    draw_projection(side, series, run, window, (0, 2), ("x [m]", "z (up) [m]"))
    t = series["t"][window]
    top.set_title(f"{run['scenario']}: the manoeuvre, t = {t.min():.1f}-{t.max():.1f} s, "
                  "top view (balls to scale)")
    side.set_title("side view")
    top.legend(loc="best", fontsize=8)
    save(fig, run_dir, "manoeuvre")


def plot_limits(ax, t, series, name):
    for suffix, style in (("max", "-"), ("min", "-"), ("max_backed_off", "--"),
                          ("min_backed_off", "--")):
        key = f"{name}_{suffix}"
        if key in series:
            ax.plot(t, series[key], color="tab:red", linestyle=style, linewidth=1)


def plot_envelope(run_dir, series, run):
    t = series["t"]
    panels = (("CL", "CL [-]", 1.0), ("e3F", "e3'F [kN]", 1e-3),
              ("TR", "roll torque TR [kN m]", 1e-3), ("airspeed", "|V| [m/s]", 1.0))
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for ax, (name, label, scale) in zip(axes, panels):
        ax.plot(t, scale * series[name], color="tab:blue")
        scaled = {k: scale * v for k, v in series.items() if k.startswith(name + "_")}
        plot_limits(ax, t, scaled, name)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_title(f"{run['scenario']}: flight envelope "
                      "(physical limits solid, backed-off dashed)")
    axes[-1].set_xlabel("t [s]")
    save(fig, run_dir, "envelope")


def plot_actuator(run_dir, series, run):
    i = run["failure"]["index"]
    names = {1: "aileron u1", 2: "elevator u2", 3: "rudder u3"}
    t = series["t"]
    bound = series[f"du_max_{i}"]
    fig, (rate, position) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    rate.step(t, series[f"du{i}_cmd"], where="post", color="tab:blue", label="commanded rate")
    rate.plot(t, series[f"du{i}_applied"], color="tab:green", linestyle=":", label="applied rate")
    rate.plot(t, bound, color="tab:red", label="rate bound")
    rate.plot(t, -bound, color="tab:red")
    rate.axvline(run["failure"]["time_s"], color="k", linestyle="--", linewidth=0.8)
    rate.set_ylabel(f"d{names[i].split()[1]}/dt [deg/s]")
    rate.legend(loc="upper right")
    rate.set_title(f"{run['scenario']}: {names[i]} fails at t = {run['failure']['time_s']:g} s")
    position.plot(t, series[f"u{i}"], color="tab:blue")
    for limit in (30.0, -30.0):
        position.axhline(limit, color="tab:red", linewidth=1)
    position.axvline(run["failure"]["time_s"], color="k", linestyle="--", linewidth=0.8)
    position.set_ylabel(f"{names[i].split()[1]} [deg]")
    position.set_xlabel("t [s]")
    for ax in (rate, position):
        ax.grid(True, alpha=0.3)
    save(fig, run_dir, "actuator")


def main(argv):
    if len(argv) < 2:
        raise SystemExit(__doc__)
    for folder in argv[1:]:
        run_dir = Path(folder)
        series = read_series(run_dir)
        run = json.loads((run_dir / "run.json").read_text())
        plot_trajectory(run_dir, series, run)
        plot_manoeuvre(run_dir, series, run)
        plot_envelope(run_dir, series, run)
        if run["failure"]:
            plot_actuator(run_dir, series, run)
        names = ["trajectory", "manoeuvre", "envelope"] + (["actuator"] if run["failure"] else [])
        print(f"figures: {', '.join(str(run_dir / (n + '.png')) for n in names)} (and .svg)")


if __name__ == "__main__":
    main(sys.argv)
