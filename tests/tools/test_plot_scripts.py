#!/usr/bin/python3
"""CTest test of the plot scripts (tools/plot/): plot_chart.py on small synthetic 2-D and 1-D chart
CSVs written here, plot_multipliers.py on a synthetic `floquet exponents --json` object,
plot_control.py on synthetic closed-loop runs (one, and two overlaid), plot_uturn.py on
synthetic U-turn paths, and their bad-input
behaviour (exit 2, one line on stderr, no file left).

    test_plot_scripts.py PLOT_DIR
"""
import json
import math
import os
import subprocess
import sys
import tempfile

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
HEADER_RESULTS = "max_real_exponent,spectral_radius,stability,steps,error_estimate"
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAILED: {what}", file=sys.stderr)


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(PLOT_DIR, script), *args],
                          capture_output=True, text=True, timeout=120)


def check_png(path, what, min_size=10000):
    check(os.path.isfile(path), f"{what}: {path} written")
    if os.path.isfile(path):
        with open(path, "rb") as f:
            data = f.read()
        check(data[:8] == PNG_SIGNATURE, f"{what}: PNG signature")
        check(len(data) > min_size, f"{what}: size {len(data)} > {min_size}")


def check_fails(what, folder, script, *args, code=2):
    before = set(os.listdir(folder))
    r = run(script, *args)
    check(r.returncode == code, f"{what}: exit {r.returncode}, expected {code} ({r.stderr!r})")
    lines = r.stderr.strip().splitlines()
    check(len(lines) == 1, f"{what}: one line on stderr, got {r.stderr!r}")
    check(r.stdout == "", f"{what}: nothing on stdout")
    check(set(os.listdir(folder)) == before, f"{what}: no file left behind")


def row(values, exponent):
    verdict = "unstable" if exponent > 1e-9 else ("stable" if exponent < -1e-9 else "marginal")
    return ",".join([repr(v) for v in values] + [repr(exponent), repr(math.exp(exponent)), verdict,
                                                 "64", "1e-12"])


RUN_COLUMNS = ("t,X,Y,Z,phi,theta,psi,u,v,w,p,q,r,u_d,v_d,w_d,p_d,q_d,r_d,x_d,y_d,z_d,phi_d,"
               "theta_d,psi_d,f_X,f_Y,f_Z,f_K,f_M,f_N").split(",")


def write_run(path, tau, columns=RUN_COLUMNS):
    """A synthetic surge step 0.3 -> 0.5 m/s with time constant tau, in the closed_loop_csv
    layout (plus one paddle column the script must ignore)."""
    with open(path, "w") as f:
        f.write(",".join(columns) + ",A_front_left\n")
        for i in range(301):
            t = 0.05 * i
            values = dict.fromkeys(columns, 0.0)
            values.update(t=t, u=0.5 - 0.2 * math.exp(-t / tau) + 0.01 * math.sin(4 * math.pi * t),
                          u_d=0.5, x_d=0.5 * t, f_X=2.0 * math.exp(-t / tau), f_M=0.1)
            f.write(",".join(repr(values[c]) for c in columns) + ",0.4\n")


def check_control_plots(folder):
    run1, run2 = os.path.join(folder, "pid.csv"), os.path.join(folder, "mbnl.csv")
    write_run(run1, 3.0)
    write_run(run2, 1.0)
    out = os.path.join(folder, "control.png")
    r = run("plot_control.py", run1, out, "--tracked", "u", "--title", "pid on surge-step")
    check(r.returncode == 0, f"control run: exit 0 ({r.stderr!r})")
    check_png(out, "control run")
    out2 = os.path.join(folder, "compare.png")
    r = run("plot_control.py", run1, run2, out2, "--tracked", "u", "--labels", "pid,mbnl")
    check(r.returncode == 0, f"control overlay: exit 0 ({r.stderr!r})")
    check_png(out2, "control overlay")
    bad = os.path.join(folder, "bad-control")
    os.mkdir(bad)
    out_bad = os.path.join(bad, "x.png")
    no_force = os.path.join(bad, "noforce.csv")
    write_run(no_force, 1.0, [c for c in RUN_COLUMNS if c != "f_M"])
    text = os.path.join(bad, "text.csv")
    with open(text, "w") as f:
        f.write(",".join(RUN_COLUMNS) + "\n" + ",".join(["0"] * len(RUN_COLUMNS)) + "\n" +
                ",".join(["1"] * 7 + ["fast"] + ["1"] * (len(RUN_COLUMNS) - 8)) + "\n")
    check_fails("control: missing run", bad, "plot_control.py", os.path.join(bad, "none.csv"),
                out_bad, "--tracked", "u")
    check_fails("control: missing column", bad, "plot_control.py", no_force, out_bad,
                "--tracked", "u")
    check_fails("control: not a number", bad, "plot_control.py", text, out_bad, "--tracked", "u")
    check_fails("control: unknown tracked column", bad, "plot_control.py", run1, out_bad,
                "--tracked", "speed")
    check_fails("control: labels do not match", bad, "plot_control.py", run1, run2, out_bad,
                "--tracked", "u", "--labels", "pid")
    check_fails("control: no --tracked", bad, "plot_control.py", run1, out_bad)
    check_fails("control: missing output folder", bad, "plot_control.py", run1,
                os.path.join(bad, "missing", "x.png"), "--tracked", "u")


