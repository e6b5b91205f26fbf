#!/usr/bin/env python3
"""Run one scene twice with different settings (e.g. np = 1 and np = 2, or
strong and weak Dirichlet conditions) and check that the functionals of the
last row agree: |a - b| <= TOL * max(|a|, |b|, FLOOR) for every column given
by --column COLUMN:TOL (or all columns with --all TOL).

  --a "--np 1" --a-set ENTRY=VALUE ...   settings of run A
  --b "--np 2" --b-set ENTRY=VALUE ...   settings of run B
  --b-prm FILE                           run B on another scene file
  --counter NAME:RATIO                   run.json counter NAME of B is at
                                         most RATIO times A's (work saved)
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--exe", required=True)
    p.add_argument("--mpiexec", default="mpirun")
    p.add_argument("--prm", required=True)
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--a-np", type=int, default=1)
    p.add_argument("--b-np", type=int, default=1)
    p.add_argument("--a-set", action="append", default=[])
    p.add_argument("--b-set", action="append", default=[])
    p.add_argument("--output-dir", required=True)
    p.add_argument("--column", action="append", default=[])
    p.add_argument("--all", type=float)
    p.add_argument("--floor", type=float, default=1e-12)
    p.add_argument("--b-prm")
    p.add_argument("--counter", action="append", default=[])
    a = p.parse_args()

    rows = []
    counters = []
    for tag, np_, sets, prm in (("a", a.a_np, a.a_set, a.prm),
                                ("b", a.b_np, a.b_set, a.b_prm or a.prm)):
        out = os.path.join(a.output_dir, tag)
        rc = run_scene(a.exe, prm, a.set + sets, out, np_, a.mpiexec)
        if rc != 0:
            print("FAIL: run %s exited with %d" % (tag, rc))
            sys.exit(1)
        rows.append(read_csv(os.path.join(out, "functionals.csv")))
        with open(os.path.join(out, "run.json")) as f:
            counters.append(json.load(f).get("counters", {}))

    checks = [(c.split(":")[0], float(c.split(":")[1])) for c in a.column]
    if a.all is not None:
        checks += [(c, a.all) for c in rows[0][0].keys() if c not in ("step", "time")]
    ok = len(rows[0]) == len(rows[1])
    if not ok:
        print("FAIL: the runs have %d and %d rows" % (len(rows[0]), len(rows[1])))
    for column, tol in checks:
        va, vb = float(rows[0][-1][column]), float(rows[1][-1][column])
        diff = abs(va - vb)
        limit = tol * max(abs(va), abs(vb), a.floor)
        good = diff <= limit
        ok = ok and good
        print("%s %-24s A=%-18.12g B=%-18.12g |A-B|=%.3e (rel %.3e) tolerance %.1e"
              % ("PASS" if good else "FAIL", column, va, vb, diff,
                 diff / max(abs(va), abs(vb), a.floor), tol))
    for spec in a.counter:
        name, ratio = spec.rsplit(":", 1)
        ca, cb = counters[0].get(name), counters[1].get(name)
        good = ca is not None and cb is not None and cb <= float(ratio) * ca
        ok = ok and good
        print("%s counter %s: A=%s B=%s (B at most %s x A)"
              % ("PASS" if good else "FAIL", name, ca, cb, ratio))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
