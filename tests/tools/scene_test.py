#!/usr/bin/env python3
"""Run a valvefsi scene and check its functionals against reference values.

Each --check is "COLUMN:REFERENCE:TOLERANCE[:KIND[:SELECT]]":
  KIND   rel (default) -> |v - ref| <= tol * |ref|;  abs -> |v - ref| <= tol;
         ge -> v >= ref - tol;  le -> v <= ref + tol (bounds)
  SELECT last (default) | max | min | absmax | at=T (row with time closest to T)
Each --series is "COLUMN|CSV|VALUE_COLUMN|SCALE|TOLERANCE": at every row,
  |v - SCALE * table(t)| <= TOL * max |SCALE * table| with the periodic
  linear interpolation of the CSV time series ('#' comments, header line).
Each --relation is "COLUMN|EXPRESSION|TOLERANCE": at every row,
  |v - EXPRESSION| <= TOL * max |EXPRESSION|, the expression a Python
  expression of col("NAME") (other columns of the row) and t.
Each --oscillation is "COLUMN|T0|MEAN|AMPLITUDE|FREQUENCY|TOL" for a
  periodic signal after time T0 (or in the window "T0:T1"): mean =
  (max + min)/2 and amplitude = (max - min)/2 over the rows with t >= T0
  (and t <= T1), frequency from the upward
  crossings of the mean (linearly interpolated, averaged over all full
  periods); |mean - MEAN| <= TOL |AMPLITUDE|, |amplitude - AMPLITUDE| <= TOL
  |AMPLITUDE|, |frequency - FREQUENCY| <= TOL FREQUENCY (TOL may be
  "t_mean,t_amplitude,t_frequency").
Each --no-growth is "COLUMN|TOL": max over rows <= first row + TOL |first|.
Each --constant is "COLUMN|TOL": max - min over rows <= TOL |first row|.
The reference values and their sources are given where the test is defined
(tests/CMakeLists.txt). Exits non-zero on any failed check.
"""
import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys


def scene_command(exe, prm, sets, outdir, np_=1, mpiexec="mpirun", extra=()):
    """The command line of a run (mpiexec only for np_ > 1)."""
    cmd = []
    if np_ > 1:
        cmd = [mpiexec, "-np", str(np_)]
    cmd += [exe, "--output-dir", outdir]
    for s in sets:
        cmd += ["--set", s]
    cmd += list(extra)
    cmd.append(prm)
    return cmd


def run_scene(exe, prm, sets, outdir, np_=1, mpiexec="mpirun", extra=()):
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    cmd = scene_command(exe, prm, sets, outdir, np_, mpiexec, extra)
    print("$ " + " ".join(("'%s'" % c) if " " in c else c for c in cmd), flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True)
    lines = proc.stdout.splitlines()
    for line in lines[-12:]:
        print("  | " + line)
    return proc.returncode


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


def select(rows, column, how):
    if column not in rows[0]:
        raise SystemExit("column '%s' not in functionals.csv (have: %s)"
                         % (column, ", ".join(rows[0].keys())))
    vals = [(float(r["time"]), float(r[column])) for r in rows]
    if how == "last":
        return vals[-1]
    if how == "max":
        return max(vals, key=lambda tv: tv[1])
    if how == "min":
        return min(vals, key=lambda tv: tv[1])
    if how == "absmax":
        return max(vals, key=lambda tv: abs(tv[1]))
    if how.startswith("at="):
        t = float(how[3:])
        return min(vals, key=lambda tv: abs(tv[0] - t))
    raise SystemExit("unknown selection " + how)


def check(rows, spec):
    parts = spec.split(":")
    column, ref, tol = parts[0], float(parts[1]), float(parts[2])
    kind = parts[3] if len(parts) > 3 and parts[3] else "rel"
    how = parts[4] if len(parts) > 4 else "last"
    t, v = select(rows, column, how)
    err = abs(v - ref)
    limit = tol * abs(ref) if kind == "rel" else tol
    ok = err <= limit
    if kind == "ge":
        ok = v >= ref - tol
    elif kind == "le":
        ok = v <= ref + tol
    rel = err / abs(ref) if ref != 0 else float("inf")
    print("%-4s %-24s %-8s t=%-10.6g value=%-16.10g reference=%-16.10g "
          "error=%.3e (rel %.3e) tolerance=%.3e %s"
          % ("PASS" if ok else "FAIL", column, how, t, v, ref, err, rel, limit, kind))
    return ok


def read_table(path, column):
    times, values, header = [], [], None
    for line in open(path):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        parts = [x.strip() for x in line.split(",")]
        if header is None:
            try:
                float(parts[0])
            except ValueError:
                header = parts
                continue
            header = []
        index = header.index(column) if column in header else int(column)
        times.append(float(parts[0]))
        values.append(float(parts[index]))
    return times, values


