#!/usr/bin/env python3
"""The layering check of doc/design.md: every '#include <valvefsi/FOLDER/...>'
in include/valvefsi/ and source/ must be an allowed edge.

  layering.py [--root DIR]        check the tree at DIR (default: the project)
  layering.py --self-test         plant a forbidden include in a copy of the
                                  tree and check that it is reported

Allowed (a folder may always include itself):
  core            -> (nothing else)
  linear_algebra  -> core
  geometry        -> core
  postprocess     -> core                      (generic writers)
  coupling        -> core, linear_algebra, geometry
  fluid, wall, mesh_motion, shell (the physics)
                  -> core, linear_algebra, geometry, coupling, postprocess
                     never another physics folder
  app             -> everything
  source/main.cc  -> core, app
Exits 1 and lists every forbidden edge (file:line) when there is one, and
also when a file sits in a folder that the rules do not know.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

PHYSICS = ("fluid", "wall", "mesh_motion", "shell")
LOWER = ("core", "linear_algebra", "geometry", "coupling", "postprocess")
ALLOWED = {
    "core": set(),
    "linear_algebra": {"core"},
    "geometry": {"core"},
    "postprocess": {"core"},
    "coupling": {"core", "linear_algebra", "geometry"},
    "app": set(PHYSICS) | set(LOWER),
    "main": {"core", "app"},
}
for p in PHYSICS:
    ALLOWED[p] = set(LOWER)

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]valvefsi/([A-Za-z_]+)/')


def folder_of(root, path):
    rel = os.path.relpath(path, root).replace(os.sep, "/")
    if rel == "source/main.cc":
        return "main"
    parts = rel.split("/")
    if parts[0] == "include" and len(parts) > 3 and parts[1] == "valvefsi":
        return parts[2]
    if parts[0] == "source" and len(parts) > 2:
        return parts[1]
    return None


def check(root):
    problems = []
    n_files = n_edges = 0
    for top in ("include", "source"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                src = folder_of(root, path)
                if src not in ALLOWED:
                    problems.append("%s: the folder '%s' is not in the "
                                    "layering rules" % (rel, src))
                    continue
                n_files += 1
                with open(path, errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        dst = m.group(1)
                        n_edges += 1
                        if dst != src and dst not in ALLOWED[src]:
                            problems.append(
                                "%s:%d: %s includes %s (%s may include: %s)"
                                % (rel, lineno, src, dst, src,
                                   ", ".join(sorted(ALLOWED[src])) or
                                   "only itself"))
    return n_files, n_edges, problems


def self_test(root):
    tmp = tempfile.mkdtemp(prefix="valvefsi-layering-")
    try:
        for top in ("include", "source"):
            shutil.copytree(os.path.join(root, top), os.path.join(tmp, top))
        planted = os.path.join(tmp, "include", "valvefsi", "fluid",
                               "planted_violation.h")
        with open(planted, "w") as f:
            f.write("#include <valvefsi/wall/solid_material.h>\n")
        _, _, problems = check(tmp)
        hits = [p for p in problems if "planted_violation.h" in p]
        if len(hits) != 1 or "fluid includes wall" not in hits[0]:
            print("FAIL: the planted fluid -> wall include was not reported "
                  "(got: %s)" % problems)
            return 1
        print("the planted violation is reported:\n  " + hits[0])
        return 0
    finally:
        shutil.rmtree(tmp)


def main():
    p = argparse.ArgumentParser()
    here = os.path.dirname(os.path.abspath(__file__))
    p.add_argument("--root", default=os.path.dirname(os.path.dirname(here)))
    p.add_argument("--self-test", action="store_true")
    a = p.parse_args()
    if a.self_test:
        return self_test(a.root)
    n_files, n_edges, problems = check(a.root)
    if problems:
        print("FAIL: %d forbidden include(s):" % len(problems))
        for q in problems:
            print("  " + q)
        return 1
    print("layering: %d files, %d valvefsi includes, no forbidden edge"
          % (n_files, n_edges))
    return 0


if __name__ == "__main__":
    sys.exit(main())
