#!/usr/bin/python3
"""Cross-checks a `floquet chart` of the Mathieu equation x'' + (a - 2q cos 2t) x = 0 against the
stability boundaries of scipy.special (Mathieu characteristic values, the same equation
y'' + (a - 2q cos 2x) y = 0).

    check_mathieu_chart.py CHART.csv [--threshold T] [--margin CELLS]
    check_mathieu_chart.py --self-test

CHART.csv: a 2-D chart whose parameter columns are a and q (in either order), then
max_real_exponent, ...; the grid is read from the distinct values of a and q (uniform steps).

Expected classification (undamped, so every point is unstable or marginal): (a, q) is unstable
iff a < a_0(|q|) or b_r(|q|) < a < a_r(|q|) for some r >= 1 (the tongues starting at a = r^2);
scipy's mathieu_a(r, q) and mathieu_b(r, q) are a_r and b_r. The chart calls a point unstable
iff max_real_exponent > T (default 1e-6: the marginal region's exponents are 0 up to the
solver's error). Points closer than --margin grid cells (default 1.5, Euclidean distance in units
of the grid steps) to a boundary curve are skipped. Prints the counts (checked, skipped near a
boundary, wrong) and the first wrong points; exit 0 if none is wrong, 1 if any is, 2 on bad
input.

--self-test checks this script's boundary logic with scipy alone: known points (verified by
direct integration), a seeded random set classified both from the curves and by integrating the
monodromy with solve_ivp, and a synthetic chart (with one deliberately wrong point far from a
boundary, and one near a boundary) run through the checker.
"""
import argparse
import csv
import math
import os
import sys
import tempfile

import numpy as np
from scipy.special import mathieu_a, mathieu_b

RESULT_COLUMNS = ["max_real_exponent", "spectral_radius", "stability", "steps", "error_estimate"]


class InputError(Exception):
    pass


def fail(message, code):
    print(f"check_mathieu_chart.py: error: {' '.join(str(message).split())}", file=sys.stderr)
    sys.exit(code)


# ---- scipy's boundary curves ---------------------------------------------------------------

def boundary_curves(q_samples, a_max):
    """The curves bounding the unstable regions as arrays over |q_samples|: a_0, and (b_r, a_r)
    for r = 1, 2, ... until b_r lies above a_max everywhere (a_r >= b_r > a_max: no tongue
    reaches the chart)."""
    q = np.abs(np.asarray(q_samples, dtype=float))
    curves = [("a_0", mathieu_a(0, q))]
    r = 1
    while True:
        b = mathieu_b(r, q)
        if np.all(b > a_max) and r * r > a_max:
            break
        curves.append((f"b_{r}", b))
        curves.append((f"a_{r}", mathieu_a(r, q)))
        r += 1
        if r > 200:
            raise RuntimeError("boundary curves: no end of the tongues below a_max")
    return curves


def expected_unstable(a, q):
    """True where (a, q) lies in an unstable region of the undamped Mathieu equation."""
    a = np.asarray(a, dtype=float)
    q = np.abs(np.asarray(q, dtype=float))
    a, q = np.broadcast_arrays(a, q)
    unstable = a < mathieu_a(0, q)
    r = 1
    while True:
        b = mathieu_b(r, q)
        if np.all(b > a) and r * r > np.max(a):
            break
        unstable |= (b < a) & (a < mathieu_a(r, q))
        r += 1
    return unstable


