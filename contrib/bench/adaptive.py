#!/usr/bin/env python3
"""Adaptive time stepping (Time/Adaptive time step) against fixed steps:
DFG 2D-3 (Q2, refinement 2, 21,456 DoFs; refinement 1 for the coarse rows)
and one Womersley period (Q2, 1,780 DoFs), with steps, rejected steps, the
range of step sizes, Newton and GMRES iterations, wall time and the errors
against the published values (DFG: Schaefer & Turek 1996 / John 2004) or
the analytic solution (Womersley 1955). Also fixed steps with C_t = 0 (tau_M
without its time-step term), which shows how much of the step-size
dependence of c_L,max at this resolution comes from tau_M. Two runs at a
time (2 cores, each run one process): wall times include that sharing.
Writes doc/benchmarks/adaptive.md.

  contrib/bench/adaptive [--quick]   (--quick: the coarse rows and Womersley)
  contrib/bench/adaptive --artery    one cardiac cycle (0.86 s) of the elastic
                                     artery at refinement 0, fixed against
                                     adaptive; writes adaptive-artery.md
"""
import concurrent.futures
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "tests", "tools"))
import bench_common as bc  # noqa: E402
from womersley import exact_periodic_state  # noqa: E402

REF3 = {"cDmax": 2.950921575, "cLmax": 0.47795, "dp8": -0.1116}
ADAPT = "Time/Adaptive time step=true"


def slug(*parts):
    """A directory name from labels: without spaces, commas, brackets."""
    return "-".join(re.sub(r"[ ,()=]", "", p) for p in parts)


def extrema(rows):
    cd = max(float(r["c_D(cylinder)"]) for r in rows)
    cl = max(float(r["c_L(cylinder)"]) for r in rows)
    t_cl = max(rows, key=lambda r: float(r["c_L(cylinder)"]))["time"]
    return cd, cl, float(t_cl), float(rows[-1]["dp(dp)"])


def dfg_cases(quick):
    cases = [("coarse", 1, "fixed", "dt 0.02", ["Time/Time step=0.02"]),
             ("coarse", 1, "adaptive", "tol 3e-3, first 0.02",
              ["Time/Time step=0.02", ADAPT, "Time/Error tolerance=3e-3"])]
    if quick:
        return cases
    for dt in ("0.02", "0.01", "0.005"):
        cases.append(("fine", 2, "fixed", "dt " + dt, ["Time/Time step=" + dt]))
    for tol, cap in (("1e-3", None), ("1e-3", "0.02"), ("3e-3", "0.02"),
                     ("1e-3", "0.01")):
        sets = ["Time/Time step=0.01", ADAPT, "Time/Error tolerance=" + tol]
        label = "tol %s, first 0.01, max %s" % (tol, cap or "0.1 (default)")
        if cap:
            sets.append("Time/Maximum time step=" + cap)
        cases.append(("fine", 2, "adaptive", label, sets))
    for dt in ("0.01", "0.005"):
        cases.append(("fine", 2, "fixed, C_t = 0", "dt " + dt,
                      ["Time/Time step=" + dt, "Fluid/Stabilization/C_t=0"]))
    return cases


def run_case(prm, case):
    group, ref, kind, label, sets = case
    out = os.path.join(bc.WORK, "adaptive-" + slug(group, kind, label))
    info, rows = bc.run(prm, ["Geometry/Global refinement=%d" % ref] + sets, out)
    return case, info, rows


def womersley_rows():
    prm = os.path.join(bc.ROOT, "prm", "womersley.prm")
    w, base = exact_periodic_state()
    cases = [("fixed", "dt %g" % dt, ["Time/Time step=%g" % dt]) for dt in (0.1, 0.05, 0.025)]
    cases += [("adaptive", "tol %s, first 0.02" % tol,
               ["Time/Time step=0.02", ADAPT, "Time/Error tolerance=" + tol])
              for tol in ("1e-2", "3e-3", "1e-3")]
    out_rows = []
    for kind, label, sets in cases:
        out = os.path.join(bc.WORK, "adaptive-" + slug("womersley", kind, label))
        info, rows = bc.run(prm, base + sets, out)
        eq, ew = w.errors(rows)
        a = info.get("adaptive_time_step", {})
        out_rows.append([kind, label, info["steps"], a.get("rejected_steps", "-"),
                         "%.3g / %.3g" % (a["smallest_time_step"], a["largest_time_step"]) if a else "-",
                         "%.2f" % info["wall_time"], "%.2e" % eq, "%.2e" % ew])
        print("Womersley %-8s %-22s %3d steps  Q %.2e  w_c %.2e" % (kind, label, info["steps"], eq, ew), flush=True)
    return out_rows