def check_uturn_plots(folder):
    """Two distances, each with an optimum and a semicircle flown as arcs of the right radius."""
    paths = os.path.join(folder, "paths.csv")
    with open(paths, "w") as f:
        f.write("label,distance,radius,X,Y\n")
        for d in (4.0, 8.0):
            for label, r in (("optimum", 0.3 * d), ("semicircle", 0.5 * d)):
                for i in range(101):
                    a = math.pi * i / 100
                    f.write(f"{label},{d},{r},{r * math.sin(a)},{0.5 * d - 0.5 * d * math.cos(a)}\n")
    out = os.path.join(folder, "uturn.png")
    r = run("plot_uturn.py", paths, out)
    check(r.returncode == 0, f"uturn: exit 0 ({r.stderr!r})")
    check_png(out, "uturn")
    bad = os.path.join(folder, "bad-uturn")
    os.mkdir(bad)
    no_y = os.path.join(bad, "noy.csv")
    with open(no_y, "w") as f:
        f.write("label,distance,radius,X\noptimum,4,1,0\n")
    text = os.path.join(bad, "text.csv")
    with open(text, "w") as f:
        f.write("label,distance,radius,X,Y\noptimum,4,one,0,0\n")
    short = os.path.join(bad, "short.csv")
    with open(short, "w") as f:
        f.write("label,distance,radius,X,Y\noptimum,4,1,0\n")
    binary = os.path.join(bad, "binary.csv")
    with open(binary, "wb") as f:
        f.write(b"label,distance\n\xff\xfe\x00\x81\n")
    out_bad = os.path.join(bad, "x.png")
    check_fails("uturn: short row", bad, "plot_uturn.py", short, out_bad)
    check_fails("uturn: binary file", bad, "plot_uturn.py", binary, out_bad)
    check_fails("uturn: missing file", bad, "plot_uturn.py", os.path.join(bad, "none.csv"),
                out_bad)
    check_fails("uturn: missing column", bad, "plot_uturn.py", no_y, out_bad)
    check_fails("uturn: not a number", bad, "plot_uturn.py", text, out_bad)
    check_fails("uturn: missing output folder", bad, "plot_uturn.py", paths,
                os.path.join(bad, "missing", "x.png"))


