#!/usr/bin/env python3
"""Immersed coupling benchmarks (issue 16): the cost of the dynamic
augmented Lagrangian coupling of an immersed shell with the fluid.

1. Cost per time step of a closed plate (prm/immersed-closed-plate.prm)
   in a fluid mesh of 24 x 24 x 48 Q1 cells (122,500 fluid DoFs), for three
   shell resolutions up to the paper's (3 leaflets x 468 = 1,404 quadratic
   elements, 12,636 Gauss points), at the paper's dt = 1e-4 and s_shell =
   1e6: point location, coupling assembly on the fluid side and on the
   shell side, load transfer, multiplier update, fluid solve (assembly,
   preconditioner, GMRES), shell solve; passes, Newton and GMRES
   iterations; and at the paper's resolution the same with a full location
   at every move (Point location = full, the baseline without reuse).
2. Memory over 1,000 steps: peak resident memory (whole process) of the
   coarse plate after 100 and after 1,000 steps.
3. Error against time of the coupled manufactured solution
   (tests/prm/immersed-mms-plug.prm, levels 0-1, with --full also 2), with
   incremental (reuse) and full location in the same invocation.

Whole-process wall times (/usr/bin/time), medians of --repeats runs where
a run is short. Writes doc/benchmarks/immersed.md and immersed.png.
  contrib/bench/immersed [--quick] [--full] [--repeats N]
"""
import argparse
import json
import math
import os
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

TPRM = os.path.join(bc.ROOT, "tests", "prm")
PLATE = os.path.join(bc.ROOT, "prm", "immersed-closed-plate.prm")
MMS = os.path.join(TPRM, "immersed-mms-plug.prm")
# The peer (CouDALFISh, legacy FEniCS) on this kind of machine
# (../shared/REFERENCES.md): its immersed-leaflet 2D valve at 42k fluid
# DoFs takes 4.5 s per time step and grows by ~15 MB per step.
PEER_STEP, PEER_DOFS, PEER_MB_PER_STEP = 4.5, 42000, 15.0


def run(prm, sets, outdir):
    """One whole-process run: (wall s, max RSS MB, run.json, csv rows)."""
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    cmd = ["/usr/bin/time", "-f", "%e %M", bc.EXE, "--output-dir", outdir]
    for s in sets + ["Scene/Verbosity=quiet", "Output/Format=none"]:
        cmd += ["--set", s]
    cmd.append(prm)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout + proc.stderr)
        raise SystemExit("benchmark run failed: " + " ".join(cmd))
    wall, rss = proc.stderr.strip().splitlines()[-1].split()
    info = json.load(open(os.path.join(outdir, "run.json")))
    import csv
    with open(os.path.join(outdir, "functionals.csv")) as f:
        rows = list(csv.DictReader(f))
    return float(wall), float(rss) / 1024.0, info, rows


