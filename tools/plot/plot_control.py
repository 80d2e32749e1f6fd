#!/usr/bin/python3
"""Plots closed-loop runs written by `aqua control --out` or `aqua compare-controllers --out-dir`.

    plot_control.py RUN.csv [RUN2.csv ...] OUT.png --tracked NAME [--labels A,B,...] [--title T]

RUN.csv: the closed_loop_csv() columns: t, the state X,Y,Z,phi,theta,psi,u,v,w,p,q,r, the reference
u_d..r_d, x_d..psi_d, the commanded force f_X,f_Y,f_Z,f_K,f_M,f_N, then paddle commands and
diagnostics (not plotted). NAME is the tracked state column (u for the surge maneuvers, phi or
theta for the attitude ones); its reference is NAME_d (x_d, y_d, z_d for X, Y, Z).

One run: four panels sharing t: the tracked variable and its reference, the tracking error
(tracked - reference), the commanded forces f_X, f_Y, f_Z and the moments f_K, f_M, f_N.
Several runs (a comparison): three panels, one colour per run with the --labels legend: the tracked
variable of every run over the reference of the first, the errors, and the force component that
drives the tracked variable (f_X for u or X, f_K for phi or p, ...).

Exit codes: 0 ok, 2 bad input (missing file, missing column, not a number), 3 matplotlib missing,
1 other failures; one line on stderr. The PNG is written atomically.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import ArgumentParser, InputError, import_pyplot, read_csv_rows, run, save_atomically, check_output_path  # noqa: E402

# The tracked state column -> (its reference column, the force column driving it, unit).
TRACKED = {
    "X": ("x_d", "f_X", "m"), "Y": ("y_d", "f_Y", "m"), "Z": ("z_d", "f_Z", "m"),
    "phi": ("phi_d", "f_K", "rad"), "theta": ("theta_d", "f_M", "rad"),
    "psi": ("psi_d", "f_N", "rad"),
    "u": ("u_d", "f_X", "m/s"), "v": ("v_d", "f_Y", "m/s"), "w": ("w_d", "f_Z", "m/s"),
    "p": ("p_d", "f_K", "rad/s"), "q": ("q_d", "f_M", "rad/s"), "r": ("r_d", "f_N", "rad/s"),
}
FORCES = ["f_X", "f_Y", "f_Z"]
MOMENTS = ["f_K", "f_M", "f_N"]


def read_run(path, needed):
    """The columns `needed` of a run CSV as lists of floats."""
    rows = read_csv_rows(path, "a header line")
    header = [c.strip() for c in rows[0]]
    missing = [c for c in needed if c not in header]
    if missing:
        raise InputError(f"{path}:1: no column {', '.join(missing)} (is it an `aqua control` run?)")
    index = {c: header.index(c) for c in needed}
    data = {c: [] for c in needed}
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{number}: expected {len(header)} values, got {len(row)}")
        for c in needed:
            try:
                value = float(row[index[c]])
            except ValueError:
                raise InputError(f"{path}:{number}: {c}: not a number: {row[index[c]]!r}")
            if not math.isfinite(value):
                raise InputError(f"{path}:{number}: {c}: not finite")
            data[c].append(value)
    if len(data["t"]) < 2:
        raise InputError(f"{path}: needs at least two rows")
    return data


def plot_single(plt, run, name, reference, unit, label):
    fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    t = run["t"]
    axes[0].plot(t, run[name], label=f"{name} ({label})" if label else name)
    axes[0].plot(t, run[reference], "k--", label=reference)
    axes[0].set_ylabel(f"{name} ({unit})")
    axes[0].legend(loc="best")
    axes[1].plot(t, [a - b for a, b in zip(run[name], run[reference])])
    axes[1].axhline(0.0, color="0.6", linewidth=0.8)
    axes[1].set_ylabel(f"error ({unit})")
    for c in FORCES:
        axes[2].plot(t, run[c], label=c)
    axes[2].set_ylabel("force (N)")
    axes[2].legend(loc="best")
    for c in MOMENTS:
        axes[3].plot(t, run[c], label=c)
    axes[3].set_ylabel("moment (N m)")
    axes[3].legend(loc="best")
    return fig, axes


def plot_overlay(plt, runs, labels, name, reference, force, unit):
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    for run, label in zip(runs, labels):
        line, = axes[0].plot(run["t"], run[name], label=label)
        axes[1].plot(run["t"], [a - b for a, b in zip(run[name], run[reference])],
                     color=line.get_color(), label=label)
        axes[2].plot(run["t"], run[force], color=line.get_color(), label=label)
    axes[0].plot(runs[0]["t"], runs[0][reference], "k--", label=reference)
    axes[0].set_ylabel(f"{name} ({unit})")
    axes[0].legend(loc="best")
    axes[1].axhline(0.0, color="0.6", linewidth=0.8)
    axes[1].set_ylabel(f"error ({unit})")
    axes[2].set_ylabel(f"{force} ({'N' if force in FORCES else 'N m'})")
    return fig, axes


def main():
    parser = ArgumentParser(description="Plot closed-loop runs of `aqua control`.")
    parser.add_argument("files", nargs="+", help="RUN.csv [RUN2.csv ...] OUT.png")
    parser.add_argument("--tracked", required=True, help="the tracked state column (u, phi, ...)")
    parser.add_argument("--labels", default="", help="comma-separated legend labels, one per run")
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    if len(args.files) < 2:
        raise InputError("give at least one run CSV and the output PNG")
    *inputs, output = args.files
    if args.tracked not in TRACKED:
        raise InputError(f"--tracked: unknown column {args.tracked!r} "
                         f"(one of {', '.join(TRACKED)})")
    labels = [s for s in args.labels.split(",")] if args.labels else []
    if labels and len(labels) != len(inputs):
        raise InputError(f"--labels: {len(labels)} labels for {len(inputs)} runs")
    if not labels:
        labels = [os.path.splitext(os.path.basename(p))[0] for p in inputs]
    check_output_path(output)
    reference, force, unit = TRACKED[args.tracked]
    needed = ["t", args.tracked, reference] + FORCES + MOMENTS
    runs = [read_run(p, needed) for p in inputs]
    plt = import_pyplot()
    if len(runs) == 1:
        fig, axes = plot_single(plt, runs[0], args.tracked, reference, unit, labels[0])
    else:
        fig, axes = plot_overlay(plt, runs, labels, args.tracked, reference, force, unit)
    axes[-1].set_xlabel("t (s)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    save_atomically(fig, output)


if __name__ == "__main__":
    run(main)
