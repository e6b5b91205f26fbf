#!/usr/bin/env python3
"""Long-run stability of the immersed coupling: run a scene (a closed plate
under a large pressure difference) and check, over the rows of
functionals.csv split into quarters Q1..Q4 of the run:

  * the run completed (no NaN, no Newton failure) with every step;
  * no drift of the multiplier: |mean_Q4(lambda) - mean_Q2(lambda)| <=
    --drift * |mean_Q2(lambda)| (column 'immersed multiplier mean');
  * no growth of the leakage through the shell and of the energy: for each
    --no-growth COLUMN, the oscillation max|v - mean| in Q4 is at most that
    in Q1 (taken about each quarter's own mean), and for each --bounded
    COLUMN, max_Q4 |v| <= max_Q1..Q3 |v| (1 + --slack).
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--steps", type=int, required=True)
    p.add_argument("--drift", type=float, default=0.1)
    p.add_argument("--no-growth", action="append", default=[])
    p.add_argument("--bounded", action="append", default=[])
    p.add_argument("--slack", type=float, default=0.0)
    p.add_argument("--jump", help="DP:TOL: mean over Q4 of p(up) - p(down) "
                   "within TOL * DP of DP (hydrostatic across the shell)")
    a = p.parse_args()
    rc = run_scene(a.exe, a.prm, a.set, a.output_dir, a.np, a.mpiexec)
    rows = read_csv(os.path.join(a.output_dir, "functionals.csv"))
    run = json.load(open(os.path.join(a.output_dir, "run.json")))
    ok = rc == 0 and len(rows) == a.steps
    print("%s run: exit %d, %d of %d steps, status %s" % (
        "PASS" if ok else "FAIL", rc, len(rows), a.steps, run.get("status")))
    if len(rows) < 8:
        return 1
    n = len(rows)
    quarter = [rows[k * n // 4:(k + 1) * n // 4] for k in range(4)]

    def col(rs, c):
        v = [float(r[c]) for r in rs]
        if not all(math.isfinite(x) for x in v):
            raise SystemExit("FAIL %s is not finite" % c)
        return v

    def mean(v):
        return sum(v) / len(v)

    m2 = mean(col(quarter[1], "immersed multiplier mean"))
    m4 = mean(col(quarter[3], "immersed multiplier mean"))
    good = abs(m4 - m2) <= a.drift * abs(m2)
    ok = ok and good
    print("%s multiplier mean: Q2 %.6g, Q4 %.6g, drift %.3g (limit %.2g)"
          % ("PASS" if good else "FAIL", m2, m4, abs(m4 - m2) / abs(m2), a.drift))
    if a.jump:
        dp, tol = (float(x) for x in a.jump.split(":"))
        j = mean([u - d for u, d in zip(col(quarter[3], "p(up)"),
                                         col(quarter[3], "p(down)"))])
        good = abs(j - dp) <= tol * abs(dp)
        ok = ok and good
        print("%s pressure jump (mean over Q4) %.5g, dp = %.5g (tolerance %.2g)"
              % ("PASS" if good else "FAIL", j, dp, tol))
    for c in a.no_growth:
        v1, v4 = col(quarter[0], c), col(quarter[3], c)
        o1 = max(abs(x - mean(v1)) for x in v1)
        o4 = max(abs(x - mean(v4)) for x in v4)
        good = o4 <= o1
        ok = ok and good
        print("%s %s: oscillation Q1 %.4g, Q4 %.4g" % (
            "PASS" if good else "FAIL", c, o1, o4))
    for c in a.bounded:
        early = max(abs(x) for x in col(rows[:3 * n // 4], c))
        late = max(abs(x) for x in col(quarter[3], c))
        good = late <= early * (1 + a.slack)
        ok = ok and good
        print("%s %s: max |v| Q1-Q3 %.4g, Q4 %.4g" % (
            "PASS" if good else "FAIL", c, early, late))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
