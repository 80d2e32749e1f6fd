#!/usr/bin/python3
"""Plots a stability chart written by `floquet chart`.

    plot_chart.py CHART.csv OUT.png [--title T] [--transpose]

CHART.csv: one header line; the varied parameters by name (1 or 2 columns), then
max_real_exponent, spectral_radius, stability (stable|marginal|unstable), steps, error_estimate;
one row per grid point, first parameter slowest. Only the parameter columns, max_real_exponent
and stability are used; the other columns must be present (so that a wrong file is caught).

2-D chart: a colour map (pcolormesh, one cell per grid point) of max_real_exponent with the first
parameter on the x axis and the second on the y axis (--transpose swaps them). The stability
boundary drawn (black line) is the contour between the points the chart classifies `unstable`
and the others (`stable` or `marginal`), taken from the `stability` column, not a contour of
max_real_exponent = 0: in a marginal region (e.g. the undamped Mathieu equation) the exponents
are 0 up to rounding and a zero contour would trace that noise.

1-D chart: max_real_exponent against the parameter, the zero line, and the points marked by
their `stability`.

Exit codes: 0 ok, 2 bad input (missing file, wrong columns, not a grid), 3 matplotlib missing,
1 other failures; one line on stderr. The PNG is written atomically.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import ArgumentParser, InputError, import_pyplot, read_csv_rows, run, save_atomically, check_output_path  # noqa: E402

RESULT_COLUMNS = ["max_real_exponent", "spectral_radius", "stability", "steps", "error_estimate"]
VERDICTS = ("stable", "marginal", "unstable")


def read_chart(path):
    """(parameter names, parameter columns as lists of floats, max_real_exponent, stability)."""
    rows = read_csv_rows(path, "a header line")
    header = [c.strip() for c in rows[0]]
    if "max_real_exponent" not in header:
        raise InputError(f"{path}:1: no column max_real_exponent (header: {','.join(header)})")
    first_result = header.index("max_real_exponent")
    names = header[:first_result]
    if header[first_result:] != RESULT_COLUMNS:
        raise InputError(f"{path}:1: expected the columns {','.join(RESULT_COLUMNS)} after the "
                         f"parameters, got {','.join(header[first_result:])}")
    if len(names) not in (1, 2):
        raise InputError(f"{path}:1: expected 1 or 2 parameter columns before max_real_exponent, "
                         f"got {len(names)}")
    if len(set(names)) != len(names) or any(not n for n in names):
        raise InputError(f"{path}:1: parameter names must be distinct and non-empty")
    data = rows[1:]
    if not data:
        raise InputError(f"{path}: no data rows")
    parameters = [[] for _ in names]
    exponent, stability = [], []
    for number, row in enumerate(data, start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{number}: {len(row)} fields, expected {len(header)}")
        try:
            values = [float(row[i]) for i in range(len(names))]
        except ValueError:
            raise InputError(f"{path}:{number}: a parameter value is not a number")
        if not all(math.isfinite(v) for v in values):
            raise InputError(f"{path}:{number}: a parameter value is not finite")
        try:
            e = float(row[first_result])
        except ValueError:
            raise InputError(f"{path}:{number}: max_real_exponent '{row[first_result]}' "
                             "is not a number")
        verdict = row[first_result + 2].strip()
        if verdict not in VERDICTS:
            raise InputError(f"{path}:{number}: stability '{verdict}' is not one of "
                             f"{'|'.join(VERDICTS)}")
        for column, v in zip(parameters, values):
            column.append(v)
        exponent.append(e)
        stability.append(verdict)
    return names, parameters, exponent, stability


def grid_2d(path, parameters, exponent, stability):
    """The 2-D grid: sorted axis values and the (len(y), len(x)) arrays, indexed by value."""
    import numpy as np
    x_values = sorted(set(parameters[0]))
    y_values = sorted(set(parameters[1]))
    if len(x_values) < 2 or len(y_values) < 2:
        raise InputError(f"{path}: a 2-D chart needs at least 2 values of each parameter")
    if len(exponent) != len(x_values) * len(y_values):
        raise InputError(f"{path}: {len(exponent)} rows is not a full {len(x_values)} x "
                         f"{len(y_values)} grid")
    x_index = {v: i for i, v in enumerate(x_values)}
    y_index = {v: i for i, v in enumerate(y_values)}
    z = np.full((len(y_values), len(x_values)), np.nan)
    unstable = np.zeros_like(z)
    seen = np.zeros(z.shape, dtype=bool)
    for x, y, e, s in zip(parameters[0], parameters[1], exponent, stability):
        i, j = y_index[y], x_index[x]
        if seen[i, j]:
            raise InputError(f"{path}: the grid point ({x:g}, {y:g}) appears twice")
        seen[i, j] = True
        z[i, j] = e
        unstable[i, j] = 1.0 if s == "unstable" else 0.0
    return np.array(x_values), np.array(y_values), z, unstable


def colour_norm(z):
    """A diverging norm centred on 0 when the exponents have both signs, else a plain one."""
    import numpy as np
    from matplotlib.colors import Normalize, TwoSlopeNorm
    finite = z[np.isfinite(z)]
    if finite.size == 0:
        return "viridis", Normalize(-1.0, 1.0)
    lo, hi = float(finite.min()), float(finite.max())
    # Exponents of one sign up to rounding (e.g. a marginal region at 0 +- 1e-12 beside unstable
    # ones) get a one-sided scale from 0, so that the noise is not drawn as a colour.
    if lo < 0.0 < hi and min(-lo, hi) <= 1e-6 * max(-lo, hi):
        if hi >= -lo:
            return "Reds", Normalize(0.0, hi)
        return "Blues_r", Normalize(lo, 0.0)
    if lo < 0.0 < hi:
        return "RdBu_r", TwoSlopeNorm(vmin=lo, vcenter=0.0, vmax=hi)
    if lo == hi:
        lo, hi = lo - 0.5, hi + 0.5
    return ("Reds" if lo >= 0.0 else "Blues_r"), Normalize(lo, hi)


def plot_2d(plt, path, names, parameters, exponent, stability, transpose):
    import numpy as np
    if transpose:
        names = names[::-1]
        parameters = parameters[::-1]
    x, y, z, unstable = grid_2d(path, parameters, exponent, stability)
    fig, ax = plt.subplots(figsize=(8.0, 6.0))
    cmap, norm = colour_norm(z)
    mesh = ax.pcolormesh(x, y, np.ma.masked_invalid(z), shading="nearest", cmap=cmap, norm=norm)
    bar = fig.colorbar(mesh, ax=ax)
    bar.set_label("max real exponent (1/s)")
    if 0.0 < unstable.sum() < unstable.size:
        ax.contour(x, y, unstable, levels=[0.5], colors="black", linewidths=1.0)
        ax.plot([], [], color="black", linewidth=1.0, label="stability boundary (unstable | not)")
        ax.legend(loc="upper right", fontsize="small", framealpha=0.8)
    ax.set_xlabel(names[0])
    ax.set_ylabel(names[1])
    counts = {v: stability.count(v) for v in VERDICTS}
    ax.set_title(f"max real exponent over {names[0]} x {names[1]} ({len(x)} x {len(y)} points; "
                 f"{counts['unstable']} unstable)", fontsize="medium")
    return fig, ax


def plot_1d(plt, names, parameters, exponent, stability):
    import numpy as np
    order = np.argsort(parameters[0], kind="stable")
    x = np.array(parameters[0])[order]
    z = np.array(exponent)[order]
    verdicts = [stability[i] for i in order]
    fig, ax = plt.subplots(figsize=(8.0, 5.0))
    ax.plot(x, z, color="tab:blue", linewidth=1.2, label="max real exponent")
    ax.axhline(0.0, color="black", linewidth=0.8, linestyle="--", label="zero")
    for verdict, colour in (("stable", "tab:green"), ("marginal", "tab:orange"),
                            ("unstable", "tab:red")):
        mask = np.array([v == verdict for v in verdicts])
        if mask.any():
            ax.scatter(x[mask], z[mask], s=10, color=colour, label=verdict, zorder=3)
    ax.set_xlabel(names[0])
    ax.set_ylabel("max real exponent (1/s)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(f"max real exponent against {names[0]} ({len(x)} points)", fontsize="medium")
    return fig, ax


def main():
    parser = ArgumentParser(description="Plot a floquet chart CSV.")
    parser.add_argument("chart", metavar="CHART.csv")
    parser.add_argument("out", metavar="OUT.png")
    parser.add_argument("--title", help="figure title (default: from the data)")
    parser.add_argument("--transpose", action="store_true",
                        help="2-D: the second parameter on the x axis")
    args = parser.parse_args()
    check_output_path(args.out)
    names, parameters, exponent, stability = read_chart(args.chart)
    plt = import_pyplot()
    if len(names) == 2:
        fig, ax = plot_2d(plt, args.chart, names, parameters, exponent, stability, args.transpose)
    else:
        fig, ax = plot_1d(plt, names, parameters, exponent, stability)
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    save_atomically(fig, args.out)
    plt.close(fig)


if __name__ == "__main__":
    run(main)