def interpolate(times, values, t):
    period = times[-1] - times[0]
    t = times[0] + (t - times[0]) % period
    for i in range(len(times) - 1):
        if times[i] <= t <= times[i + 1]:
            w = (t - times[i]) / (times[i + 1] - times[i])
            return (1 - w) * values[i] + w * values[i + 1]
    return values[-1]


def check_series(rows, spec):
    column, path, value_column, scale, tol = spec.split("|")
    times, values = read_table(path, value_column)
    ref = [float(scale) * interpolate(times, values, float(r["time"])) for r in rows]
    err = max(abs(float(r[column]) - x) for r, x in zip(rows, ref))
    limit = float(tol) * max(abs(x) for x in ref)
    ok = err <= limit
    print("%s %-24s against %s (%s x %s): max error %.4g, tolerance %.4g"
          % ("PASS" if ok else "FAIL", column, os.path.basename(path),
             scale, value_column, err, limit))
    return ok


def check_relation(rows, spec):
    column, expression, tol = spec.split("|")
    ref = []
    for r in rows:
        env = {"col": lambda name, r=r: float(r[name]), "t": float(r["time"]),
               "exp": math.exp, "sqrt": math.sqrt, "sin": math.sin,
               "cos": math.cos, "pi": math.pi}
        ref.append(eval(expression, {"__builtins__": {}}, env))
    err = max(abs(float(r[column]) - x) for r, x in zip(rows, ref))
    limit = float(tol) * max(abs(x) for x in ref)
    ok = err <= limit
    print("%s %-24s = %s: max error %.4g, tolerance %.4g"
          % ("PASS" if ok else "FAIL", column, expression, err, limit))
    return ok


def oscillation(rows, column, t0, t1=float("inf")):
    data = [(float(r["time"]), float(r[column])) for r in rows
            if t0 <= float(r["time"]) <= t1]
    values = [v for _, v in data]
    mean = 0.5 * (max(values) + min(values))
    amplitude = 0.5 * (max(values) - min(values))
    # upward crossings of the mean, each after the signal has been below
    # mean - amplitude/4 (hysteresis: a step-to-step wiggle at the mean,
    # such as the decaying 2 dt oscillation after the FSI2 kick, is not a
    # period)
    crossings = []
    armed = False
    for (ta, a), (tb, b) in zip(data[:-1], data[1:]):
        if a < mean - 0.25 * amplitude:
            armed = True
        if armed and a < mean <= b:
            crossings.append(ta + (mean - a) / (b - a) * (tb - ta))
            armed = False
    frequency = float("nan")
    if len(crossings) >= 2:
        frequency = (len(crossings) - 1) / (crossings[-1] - crossings[0])
    return mean, amplitude, frequency, len(crossings) - 1


def check_oscillation(rows, spec):
    column, t0, mean_ref, amp_ref, freq_ref, tol = spec.split("|")
    tols = [float(x) for x in tol.split(",")]
    if len(tols) == 1:
        tols = tols * 3
    window = [float(x) for x in t0.split(":")]
    if not any(window[0] <= float(r["time"]) <= (window + [float("inf")])[1]
               for r in rows):
        print("FAIL %-24s no rows in t=%s (the run ended at t=%s)"
              % (column, t0, rows[-1]["time"] if rows else "?"))
        return False
    mean, amp, freq, periods = oscillation(rows, column, *window)
    mean_ref, amp_ref, freq_ref = float(mean_ref), float(amp_ref), float(freq_ref)
    ok = True
    for name, v, ref, limit in (
            ("mean", mean, mean_ref, tols[0] * abs(amp_ref)),
            ("amplitude", amp, amp_ref, tols[1] * abs(amp_ref)),
            ("frequency", freq, freq_ref, tols[2] * abs(freq_ref))):
        good = abs(v - ref) <= limit
        ok = ok and good
        print("%-4s %-24s %-9s t=%-9s value=%-14.8g reference=%-14.8g "
              "error=%.3e (rel %.3e) tolerance=%.3e (%d periods)"
              % ("PASS" if good else "FAIL", column, name, t0, v, ref,
                 abs(v - ref), abs(v - ref) / abs(ref) if ref else float("inf"),
                 limit, periods))
    return ok


def check_no_growth(rows, spec):
    column, tol = spec.split("|")
    values = [float(r[column]) for r in rows]
    growth = max(values) - values[0]
    limit = float(tol) * abs(values[0])
    ok = growth <= limit
    print("%s %-24s max - first = %.4g (relative %.3e), tolerance %.4g; "
          "min - first = %.4g"
          % ("PASS" if ok else "FAIL", column, growth,
             growth / abs(values[0]) if values[0] else float("inf"), limit,
             min(values) - values[0]))
    return ok


def check_constant(rows, spec):
    column, tol = spec.split("|")
    values = [float(r[column]) for r in rows]
    spread = max(values) - min(values)
    limit = float(tol) * abs(values[0])
    ok = spread <= limit
    print("%s %-24s max - min = %.4g (relative %.3e over %d rows), "
          "tolerance %.4g"
          % ("PASS" if ok else "FAIL", column, spread,
             spread / abs(values[0]) if values[0] else float("inf"),
             len(values), limit))
    return ok


