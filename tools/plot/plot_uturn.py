#!/usr/bin/python3
"""Plots the U-turns written by `aqua uturn --plot`: for each track-line separation D, the flown
path of the optimum and of the semicircle over their desired paths (the thesis's Fig. 5-1 and
5-2: a quarter circle of radius R, a straight of D - 2R, a quarter circle; eq. 5.1).

    plot_uturn.py PATHS.csv OUT.png

PATHS.csv: columns label (optimum or semicircle), distance, radius, X, Y (m), one row per sample.

Exit codes: 0 ok, 2 bad input (missing file, missing column, not a number), 3 matplotlib missing,
1 other failures; one line on stderr. The PNG is written atomically.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import ArgumentParser, InputError, import_pyplot, read_csv_rows, run, save_atomically, check_output_path  # noqa: E402

COLUMNS = ("label", "distance", "radius", "X", "Y")


def read_paths(path):
    """{(distance, label): (radius, [X], [Y])} in file order."""
    table = read_csv_rows(path, f"a header line with the columns {', '.join(COLUMNS)}")
    header = [c.strip() for c in table[0]]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise InputError(f"{path}:1: missing column {missing[0]}")
    if len(table) < 2:
        raise InputError(f"{path}: no rows after the header")
    paths = {}
    for line, values in enumerate(table[1:], start=2):
        if len(values) != len(header):
            raise InputError(f"{path}:{line}: expected {len(header)} values, got {len(values)}")
        row = dict(zip(header, values))
        try:
            d, r, x, y = (float(row[c]) for c in ("distance", "radius", "X", "Y"))
        except (TypeError, ValueError):
            raise InputError(f"{path}:{line}: not a number")
        entry = paths.setdefault((d, row["label"]), (r, [], []))
        entry[1].append(x)
        entry[2].append(y)
    return paths


def desired_path(distance, radius, points=200):
    """The path of (5.1) from x = -2 m on the first track line to x = -8 m on the second."""
    xs, ys = [-2.0, 0.0], [0.0, 0.0]
    for k in range(points + 1):
        a = 0.5 * math.pi * k / points
        xs.append(radius * math.sin(a))
        ys.append(radius * (1 - math.cos(a)))
    for k in range(points + 1):
        a = 0.5 * math.pi * k / points
        xs.append(radius * math.cos(a))
        ys.append(distance - radius + radius * math.sin(a))
    xs.append(-8.0)
    ys.append(distance)
    return xs, ys


def main():
    parser = ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("paths")
    parser.add_argument("out")
    args = parser.parse_args()
    check_output_path(args.out)
    paths = read_paths(args.paths)
    plt = import_pyplot()
    fig, ax = plt.subplots(figsize=(11, 7))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    distances = sorted({d for d, _ in paths})
    for i, d in enumerate(distances):
        colour = colours[i % len(colours)]
        for label, style in (("optimum", "-"), ("semicircle", ":")):
            if (d, label) not in paths:
                continue
            radius, xs, ys = paths[(d, label)]
            px, py = desired_path(d, radius)
            ax.plot(px, py, style, color=colour, alpha=0.35, linewidth=3)
            ax.plot(xs, ys, style, color=colour, linewidth=1.2,
                    label=f"D = {d:g} m, {label} (R = {radius:.2f} m)")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_title("U-turns: flown (thin) over desired (wide) paths")
    fig.tight_layout()
    save_atomically(fig, args.out)


if __name__ == "__main__":
    run(main)
