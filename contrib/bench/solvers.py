#!/usr/bin/env python3
"""Solver and startup measurements for the 3D speed work:

1. Startup: whole-process wall time of `--help`, `--validate` and the
   Scordelis-Lo quarter (8 x 8, cubic) against the same executable started
   the way Open MPI starts a singleton by default (a private runtime daemon
   and the UCX layer), measured in the same invocation.
2. Preconditioners: GMRES iterations per Newton step, setup and solve time
   and peak memory of the monolithic preconditioner ('auto') against the
   block upper-triangular one ('block', velocity ILU or AMG, SIMPLE Schur
   complement with AMG) on the steady DFG 2D-1 over three refinements and on
   Womersley 3D Q2 (from the exact periodic state) over three refinements.
3. Mesh motion: its share of the fluid's assembly and solve in the pulsing
   pipe, with the previous defaults (zero initial guess, CG to 1e-10, and
   1e-6) against the current ones (projection onto previous solutions,
   constraints built once, tolerance from the fluid).

Writes doc/benchmarks/solvers.md.

  contrib/bench/solvers [--quick]
"""
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

sys.path.insert(0, os.path.join(bc.ROOT, "tests", "tools"))
from womersley import Womersley, horner  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm")
L = "Fluid/Linear solver/"
# (every configuration on the Q_k Jacobian: the block preconditioner does not
# work with prm/womersley.prm's Q1 iso Q2 preconditioner matrix)
Q = "Fluid/Preconditioner matrix=Jacobian"
CONFIGS = {
    "auto (monolithic)": [Q],
    "block, velocity ILU": [Q, L + "Preconditioner=block"],
    "block, velocity AMG": [Q, L + "Preconditioner=block",
                            L + "Block velocity preconditioner=amg"],
}
# FEATFLOW reference (Schaefer & Turek 1996; REFERENCES.md)
CD_REF = 5.57953523384
skipped = []
R, RHO, MU, T, P0, P1 = 0.5, 1.0, 0.1, 1.0, 2.0, 8.0


