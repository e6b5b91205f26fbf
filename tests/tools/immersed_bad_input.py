#!/usr/bin/env python3
"""Bad input of the immersed coupling: each case overrides entries of the
valid closed-plate scene with --set and runs it; the run must stop with exit
code 1 (input error), no crash, a one-line message naming the file, the
section and the entry (the words listed), and nothing in the output
directory but run.json."""
import argparse
import os
import shutil
import subprocess
import sys

CASES = [
    ("no shell in the scene", ["Scene/Components=fluid, immersed coupling"],
     ["[Scene] Components", "shell"]),
    ("no fluid in the scene", ["Scene/Components=shell, immersed coupling"],
     ["[Scene] Components", "fluid"]),
    ("zero normal penalty", ["Immersed coupling/Normal penalty=0"],
     ["[Immersed coupling] Normal penalty", "positive"]),
    ("negative tangential penalty", ["Immersed coupling/Tangential penalty=-1"],
     ["[Immersed coupling] Tangential penalty", "positive"]),
    ("steady scene", ["Time/Mode=steady"],
     ["[Time] Mode", "transient"]),
    ("shell outside the fluid mesh",
     ["Geometry/Generator arguments=4, 4, 8 : 0, 0, 1 : 1, 1, 2 : true",
      "Fluid/Functionals/Pressure points="],
     ["[Shell] Geometry", "inside the fluid"]),
]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--prm", required=True)
    p.add_argument("--prm-2d", required=True,
                   help="an immersed scene of Dimension = 2")
    p.add_argument("--output-dir", required=True)
    a = p.parse_args()
    ok = True
    cases = [(name, sets, words, a.prm) for name, sets, words in CASES]
    cases.append(("two-dimensional scene", [], ["[Scene] Dimension", "3"],
                  a.prm_2d))
    for i, (name, sets, words, prm) in enumerate(cases):
        out = os.path.join(a.output_dir, "case%d" % i)
        shutil.rmtree(out, ignore_errors=True)
        cmd = [a.exe, "--output-dir", out]
        for s in sets:
            cmd += ["--set", s]
        cmd.append(prm)
        proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True)
        lines = [l for l in proc.stdout.strip().splitlines()
                 if not l.startswith("shell:")]
        msg = lines[-1] if lines else ""
        errors = [l for l in lines if "error" in l]
        files = sorted(os.listdir(out)) if os.path.isdir(out) else []
        good = proc.returncode == 1 and all(w in msg for w in words) \
            and prm.split("/")[-1] in msg and len(errors) == 1 \
            and files in ([], ["run.json"])
        print("%s %-30s exit %d, files %s: %s" % (
            "PASS" if good else "FAIL", name, proc.returncode, files, msg[:220]))
        ok = ok and good
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
