#!/usr/bin/env python3
"""Golden-output regression test: run a scene and compare its functionals.csv
with a recorded one by numdiff, and its iteration counts (run.json) with the
recorded ones.

  golden.py --exe valvefsi --prm SCENE.prm --golden tests/golden/NAME
            [--set S]... [--np N --mpiexec mpirun] [--output-dir DIR]
            [--relative 1e-10] [--floor 1e-10] [--column-abs COL:ABS]...
            [--linear-tolerance 0.02] [--record]

The golden files are NAME.csv (functionals.csv) and NAME.json (the Newton,
linear and coupling iteration totals of run.json). A value passes numdiff
when |v - ref| <= RELATIVE |ref| or |v - ref| <= ABS of its column, with ABS
= FLOOR * max |ref| over the column (so that a value crossing zero is
compared at the scale of its column) or the column's --column-abs (for
columns that are round-off by design, e.g. the error of an exactly
represented solution; the reason is stated where the test is defined).
Newton iterations and coupling passes must match exactly, linear (GMRES)
iterations within --linear-tolerance relative.

--record (or VALVEFSI_GOLDEN_RECORD=1 in the environment, for a whole ctest
run) writes the golden files from this run instead of comparing (only when
the change of the numbers is intended; say why in the commit).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

ITERATION_KEYS = ("nonlinear_iterations", "linear_iterations",
                  "coupling_passes", "steps")


def run(args):
    if os.path.isdir(args.output_dir):
        shutil.rmtree(args.output_dir)
    cmd = []
    if args.np > 1:
        cmd = [args.mpiexec, "-np", str(args.np)]
    cmd += [args.exe, "--output-dir", args.output_dir,
            "--set", "Output/Format=none"]
    for s in args.set:
        cmd += ["--set", s]
    cmd.append(args.prm)
    print("$ " + " ".join(("'%s'" % c) if " " in c else c for c in cmd),
          flush=True)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True)
    for line in proc.stdout.splitlines()[-6:]:
        print("  | " + line)
    if proc.returncode != 0:
        raise SystemExit("FAIL: the scene exited with code %d" % proc.returncode)


def iterations(run_json):
    with open(run_json) as f:
        data = json.load(f)
    out = {}
    for key in ITERATION_KEYS:
        if key in data:
            out[key] = data[key]
    if "status" in data:
        out["status"] = data["status"]
    return out


def column_floors(path, floor, overrides):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    floors = []
    for j, name in enumerate(header):
        if name in overrides:
            floors.append(overrides[name])
            continue
        scale = 0.0
        for r in body:
            try:
                scale = max(scale, abs(float(r[j])))
            except (ValueError, IndexError):
                pass
        floors.append(floor * scale)
    return header, floors


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--golden", required=True,
                   help="path without extension of NAME.csv / NAME.json")
    p.add_argument("--set", action="append", default=[])
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--mpiexec", default="mpirun")
    p.add_argument("--output-dir", default=None)
    p.add_argument("--relative", type=float, default=1e-10)
    p.add_argument("--floor", type=float, default=1e-10)
    p.add_argument("--column-abs", action="append", default=[])
    p.add_argument("--linear-tolerance", type=float, default=0.02)
    p.add_argument("--numdiff", default="numdiff")
    p.add_argument("--record", action="store_true")
    args = p.parse_args()
    # VALVEFSI_GOLDEN_RECORD=1 ctest -R golden/ records the whole class
    args.record = args.record or os.environ.get("VALVEFSI_GOLDEN_RECORD") == "1"
    if args.output_dir is None:
        args.output_dir = os.path.join("output-golden",
                                       os.path.basename(args.golden))

    run(args)
    out_csv = os.path.join(args.output_dir, "functionals.csv")
    out_its = iterations(os.path.join(args.output_dir, "run.json"))
    ref_csv, ref_json = args.golden + ".csv", args.golden + ".json"

    if args.record:
        os.makedirs(os.path.dirname(os.path.abspath(ref_csv)), exist_ok=True)
        shutil.copyfile(out_csv, ref_csv)
        with open(ref_json, "w") as f:
            json.dump(out_its, f, indent=1, sort_keys=True)
            f.write("\n")
        print("recorded %s and %s" % (ref_csv, ref_json))
        return 0

    overrides = {}
    for item in args.column_abs:
        name, value = item.rsplit(":", 1)
        overrides[name] = float(value)
    header, floors = column_floors(ref_csv, args.floor, overrides)
    for name in overrides:
        if name not in header:
            raise SystemExit("FAIL: --column-abs names '%s', which is not a "
                             "column of %s" % (name, ref_csv))
    with open(out_csv) as f:
        out_header = f.readline().strip().split(",")
    if out_header != header:
        print("FAIL: columns differ:\n  golden %s\n  now    %s"
              % (",".join(header), ",".join(out_header)))
        return 1

    cmd = [args.numdiff, "-q", "-s", ", \\n", "-r", str(args.relative)]
    for j, a in enumerate(floors):
        cmd += ["-a", "%.6e:%d" % (a, j + 1)]
    cmd += [ref_csv, out_csv]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, universal_newlines=True)
    failed = False
    if proc.returncode != 0:
        failed = True
        verbose = [c for c in cmd if c != "-q"]
        diff = subprocess.run(verbose, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True)
        print("FAIL: functionals.csv differs from %s (relative %g):"
              % (ref_csv, args.relative))
        print("\n".join(diff.stdout.splitlines()[:40]))
    else:
        print("functionals.csv: %d columns equal to %s within relative %g"
              % (len(header), ref_csv, args.relative))

    with open(ref_json) as f:
        ref_its = json.load(f)
    for key, ref in sorted(ref_its.items()):
        now = out_its.get(key)
        if key == "linear_iterations":
            ok = now is not None and abs(now - ref) <= \
                args.linear_tolerance * max(ref, 1)
        else:
            ok = now == ref
        print("%-21s golden %-10s now %-10s %s"
              % (key, ref, now, "ok" if ok else "FAIL"))
        failed = failed or not ok
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
