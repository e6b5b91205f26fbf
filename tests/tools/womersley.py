#!/usr/bin/env python3
"""Womersley flow in a rigid circular pipe: run prm/womersley.prm and check
the flow rate and the centreline velocity against the analytic solution.

The pipe (radius R, axis z) is driven by -dp/dz = P0 + P1 cos(omega t).
With alpha = R sqrt(omega rho / mu) and Lambda = i^{3/2} alpha (Womersley
1955; ../shared/REFERENCES.md):
  u(r,t) = P0/(4 mu) (R^2 - r^2)
         + Re{ P1/(i rho omega) [1 - J0(Lambda r/R)/J0(Lambda)] e^{i omega t} }
  Q(t)   = P0 pi R^4/(8 mu)
         + Re{ P1 pi R^2/(i rho omega) [1 - 2 J1(Lambda)/(Lambda J0(Lambda))]
               e^{i omega t} }
The run starts from the exact periodic state (velocity and its time
derivative are written as polynomials in r^2 from the Bessel series), so
the error is the discretization error alone. The errors are the maxima over
all steps of |Q - Q_exact| and |w_c - w_c,exact|, relative to the maxima of
|Q_exact| and |w_c,exact|.

  --refinements 0 1 2  runs the levels in turn and also requires each error
                       to decrease under refinement (convergence study);
  --time-steps a b c   the time step of each level;
  --max-steps N        also requires at most N steps (adaptive stepping).
"""
import cmath
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import (check_gmres_per_newton, read_csv, run_scene,  # noqa: E402
                        scene_arguments)


def bessel(n, z, terms=80):
    """J_n(z) for complex z by its power series (|z| up to ~20)."""
    s, term = 0j, (z / 2) ** n / math.factorial(n)
    for k in range(terms):
        s += term
        term *= -(z / 2) ** 2 / ((k + 1) * (k + 1 + n))
    return s


class Womersley:
    def __init__(self, R, rho, mu, omega, P0, P1):
        self.R, self.rho, self.mu, self.omega = R, rho, mu, omega
        self.P0, self.P1 = P0, P1
        self.alpha = R * math.sqrt(omega * rho / mu)
        self.lam = cmath.exp(1j * 3 * math.pi / 4) * self.alpha  # i^{3/2} alpha
        self.j0 = bessel(0, self.lam)
        self.j1 = bessel(1, self.lam)

    def velocity(self, r, t):
        steady = self.P0 / (4 * self.mu) * (self.R ** 2 - r ** 2)
        osc = self.P1 / (1j * self.rho * self.omega) * (
            1 - bessel(0, self.lam * r / self.R) / self.j0)
        return steady + (osc * cmath.exp(1j * self.omega * t)).real

    def errors(self, rows):
        """The largest |Q - Q_exact| and |w_c - w_c,exact| over the rows of
        functionals.csv, relative to the largest |Q_exact|, |w_c,exact|."""
        eq = ew = sq = sw = 0.0
        for r in rows:
            t = float(r["time"])
            q, qe = float(r["Q(outflow)"]), self.flow_rate(t)
            wc, we = float(r["w(centre)"]), self.velocity(0.0, t)
            eq, ew = max(eq, abs(q - qe)), max(ew, abs(wc - we))
            sq, sw = max(sq, abs(qe)), max(sw, abs(we))
        return eq / sq, ew / sw

    def flow_rate(self, t):
        steady = self.P0 * math.pi * self.R ** 4 / (8 * self.mu)
        osc = self.P1 * math.pi * self.R ** 2 / (1j * self.rho * self.omega) * (
            1 - 2 * self.j1 / (self.lam * self.j0))
        return steady + (osc * cmath.exp(1j * self.omega * t)).real

    def profile_polynomials(self, t=0.0, terms=24):
        """Coefficients c_k of u(r,t) and du/dt(r,t) in s2^k, s2 = r^2/R^2."""
        e = cmath.exp(1j * self.omega * t)
        amp = self.P1 / (1j * self.rho * self.omega) * e
        u, du = [], []
        z = (self.lam / 2) ** 2
        for k in range(terms):
            ak = (-z) ** k / math.factorial(k) ** 2  # J0(lam s) = sum ak s^{2k}
            ck = -amp * ak / self.j0
            if k == 0:
                ck += amp
            u.append(ck.real)
            du.append((1j * self.omega * ck).real)
        u[0] += self.P0 / (4 * self.mu) * self.R ** 2
        u[1] -= self.P0 / (4 * self.mu) * self.R ** 2
        return u, du


def horner(coefficients, var):
    text = "%.17g" % coefficients[-1]
    for c in reversed(coefficients[:-1]):
        text = "%.17g + %s*(%s)" % (c, var, text)
    return text


