#!/usr/bin/env python3
"""Run a moving-mesh scene and check its mass balance: at every step the
outward flow rates through the open boundaries (--flow COLUMN, repeatable)
plus the rate of change of the fluid volume (--rate COLUMN, the mesh
motion's dV_dt = int div(uhat) dx) must add up to zero,
  |sum Q + dV/dt| <= TOL * max_t |dV/dt|,
and the minimum Jacobian ratio (--jacobian COLUMN) must stay positive.
The finite-difference rate of the volume column (--volume; (V_{n+1} -
V_{n-1}) / (2 dt) on even steps, its second-order form on uneven ones) is
compared with dV/dt and printed (a consistency check of the volume rate
itself, bounded by --fd-tolerance). --max-steps N: the run took at most N
time steps; --end-time T: its last step is at T (adaptive time stepping
over a given interval).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_test import run_scene, read_csv, scene_arguments  # noqa: E402


def main():
    p = scene_arguments(__doc__)
    p.add_argument("--flow", action="append", required=True)
    p.add_argument("--rate", default="dV_dt")
    p.add_argument("--volume", default="volume")
    p.add_argument("--jacobian", default="min_J")
    p.add_argument("--tolerance", type=float, required=True)
    p.add_argument("--fd-tolerance", type=float, default=0.1)
    p.add_argument("--max-steps", type=int, default=None)
    p.add_argument("--end-time", type=float, default=None)
    a = p.parse_args()
    rc = run_scene(a.exe, a.prm, a.set, a.output_dir, a.np, a.mpiexec)
    run = json.load(open(os.path.join(a.output_dir, "run.json")))
    if rc != 0 or run["status"] != "completed":
        print("FAIL run status %s (exit code %d)" % (run["status"], rc))
        sys.exit(1)
    rows = read_csv(os.path.join(a.output_dir, "functionals.csv"))
    rate = [float(r[a.rate]) for r in rows]
    scale = max(abs(x) for x in rate)
    balance = max(abs(sum(float(r[c]) for c in a.flow) + float(r[a.rate]))
                  for r in rows) / scale
    min_j = min(float(r[a.jacobian]) for r in rows)
    t = [float(r["time"]) for r in rows]
    v = [float(r[a.volume]) for r in rows]
    def derivative(i):
        # second order on uneven steps (adaptive time stepping); on even
        # steps the central difference (v[i+1] - v[i-1]) / (2 dt)
        h1, h2 = t[i] - t[i - 1], t[i + 1] - t[i]
        return (-h2 / (h1 * (h1 + h2)) * v[i - 1] + (h2 - h1) / (h1 * h2) * v[i]
                + h1 / (h2 * (h1 + h2)) * v[i + 1])
    fd = max(abs(derivative(i) - rate[i]) for i in range(1, len(rows) - 1)) / scale
    ok = balance <= a.tolerance and min_j > 0 and fd <= a.fd_tolerance
    if a.max_steps is not None:
        steps_ok = run["steps"] <= a.max_steps
        print("%s %d steps (at most %d)" % ("PASS" if steps_ok else "FAIL", run["steps"],
                                            a.max_steps))
        ok = ok and steps_ok
    if a.end_time is not None:
        end_ok = abs(t[-1] - a.end_time) <= 1e-9 * max(1.0, a.end_time)
        print("%s last step at t = %.9g (end time %g)" % ("PASS" if end_ok else "FAIL", t[-1],
                                                          a.end_time))
        ok = ok and end_ok
    print("%s mass balance max |sum Q + dV/dt| / max |dV/dt| = %.3e (tolerance "
          "%.1e); min J/J_ref = %.4f; volume rate against the finite "
          "difference of the volume %.2e (tolerance %.1e); max |dV/dt| = %.4g; "
          "%d steps, %.1f s"
          % ("PASS" if ok else "FAIL", balance, a.tolerance, min_j, fd,
             a.fd_tolerance, scale, run["steps"], run["wall_time"]))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
