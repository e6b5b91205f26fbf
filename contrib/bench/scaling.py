#!/usr/bin/env python3
"""Per-rank costs for the scaling plan (doc/design.md, "Parallel runs"):

1. Womersley 3D Q2, refinement 2 (89,284 DoFs), 2 steps from the exact
   periodic state, on np = 1 and 2, with the monolithic AMG ('auto'; its
   coarse levels smoothed by the fine level's ILU, the previous default, and
   by symmetric Gauss-Seidel, the default now) and the block preconditioner
   with velocity ILU: wall time of the whole run and of each phase
   (assembly, preconditioner setup, GMRES), GMRES iterations per Newton
   step, preconditioner setups, peak memory per rank, and the parallel
   efficiency T_1 / (np T_np) of each phase.
2. Correctness on more ranks than cores: refinement 1, 8 steps, np = 1, 2
   and 4 (oversubscribed on this 2-core machine; its times are not
   speed-ups): the flow rate against np = 1 and against the analytic
   Womersley flow.

Writes doc/benchmarks/scaling.md.

  contrib/bench/scaling [--quick]   (--quick: refinement 1 only)
"""
import math
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

sys.path.insert(0, os.path.join(bc.ROOT, "tests", "tools"))
from womersley import Womersley, horner  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm", "womersley.prm")
L = "Fluid/Linear solver/"
# (on the Q2 Jacobian: the block preconditioner does not work with the
# scene's Q1 iso Q2 preconditioner matrix)
Q = "Fluid/Preconditioner matrix=Jacobian"
CONFIGS = {"auto, coarse levels ILU (previous default)": [Q, L + "AMG coarse-level smoother=same"],
           "auto (monolithic AMG)": [Q],
           "block, velocity ILU": [Q, L + "Preconditioner=block"]}
R, RHO, MU, T, P0, P1 = 0.5, 1.0, 0.1, 1.0, 2.0, 8.0
PHASES = [("assembly", ["fluid assembly"]), ("preconditioner setup", ["fluid preconditioner setup"]),
          ("GMRES", ["fluid linear solve"])]


def settings(ref, steps):
    w = Womersley(R, RHO, MU, 2 * math.pi / T, P0, P1)
    u, du = w.profile_polynomials()
    s2 = "((x^2+y^2)/%.17g)" % (R * R)
    return w, ["Geometry/Global refinement=%d" % ref, "Time/Time step=0.0125",
               "Time/End time=%g" % (steps * 0.0125),
               "Fluid/Initial conditions/Velocity=0; 0; " + horner(u, s2),
               "Fluid/Initial conditions/Velocity time derivative=0; 0; " + horner(du, s2)]


def flow_error(w, rows):
    return max(abs(float(r["Q(outflow)"]) - w.flow_rate(float(r["time"]))) for r in rows) / 1.19


def per_rank_costs(ref, steps):
    w, base = settings(ref, steps)
    rows, times = [], {}
    for cfg, extra in CONFIGS.items():
        for np_ in (1, 2):
            info, csv_rows = bc.run(PRM, base + extra, os.path.join(
                bc.WORK, "scaling-%d-%s-np%d" % (ref, "".join(c for c in cfg if c.isalnum()), np_)),
                np_=np_)
            ph = {name: sum(bc.phase(info, k) for k in keys) for name, keys in PHASES}
            ph["whole run"] = info["wall_time"]
            ph["other"] = info["wall_time"] - sum(ph[n] for n, _ in PHASES)
            times[(cfg, np_)] = ph
            n = max(1, info["nonlinear_iterations"])
            rows.append([cfg, np_, info["dofs"]["total"], info["steps"],
                         "%.1f" % (info["linear_iterations"] / n),
                         info.get("counters", {}).get("fluid preconditioner setups", "-")] +
                        ["%.2f" % ph[k] for k in ("whole run", "assembly", "preconditioner setup",
                                                  "GMRES", "other")] +
                        ["%.0f" % info["peak_memory_MB_per_rank_max"],
                         "%.2e" % flow_error(w, csv_rows)])
            print(" | ".join(str(c) for c in rows[-1]), flush=True)
    eff = []
    for cfg in CONFIGS:
        t1, t2 = times[(cfg, 1)], times[(cfg, 2)]
        eff.append([cfg] + ["%.2f (%.0f %%)" % (t1[k] / t2[k], 50 * t1[k] / t2[k])
                            if t2[k] > 0 else "-" for k in
                            ("whole run", "assembly", "preconditioner setup", "GMRES", "other")])
    return rows, eff


def correctness():
    w, base = settings(1, 8)
    rows, ref_rows = [], None
    for np_ in (1, 2, 4):
        info, csv_rows = bc.run(PRM, base + CONFIGS["block, velocity ILU"],
                                os.path.join(bc.WORK, "scaling-check-np%d" % np_), np_=np_)
        if ref_rows is None:
            ref_rows = csv_rows
        diff = max(abs(float(a["Q(outflow)"]) - float(b["Q(outflow)"]))
                   for a, b in zip(ref_rows, csv_rows)) / 1.19
        n = max(1, info["nonlinear_iterations"])
        rows.append([np_, info["dofs"]["total"], info["steps"],
                     "%.1f" % (info["linear_iterations"] / n), "%.2e" % diff,
                     "%.2e" % flow_error(w, csv_rows), "%.2f" % info["wall_time"]])
        print(" | ".join(str(c) for c in rows[-1]), flush=True)
    return rows


def main():
    quick = "--quick" in sys.argv
    t0 = time.time()
    ref = 1 if quick else 2
    cost_rows, eff_rows = per_rank_costs(ref, 8 if quick else 2)
    check_rows = correctness()
    md = "# Per-rank costs and rank-count independence\n\n"
    md += ("Generated by `contrib/bench/scaling` on %s (%s), %.0f s in all. One rank per core; "
           "np = 4 runs two ranks per core (oversubscribed), so only its numbers, not its "
           "times, are results.\n\n" % (time.strftime("%Y-%m-%d"), bc.machine(), time.time() - t0))
    md += ("## Womersley 3D Q2, refinement %d, %s steps from the exact periodic state\n\n"
           % (ref, 8 if quick else 2))
    md += ("Phases are the maxima over the ranks (run.json); 'other' is the rest of the "
           "whole run (mesh, DoFs, sparsity, output, start-up). Error: max |Q - Q_exact| / Q_max "
           "over the steps.\n\n")
    md += bc.table(["preconditioner", "np", "DoFs", "steps", "GMRES / Newton",
                    "preconditioner setups", "whole run [s]",
                    "assembly [s]", "preconditioner setup [s]", "GMRES [s]", "other [s]",
                    "peak MB per rank", "error"], cost_rows)
    md += "\nSpeed-up T_1 / T_2 (parallel efficiency T_1 / (2 T_2)):\n\n"
    md += bc.table(["preconditioner", "whole run", "assembly", "preconditioner setup", "GMRES",
                    "other"], eff_rows)
    md += ("\n## Rank-count independence (refinement 1, 8 steps, block + velocity ILU)\n\n"
           "abs(Q_np - Q_1) / Q_max: the largest difference over the steps.\n\n")
    md += bc.table(["np", "DoFs", "steps", "GMRES / Newton", "max abs(Q_np - Q_1) / Q_max",
                    "error against exact", "wall [s]"], check_rows)
    bc.write_doc("scaling.md", md)


if __name__ == "__main__":
    main()
