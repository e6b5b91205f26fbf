#!/usr/bin/env python3
"""Mesh convergence of one functional of a shell scene towards a reference.

  --vary ENTRY --values v1 v2 ... --column COLUMN --reference REF
  --tolerance TOL [--scale S]

Runs the scene for each value of ENTRY (e.g. Shell/Geometry/Subdivisions),
reads COLUMN (times S) of the last row, and requires
  - monotone convergence: the values move in one direction and the error
    |v - REF| decreases from each mesh to the next (beyond 1e-6 |REF|, the
    reference's own precision),
  - the finest value within TOL |REF| of REF.
Prints the table (value, DoFs, wall time, relative error).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import read_csv, run_scene, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--vary", required=True)
    p.add_argument("--values", nargs="+", required=True)
    p.add_argument("--column", required=True)
    p.add_argument("--reference", type=float, required=True)
    p.add_argument("--tolerance", type=float, required=True)
    p.add_argument("--scale", type=float, default=1.0)
    a = p.parse_args()
    ref = a.reference
    rows = []
    for v in a.values:
        out = os.path.join(a.output_dir, "run-" + v.replace(" ", "").replace(",", "-"))
        rc = run_scene(a.exe, a.prm, a.set + ["%s=%s" % (a.vary, v)], out,
                       a.np, a.mpiexec)
        if rc != 0:
            print("FAIL the run with %s = %s exited with %d" % (a.vary, v, rc))
            return 1
        run = json.load(open(os.path.join(out, "run.json")))
        value = a.scale * float(read_csv(os.path.join(out, "functionals.csv"))[-1][a.column])
        rows.append((v, value, run["dofs"]["total"], run["wall_time"]))
    print("%-12s %-16s %-8s %-10s %s" % (a.vary.split("/")[-1], a.column, "DoFs",
                                         "wall [s]", "error"))
    for v, value, dofs, wall in rows:
        print("%-12s %-16.9g %-8d %-10.2f %+.3e" % (v, value, dofs, wall,
                                                   (value - ref) / abs(ref)))
    ok = True
    errors = [abs(r[1] - ref) for r in rows]
    for k in range(1, len(rows)):
        if errors[k] > errors[k - 1] + 1e-6 * abs(ref):
            print("FAIL the error grows from %s to %s" % (rows[k - 1][0], rows[k][0]))
            ok = False
    steps = [rows[k][1] - rows[k - 1][1] for k in range(1, len(rows))]
    big = [s for s in steps if abs(s) > 1e-6 * abs(ref)]
    if big and not (all(s > 0 for s in big) or all(s < 0 for s in big)):
        print("FAIL the values are not monotone")
        ok = False
    final = errors[-1] / abs(ref)
    if final > a.tolerance:
        print("FAIL finest error %.3e > tolerance %.3e" % (final, a.tolerance))
        ok = False
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