def boundary_distance(a_values, q_values, da, dq, margin):
    """For the grid (len(a_values) x len(q_values)) the distance of every point to the nearest
    boundary curve in grid cells (Euclidean in (a/da, q/dq)); distances beyond `margin` are only
    known to be > margin and reported as inf."""
    a_values = np.asarray(a_values, dtype=float)
    q_values = np.asarray(q_values, dtype=float)
    lo, hi = q_values.min() - margin * dq, q_values.max() + margin * dq
    count = int(math.ceil((hi - lo) / (dq / 40.0))) + 1
    q_fine = np.linspace(lo, hi, count)
    if lo < 0.0 < hi:  # the curves of |q| have a kink at 0: sample it exactly
        q_fine = np.unique(np.append(q_fine, 0.0))
    curves = boundary_curves(q_fine, a_values.max() + margin * da)
    distance = np.full((len(a_values), len(q_values)), np.inf)
    for j, qp in enumerate(q_values):
        window = np.abs(q_fine - qp) <= margin * dq + 1e-12 * max(1.0, abs(qp))
        index = np.flatnonzero(window)
        if index.size == 0:
            continue
        # One sample beyond each end, so that the segments cover the whole window.
        index = np.arange(max(index[0] - 1, 0), min(index[-1] + 2, q_fine.size))
        v = (q_fine[index] - qp) / dq
        for _, curve in curves:
            u = (curve[index][None, :] - a_values[:, None]) / da  # points x samples
            if u.shape[1] == 1:
                d = np.hypot(u[:, 0], v[0])
            else:
                u0, u1 = u[:, :-1], u[:, 1:]
                v0, v1 = v[None, :-1], v[None, 1:]
                du, dv = u1 - u0, v1 - v0
                length2 = du * du + dv * dv
                t = np.where(length2 > 0, -(u0 * du + v0 * dv) / np.where(length2 > 0, length2, 1),
                             0.0)
                t = np.clip(t, 0.0, 1.0)
                d = np.hypot(u0 + t * du, v0 + t * dv).min(axis=1)
            distance[:, j] = np.minimum(distance[:, j], d)
    distance[distance > margin] = np.inf
    return distance


# ---- the chart -----------------------------------------------------------------------------

def read_chart(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    if not rows:
        raise InputError(f"{path}: empty file")
    header = [c.strip() for c in rows[0]]
    if header[2:] != RESULT_COLUMNS or sorted(header[:2]) != ["a", "q"]:
        raise InputError(f"{path}:1: expected the columns a,q (either order),"
                         f"{','.join(RESULT_COLUMNS)}; got {','.join(header)}")
    ia, iq, ie = header.index("a"), header.index("q"), header.index("max_real_exponent")
    a, q, e = [], [], []
    for number, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"{path}:{number}: {len(row)} fields, expected {len(header)}")
        try:
            a.append(float(row[ia]))
            q.append(float(row[iq]))
            e.append(float(row[ie]))
        except ValueError:
            raise InputError(f"{path}:{number}: a field is not a number")
    if not a:
        raise InputError(f"{path}: no data rows")
    return np.array(a), np.array(q), np.array(e)


def grid_axis(path, name, values):
    axis = np.unique(values)
    if axis.size < 2:
        raise InputError(f"{path}: {name} needs at least 2 distinct values")
    step = (axis[-1] - axis[0]) / (axis.size - 1)
    if np.max(np.abs(np.diff(axis) - step)) > 1e-6 * step:
        raise InputError(f"{path}: the values of {name} are not uniformly spaced")
    return axis, step


def check_chart(path, threshold, margin, out=sys.stdout, max_listed=10):
    """Returns (checked, skipped, wrong)."""
    a, q, e = read_chart(path)
    a_axis, da = grid_axis(path, "a", a)
    q_axis, dq = grid_axis(path, "q", q)
    if a.size != a_axis.size * q_axis.size:
        raise InputError(f"{path}: {a.size} rows is not a full {a_axis.size} x {q_axis.size} grid")
    distance = boundary_distance(a_axis, q_axis, da, dq, margin)
    i = np.searchsorted(a_axis, a)
    j = np.searchsorted(q_axis, q)
    near = np.isfinite(distance[i, j])
    expected = expected_unstable(a, q)
    chart_unstable = e > threshold
    wrong = ~near & ((chart_unstable != expected) | ~np.isfinite(e))
    checked = int((~near).sum())
    print(f"{path}: {a_axis.size} x {q_axis.size} grid, a in [{a_axis[0]:g}, {a_axis[-1]:g}], "
          f"q in [{q_axis[0]:g}, {q_axis[-1]:g}]; unstable iff max_real_exponent > {threshold:g}",
          file=out)
    print(f"checked {checked}, skipped near a boundary (< {margin:g} cells) {int(near.sum())}, "
          f"wrong {int(wrong.sum())}", file=out)
    for k in np.flatnonzero(wrong)[:max_listed]:
        print(f"  wrong: a = {a[k]!r}, q = {q[k]!r}: max_real_exponent {e[k]!r}, expected "
              f"{'unstable' if expected[k] else 'marginal'}", file=out)
    return checked, int(near.sum()), int(wrong.sum())


