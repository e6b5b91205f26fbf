#!/usr/bin/env python3
"""Convergence of the coupled manufactured solution of
tests/prm/immersed-mms-plug.prm (a free plate carried by a plug flow, with
a pressure jump J(t) = rho_s h w'(t) across it): runs level r = 0, 1, ...
with the fluid mesh refined r times, the shell's Subdivisions 8 * 2^r and
the time step 0.02 / 2^r, and at time --time compares

  L2_u_error, L2_p_error  (fluid functionals against the exact solution)
  plate displacement error |A_uz - d(t)|, d(t) = W (t/2 - T/(4 pi)
  sin(2 pi t / T))

Every error must decrease from level to level with an observed order of at
least --min-order (a pressure jump smeared over a band of cells limits the
immersed method to about h^(1/2) in these norms)."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--levels", type=int, default=2)
    p.add_argument("--time", type=float, default=0.24)
    p.add_argument("--min-order", type=float, default=0.4)
    p.add_argument("--W", type=float, default=0.5)
    p.add_argument("--T", type=float, default=1.0)
    a = p.parse_args()
    errors = []
    for r in range(a.levels):
        out = os.path.join(a.output_dir, "level%d" % r)
        sets = a.set + ["Geometry/Global refinement=%d" % r,
                "Shell/Geometry/Subdivisions=%d" % (8 * 2 ** r),
                "Time/Time step=%.17g" % (0.02 / 2 ** r)]
        rc = run_scene(a.exe, a.prm, sets, out, a.np, a.mpiexec)
        if rc != 0:
            print("FAIL: level %d exited with %d" % (r, rc))
            return 1
        rows = read_csv(os.path.join(out, "functionals.csv"))
        row = min(rows, key=lambda row: abs(float(row["time"]) - a.time))
        t = float(row["time"])
        d = a.W * (t / 2 - a.T / (4 * math.pi) * math.sin(2 * math.pi * t / a.T))
        errors.append({"u": float(row["L2_u_error"]),
                       "p": float(row["L2_p_error"]),
                       "d": abs(float(row["A_uz"]) - d)})
        print("level %d (t = %g): L2 u %.4e  L2 p %.4e  plate %.4e" % (
            r, t, errors[-1]["u"], errors[-1]["p"], errors[-1]["d"]))
    ok = True
    for k in range(1, len(errors)):
        for c in ("u", "p", "d"):
            order = math.log(errors[k - 1][c] / errors[k][c]) / math.log(2)
            good = order >= a.min_order
            ok = ok and good
            print("%s %s: order %.2f between levels %d and %d (at least %g)"
                  % ("PASS" if good else "FAIL", c, order, k - 1, k, a.min_order))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