def exact_periodic_state(radius=0.5, density=1.0, viscosity=0.1, period=1.0,
                         P0=2.0, P1=8.0):
    """The Womersley solution of prm/womersley.prm (its defaults) and the
    --set entries that start a run from its state at t = 0."""
    w = Womersley(radius, density, viscosity, 2 * math.pi / period, P0, P1)
    u, du = w.profile_polynomials()
    s2 = "((x^2+y^2)/%.17g)" % (radius ** 2)
    return w, ["Fluid/Initial conditions/Velocity=0; 0; " + horner(u, s2),
               "Fluid/Initial conditions/Velocity time derivative=0; 0; " + horner(du, s2)]


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--radius", type=float, default=0.5)
    p.add_argument("--density", type=float, default=1.0)
    p.add_argument("--viscosity", type=float, default=0.1)
    p.add_argument("--period", type=float, default=1.0)
    p.add_argument("--P0", type=float, default=2.0)
    p.add_argument("--P1", type=float, default=8.0)
    p.add_argument("--tolerance", type=float, default=0.03)
    p.add_argument("--refinements", type=int, nargs="*", default=None)
    p.add_argument("--time-steps", type=float, nargs="*", default=None,
                   help="time step per refinement level (default: the prm's)")
    p.add_argument("--max-steps", type=int, default=None,
                   help="also require at most this many steps (adaptive "
                        "time stepping)")
    p.add_argument("--max-jacobians", type=int, default=None,
                   help="also require at most this many fluid Jacobian "
                        "assemblies (run.json counters)")
    p.add_argument("--max-gmres-per-newton", type=float, default=None,
                   help="fail if the run needs more GMRES iterations per "
                   "Newton step on average")
    p.add_argument("--print-initial-condition", action="store_true")
    a = p.parse_args()

    w, state = exact_periodic_state(a.radius, a.density, a.viscosity, a.period,
                                    a.P0, a.P1)
    if a.print_initial_condition:
        print("alpha = %.4f" % w.alpha)
        for entry in state:
            name, value = entry.split("=", 1)
            print("set %s = %s" % (name.split("/")[-1], value))
        return
    print("Womersley number alpha = %.4f, Q0 = %.6g" % (w.alpha, w.flow_rate(0)))
    sets = ["Scene/Constants=R=%.17g, L=2, rho=%.17g, mu=%.17g, T=%.17g, "
            "P0=%.17g, P1=%.17g" % (a.radius, a.density, a.viscosity,
                                    a.period, a.P0, a.P1)] + state + a.set
    levels = a.refinements if a.refinements else [None]
    ok, history = True, []
    for i, level in enumerate(levels):
        extra = [] if level is None else ["Geometry/Global refinement=%d" % level]
        if a.time_steps:
            extra.append("Time/Time step=%.17g" % a.time_steps[i])
        out = a.output_dir if level is None else os.path.join(a.output_dir,
                                                              "ref%d" % level)
        rc = run_scene(a.exe, a.prm, sets + extra, out, a.np, a.mpiexec)
        run = json.load(open(os.path.join(out, "run.json")))
        if rc != 0 or run["status"] != "completed":
            print("FAIL run status %s (exit code %d)" % (run["status"], rc))
            sys.exit(1)
        rows = read_csv(os.path.join(out, "functionals.csv"))
        eq, ew = w.errors(rows)
        history.append((level, run["dofs"]["total"], run["steps"],
                        run["wall_time"], eq, ew))
        good = eq < a.tolerance and ew < a.tolerance
        if a.max_steps is not None and run["steps"] > a.max_steps:
            print("FAIL %d steps, more than %d" % (run["steps"], a.max_steps))
            good = False
        if a.max_jacobians is not None:
            n_jac = run.get("counters", {}).get("fluid Jacobian assemblies", -1)
            print("%s %d fluid Jacobian assemblies, at most %d"
                  % ("PASS" if 0 <= n_jac <= a.max_jacobians else "FAIL",
                     n_jac, a.max_jacobians))
            good = good and 0 <= n_jac <= a.max_jacobians
        if a.max_gmres_per_newton is not None:
            good = check_gmres_per_newton(run, a.max_gmres_per_newton) and good
        print("%s refinement %s: DoFs %d, steps %d, wall %.1f s, "
              "relative error Q %.3e, centreline velocity %.3e (tolerance %.2e)"
              % ("PASS" if good else "FAIL", level, run["dofs"]["total"],
                 run["steps"], run["wall_time"], eq, ew, a.tolerance))
        ok = ok and good
    for prev, cur in zip(history, history[1:]):
        conv = cur[4] < prev[4] and cur[5] < prev[5]
        print("%s errors decrease from refinement %s to %s: Q %.2f x, w_c %.2f x"
              % ("PASS" if conv else "FAIL", prev[0], cur[0],
                 prev[4] / cur[4], prev[5] / cur[5]))
        ok = ok and conv
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