def median_run(prm, sets, outdir, repeats):
    results = []
    for r in range(repeats):
        res = run(prm, sets, outdir + "-r%d" % r)
        results.append(res)
        if res[0] > 60:
            break
    results.sort(key=lambda x: x[0])
    return results[len(results) // 2], [r[0] for r in results]


def phase(info, name):
    return info["wall_time_per_phase"].get(name, 0.0)


def cost_table(quick, repeats):
    mesh = "12, 12, 24" if quick else "24, 24, 48"
    steps = 2 if quick else 3
    common = ["Geometry/Generator arguments=%s : 0, 0, -1 : 1, 1, 1.1 : true" % mesh,
              "Time/Time step=1e-4", "Time/End time=%g" % (steps * 1e-4),
              "Immersed coupling/Tau_M scaling=1e6",
              "Shell/Nonlinear solver/Relative tolerance=1e-8"]
    cases = [("156", "12, 13", "incremental"), ("468", "18, 26", "incremental"),
             ("1404", "36, 39", "incremental"), ("1404", "36, 39", "full")]
    rows, plot = [], []
    for elements, sub, loc in cases:
        out = os.path.join(bc.WORK, "immersed-cost-%s-%s" % (elements, loc))
        (wall, rss, info, csvrows), walls = median_run(
            PLATE, common + ["Shell/Geometry/Subdivisions=" + sub,
                             "Immersed coupling/Point location=" + loc], out, 1)
        n = info["steps"]
        points = info["dofs"]["immersed points"]
        location = phase(info, "immersed point location") / n
        fluid_side = phase(info, "immersed coupling assembly (fluid)") / n
        shell_side = phase(info, "shell immersed load assembly") / n
        transfer = phase(info, "immersed load transfer") / n
        multiplier = phase(info, "immersed multiplier update") / n
        fluid = (phase(info, "fluid assembly") + phase(info, "fluid linear solve") +
                 phase(info, "fluid preconditioner setup")) / n
        shell = (phase(info, "shell assembly") - phase(info, "shell immersed load assembly")
                 + phase(info, "shell solve")) / n
        coupling = location + fluid_side + shell_side + transfer + multiplier
        rows.append([elements, points, loc, info["dofs"]["fluid"], n,
                     "%.2f" % (wall / n), "%.3f" % location, "%.3f" % fluid_side,
                     "%.3f" % shell_side, "%.3f" % transfer, "%.4f" % multiplier,
                     "%.2f" % fluid, "%.2f" % shell,
                     "%.1f %%" % (100 * coupling / fluid),
                     "%.2f" % (1e6 * coupling / points),
                     "%.2f" % (info["coupling_passes"] / n),
                     "%.1f" % (info["nonlinear_iterations"] / n),
                     "%.0f" % (info["linear_iterations"] / n),
                     int(float(csvrows[-1]["immersed full locations"])),
                     "%.0f" % rss])
        plot.append((loc, points, coupling, location, fluid))
    header = ["shell elements", "points", "location", "fluid DoFs", "steps",
              "wall s/step (whole process)", "location s/step",
              "fluid-side coupling s/step", "shell-side coupling s/step",
              "transfer s/step", "multiplier s/step", "fluid solve s/step",
              "shell solve s/step", "(location + coupling) / fluid solve",
              "coupling us/point/step", "passes/step", "Newton/step",
              "GMRES/step", "full locations", "peak MB"]
    return bc.table(header, rows), plot


def memory_table():
    sets = ["Scene/Constants=dp=106657.6", "Time/Time step=1e-4",
            "Fluid/Viscosity=0.03", "Immersed coupling/Tau_M scaling=1e6"]
    rows, rss = [], {}
    for steps in (100, 1000):
        out = os.path.join(bc.WORK, "immersed-memory-%d" % steps)
        wall, mb, info, _ = run(PLATE, sets + ["Time/End time=%g" % (steps * 1e-4)], out)
        rss[steps] = mb
        rows.append([steps, info["dofs"]["fluid"], info["dofs"]["immersed points"],
                     "%.1f" % wall, "%.1f" % mb,
                     "%.1f" % info["peak_memory_MB_per_rank_max"]])
    growth = (rss[1000] - rss[100]) / 900.0
    return bc.table(["steps", "fluid DoFs", "points", "wall s (whole process)",
                     "peak RSS MB (whole process)", "peak MB (run.json)"], rows), growth


def mms_table(full, repeats):
    levels = [0, 1, 2] if full else [0, 1]
    rows, plot = [], {"incremental": [], "full": []}
    for r in levels:
        sets = ["Geometry/Global refinement=%d" % r,
                "Shell/Geometry/Subdivisions=%d" % (8 * 2 ** r),
                "Time/Time step=%.17g" % (0.02 / 2 ** r)]
        for loc in ("incremental", "full"):
            out = os.path.join(bc.WORK, "immersed-mms-%d-%s" % (r, loc))
            (wall, rss, info, csvrows), walls = median_run(
                MMS, sets + ["Immersed coupling/Point location=" + loc], out,
                repeats if r == 0 else 1)
            row = min(csvrows, key=lambda x: abs(float(x["time"]) - 0.24))
            t = float(row["time"])
            d = 0.5 * (t / 2 - 1 / (4 * math.pi) * math.sin(2 * math.pi * t))
            eu, ep = float(row["L2_u_error"]), float(row["L2_p_error"])
            ed = abs(float(row["A_uz"]) - d)
            rows.append([r, loc, info["dofs"]["fluid"], info["dofs"]["immersed points"],
                         info["steps"], "%.2f" % wall,
                         "%.3f" % phase(info, "immersed point location"),
                         int(float(csvrows[-1]["immersed full locations"])),
                         info["nonlinear_iterations"], info["linear_iterations"],
                         "%.3e" % eu, "%.3e" % ep, "%.3e" % ed])
            plot[loc].append((wall, eu, ep, ed))
    header = ["level", "location", "fluid DoFs", "points", "steps",
              "wall s (whole process)", "location s", "full locations",
              "Newton", "GMRES", "L2 u error", "L2 p error", "plate error"]
    return bc.table(header, rows), plot


def paired(repeats):
    """Incremental against full location on MMS level 0, A B A B ...: the
    median of the pairwise whole-process wall-time ratios (the machine's
    drift hits both alike)."""
    walls = {"incremental": [], "full": []}
    for k in range(max(repeats, 5)):
        for loc in ("incremental", "full"):
            out = os.path.join(bc.WORK, "immersed-pair-%s-%d" % (loc, k))
            walls[loc].append(run(MMS, ["Immersed coupling/Point location=" + loc],
                                  out)[0])
    ratios = [a / b for a, b in zip(walls["incremental"], walls["full"])]
    return ("Paired runs of level 0 (%d pairs, A B A B ...): incremental %.2f s, "
            "full %.2f s (medians); ratio incremental / full %.3f (min %.3f, "
            "max %.3f).\n" % (len(ratios), statistics.median(walls["incremental"]),
                               statistics.median(walls["full"]),
                               statistics.median(ratios), min(ratios), max(ratios)))


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true")
    p.add_argument("--full", action="store_true")
    p.add_argument("--repeats", type=int, default=3)
    a = p.parse_args()
    os.makedirs(bc.WORK, exist_ok=True)
    cost, cost_plot = cost_table(a.quick, a.repeats)
    memory, growth = memory_table()
    mms, mms_plot = mms_table(a.full, a.repeats)
    md = "# Immersed coupling (DAL) benchmarks\n\n"
    md += "Machine: %s. Generated by `contrib/bench/immersed%s`.\n\n" % (
        bc.machine(), " --quick" if a.quick else "")
    md += "## 1. Cost per time step\n\n" + cost + "\n"
    md += ("Peer (CouDALFISh, ../shared/REFERENCES.md): 2D valve, %d fluid DoFs, "
           "%.1f s per step.\n\n" % (PEER_DOFS, PEER_STEP))
    md += "## 2. Memory over 1,000 steps\n\n" + memory + "\n"
    md += ("Growth: %.3f MB per step (the peer: ~%.0f MB per step).\n\n"
           % (growth, PEER_MB_PER_STEP))
    md += "## 3. Manufactured solution: error against time\n\n" + mms + "\n"
    md += paired(a.repeats) + "\n"
    out = os.path.join(bc.ROOT, "doc", "benchmarks", "immersed.md")
    with open(out, "w") as f:
        f.write(md)
    print(md)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        inc = [c for c in cost_plot if c[0] == "incremental"]
        ax[0].loglog([c[1] for c in inc], [c[2] for c in inc], "o-",
                     label="location + coupling (incremental)")
        ax[0].loglog([c[1] for c in inc], [c[4] for c in inc], "s-", label="fluid solve")
        full = [c for c in cost_plot if c[0] == "full"]
        ax[0].loglog([c[1] for c in full], [c[2] for c in full], "x",
                     markersize=10, label="location + coupling (full location)")
        x0 = inc[0][1]
        ax[0].loglog([x0, inc[-1][1]], [inc[0][2], inc[0][2] * inc[-1][1] / x0],
                     "k:", label="linear in points")
        ax[0].set_xlabel("shell Gauss points")
        ax[0].set_ylabel("seconds per step")
        ax[0].set_title("cost per step, 122,500 fluid DoFs")
        ax[0].legend(fontsize=8)
        for loc, mk in (("incremental", "o-"), ("full", "x--")):
            pts = mms_plot[loc]
            for k, name in ((1, "u"), (2, "p"), (3, "plate")):
                ax[1].loglog([q[0] for q in pts], [q[k] for q in pts], mk,
                             label="%s (%s)" % (name, loc))
        ax[1].set_xlabel("wall time [s] (whole process)")
        ax[1].set_ylabel("error at t = 0.24")
        ax[1].set_title("manufactured solution")
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(bc.ROOT, "doc", "benchmarks", "immersed.png"), dpi=110)
    except ImportError:
        print("matplotlib missing: no plot")


if __name__ == "__main__":
    main()
