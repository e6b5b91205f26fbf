#!/usr/bin/env python3
"""The 3D elastic artery (prm/artery-lv-resistance.prm: lumen + conforming
neo-Hookean wall, LV pressure inflow, resistance outflow, mesh motion) over
three refinements, with the fluid+wall system solved

- by the sparse direct solve (MUMPS; the conforming-FSI tests' setting, the
  baseline),
- by GMRES with 'auto' (the monolithic AMG for a transient scene),
- by GMRES with the block preconditioner (velocity ILU; the wall's
  velocity is in the velocity block),
- by GMRES with ILU(1) and ILU(3) (the scene's setting before), and with
  the block preconditioner on ILU(3),
- by GMRES with ILU(1) on the diagonal scaled by 1.02 (ILU relative
  threshold; the scene's setting),

each for the first STEPS steps of systole from the same state, on one rank,
with every coupling pass's Newton solve to 1e-8 of its first residual (the
scene's tolerances before contrib/bench/artery_cycle; pinned here so that
every solver does the same nonlinear work as when this page was measured):
status, Newton iterations per step, GMRES iterations per Newton step (and
their growth per refinement), wall time per step, peak memory per DoF, and
the difference of the outflow rate and of the wall displacement from the
direct solve. The shifted ILU(1), ILU(3) and the block preconditioner on
ILU(3) run on all three levels, the others on the two coarser ones (they
stagnate from refinement 1 on). A fresh ILU that fails is rebuilt with a
raised shift (doc/parameters.md, ILU relative threshold), which the
unshifted ILU(1) rows show.

Writes doc/benchmarks/artery.md.

  contrib/bench/artery [--quick]   (--quick: refinements 0 and 1)
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm", "artery-lv-resistance.prm")
L = "Fluid/Linear solver/"
G = [L + "Solver=gmres"]
NEWTON = ["Fluid/Nonlinear solver/Relative tolerance=1e-8",
          "Fluid/Nonlinear solver/Absolute tolerance=1e-6"]
CONFIGS = {"direct (baseline)": [L + "Solver=direct"],
           "GMRES + auto (monolithic AMG)": G + [L + "Preconditioner=auto"],
           "GMRES + block, velocity ILU": G + [L + "Preconditioner=block", L + "ILU fill=1",
                                               L + "ILU relative threshold=1"],
           "GMRES + ilu": G + [L + "Preconditioner=ilu", L + "ILU fill=1",
                               L + "ILU relative threshold=1"],
           "GMRES + ilu, fill 3 (the scene's before)": G + [L + "Preconditioner=ilu",
                                                            L + "ILU fill=3",
                                                            L + "ILU relative threshold=1"],
           "GMRES + ilu, relative threshold 1.02 (the scene's)": G + [
               L + "Preconditioner=ilu", L + "ILU fill=1", L + "ILU relative threshold=1.02"],
           "GMRES + block, velocity ILU fill 3": G + [L + "Preconditioner=block",
                                                      L + "ILU fill=3",
                                                      L + "ILU relative threshold=1"]}
ALL_LEVELS = ("direct (baseline)", "GMRES + ilu, fill 3 (the scene's before)",
              "GMRES + ilu, relative threshold 1.02 (the scene's)",
              "GMRES + block, velocity ILU fill 3")
STEPS = 3
TIMEOUT = 300  # seconds per run
DT = 0.001


def one(cfg, ref, np_=1):
    sets = CONFIGS[cfg] + NEWTON + ["Geometry/Global refinement=%d" % ref,
                           "Time/End time=%g" % (STEPS * DT)]
    tag = "artery-%d-%s-np%d" % (ref, "".join(c for c in cfg if c.isalnum()), np_)
    info, rows = bc.run(PRM, sets, os.path.join(bc.WORK, tag), np_=np_, allow_diverged=True,
                        timeout=TIMEOUT)
    return info, rows


def main():
    quick = "--quick" in sys.argv
    refs = [0, 1] if quick else [0, 1, 2]
    t0 = time.time()
    table_rows, per_newton = [], {}
    for ref in refs:
        base = None
        for cfg in CONFIGS:
            if ref == 2 and cfg not in ALL_LEVELS:
                continue
            info, rows = one(cfg, ref)
            if info is None:
                table_rows.append([ref, "-", cfg, 1, "stopped after %d s" % TIMEOUT]
                                  + ["-"] * 6)
                print(" | ".join(str(c) for c in table_rows[-1]), flush=True)
                continue
            last = rows[-1] if rows else {}
            if cfg.startswith("direct") or base is None:
                base = last
            n = max(1, info["nonlinear_iterations"])
            it = info["linear_iterations"] / n
            per_newton[(cfg, ref)] = it
            dq = abs(float(last["Q(outflow)"]) - float(base["Q(outflow)"])) / abs(
                float(base["Q(outflow)"])) if last and base else float("nan")
            du = abs(float(last["ux(mid)"]) - float(base["ux(mid)"])) / abs(
                float(base["ux(mid)"])) if last and base else float("nan")
            dofs = info["dofs"]["total"]
            table_rows.append([
                ref, dofs, cfg, 1, "%s (%d)" % (info["status"], info["steps"]),
                "%.1f" % (n / max(1, info["steps"])),
                "-" if cfg.startswith("direct") else "%.1f" % it,
                "%.2f" % (info["wall_time"] / max(1, info["steps"])),
                "%.1f" % (1024 * info["peak_memory_MB_total"] / dofs),
                "%.1e" % dq, "%.1e" % du])
            print(" | ".join(str(c) for c in table_rows[-1]), flush=True)
    growth = []
    for cfg in list(CONFIGS)[1:]:
        its = [per_newton[(cfg, r)] for r in refs if (cfg, r) in per_newton]
        growth.append([cfg] + ["%.1f" % x for x in its] +
                      [" → ".join("%.2f" % (its[i + 1] / its[i]) for i in range(len(its) - 1))])
    md = "# 3D elastic artery: iterative fluid–wall solves over refinements\n\n"
    md += ("Generated by `contrib/bench/artery` on %s (%s), %.0f s in all. "
           "`prm/artery-lv-resistance.prm` (Q1 lumen and wall, conforming; mesh motion "
           "following the wall), %d steps of dt = %g s from the start of systole, "
           "Newton in each coupling pass to 1e-8 of its first residual (absolute 1e-6; "
           "the scene now stops at 1e-3, see artery-cycle.md), "
           "`Geometry/Global refinement` 0, 1, 2. 'Newton / step' counts the fluid+wall "
           "Newton iterations of all coupling passes. Differences are relative to the "
           "direct solve at the last step (where it did not finish within the time limit of "
           "%d s, to the first solver that did). One run each.\n\n"
           % (time.strftime("%Y-%m-%d"), bc.machine(), time.time() - t0, STEPS, DT, TIMEOUT))
    md += bc.table(["refinement", "DoFs", "fluid+wall solver", "np", "status (steps)",
                    "Newton / step", "GMRES / Newton", "wall time / step [s]",
                    "peak memory [KB/DoF]", "ΔQ(outflow)", "Δu_x(mid)"], table_rows)
    md += "\nGMRES iterations per Newton step on one rank, and their growth per refinement:\n\n"
    md += bc.table(["preconditioner", "refinements measured", "GMRES / Newton", "growth"],
                   [[g[0], len(g) - 2, " → ".join(g[1:-1]), g[-1]] for g in growth])
    md += ("\nWhat the table says: on the coarsest level every solver reaches the direct "
           "solve's flow rate and wall displacement. From refinement 1 on, the monolithic "
           "AMG stagnates at the GMRES limit of 1,000 iterations inside the first step: "
           "the thin wall (0.15 cm, one cell across) is stiff, E = 1e7 against the "
           "fluid's rho/dt = 1e3, and nearly incompressible (nu = 0.45). An unshifted "
           "ILU(1), alone or in the block preconditioner, meets pivots near zero there: "
           "GMRES stagnates with its first factorization, and the solver rebuilds it with "
           "the diagonal scaled by 1.02 (their iteration counts include those failed "
           "solves). ILU(3) does not break down in these steps, but did later in the "
           "cycle (artery-cycle.md). ILU(1) shifted from the start, the scene's setting, "
           "needs more GMRES iterations than ILU(3) but a fraction of its setup and "
           "memory, and is the faster one per step from refinement 1 on. The iterations "
           "of every ILU still grow faster than 1.5x per refinement; a wall block of its "
           "own (elasticity AMG with the rigid-body modes) is the next step for larger "
           "meshes.\n")
    bc.write_doc("artery.md", md)


if __name__ == "__main__":
    main()
