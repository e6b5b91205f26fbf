#!/usr/bin/env python3
"""One cardiac cycle of the 3D elastic artery with the scene's default
solvers (prm/artery-lv-resistance.prm: Q1 lumen + conforming neo-Hookean
wall, LV pressure inflow, resistance outflow, mesh motion following the
wall; fluid+wall by GMRES with ILU(1) on the diagonal scaled by 1.02), at
more than 200k DoFs (`Global refinement = 2` with 16 axial coarse cells
instead of 8), with adaptive time steps (tolerance 1e-2, first step 1e-3,
at most 1e-2), on one and (with --np2) on two ranks: time steps, rejected
steps, Newton and GMRES iterations, preconditioner setups and ILU shift
increases, wall time per step and per cycle, peak memory, and the outflow
rate's maximum and cycle mean with np = 2 against np = 1.

Before it, the baseline in the same invocation: the scene's solver before
(ILU(3), unshifted) against the scene's now, on the first 10 steps of
systole (fixed dt = 1e-3) on the refinement-2 mesh of 8 axial cells and
over one cycle at refinement 0 (adaptive steps as above).

Writes doc/benchmarks/artery-cycle.md.

  contrib/bench/artery_cycle [--reuse] [--np2]
      --reuse: read runs already in VALVEFSI_BENCH_DIR instead of repeating them
      --np2:   also the cycle on two ranks
"""
import csv
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm", "artery-lv-resistance.prm")
L = "Fluid/Linear solver/"
SOLVERS = [("ILU(3), unshifted (the scene's before; baseline)", "ilu3",
            [L + "ILU fill=3", L + "ILU relative threshold=1"]),
           ("ILU(1), relative threshold 1.02 (the scene's)", "ilu1-shift", [])]
WINDOW = ["Geometry/Global refinement=2", "Time/Time step=1e-3", "Time/End time=0.01"]
ADAPTIVE = ["Time/End time=0.86", "Time/Time step=1e-3", "Time/Adaptive time step=true",
            "Time/Error tolerance=1e-2", "Time/Maximum time step=1e-2"]
CYCLE = ["Geometry/Global refinement=2", "Geometry/Pipe/Axial cells=16"] + ADAPTIVE


RUN_TIME = [0.0]  # wall time of the runs on this page, reused ones included


def run(tag, sets, np_=1):
    out = os.path.join(bc.WORK, "artery-cycle-" + tag)
    if "--reuse" in sys.argv and os.path.isfile(os.path.join(out, "run.json")):
        with open(os.path.join(out, "functionals.csv")) as f:
            info, rows = json.load(open(os.path.join(out, "run.json"))), list(csv.DictReader(f))
    else:
        info, rows = bc.run(PRM, sets, out, np_=np_, allow_diverged=True)
    RUN_TIME[0] += info["wall_time"]
    return info, rows


