#!/usr/bin/env python3
"""One cardiac cycle of the 3D elastic artery with the scene's default
solvers (prm/artery-lv-resistance.prm: Q1 lumen + conforming neo-Hookean
wall, LV pressure inflow, resistance outflow, mesh motion following the
wall; fluid+wall by GMRES with ILU(3)), at more than 200k DoFs
(`Global refinement = 2` with 16 axial coarse cells instead of 8), with
adaptive time steps (tolerance 1e-2, first step 1e-3, at most 1e-2), on one
and on two ranks: time steps, rejected steps, Newton and GMRES iterations,
preconditioner setups, wall time per step and per cycle, peak memory, and
the outflow rate's maximum and cycle mean with np = 2 against np = 1.

Before it, the baseline in the same invocation: the first 10 steps of
systole (fixed dt = 1e-3) on the refinement-2 mesh with the Newton
tolerances of the scene before this benchmark (relative 1e-8, absolute
1e-6) against the scene's (relative 1e-3, absolute 1e-2).

Writes doc/benchmarks/artery-cycle.md.

  contrib/bench/artery_cycle [--reuse]   (--reuse: read runs already in
                                          VALVEFSI_BENCH_DIR instead of
                                          repeating them)
"""
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm", "artery-lv-resistance.prm")
N = "Fluid/Nonlinear solver/"
OLD_NEWTON = [N + "Relative tolerance=1e-8", N + "Absolute tolerance=1e-6"]
WINDOW = ["Geometry/Global refinement=2", "Time/Time step=1e-3", "Time/End time=0.01"]
CYCLE = ["Geometry/Global refinement=2", "Geometry/Pipe/Axial cells=16",
         "Time/End time=0.86", "Time/Time step=1e-3", "Time/Adaptive time step=true",
         "Time/Error tolerance=1e-2", "Time/Maximum time step=1e-2"]


def run(tag, sets, np_=1):
    out = os.path.join(bc.WORK, "artery-cycle-" + tag)
    if "--reuse" in sys.argv and os.path.isfile(os.path.join(out, "run.json")):
        import csv
        with open(os.path.join(out, "functionals.csv")) as f:
            return json.load(open(os.path.join(out, "run.json"))), list(csv.DictReader(f))
    return bc.run(PRM, sets, out, np_=np_, allow_diverged=True)


def flow(rows):
    """Maximum of the outflow rate, its cycle mean (trapezoidal rule on the
    steps taken) and the mass balance max |Q_in + Q_out + dV/dt| / max |dV/dt|."""
    t = [0.0] + [float(r["time"]) for r in rows]
    q = [float(r["Q(outflow)"]) for r in rows]
    q = [q[0]] + q
    mean = sum(0.5 * (q[i] + q[i - 1]) * (t[i] - t[i - 1]) for i in range(1, len(t))) / t[-1]
    balance = max(abs(float(r["Q(inflow)"]) + float(r["Q(outflow)"]) + float(r["dV_dt"]))
                  for r in rows) / max(abs(float(r["dV_dt"])) for r in rows)
    return max(q), mean, balance


def main():
    t0 = time.time()
    window = []
    for label, sets in (("relative 1e-8, absolute 1e-6 (before; baseline)", OLD_NEWTON),
                        ("relative 1e-3, absolute 1e-2 (the scene's)", [])):
        info, rows = run("window-" + ("old" if sets else "new"), WINDOW + sets)
        n, s = info["nonlinear_iterations"], info["steps"]
        last = rows[-1]
        window.append([label, info["dofs"]["total"], s, "%.1f" % (n / s),
                       "%.1f" % (info["linear_iterations"] / n),
                       "%.1f" % (info["coupling_passes"] / s),
                       "%.1f" % bc.phase(info, "fluid preconditioner setup"),
                       "%.1f" % info["wall_time"], float(last["Q(outflow)"]),
                       float(last["ux(mid)"])])
        print(" | ".join(str(c) for c in window[-1]), flush=True)
    q0, u0 = window[0][8], window[0][9]
    for r in window:
        r.append("%.1e / %.1e" % (abs(r[8] / q0 - 1), abs(r[9] / u0 - 1)))
        r[8], r[9] = "%.7g" % r[8], "%.7g" % r[9]

    cycle, ref = [], None
    for np_ in (1, 2):
        info, rows = run("np%d" % np_, CYCLE, np_)
        a = info.get("adaptive_time_step", {})
        qmax, mean, balance = flow(rows)
        if ref is None:
            ref = (qmax, mean)
        s, n = info["steps"], max(1, info["nonlinear_iterations"])
        dofs = info["dofs"]["total"]
        cycle.append([np_, dofs, "%s (t = %.3f)" % (info["status"], float(rows[-1]["time"])), s,
                      a.get("rejected_steps", "-"),
                      "%.2g / %.2g" % (a["smallest_time_step"], a["largest_time_step"]) if a else "-",
                      "%.1f" % (n / s), "%.1f" % (info["linear_iterations"] / n),
                      info["counters"].get("fluid preconditioner setups", "-"),
                      "%.2f" % (info["wall_time"] / s), "%.0f" % info["wall_time"],
                      "%.1f" % (1024 * info["peak_memory_MB_total"] / dofs),
                      "%.6g (%+.1e)" % (qmax, qmax / ref[0] - 1),
                      "%.6g (%+.1e)" % (mean, mean / ref[1] - 1), "%.1e" % balance])
        print(" | ".join(str(c) for c in cycle[-1]), flush=True)

    md = "# 3D elastic artery: one cardiac cycle with the default solvers\n\n"
    md += ("Generated by `contrib/bench/artery_cycle` on %s (%s), %.0f s in all. "
           "`prm/artery-lv-resistance.prm` with its default solvers (fluid+wall: GMRES "
           "with ILU(3), one Newton system; mesh motion: CG with AMG), one run each.\n\n"
           % (time.strftime("%Y-%m-%d"), bc.machine(), time.time() - t0))
    md += ("## Baseline in the same invocation: the Newton tolerances per coupling pass\n\n"
           "The first 10 steps of systole, dt = 1e-3, `Global refinement = 2`, one rank. "
           "Per step: Newton iterations of all coupling passes, coupling passes; "
           "GMRES per Newton step; the last two columns are relative to the first row "
           "at the last step.\n\n")
    md += bc.table(["Newton tolerance", "DoFs", "steps", "Newton / step", "GMRES / Newton",
                    "passes / step", "ILU setup [s]", "wall [s]", "Q(outflow)", "u_x(mid)",
                    "ΔQ / Δu_x"], window)
    md += ("\n## One cycle (0.86 s) from rest at 80 mmHg\n\n"
           "`Global refinement = 2`, `Geometry/Pipe/Axial cells = 16`; `Time/Adaptive "
           "time step = true`, `Error tolerance = 1e-2`, first step 1e-3, `Maximum time "
           "step = 1e-2`. The outflow's maximum and mean are compared with np = 1 "
           "(relative difference in brackets); 'balance' is max |Q_in + Q_out + dV/dt| / "
           "max |dV/dt| over the steps.\n\n")
    md += bc.table(["np", "DoFs", "status", "steps", "rejected", "dt min / max [s]",
                    "Newton / step", "GMRES / Newton", "ILU setups", "wall / step [s]",
                    "wall / cycle [s]", "peak memory [KB/DoF]", "Q_out max", "Q_out mean",
                    "balance"], cycle)
    bc.write_doc("artery-cycle.md", md)


if __name__ == "__main__":
    main()