# ---- self-test -----------------------------------------------------------------------------

def integrated_exponent(a, q):
    """max Re of the Floquet exponents by the n-pass monodromy (solve_ivp DOP853)."""
    from scipy.integrate import solve_ivp

    def rhs(t, x):
        return [x[1], -(a - 2.0 * q * math.cos(2.0 * t)) * x[0]]

    m = np.empty((2, 2))
    for k in range(2):
        e = np.zeros(2)
        e[k] = 1.0
        m[:, k] = solve_ivp(rhs, (0.0, math.pi), e, method="DOP853", rtol=1e-10,
                            atol=1e-12).y[:, -1]
    return float(np.max(np.log(np.abs(np.linalg.eigvals(m)))) / math.pi)


def self_test():
    problems = []

    def expect(condition, what):
        print(f"  {'ok  ' if condition else 'FAIL'} {what}")
        if not condition:
            problems.append(what)

    print("known points (classification from scipy's curves, confirmed by integration):")
    # (a, q, unstable): checked by hand with solve_ivp; note (1, 0.05) lies inside the first
    # tongue (b_1(0.05) = 0.9497 < 1 < a_1(0.05) = 1.0497) and (4, 0.1) inside the narrow second
    # one (b_2(0.1) = 3.99917 < 4 < a_2(0.1) = 4.00416, exponent 4.7e-4).
    known = [(1.0, 0.05, True), (1.0, 0.5, True), (4.0, 0.1, True), (-0.5, 0.1, True),
             (-1.0, 2.0, True), (2.5, 0.5, False), (0.5, 0.05, False), (9.0, 0.1, False),
             (9.0, 1.0, False), (6.0, 3.0, True), (4.0, -1.0, True), (2.5, -0.5, False)]
    for a, q, unstable in known:
        curve = bool(expected_unstable(a, q))
        mu = integrated_exponent(a, q)
        expect(curve == unstable and (mu > 1e-6) == unstable,
               f"(a, q) = ({a:g}, {q:g}) {'unstable' if unstable else 'marginal'}: curves say "
               f"{'unstable' if curve else 'marginal'}, integration max Re = {mu:.3g}")

    print("seeded random points away from the curves, curves vs integration:")
    rng = np.random.default_rng(20261215)
    a = rng.uniform(-1.0, 10.0, 400)
    q = rng.uniform(0.0, 5.0, 400)
    curves = boundary_curves(q, 10.5)
    gap = np.min(np.abs(np.array([c for _, c in curves]) - a[None, :]), axis=0)
    a, q = a[gap > 0.05][:120], q[gap > 0.05][:120]
    predicted = expected_unstable(a, q)
    integrated = np.array([integrated_exponent(x, y) for x, y in zip(a, q)]) > 1e-6
    disagree = int((predicted != integrated).sum())
    expect(disagree == 0, f"{a.size} points ({int(predicted.sum())} unstable): {disagree} "
           "disagreements")

    print("synthetic charts through the checker:")
    a_axis = np.linspace(-1.0, 10.0, 45)
    q_axis = np.linspace(0.0, 5.0, 21)
    da, dq = a_axis[1] - a_axis[0], q_axis[1] - q_axis[0]
    distance = boundary_distance(a_axis, q_axis, da, dq, 1.5)
    aa, qq = np.meshgrid(a_axis, q_axis, indexing="ij")
    truth = expected_unstable(aa, qq)
    # The checker's distance against a brute-force one on a fine sampling of the curves.
    q_fine = np.linspace(-2 * dq, 5.0 + 2 * dq, 6001)
    brute = np.full(aa.shape, np.inf)
    for _, c in boundary_curves(q_fine, 10.0 + 2 * da):
        d = np.hypot((aa[..., None] - c) / da, (qq[..., None] - q_fine) / dq).min(axis=-1)
        brute = np.minimum(brute, d)
    near_brute = brute < 1.5
    near = np.isfinite(distance)
    mismatch = near != near_brute
    # Sampling differences only where the distance is 1.5 up to the fine sampling's resolution.
    expect(np.all(np.abs(brute[mismatch] - 1.5) < 0.02),
           f"near-boundary sets agree with a brute-force distance ({int(mismatch.sum())} "
           "borderline differences)")
    expect(0 < near.sum() < near.size, f"{int(near.sum())} of {near.size} points near a boundary")
    far_unstable = np.argwhere(~near & truth)
    far_stable = np.argwhere(~near & ~truth)
    near_points = np.argwhere(near)
    expect(far_unstable.size > 0 and far_stable.size > 0, "points far from the curves on both sides")

    def write(path, exponent, order):
        with open(path, "w") as f:
            f.write(",".join(order) + "," + ",".join(RESULT_COLUMNS) + "\n")
            for i in range(a_axis.size):
                for j in range(q_axis.size):
                    e = exponent[i, j]
                    verdict = "unstable" if e > 1e-6 else "marginal"
                    pair = {"a": repr(float(a_axis[i])), "q": repr(float(q_axis[j]))}
                    f.write(f"{pair[order[0]]},{pair[order[1]]},{e!r},{math.exp(e * math.pi)!r},"
                            f"{verdict},128,1e-12\n")

    exponent = np.where(truth, 0.1, 1e-12)
    with tempfile.TemporaryDirectory(prefix="check-mathieu-") as folder:
        quiet = open(os.devnull, "w")
        right = os.path.join(folder, "right.csv")
        write(right, exponent, ("a", "q"))
        checked, skipped, wrong = check_chart(right, 1e-6, 1.5, out=quiet)
        expect(wrong == 0 and checked + skipped == a_axis.size * q_axis.size,
               f"a correct chart (a, q): checked {checked}, skipped {skipped}, wrong {wrong}")
        swapped = os.path.join(folder, "swapped.csv")
        write(swapped, exponent, ("q", "a"))
        result = check_chart(swapped, 1e-6, 1.5, out=quiet)
        expect(result == (checked, skipped, 0), f"the same chart with columns (q, a): {result}")
        flipped = exponent.copy()
        i, j = far_stable[len(far_stable) // 2]
        flipped[i, j] = 0.1
        i, j = far_unstable[len(far_unstable) // 2]
        flipped[i, j] = 0.0
        i, j = near_points[len(near_points) // 2]
        flipped[i, j] = 0.1 - flipped[i, j]
        bad = os.path.join(folder, "bad.csv")
        write(bad, flipped, ("a", "q"))
        result = check_chart(bad, 1e-6, 1.5, out=quiet)
        expect(result == (checked, skipped, 2),
               f"two wrong points far from a boundary and one near one: {result}")
        quiet.close()

    if problems:
        print(f"self-test: {len(problems)} problem(s)")
        return 1
    print("self-test: passed")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("chart", nargs="?", metavar="CHART.csv")
    parser.add_argument("--threshold", type=float, default=1e-6,
                        help="unstable iff max_real_exponent > this (default 1e-6)")
    parser.add_argument("--margin", type=float, default=1.5,
                        help="skip points closer than this many grid cells to a boundary")
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        sys.exit(self_test())
    if args.chart is None:
        fail("CHART.csv is required (or --self-test)", 2)
    try:
        _, _, wrong = check_chart(args.chart, args.threshold, args.margin)
    except InputError as e:
        fail(e, 2)
    sys.exit(1 if wrong else 0)


if __name__ == "__main__":
    main()
