#!/usr/bin/env python3
"""Run tests/prm/pipe-outflow.prm with a resistance or RCR outflow and check
the mean outlet pressure against the lumped model driven by the imposed
flow rate Q(t) = Q0 (1 + A sin(2 pi t / T)):
  resistance  p(t) = p0 + R Q(t)
  rcr         p(t) = R_p Q(t) + p_c(t),  C dp_c/dt = Q - (p_c - p_d)/R_d,
              p_c(0) = p_c0 (integrated here by RK4 with 1000 substeps per
              time step of the scene).
The initial pressure is set to the model's value at t = 0.
The error is max_t |p - p_model| / max_t |p_model| over all steps; the
mean Newton iterations per step (from run.json) are printed and bounded.
With --time-steps dt1 dt2 ... the scene runs once per time step and the
observed order of the error (least squares) must reach --min-order.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import run_scene, read_csv, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--model", choices=["resistance", "rcr"], required=True)
    p.add_argument("--Q0", type=float, default=10.0)
    p.add_argument("--A", type=float, default=0.5)
    p.add_argument("--T", type=float, default=0.2)
    p.add_argument("--R", type=float, default=70.0)
    p.add_argument("--p0", type=float, default=80 * 1333.22)
    p.add_argument("--Rp", type=float, default=121.0)
    p.add_argument("--C", type=float, default=1.5e-5)
    p.add_argument("--Rd", type=float, default=1212.0)
    p.add_argument("--pd", type=float, default=0.0)
    p.add_argument("--pc0", type=float, default=0.0)
    p.add_argument("--tolerance", type=float, default=0.01)
    p.add_argument("--max-newton", type=float, default=6.0,
                   help="bound on the mean Newton iterations per step")
    p.add_argument("--time-steps", type=float, nargs="*", default=None)
    p.add_argument("--min-order", type=float, default=1.8)
    p.add_argument("--capacitor", action="store_true",
                   help="rcr: compare the capacitor pressure p_c(outflow) of "
                        "the condition with the ODE's p_c instead of the mean "
                        "outlet pressure with R_p Q + p_c (the time "
                        "integration of the ODE alone)")
    p.add_argument("--discrete-flow-rate", action="store_true",
                   help="drive the model with c Q(t), c the mean ratio of the "
                        "computed outflow rate to Q(t) (removes the "
                        "interpolation error of the inflow profile, which "
                        "does not depend on the time step)")
    a = p.parse_args()
    if a.time_steps:
        ok, errors = True, []
        for dt in a.time_steps:
            e, good = run_once(a, ["Time/Time step=%.17g" % dt],
                               os.path.join(a.output_dir, "dt%g" % dt))
            errors.append(e)
            ok = ok and good
        xs = [math.log(dt) for dt in a.time_steps]
        ys = [math.log(e) for e in errors]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        order = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / \
            sum((x - mx) ** 2 for x in xs)
        good = order >= a.min_order
        print("%s observed order in time %.3f (required >= %.2f); errors %s"
              % ("PASS" if good else "FAIL", order, a.min_order,
                 ", ".join("%.3e" % e for e in errors)))
        sys.exit(0 if ok and good else 1)
    e, ok = run_once(a, [], a.output_dir)
    sys.exit(0 if ok else 1)


def run_once(a, extra, output_dir):

    def Q(t):
        return a.Q0 * (1 + a.A * math.sin(2 * math.pi * t / a.T))

    bc = "Fluid/Boundary conditions/outflow/"
    sets = ["Scene/Constants=R=0.5, Q0=%.17g, A=%.17g, T=%.17g"
            % (a.Q0, a.A, a.T), bc + "Type=" + a.model]
    # The initial pressure is the one the outflow model gives for Q(0) (an
    # inconsistent one makes p_{n+1} oscillate for a few steps, see
    # doc/design.md).
    p_init = a.p0 + a.R * Q(0) if a.model == "resistance" else a.Rp * Q(0) + a.pc0
    sets.append("Fluid/Initial conditions/Pressure=%.17g" % p_init)
    if a.model == "resistance":
        sets += [bc + "Resistance=%.17g" % a.R, bc + "Pressure=%.17g" % a.p0]
    else:
        sets += [bc + "Proximal resistance=%.17g" % a.Rp,
                 bc + "Capacitance=%.17g" % a.C,
                 bc + "Distal resistance=%.17g" % a.Rd,
                 bc + "Distal pressure=%.17g" % a.pd,
                 bc + "Initial capacitor pressure=%.17g" % a.pc0]
    rc = run_scene(a.exe, a.prm, sets + a.set + extra, output_dir, a.np,
                   a.mpiexec)
    run = json.load(open(os.path.join(output_dir, "run.json")))
    if rc != 0 or run["status"] != "completed":
        print("FAIL run status %s (exit code %d)" % (run["status"], rc))
        sys.exit(1)
    rows = read_csv(os.path.join(output_dir, "functionals.csv"))
    c = 1.0
    if a.discrete_flow_rate:
        ratios = [float(r["Q(outflow)"]) / Q(float(r["time"])) for r in rows]
        c = sum(ratios) / len(ratios)
        print("discrete flow rate / Q(t) = %.8f" % c)

    def Q_model(t):
        return c * Q(t)

    model = []
    if a.model == "resistance":
        model = [a.p0 + a.R * Q_model(float(r["time"])) for r in rows]
    else:
        pc, t = a.pc0, 0.0
        f = lambda tt, y: (Q_model(tt) - (y - a.pd) / a.Rd) / a.C  # noqa: E731
        for r in rows:
            t1 = float(r["time"])
            n = 1000
            h = (t1 - t) / n
            for _ in range(n):
                k1 = f(t, pc)
                k2 = f(t + h / 2, pc + h / 2 * k1)
                k3 = f(t + h / 2, pc + h / 2 * k2)
                k4 = f(t + h, pc + h * k3)
                pc += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
                t += h
            model.append(pc if a.capacitor else a.Rp * Q_model(t1) + pc)
    column = "p_c(outflow)" if a.capacitor else "p_mean(outflow)"
    err = max(abs(float(r[column]) - m) for r, m in zip(rows, model))
    scale = max(abs(m) for m in model)
    qerr = max(abs(float(r["Q(outflow)"]) - Q(float(r["time"]))) for r in rows)
    newton = run["nonlinear_iterations"] / max(run["steps"], 1)
    ok = err / scale < a.tolerance and newton <= a.max_newton
    print("%s %s outflow: max |p - p_model| / max |p_model| = %.3e (tolerance "
          "%.1e); flow rate deviation from Q(t) %.2e relative; %.2f Newton "
          "iterations per step (bound %.1f); %d steps, %.1f s"
          % ("PASS" if ok else "FAIL", a.model, err / scale, a.tolerance,
             qerr / a.Q0, newton, a.max_newton, run["steps"], run["wall_time"]))
    return err / scale, ok


if __name__ == "__main__":
    main()