def main():
    with tempfile.TemporaryDirectory(prefix="floquet-plot-test-") as folder:
        check_control_plots(folder)
        check_uturn_plots(folder)
        # 2-D: a tongue-like unstable region, first parameter slowest.
        chart2 = os.path.join(folder, "chart2.csv")
        with open(chart2, "w") as f:
            f.write(f"a,q,{HEADER_RESULTS}\n")
            for i in range(21):
                a = -1.0 + 0.25 * i
                for j in range(11):
                    q = 0.2 * j
                    exponent = max(0.0, 0.4 * q - abs(a - 1.0)) - (0.05 if a > 3 else 0.0)
                    f.write(row([a, q], exponent) + "\n")
        out2 = os.path.join(folder, "chart2.png")
        r = run("plot_chart.py", chart2, out2, "--title", "synthetic 2-D chart")
        check(r.returncode == 0, f"2-D chart: exit 0 ({r.stderr!r})")
        check_png(out2, "2-D chart")
        r = run("plot_chart.py", chart2, out2, "--transpose")
        check(r.returncode == 0, f"2-D chart --transpose: exit 0 ({r.stderr!r})")
        check_png(out2, "2-D chart --transpose")

        # 1-D.
        chart1 = os.path.join(folder, "chart1.csv")
        with open(chart1, "w") as f:
            f.write(f"damping,{HEADER_RESULTS}\n")
            for i in range(41):
                d = -0.5 + 0.025 * i
                f.write(row([d], 0.3 * math.sin(6 * d) - d) + "\n")
        out1 = os.path.join(folder, "chart1.png")
        r = run("plot_chart.py", chart1, out1)
        check(r.returncode == 0, f"1-D chart: exit 0 ({r.stderr!r})")
        check_png(out1, "1-D chart")

        # Multipliers.
        exponents = os.path.join(folder, "exponents.json")
        with open(exponents, "w") as f:
            json.dump({"model": "synthetic", "multipliers": [[0.5, 0.5], [0.5, -0.5], [1.5, 0.0],
                                                             [None, None]],
                       "verdicts": ["stable", "stable", "unstable", "unstable"],
                       "stability": "unstable"}, f)
        out_m = os.path.join(folder, "multipliers.png")
        r = run("plot_multipliers.py", exponents, out_m)
        check(r.returncode == 0, f"multipliers: exit 0 ({r.stderr!r})")
        check_png(out_m, "multipliers")

        # Bad input: exit 2, one line, nothing written.
        bad = os.path.join(folder, "bad")
        os.mkdir(bad)
        out_bad = os.path.join(bad, "x.png")
        wrong_columns = os.path.join(bad, "wrong.csv")
        with open(wrong_columns, "w") as f:
            f.write("a,q,max_real_exponent,spectral_radius,verdict,steps,error_estimate\n"
                    "0,0,0,1,stable,64,0\n")
        three = os.path.join(bad, "three.csv")
        with open(three, "w") as f:
            f.write(f"a,b,c,{HEADER_RESULTS}\n0,0,0,0,1,stable,64,0\n")
        holes = os.path.join(bad, "holes.csv")
        with open(holes, "w") as f:
            f.write(f"a,q,{HEADER_RESULTS}\n" + row([0.0, 0.0], 0.0) + "\n" +
                    row([1.0, 0.0], 0.0) + "\n" + row([0.0, 1.0], 0.0) + "\n")
        verdict = os.path.join(bad, "verdict.csv")
        with open(verdict, "w") as f:
            f.write(f"a,{HEADER_RESULTS}\n0,0,1,maybe,64,0\n")
        not_json = os.path.join(bad, "not.json")
        with open(not_json, "w") as f:
            f.write("{\"multipliers\": [[1, 0]\n")
        no_key = os.path.join(bad, "nokey.json")
        with open(no_key, "w") as f:
            json.dump({"exponents": [[0, 0]]}, f)
        check_fails("missing chart", bad, "plot_chart.py", os.path.join(bad, "none.csv"), out_bad)
        check_fails("wrong columns", bad, "plot_chart.py", wrong_columns, out_bad)
        check_fails("three parameters", bad, "plot_chart.py", three, out_bad)
        check_fails("incomplete grid", bad, "plot_chart.py", holes, out_bad)
        check_fails("bad verdict", bad, "plot_chart.py", verdict, out_bad)
        check_fails("missing output folder", bad, "plot_chart.py", chart1,
                    os.path.join(bad, "missing", "x.png"))
        check_fails("usage", bad, "plot_chart.py", chart1)
        check_fails("missing JSON", bad, "plot_multipliers.py", os.path.join(bad, "none.json"),
                    out_bad)
        check_fails("not JSON", bad, "plot_multipliers.py", not_json, out_bad)
        check_fails("no multipliers key", bad, "plot_multipliers.py", no_key, out_bad)
        check_fails("multipliers into a missing folder", bad, "plot_multipliers.py", exponents,
                    os.path.join(bad, "missing", "x.png"))
    if failures:
        print(f"{len(failures)} check(s) failed", file=sys.stderr)
        sys.exit(1)
    print("plot scripts: all checks passed")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: test_plot_scripts.py PLOT_DIR", file=sys.stderr)
        sys.exit(2)
    PLOT_DIR = sys.argv[1]
    main()
