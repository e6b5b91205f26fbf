#!/usr/bin/env python3
"""Kirchhoff-Love shell benchmarks (issue 5), each error against wall time:

1. Scordelis-Lo roof (linear), quadratic and cubic, on the quarter model
   (our scene) and on the full roof (the peer's setup, ShNAPr: N x N cubic
   NURBS elements over the whole roof, figures in ../shared/REFERENCES.md),
   error against the converged value 0.3006 and against the peer's
   converged digits 0.3005924; assembly and solve times.
2. Roll-up of a cantilever by an end moment (geometrically nonlinear, 40
   load steps to a full circle): tip error against the exact formula at
   theta = pi/2, pi, 2 pi, quadratic and cubic, 16 to 64 elements.
3. Contact search time per step of the three-leaflet closing scene.

Medians of three runs. Writes doc/benchmarks/shell.md and shell.png.
  contrib/bench/shell [--quick]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

PRM = os.path.join(bc.ROOT, "prm")
REF = 0.3006
PEER_CONVERGED = 0.3005924
# ShNAPr on this kind of machine (../shared/REFERENCES.md): full roof,
# N x N cubic (quadratic where noted) NURBS elements, serial.
PEER = [("cubic", 16, 1083, 0.300584, 5.9), ("cubic", 32, 3675, 0.3005923, 15.0),
        ("cubic", 64, None, 0.3005924, 55.0), ("quadratic", 32, None, 0.300238, 5.9)]


def scordelis(quick):
    rows, points = [], {}
    cases = []
    for deg, elev in (("quadratic", "0, 1"), ("cubic", "1, 2"), ("quartic", "2, 3")):
        for n in ([4, 8, 16] if quick else [4, 8, 16, 32]):
            cases.append(("quarter", deg, elev, n))
    for n in ([8, 16] if quick else [8, 16, 32]):
        cases.append(("full roof", "cubic", "1, 2", n))
    for model, deg, elev, n in cases:
        sets = ["Shell/Geometry/Degree elevation=" + elev,
                "Shell/Geometry/Subdivisions=%d" % n]
        if model == "full roof":
            # the whole roof: diaphragms at both ends, one point holds the
            # axial rigid-body motion, the free edge's midpoint at v = 0.5
            sets += ["Shell/Geometry/Arguments=25, 50, -40, 40",
                     "Shell/Boundary conditions/Symmetry=",
                     "Shell/Boundary conditions/Fixed components=0:v0:xz | 0:v1:xz | 0:u0v0:y",
                     "Shell/Output/Points=A = 0@1,0.5"]
        info, csv_rows, walls = bc.run_median(
            os.path.join(PRM, "shell-scordelis-lo.prm"), sets,
            os.path.join(bc.WORK, "shell-sl-%s-%s-%d" % (model.replace(" ", ""), deg, n)))
        w = -float(csv_rows[-1]["A_uz"])
        err = abs(w - REF) / REF
        err_peer = abs(w - PEER_CONVERGED) / PEER_CONVERGED
        wall = info["wall_time"]
        rows.append([model, deg, "%d x %d" % (n, n), info["dofs"]["total"],
                     "%.7f" % w, "%.2e" % err, "%.2e" % err_peer,
                     "%.3f" % wall, "%.3f" % bc.phase(info, "shell assembly"),
                     "%.3f" % bc.phase(info, "shell solve"),
                     "%.0f" % info.get("peak_memory_MB_per_rank_max", 0)])
        points.setdefault("%s %s" % (model, deg), []).append((wall, max(err_peer, 1e-8)))
    return rows, points


def rollup(quick):
    rows, points = [], {}
    L = 12.0
    for deg, elev in (("quadratic", "1"), ("cubic", "2"), ("quartic", "3")):
        for n in ([16, 32] if quick else [8, 16, 32, 64]):
            sets = ["Shell/Geometry/Degree elevation=" + elev,
                    "Shell/Geometry/Subdivisions=%d, 1" % n]
            info, csv_rows, walls = bc.run_median(
                os.path.join(PRM, "shell-roll-up.prm"), sets,
                os.path.join(bc.WORK, "shell-roll-%s-%d" % (deg, n)))
            errs = []
            for r in csv_rows:
                t = float(r["time"])
                if min(abs(t - x) for x in (0.25, 0.5, 1.0)) < 1e-9:
                    th = 2 * math.pi * t
                    U = -L * (1 - math.sin(th) / th)
                    W = L * (1 - math.cos(th)) / th
                    e = math.hypot(float(r["A_ux"]) - U, float(r["A_uz"]) - W) / L
                    errs.append(e)
            wall = info["wall_time"]
            rows.append([deg, n, info["dofs"]["total"], info["steps"],
                         info["nonlinear_iterations"], "%.2e" % errs[0], "%.2e" % errs[1],
                         "%.2e" % errs[2], "%.2f" % wall,
                         "%.2f" % bc.phase(info, "shell assembly"),
                         "%.2f" % bc.phase(info, "shell solve")])
            points.setdefault("roll-up " + deg, []).append((wall, max(errs)))
    return rows, points


def contact():
    info, csv_rows, walls = bc.run_median(
        os.path.join(PRM, "shell-three-leaflets.prm"), [],
        os.path.join(bc.WORK, "shell-leaflets"), repeats=1)
    steps = info["steps"]
    newton = info["nonlinear_iterations"]
    search = bc.phase(info, "shell contact search")
    active = max(int(float(r["contact_points"])) for r in csv_rows)
    return [[info["dofs"]["total"], steps, newton, "%.1f" % info["wall_time"],
             "%.2f" % bc.phase(info, "shell assembly"), "%.2f" % bc.phase(info, "shell solve"),
             "%.2f" % search, "%.1f" % (1000 * search / steps),
             "%.2f" % (1000 * search / (steps + newton)), active]]


def main():
    quick = "--quick" in sys.argv
    sl_rows, sl_points = scordelis(quick)
    ro_rows, ro_points = rollup(quick)
    ct_rows = contact()
    out = ["# Kirchhoff-Love shell benchmarks\n",
           "Generated by `contrib/bench/shell%s` on %s (medians of three runs; "
           "serial). Reference values: ../shared/REFERENCES.md.\n"
           % (" --quick" if quick else "", bc.machine()),
           "## Scordelis-Lo roof (linear)\n",
           "Vertical displacement of the free edge's midpoint. Quarter model: our "
           "scene (`prm/shell-scordelis-lo.prm`, two symmetry edges; N x N "
           "quarter elements are the full roof's 2N x 2N). Full roof: the peer's "
           "setup, the baseline measured in the same run. Errors against the "
           "converged value 0.3006 and against the peer's converged 0.3005924. "
           "Wall time of the whole run (setup, assembly, direct solve, output "
           "of functionals).\n",
           bc.table(["model", "degree", "elements", "DoFs", "w", "error vs 0.3006",
                     "error vs 0.3005924", "wall [s]", "assembly [s]", "solve [s]",
                     "peak memory [MB]"],
                    sl_rows),
           "\nThe peer (ShNAPr, legacy FEniCS, serial, same kind of machine):\n",
           bc.table(["degree", "full roof elements", "DoFs", "w", "wall [s]"],
                    [[d, "%d x %d" % (n, n), dofs if dofs else "-", "%.7f" % w, t]
                     for d, n, dofs, w, t in PEER]),
           "\n## Roll-up by an end moment (nonlinear, 40 load steps)\n",
           "Tip error |x - x_exact| / L at theta = pi/2, pi, 2 pi "
           "(`prm/shell-roll-up.prm`, n x 1 elements).\n",
           bc.table(["degree", "elements", "DoFs", "steps", "Newton iterations",
                     "error pi/2", "error pi", "error 2 pi", "wall [s]",
                     "assembly [s]", "solve [s]"], ro_rows),
           "\n## Contact search on the three-leaflet model\n",
           "`prm/shell-three-leaflets.prm` (3 patches of 8 x 8 quadratic elements, "
           "576 Gauss points each): the closest-point search runs once per Newton "
           "iteration and once per accepted step.\n",
           bc.table(["DoFs", "steps", "Newton iterations", "wall [s]", "assembly [s]",
                     "solve [s]", "search [s]", "search per step [ms]",
                     "per search [ms]", "max contact points"], ct_rows)]
    md = "\n".join(out)
    os.makedirs(os.path.join(bc.ROOT, "doc", "benchmarks"), exist_ok=True)
    with open(os.path.join(bc.ROOT, "doc", "benchmarks", "shell.md"), "w") as f:
        f.write(md)
    print(md)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        for label, pts in sl_points.items():
            ax[0].loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
        ax[0].loglog([t for _, _, _, _, t in PEER[:3]],
                     [max(abs(w - PEER_CONVERGED) / PEER_CONVERGED, 1e-8)
                      for _, _, _, w, t in PEER[:3]], "ks--", label="peer (ShNAPr) cubic")
        ax[0].set_xlabel("wall time [s]")
        ax[0].set_ylabel("relative error vs 0.3005924")
        ax[0].set_title("Scordelis-Lo roof")
        ax[0].legend(fontsize=8)
        for label, pts in ro_points.items():
            ax[1].loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
        ax[1].set_xlabel("wall time [s]")
        ax[1].set_ylabel("max tip error / L")
        ax[1].set_title("roll-up")
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(bc.ROOT, "doc", "benchmarks", "shell.png"), dpi=110)
    except ImportError:
        print("matplotlib missing: no plot")


if __name__ == "__main__":
    main()