def main():
    window, coarse = [], []
    for label, tag, sets in SOLVERS:
        info, rows = run("window-" + tag, WINDOW + sets)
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
    for label, tag, sets in SOLVERS:
        info, rows = run("ref0-" + tag, ["Geometry/Global refinement=0"] + ADAPTIVE + sets)
        qmax, mean, balance = bc.outflow_summary(rows)
        s, n = info["steps"], info["nonlinear_iterations"]
        limit = bc.coupling_limit_steps(info, rows)
        coarse.append([label, info["dofs"]["total"], s, info["coupling_passes"], limit, n,
                       info["linear_iterations"], "%.1f" % info["wall_time"], qmax, mean,
                       "%.1e" % balance])
        print(" | ".join(str(c) for c in coarse[-1]), flush=True)
    q0, m0 = coarse[0][8], coarse[0][9]
    for r in coarse:
        r[8] = "%.6f (%+.1e)" % (r[8], r[8] / q0 - 1)
        r[9] = "%.6f (%+.1e)" % (r[9], r[9] / m0 - 1)

    cycle, ref = [], None
    for np_ in (1, 2) if "--np2" in sys.argv else (1,):
        info, rows = run("ilu1-shift-np%d" % np_, CYCLE, np_)
        a = info.get("adaptive_time_step", {})
        qmax, mean, balance = bc.outflow_summary(rows)
        if ref is None:
            ref = (qmax, mean)
        s, n = info["steps"], max(1, info["nonlinear_iterations"])
        dofs = info["dofs"]["total"]
        limit = bc.coupling_limit_steps(info, rows)
        cycle.append([np_, dofs, "%s (t = %.3f)" % (info["status"], float(rows[-1]["time"])), s,
                      "%.1f (%d)" % (info["coupling_passes"] / s, limit),
                      a.get("rejected_steps", "-"),
                      "%.2g / %.2g" % (a["smallest_time_step"], a["largest_time_step"]) if a else "-",
                      "%.1f" % (n / s), "%.1f" % (info["linear_iterations"] / n),
                      "%s (%s)" % (info["counters"].get("fluid preconditioner setups", "-"),
                                   info["counters"].get("fluid ILU shift increases", 0)),
                      "%.2f" % (info["wall_time"] / s), "%.0f" % info["wall_time"],
                      "%.1f" % (1024 * info["peak_memory_MB_total"] / dofs),
                      "%.6g (%+.1e)" % (qmax, qmax / ref[0] - 1),
                      "%.6g (%+.1e)" % (mean, mean / ref[1] - 1), "%.1e" % balance])
        print(" | ".join(str(c) for c in cycle[-1]), flush=True)

    md = "# 3D elastic artery: one cardiac cycle with the default solvers\n\n"
    md += ("Generated by `contrib/bench/artery_cycle` on %s (%s); the runs take %.0f s "
           "in all. `prm/artery-lv-resistance.prm` with its default solvers (fluid+wall: "
           "GMRES with ILU(1) on the diagonal scaled by 1.02, one Newton system; mesh "
           "motion: CG with AMG), one run each.\n\n"
           % (time.strftime("%Y-%m-%d"), bc.machine(), RUN_TIME[0]))
    md += ("## Baseline in the same invocation: the scene's solver before\n\n"
           "The first 10 steps of systole, dt = 1e-3, `Global refinement = 2` (8 axial "
           "cells), one rank. Per step: Newton iterations of all coupling passes, "
           "coupling passes; GMRES per Newton step; the last column is relative to the "
           "first row at the last step.\n\n")
    md += bc.table(["fluid+wall preconditioner", "DoFs", "steps", "Newton / step", "GMRES / Newton",
                    "passes / step", "ILU setup [s]", "wall [s]", "Q(outflow)", "u_x(mid)",
                    "ΔQ / Δu_x"], window)
    md += ("\nOne cycle at `Global refinement = 0` with the adaptive steps below; 'at the "
           "limit': steps whose coupling passes stopped at `Scene/Coupling/Iterations` "
           "without reaching the coupling tolerance. The outflow's maximum and mean are "
           "relative to the first row.\n\n")
    md += bc.table(["fluid+wall preconditioner", "DoFs", "steps", "passes", "at the limit", "Newton",
                    "GMRES", "wall [s]", "Q_out max", "Q_out mean", "balance"], coarse)
    md += ("\n## One cycle (0.86 s) from rest at 80 mmHg\n\n"
           "`Global refinement = 2`, `Geometry/Pipe/Axial cells = 16`; `Time/Adaptive "
           "time step = true`, `Error tolerance = 1e-2`, first step 1e-3, `Maximum time "
           "step = 1e-2`; everything else the scene's (Newton per coupling pass to "
           "relative 1e-3, absolute 1e-6). 'at the limit': steps whose coupling passes "
           "stopped at the pass limit; 'ILU setups (shift increases)': factorizations, and "
           "how many of them raised the diagonal factor after a failed one. The outflow's "
           "maximum and mean are compared with np = 1 (relative difference in brackets); "
           "'balance' is max |Q_in + Q_out + dV/dt| / max |dV/dt| over the steps.\n\n")
    md += bc.table(["np", "DoFs", "status", "steps", "passes / step (at the limit)", "rejected",
                    "dt min / max [s]",
                    "Newton / step", "GMRES / Newton", "ILU setups (shift increases)",
                    "wall / step [s]",
                    "wall / cycle [s]", "peak memory [KB/DoF]", "Q_out max", "Q_out mean",
                    "balance"], cycle)
    if "--np2" not in sys.argv:
        md += "\nThe two-rank cycle was not run for this page (`--np2`).\n"
    md += ("\nWhy the scene left ILU(3) (an earlier single run, not on this page): the "
           "same cycle with ILU(3) unshifted reached step 138 (t = 0.456 s); "
           "in step 139 the ILU rebuilt after a 54-iteration solve (above "
           "`Rebuild iterations` = 50) took 41 s and gave a NaN at the first GMRES "
           "iteration, again at half the step, and at a quarter GMRES ran to its limit "
           "of 1,000 iterations (2 min 20 s per Newton step). An ILU of this system "
           "meets pivots near zero; the shift keeps them away from it, and a failed "
           "fresh ILU now raises it by itself (`ILU relative threshold`).\n")
    bc.write_doc("artery-cycle.md", md)


if __name__ == "__main__":
    main()
