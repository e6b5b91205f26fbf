#!/usr/bin/env python3
"""Bad input of the shell component: each case overrides entries of a valid
shell scene with --set; the run must stop with exit code 1 (input error), no
crash, and a one-line message naming the file, the section and the entry
(the words listed)."""
import argparse
import subprocess
import sys

CASES = [
    ("patch out of range", ["Shell/Boundary conditions/Pinned=3:u0"],
     ["[Shell/Boundary conditions] Pinned", "patch 3"]),
    ("bad edge name", ["Shell/Loads/Edge loads=0:u7 = 1; 0; 0"],
     ["[Shell/Loads] Edge loads", "u7"]),
    ("generator arguments", ["Shell/Geometry/Arguments=10"],
     ["[Shell/Geometry] Arguments", "2 arguments"]),
    ("missing patch file", ["Shell/Geometry/Source=patch file",
                            "Shell/Geometry/File=nothere.patch"],
     ["[Shell/Geometry] File", "nothere.patch"]),
    ("smesh pattern without *", ["Shell/Geometry/Source=smesh files",
                                 "Shell/Geometry/File=smesh.1.txt"],
     ["[Shell/Geometry] File", "'*'"]),
    ("two-dimensional scene", ["Scene/Dimension=2"],
     ["[Scene] Dimension", "3"]),
    ("vector with two components", ["Shell/Loads/Edge loads=0:u1 = 1; 0"],
     ["[Shell/Loads] Edge loads", "3 are needed"]),
    ("parametric point outside", ["Shell/Output/Points=P = 0@2,0"],
     ["[Shell/Output] Points", "outside"]),
    ("symmetry off a coordinate plane",
     ["Shell/Boundary conditions/Symmetry=0:u0",
      "Shell/Geometry/Generator=hemisphere",
      "Shell/Geometry/Arguments=10, 18, 60",
      "Shell/Boundary conditions/Symmetry=0:u1"],
     ["[Shell/Boundary conditions] Symmetry"]),
    ("components", ["Shell/Boundary conditions/Fixed components=0:u0:w"],
     ["[Shell/Boundary conditions] Fixed components", "x, y, z"]),
    ("zero thickness", ["Shell/Material/Thickness=0"],
     ["[Shell/Material] Thickness"]),
    ("point without a location", ["Shell/Output/Points=A ="],
     ["[Shell/Output] Points", "names no point"]),
    ("degree beyond the limit", ["Shell/Geometry/Degree elevation=12"],
     ["[Shell/Geometry] Degree elevation", "between 1 and 10"]),
    ("no degree elevation of a plate", ["Shell/Geometry/Degree elevation=0"],
     ["[Shell/Geometry] Degree elevation", "degree 2 or more"]),
]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--prm", required=True)
    a = p.parse_args()
    ok = True
    for name, sets, words in CASES:
        cmd = [a.exe, "--validate"]
        for s in sets:
            cmd += ["--set", s]
        cmd.append(a.prm)
        proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, universal_newlines=True)
        out = proc.stdout.strip()
        good = proc.returncode == 1 and all(w in out for w in words) \
            and a.prm.split("/")[-1] in out and len(out.splitlines()) == 1
        print("%s %-34s exit %d: %s" % ("PASS" if good else "FAIL", name,
                                         proc.returncode, out[:200]))
        ok = ok and good
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