def check_gmres_per_newton(run, bound):
    """Whether run.json's GMRES iterations per Newton step (on average) are
    at most bound; prints PASS/FAIL."""
    per = run["linear_iterations"] / max(1, run["nonlinear_iterations"])
    print("%s %.1f GMRES iterations per Newton step, at most %.1f"
          % ("PASS" if per <= bound else "FAIL", per, bound))
    return per <= bound


def scene_arguments(doc, prm=True):
    """The options every scene-running test tool takes (without --prm for
    a tool that runs two scenes)."""
    p = argparse.ArgumentParser(description=doc,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", required=True)
    p.add_argument("--mpiexec", default="mpirun")
    p.add_argument("--np", type=int, default=1)
    if prm:
        p.add_argument("--prm", required=True)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--output-dir", required=True)
    return p


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--check", action="append", default=[])
    p.add_argument("--series", action="append", default=[])
    p.add_argument("--relation", action="append", default=[])
    p.add_argument("--oscillation", action="append", default=[])
    p.add_argument("--no-growth", action="append", default=[])
    p.add_argument("--constant", action="append", default=[])
    p.add_argument("--expect-status", default="completed")
    p.add_argument("--expect-exit-code", type=int, default=None)
    p.add_argument("--expect-file", action="append", default=[],
                   help="a file that must exist in the output directory")
    p.add_argument("--expect-no-dofs", action="append", default=[],
                   help="a component that must have no DoFs in run.json")
    p.add_argument("--expect-message", action="append", default=[],
                   help="a text the run.json message must contain")
    p.add_argument("--max-gmres-per-newton", type=float, default=None,
                   help="fail if the run needs more GMRES iterations per "
                   "Newton step on average")
    p.add_argument("--expect-run", action="append", default=[],
                   help="KEY<=X, KEY>=X or KEY==X on a number of run.json "
                        "(KEY dotted for nested objects, e.g. "
                        "adaptive_time_step.rejected_steps>=1)")
    a = p.parse_args()

    rc = run_scene(a.exe, a.prm, a.set, a.output_dir, a.np, a.mpiexec)
    run = json.load(open(os.path.join(a.output_dir, "run.json")))
    print("status: %s (exit code %d), steps %d, wall time %.1f s"
          % (run["status"], rc, run["steps"], run["wall_time"]))
    ok = run["status"] == a.expect_status
    if not ok:
        print("FAIL status %s, expected %s" % (run["status"], a.expect_status))
    expected_rc = a.expect_exit_code
    if expected_rc is None:
        expected_rc = {"completed": 0, "diverged": 2}.get(a.expect_status, 3)
    if rc != expected_rc:
        ok = False
        print("FAIL exit code %d, expected %d" % (rc, expected_rc))
    for m in a.expect_message:
        present = m in run.get("message", "")
        ok = ok and present
        print("%s message contains '%s' (message: %s)"
              % ("PASS" if present else "FAIL", m, run.get("message", "")))
    for e in a.expect_run:
        m = re.match(r"^([\w.]+)(<=|>=|==)(.+)$", e)
        if not m:
            raise SystemExit("bad --expect-run '%s'" % e)
        value = run
        for k in m.group(1).split("."):
            value = value.get(k, {}) if isinstance(value, dict) else {}
        bound = float(m.group(3))
        good = isinstance(value, (int, float)) and {
            "<=": value <= bound, ">=": value >= bound,
            "==": value == bound}[m.group(2)]
        ok = ok and good
        print("%s run.json %s = %s, required %s %s"
              % ("PASS" if good else "FAIL", m.group(1), value, m.group(2),
                 m.group(3)))
    if a.max_gmres_per_newton is not None:
        ok = check_gmres_per_newton(run, a.max_gmres_per_newton) and ok
    for name in a.expect_no_dofs:
        n = run.get("dofs", {}).get(name, 0)
        ok = ok and n == 0
        print("%s no DoFs for '%s' (run.json dofs: %s)"
              % ("PASS" if n == 0 else "FAIL", name, run.get("dofs", {})))
    for f in a.expect_file:
        present = os.path.exists(os.path.join(a.output_dir, f))
        ok = ok and present
        print("%s file %s %s" % ("PASS" if present else "FAIL", f,
                                 "exists" if present else "is missing"))
    if (a.check or a.series or a.relation or a.oscillation or a.no_growth
            or a.constant):
        rows = read_csv(os.path.join(a.output_dir, "functionals.csv"))
        for spec in a.check:
            ok = check(rows, spec) and ok
        for spec in a.series:
            ok = check_series(rows, spec) and ok
        for spec in a.relation:
            ok = check_relation(rows, spec) and ok
        for spec in a.oscillation:
            ok = check_oscillation(rows, spec) and ok
        for spec in a.no_growth:
            ok = check_no_growth(rows, spec) and ok
        for spec in a.constant:
            ok = check_constant(rows, spec) and ok
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