def artery():
    """One cardiac cycle of prm/artery-lv-resistance.prm at refinement 0:
    fixed dt = 1e-3 against adaptive steps (first 1e-3). The flow is
    compared through the outflow rate (its maximum and its mean over the
    cycle) and the mass balance Q_in + Q_out + dV/dt."""
    prm = os.path.join(bc.ROOT, "prm", "artery-lv-resistance.prm")
    base = ["Geometry/Global refinement=0", "Time/End time=0.86"]
    cases = [("fixed", "dt 1e-3", ["Time/Time step=1e-3"])]
    cases += [("adaptive", "tol %s, first 1e-3, max 1e-2" % tol,
               ["Time/Time step=1e-3", ADAPT, "Time/Error tolerance=" + tol])
              for tol in ("1e-3", "1e-2")]

    def one(case):
        kind, label, sets = case
        out = os.path.join(bc.WORK, "adaptive-" + slug("artery", label))
        return case, bc.run(prm, base + sets, out)

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(one, cases))
    table, ref = [], None
    for (kind, label, sets), (info, rows) in results:
        qmax, mean, balance = bc.outflow_summary(rows)
        if ref is None:
            ref = (qmax, mean)
        a = info.get("adaptive_time_step", {})
        table.append([kind, label, info["dofs"]["total"], info["steps"], a.get("rejected_steps", "-"),
                      "%.3g / %.3g" % (a["smallest_time_step"], a["largest_time_step"]) if a else "-",
                      info["nonlinear_iterations"], info["linear_iterations"], "%.1f" % info["wall_time"],
                      "%.6g (%+.2e)" % (qmax, qmax / ref[0] - 1), "%.6g (%+.2e)" % (mean, mean / ref[1] - 1),
                      "%.1e" % balance])
        print("artery %-8s %-28s %4d steps  %6.1f s  Q_out max %.6g  mean %.6g  balance %.1e"
              % (kind, label, info["steps"], info["wall_time"], qmax, mean, balance), flush=True)
    md = "# Adaptive time stepping: one cardiac cycle of the elastic artery\n\n"
    md += ("Generated by `contrib/bench/adaptive --artery` on %s. `prm/artery-lv-resistance.prm` "
           "at `Geometry/Global refinement = 0` (Q1 lumen and conforming neo-Hookean wall, mesh "
           "following the wall, LV pressure in, resistance out) over one cycle, 0.86 s, from rest "
           "at 80 mmHg. Two runs at a time on the two cores, one run each. The outflow rate's maximum "
           "and cycle mean are compared with the fixed-step run (relative difference in "
           "brackets); 'balance' is max |Q_in + Q_out + dV/dt| / max |dV/dt| over the steps.\n\n"
           % bc.machine())
    md += bc.table(["kind", "setting", "DoFs", "steps", "rejected", "dt min / max", "Newton",
                    "GMRES", "wall [s]", "Q_out max", "Q_out mean", "balance"], table)
    bc.write_doc("adaptive-artery.md", md)


def main():
    if "--artery" in sys.argv:
        artery()
        return
    quick = "--quick" in sys.argv
    prm = os.path.join(bc.ROOT, "prm", "dfg-2d-3.prm")
    cases = dfg_cases(quick)
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(lambda c: run_case(prm, c), cases))
    fixed01 = None
    for case, info, rows in results:
        if case[0] == "fine" and case[2] == "fixed" and case[3] == "dt 0.01":
            fixed01 = extrema(rows)[1]
    table = []
    for (group, ref, kind, label, sets), info, rows in results:
        cd, cl, t_cl, dp8 = extrema(rows)
        a = info.get("adaptive_time_step", {})
        vs = "%+.2f %%" % (100 * (cl / fixed01 - 1)) if fixed01 and group == "fine" else "-"
        table.append([ref, kind, label, info["dofs"]["fluid"], info["steps"],
                      a.get("rejected_steps", "-"),
                      "%.3g / %.3g" % (a["smallest_time_step"], a["largest_time_step"]) if a else "-",
                      info["nonlinear_iterations"], info["linear_iterations"],
                      "%.1f" % info["wall_time"],
                      "%.5f (%.2e)" % (cd, abs(cd / REF3["cDmax"] - 1)),
                      "%.5f (%.2e)" % (cl, abs(cl / REF3["cLmax"] - 1)),
                      "%.3f" % t_cl, vs,
                      "%.5f (%.2e)" % (dp8, abs(dp8 / REF3["dp8"] - 1))])
        print("DFG 2D-3 ref %d %-16s %-36s %5d steps  %6.1f s  c_D %.5f  c_L %.5f at %.3f  dp8 %.5f"
              % (ref, kind, label, info["steps"], info["wall_time"], cd, cl, t_cl, dp8), flush=True)
    wrows = womersley_rows()
    md = "# Adaptive time stepping\n\n"
    md += ("Generated by `contrib/bench/adaptive%s` on %s. The method and its limits: "
           "`doc/time.md`. Two runs at a time on the two cores, one process each; "
           "one run per row (no repeats: steps and errors are deterministic, wall "
           "times vary by about 10 %%).\n\n" % (" --quick" if quick else "", bc.machine()))
    md += "## DFG 2D-3 (Q2, np = 1)\n\n"
    md += ("References: c_D,max = 2.950921575, c_L,max = 0.47795, dp(8) = -0.1116 "
           "(relative errors in brackets). 'c_L,max vs fixed 0.01' compares with the "
           "fixed-step run of the shipped scene's step on the same mesh.\n\n")
    md += bc.table(["ref", "kind", "setting", "DoFs", "steps", "rejected",
                    "dt min / max", "Newton", "GMRES", "wall [s]", "c_D,max",
                    "c_L,max", "t(c_L,max)", "c_L,max vs fixed 0.01", "dp(8)"], table)
    md += "\n## Womersley, one period (Q2, 1,780 DoFs)\n\n"
    md += ("Errors: the largest deviation over the period of the outflow rate and of the "
           "centreline velocity from the analytic solution, relative to their maxima.\n\n")
    md += bc.table(["kind", "setting", "steps", "rejected", "dt min / max",
                    "wall [s]", "error Q", "error w_c"], wrows)
    bc.write_doc("adaptive.md", md)


if __name__ == "__main__":
    main()
