#!/usr/bin/python3
"""Plots Floquet multipliers in the complex plane against the unit circle.

    plot_multipliers.py EXPONENTS.json OUT.png [--title T]

EXPONENTS.json is what `floquet exponents MODEL --json` prints: `multipliers` is a list of
[re, im] (null entries, multipliers beyond the double range, are left out and counted in the
title); `verdicts` (stable|marginal|unstable per multiplier), `model` and `stability` are used
when present. Without verdicts a multiplier is marked unstable when |multiplier| > 1.

Exit codes: 0 ok, 2 bad input, 3 matplotlib missing, 1 other failures; one line on stderr. The
PNG is written atomically.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import ArgumentParser, InputError, check_output_path, import_pyplot, run, save_atomically  # noqa: E402

COLOURS = {"stable": "tab:green", "marginal": "tab:orange", "unstable": "tab:red"}


def read_multipliers(path):
    try:
        with open(path) as f:
            document = json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise InputError(f"{path}: not JSON: {e}")
    if not isinstance(document, dict) or "multipliers" not in document:
        raise InputError(f"{path}: no key 'multipliers' (expected the output of "
                         "`floquet exponents --json`)")
    raw = document["multipliers"]
    if not isinstance(raw, list) or not raw:
        raise InputError(f"{path}: multipliers: expected a non-empty list of [re, im]")
    verdicts = document.get("verdicts")
    if verdicts is not None and (not isinstance(verdicts, list) or len(verdicts) != len(raw)
                                 or any(v not in COLOURS for v in verdicts)):
        raise InputError(f"{path}: verdicts: expected one of stable|marginal|unstable per "
                         "multiplier")
    points, marks, left_out = [], [], 0
    for i, z in enumerate(raw):
        if (not isinstance(z, list) or len(z) != 2
                or not all(v is None or isinstance(v, (int, float)) for v in z)):
            raise InputError(f"{path}: multipliers[{i}]: expected [re, im]")
        if z[0] is None or z[1] is None or not all(math.isfinite(v) for v in z):
            left_out += 1
            continue
        value = complex(z[0], z[1])
        points.append(value)
        if verdicts is not None:
            marks.append(verdicts[i])
        else:
            marks.append("unstable" if abs(value) > 1.0 else "stable")
    return document, points, marks, left_out


def main():
    parser = ArgumentParser(description="Plot Floquet multipliers against the unit "
                                     "circle.")
    parser.add_argument("exponents", metavar="EXPONENTS.json")
    parser.add_argument("out", metavar="OUT.png")
    parser.add_argument("--title", help="figure title (default: model and stability)")
    args = parser.parse_args()
    check_output_path(args.out)
    document, points, marks, left_out = read_multipliers(args.exponents)
    plt = import_pyplot()
    import numpy as np

    fig, ax = plt.subplots(figsize=(6.5, 6.0))
    t = np.linspace(0.0, 2.0 * math.pi, 721)
    ax.plot(np.cos(t), np.sin(t), color="black", linewidth=1.0, label="unit circle")
    ax.axhline(0.0, color="grey", linewidth=0.5)
    ax.axvline(0.0, color="grey", linewidth=0.5)
    for verdict in ("stable", "marginal", "unstable"):
        chosen = [z for z, m in zip(points, marks) if m == verdict]
        if chosen:
            ax.scatter([z.real for z in chosen], [z.imag for z in chosen], s=60,
                       marker="x" if verdict == "unstable" else "o", color=COLOURS[verdict],
                       label=f"{verdict} ({len(chosen)})", zorder=3, linewidths=2.0)
    extent = max([1.25] + [1.1 * abs(z) for z in points])
    ax.set_xlim(-extent, extent)
    ax.set_ylim(-extent, extent)
    ax.set_aspect("equal")
    ax.set_xlabel("Re(multiplier)")
    ax.set_ylabel("Im(multiplier)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize="small", framealpha=0.8)
    if args.title:
        title = args.title
    else:
        title = f"Floquet multipliers of {document.get('model') or '(unnamed)'}"
        if isinstance(document.get("stability"), str):
            title += f": {document['stability']}"
        if left_out:
            title += f" ({left_out} beyond the double range not shown)"
    ax.set_title(title, fontsize="medium")
    fig.tight_layout()
    save_atomically(fig, args.out)
    plt.close(fig)


if __name__ == "__main__":
    run(main)
