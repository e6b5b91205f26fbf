#!/usr/bin/env python3
"""Compare the steady tip displacement of a flap computed two ways: run A
(an immersed shell, column --a-column) and run B (the boundary-fitted
solid, column --b-column), both to steady state. Checks

  * both runs complete, the tip has settled: the last --settle-rows rows of
    each run vary by less than --settle of their last value;
  * |A - B| <= --tolerance |B| at the last row.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__, prm=False)
    p.add_argument("--a-prm", required=True)
    p.add_argument("--b-prm", required=True)
    p.add_argument("--a-column", required=True)
    p.add_argument("--b-column", required=True)
    p.add_argument("--tolerance", type=float, required=True)
    p.add_argument("--settle", type=float, default=0.01)
    p.add_argument("--settle-rows", type=int, default=10)
    a = p.parse_args()
    values, ok = [], True
    for tag, prm, column in (("a", a.a_prm, a.a_column), ("b", a.b_prm, a.b_column)):
        out = os.path.join(a.output_dir, tag)
        rc = run_scene(a.exe, prm, a.set, out, a.np, a.mpiexec)
        if rc != 0:
            print("FAIL: run %s exited with %d" % (tag, rc))
            return 1
        rows = read_csv(os.path.join(out, "functionals.csv"))
        series = [float(r[column]) for r in rows[-a.settle_rows:]]
        last = series[-1]
        spread = max(series) - min(series)
        good = spread <= a.settle * abs(last)
        ok = ok and good
        print("%s run %s: %s = %.6g at t = %s, last %d rows vary by %.3g (%.2g relative)"
              % ("PASS" if good else "FAIL", tag, column, last, rows[-1]["time"],
                 len(series), spread, spread / max(abs(last), 1e-300)))
        values.append(last)
    diff = abs(values[0] - values[1]) / abs(values[1])
    good = diff <= a.tolerance
    ok = ok and good
    print("%s tip displacement: immersed %.6g, boundary-fitted %.6g, difference "
          "%.3g relative (tolerance %.2g)" % ("PASS" if good else "FAIL",
                                              values[0], values[1], diff,
                                              a.tolerance))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