def median_run(prm, sets, out, repeats=3):
    """bc.run_median, but a diverged run (run.json says so) is a result."""
    results = []
    for r in range(repeats):
        info, rows = bc.run(prm, sets, out + "-r%d" % r, allow_diverged=True)
        results.append((info["wall_time"], info, rows))
        if info["wall_time"] > 30 or info["status"] != "completed":
            break
    results.sort(key=lambda x: x[0])
    return results[len(results) // 2][1:]


def tag(cfg):
    return "".join(ch for ch in cfg if ch.isalnum())


def whole_process(cmd, env, repeats=5):
    walls = []
    for _ in range(repeats):
        t = time.time()
        subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=True)
        walls.append(time.time() - t)
    walls.sort()
    return walls[len(walls) // 2]


def startup():
    default = dict(os.environ)
    for k in ("OMPI_MCA_pml", "OMPI_MCA_ess_singleton_isolated"):
        default.pop(k, None)
    # what Open MPI does without the singleton settings of main.cc
    stock = dict(default, OMPI_MCA_pml="^cm", OMPI_MCA_ess_singleton_isolated="0")
    out = os.path.join(bc.WORK, "startup-sl")
    sl = [bc.EXE, "--output-dir", out, "--set", "Scene/Verbosity=quiet",
          "--set", "Output/Format=none", "--set", "Shell/Geometry/Degree elevation=1, 2",
          "--set", "Shell/Geometry/Subdivisions=8", os.path.join(PRM, "shell-scordelis-lo.prm")]
    cases = [("--help", [bc.EXE, "--help"]),
             ("--validate dfg-2d-1", [bc.EXE, "--validate", os.path.join(PRM, "dfg-2d-1.prm")]),
             ("Scordelis-Lo 8 x 8 cubic", sl)]
    rows = []
    for name, cmd in cases:
        a = whole_process(cmd, stock)
        b = whole_process(cmd, default)
        solve = ""
        if name.startswith("Scordelis"):
            info, _ = bc.run(os.path.join(PRM, "shell-scordelis-lo.prm"),
                             ["Shell/Geometry/Degree elevation=1, 2",
                              "Shell/Geometry/Subdivisions=8"], out)
            solve = "%.3f" % sum(v for k, v in info["wall_time_per_phase"].items()
                                 if k.startswith("shell") and ":" not in k)
        rows.append([name, "%.3f" % a, "%.3f" % b, solve])
        print("startup %-28s stock %.3f s  now %.3f s" % (name, a, b), flush=True)
    return rows


def dfg(quick):
    rows = []
    for ref in ([1, 2] if quick else [1, 2, 3]):
        for cfg in ("auto (monolithic)", "block, velocity ILU", "block, velocity AMG"):
            if ref == 3 and cfg.endswith("AMG"):
                # Newton does not converge (GMRES at its limit): more than 7 min
                skipped.append("DFG 2D-1 ref 3 with " + cfg)
                continue
            sets = ["Geometry/Global refinement=%d" % ref] + CONFIGS[cfg]
            info, csv_rows = median_run(
                os.path.join(PRM, "dfg-2d-1.prm"), sets,
                os.path.join(bc.WORK, "solvers-dfg-%d-%s" % (ref, tag(cfg))))
            rows.append(row("DFG 2D-1 ref %d" % ref, cfg, info,
                            abs(float(csv_rows[-1]["c_D(cylinder)"]) - CD_REF) / CD_REF
                            if csv_rows else float("nan"), "c_D"))
    return rows


def womersley(quick):
    w = Womersley(R, RHO, MU, 2 * math.pi / T, P0, P1)
    u, du = w.profile_polynomials()
    s2 = "((x^2+y^2)/%.17g)" % (R * R)
    rows = []
    for ref, steps in ([(0, 8), (1, 8)] if quick else [(0, 8), (1, 8), (2, 2)]):
        for cfg in ("auto (monolithic)", "block, velocity ILU", "block, velocity AMG"):
            if ref == 2 and cfg.endswith("AMG"):
                # 100+ GMRES iterations per Newton step (107 measured by hand)
                skipped.append("Womersley ref 2 with " + cfg)
                continue
            sets = ["Geometry/Global refinement=%d" % ref, "Time/Time step=0.0125",
                    "Time/End time=%g" % (steps * 0.0125),
                    "Fluid/Initial conditions/Velocity=0; 0; " + horner(u, s2),
                    "Fluid/Initial conditions/Velocity time derivative=0; 0; " + horner(du, s2)
                    ] + CONFIGS[cfg]
            info, csv_rows = median_run(
                os.path.join(PRM, "womersley.prm"), sets,
                os.path.join(bc.WORK, "solvers-wom-%d-%s" % (ref, tag(cfg))),
                repeats=1 if ref == 2 else 3)
            err = max([abs(float(r["Q(outflow)"]) - w.flow_rate(float(r["time"])))
                       for r in csv_rows] or [float("nan")]) / 1.19
            rows.append(row("Womersley Q2 ref %d, %d steps" % (ref, steps), cfg, info, err, "Q"))
    return rows


def row(case, cfg, info, err, what):
    n = max(1, info["nonlinear_iterations"])
    dofs = info["dofs"]["total"]
    mem = info["peak_memory_MB_total"]
    r = [case, cfg, dofs, info["steps"], info["nonlinear_iterations"],
         info["linear_iterations"], "%.1f" % (info["linear_iterations"] / n),
         "%.2f" % info["wall_time"], "%.2f" % bc.phase(info, "fluid preconditioner setup"),
         "%.2f" % bc.phase(info, "fluid linear solve"), "%.0f" % mem,
         "%.1f" % (mem * 1024.0 / dofs),
         "%s %.2e" % (what, err) if info["status"] == "completed" else
         "Newton failed (%s)" % info["message"][:60]]
    print(" | ".join(str(c) for c in r), flush=True)
    return r


def mesh_motion():
    """The pulsing pipe with the previous defaults (CG to 1e-10 from a zero
    guess, constraints rebuilt every step: the baseline) against the
    current ones (tolerance from the fluid, projection onto the previous
    solutions, constraints built once)."""
    prm = os.path.join(bc.ROOT, "tests", "prm", "pipe-wall-motion.prm")
    finer = ["Geometry/Pipe/Core cells=4", "Geometry/Pipe/Radial cells=4",
             "Geometry/Pipe/Axial cells=8", "Time/End time=0.125"]
    cases = [("1e-10, zero guess (previous default)",
              ["Mesh motion/Solver tolerance=1e-10", "Mesh motion/Projection vectors=0"]),
             ("1e-6, zero guess", ["Mesh motion/Solver tolerance=1e-6",
                                   "Mesh motion/Projection vectors=0"]),
             ("auto (1e-10), projection 8 (default)", [])]
    rows = []
    for name, sets in cases:
        info, csv_rows = bc.run(prm, finer + sets,
                                os.path.join(bc.WORK, "solvers-mm-" + tag(name)))
        steps = info["steps"]
        loop = bc.phase(info, "mesh motion")
        total = bc.phase(info, "mesh motion: solve")
        fluid = bc.phase(info, "fluid: assemble Jacobian") + bc.phase(
            info, "fluid: assemble residual") + bc.phase(info, "fluid: linear solve")
        rows.append([name, info["dofs"]["mesh motion"], info["dofs"]["fluid"], steps,
                     info.get("counters", {}).get("mesh motion CG iterations", "-"),
                     "%.4f" % (loop / steps), "%.3f" % (total / steps),
                     "%.3f" % (fluid / steps), "%.1f %%" % (100 * loop / fluid),
                     "%.1f %%" % (100 * total / fluid), csv_rows[-1]["min_J"],
                     csv_rows[-1]["Q(outflow)"]])
        print("mesh motion %s: %s" % (name, rows[-1]), flush=True)
    return rows


def main():
    quick = "--quick" in sys.argv
    t0 = time.time()
    s_rows = startup()
    p_rows = dfg(quick) + womersley(quick)
    m_rows = mesh_motion()
    head = ["case", "preconditioner", "DoFs", "steps", "Newton", "GMRES", "GMRES / Newton",
            "wall [s]", "setup [s]", "solve [s]", "peak memory [MB]", "KB / DoF", "error"]
    md = "# Linear solvers, startup and mesh motion\n\n"
    md += ("Generated by `contrib/bench/solvers` on %s (%s), %.0f s in all; "
           "1 rank; wall times are medians of up to 3 runs (one run above 30 s).\n\n"
           % (time.strftime("%Y-%m-%d"), bc.machine(), time.time() - t0))
    md += "## Startup (whole process, median of 5)\n\n"
    md += ("`stock`: the same executable started as Open MPI starts a singleton by default "
           "(`OMPI_MCA_ess_singleton_isolated=0`, `OMPI_MCA_pml=^cm`, i.e. the default selection, which tries UCX first); `now`: as `main.cc` "
           "starts a process that mpirun did not launch (isolated, ob1). What remains of "
           "`--help` is the dynamic loader (about 0.3 s: Debian's libdeal.ii pulls in about "
           "200 shared libraries, and resolving their symbols dominates; a five-line "
           "program linked to deal.II takes the same).\n\n")
    md += bc.table(["process", "stock [s]", "now [s]", "shell solve [s]"], s_rows) + "\n"
    md += "## Preconditioners\n\n"
    md += ("GMRES (right preconditioned) inside inexact Newton with the default "
           "Eisenstat-Walker tolerances; 'auto' is monolithic ILU for the steady DFG 2D-1 "
           "and monolithic ML AMG (ILU smoother) for the transient Womersley flow. The error "
           "column is |c_D - c_D,ref| / c_D,ref (FEATFLOW 5.57953523384) and "
           "max |Q - Q_exact| / max |Q_exact| over the steps.\n\n")
    md += bc.table(head, p_rows) + "\n"
    if skipped:
        md += ("Left out: " + "; ".join(skipped) + " (one AMG cycle on the velocity block does "
               "not converge there: more than 7 min without a converged Newton step on DFG, "
               "100+ GMRES iterations per Newton step on Womersley).\n\n")
    md += "## Mesh motion (pulsing pipe, Q2, elastic, CG + AMG)\n\n"
    md += ("`time loop`: the component's time in the steps (constraints, CG, velocity, "
           "geometry, Jacobian check); `with initial state`: also the solves of the initial "
           "displacement and velocity (three solves before the first step, the first from "
           "zero). Fluid: assembly and GMRES of the fluid.\n\n")
    md += bc.table(["CG tolerance, initial guess", "mesh DoFs", "fluid DoFs", "steps",
                    "CG iterations (all)", "time loop [s/step]", "with initial state [s/step]",
                    "fluid [s/step]", "time loop / fluid", "with initial state / fluid",
                    "min J (last)", "Q(outflow) (last)"], m_rows) + "\n"
    bc.write_doc("solvers.md", md)


if __name__ == "__main__":
    main()
