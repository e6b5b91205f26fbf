#!/usr/bin/env python3
"""The closed plate of prm/immersed-closed-plate.prm: a plate immersed
across a square duct (side a, length L, viscosity mu, density 1) under a
pressure difference dp. Checks, at the last row of each run:

  * the pressure jump across the plate p(up) - p(down) within --jump-tol of
    dp (the flow stops: the pressure is hydrostatic on either side);
  * the leakage flux |Q(outlet)| below --max-leak times the flux of the
    unobstructed duct, Q0 = 4 b c^3 G / (3 mu) [1 - 192 c / (pi^5 b)
    sum_{n odd} tanh(n pi b / (2 c)) / n^5] with b = c = a/2, G = dp / L
    (Poiseuille flow in a rectangular duct, White, Viscous Fluid Flow,
    Eq. (3-48));
  * the force balance (force on the fluid + force on the shell, relative)
    below 1e-12 and no shell point outside the fluid;
  * with --penalty-ratio R: the same scene with the penalty alone
    (Immersed coupling/Multiplier = false) leaks at least R times more;
  * with --refine SET...: the scene once more with these settings (a finer
    mesh) leaks less.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene, scene_arguments  # noqa: E402


def duct_flux(a, length, mu, dp):
    b = c = a / 2
    g = dp / length
    s = sum(math.tanh(n * math.pi * b / (2 * c)) / n**5 for n in range(1, 200, 2))
    return 4 * b * c**3 * g / (3 * mu) * (1 - 192 * c / (math.pi**5 * b) * s)


def run(a, tag, extra):
    out = os.path.join(a.output_dir, tag)
    rc = run_scene(a.exe, a.prm, a.set + extra, out, a.np, a.mpiexec)
    if rc != 0:
        print("FAIL: run %s exited with %d" % (tag, rc))
        sys.exit(1)
    return read_csv(os.path.join(out, "functionals.csv"))[-1]


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--side", type=float, default=1.0)
    p.add_argument("--length", type=float, default=2.1)
    p.add_argument("--viscosity", type=float, default=0.1)
    p.add_argument("--dp", type=float, default=10.0)
    p.add_argument("--jump-tol", type=float, default=0.02)
    p.add_argument("--max-leak", type=float, default=0.01)
    p.add_argument("--penalty-ratio", type=float)
    p.add_argument("--refine", action="append", default=[])
    a = p.parse_args()

    q0 = duct_flux(a.side, a.length, a.viscosity, a.dp)
    ok = True

    def check(good, text):
        nonlocal ok
        ok = ok and good
        print(("PASS " if good else "FAIL ") + text)

    row = run(a, "dal", [])
    leak = abs(float(row["Q(outlet)"]))
    jump = float(row["p(up)"]) - float(row["p(down)"])
    check(abs(jump - a.dp) <= a.jump_tol * a.dp,
          "pressure jump %.6g, dp = %.6g (tolerance %.2g relative)"
          % (jump, a.dp, a.jump_tol))
    check(leak <= a.max_leak * q0,
          "leakage %.4e = %.3e Q0 (Q0 = %.5g, limit %.2g Q0)"
          % (leak, leak / q0, q0, a.max_leak))
    balance = float(row["immersed force balance"])
    check(balance <= 1e-12, "force balance fluid vs shell %.3e (limit 1e-12)" % balance)
    outside = float(row["immersed points outside"])
    check(outside == 0, "shell points outside the fluid: %d" % outside)

    if a.penalty_ratio is not None:
        prow = run(a, "penalty", ["Immersed coupling/Multiplier=false"])
        pleak = abs(float(prow["Q(outlet)"]))
        check(pleak >= a.penalty_ratio * leak,
              "penalty alone leaks %.4e, %.1f times the DAL's (at least %g)"
              % (pleak, pleak / max(leak, 1e-300), a.penalty_ratio))
    if a.refine:
        frow = run(a, "fine", a.refine)
        fleak = abs(float(frow["Q(outlet)"]))
        fjump = float(frow["p(up)"]) - float(frow["p(down)"])
        check(fleak < leak, "refined: leakage %.4e < %.4e (ratio %.2f)"
              % (fleak, leak, leak / max(fleak, 1e-300)))
        check(abs(fjump - a.dp) <= a.jump_tol * a.dp,
              "refined: pressure jump %.6g" % fjump)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
