#!/usr/bin/env python3
"""Bad input must give a one-line error that names the file, the section and
the entry, a non-zero exit code (1 = input error) and no crash (no signal,
no stack trace), also under mpirun. Each case edits a valid scene
(prm/dfg-2d-1.prm) or passes bad options, and lists words the message must
contain."""
import argparse
import os
import re
import subprocess
import sys
import tempfile


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--exe", required=True)
    p.add_argument("--mpiexec", default="mpirun")
    p.add_argument("--prm", required=True)
    p.add_argument("--wall-prm", help="a wall-only scene (CSM1)")
    p.add_argument("--fsi-prm", help="a conforming fluid-wall scene")
    a = p.parse_args()
    base = open(a.prm).read()
    tmp = tempfile.mkdtemp()

    def variant(name, old, new):
        assert old in base, old
        path = os.path.join(tmp, name + ".prm")
        with open(path, "w") as f:
            f.write(base.replace(old, new, 1))
        return path

    cases = [
        ("unknown parameter",
         [variant("unknown", "set Density   = 1", "set Densty = 1")],
         ["unknown.prm:", "Fluid", "Densty"]),
        ("wrong type",
         [variant("type", "set Density   = 1", "set Density   = heavy")],
         ["type.prm:", "Fluid", "Density", "heavy"]),
        ("missing mesh file",
         [variant("mesh", "set Source              = generator",
                  "set Source = file\n  set Mesh file = missing.msh")],
         ["mesh.prm", "Geometry", "Mesh file", "missing.msh"]),
        ("invalid expression",
         [variant("expr", "set Velocity = 4*U*y*(H-y)/H^2; 0",
                  "set Velocity = 4*U*y*(H-y/H^2; 0")],
         ["expr.prm", "Fluid/Boundary conditions/inflow", "Velocity"]),
        ("unknown variable in expression",
         [variant("var", "set Velocity = 4*U*y*(H-y)/H^2; 0",
                  "set Velocity = 4*W*y*(H-y)/H^2; 0")],
         ["var.prm", "Fluid/Boundary conditions/inflow", "Velocity", "W"]),
        ("unknown boundary name in a boundary condition",
         [variant("bname", "subsection cylinder", "subsection cylindr")],
         ["bname.prm:", "cylindr", "Boundary conditions"]),
        ("unknown boundary name in a functional",
         [variant("fname", "set Force boundaries     = cylinder",
                  "set Force boundaries     = cylindr")],
         ["fname.prm", "Fluid/Functionals", "Force boundaries", "cylindr",
          "cylinder"]),
        ("boundary id not in the mesh",
         [variant("bid", "walls:3", "walls:7")],
         ["bid.prm", "Geometry", "Boundary names", "walls", "id 7"]),
        ("unknown --set entry",
         ["--set", "Fluid/Viscosty=1", a.prm],
         ["--set", "Viscosty"]),
        ("adaptive time step: minimum above the first step",
         ["--set", "Time/Mode=transient", "--set", "Time/Time step=0.01",
          "--set", "Time/Adaptive time step=true",
          "--set", "Time/Minimum time step=0.1", a.prm],
         ["Time", "Minimum time step"]),
        ("adaptive time step: maximum below the first step",
         ["--set", "Time/Mode=transient", "--set", "Time/Time step=0.01",
          "--set", "Time/Adaptive time step=true",
          "--set", "Time/Maximum time step=0.001", a.prm],
         ["Time", "Maximum time step"]),
        ("adaptive time step: zero tolerance",
         ["--set", "Time/Mode=transient",
          "--set", "Time/Adaptive time step=true",
          "--set", "Time/Error tolerance=0", a.prm],
         ["Time", "Error tolerance"]),
        ("adaptive time step: growth below 1",
         ["--set", "Time/Maximum growth=0.5", a.prm],
         ["Time", "Maximum growth", "0.5"]),
        ("unknown option", ["--frobnicate", a.prm], ["--frobnicate"]),
        ("missing parameter file", [os.path.join(tmp, "none.prm")],
         ["none.prm"]),
        ("bad dimension", ["--set", "Scene/Dimension=4", a.prm],
         ["Scene", "Dimension", "4"]),
        ("point outside the mesh",
         [variant("point", "dp: 0.15, 0.2 | 0.25, 0.2", "dp: 0.15, 0.2 | 3.25, 0.2")],
         ["point.prm", "Fluid/Functionals", "outside"]),
        ("mesh motion degree other than the fluid's",
         ["--set", "Scene/Components=mesh motion, fluid",
          "--set", "Mesh motion/Degree=1", a.prm],
         ["Mesh motion", "Degree"]),
        ("distance stiffening without a moving boundary",
         ["--set", "Scene/Components=mesh motion, fluid",
          "--set", "Mesh motion/Distance exponent=1", a.prm],
         ["Mesh motion", "Distance exponent", "moving boundary"]),
        ("invalid mesh displacement",
         ["--set", "Scene/Components=mesh motion, fluid",
          "--set", "Mesh motion/Method=prescribed",
          "--set", "Mesh motion/Displacement=x*(; 0", a.prm],
         ["Mesh motion", "Displacement"]),
        ("RCR outflow without capacitance",
         ["--set", "Fluid/Boundary conditions/outflow/Type=rcr",
          "--set", "Fluid/Boundary conditions/outflow/Capacitance=0", a.prm],
         ["Fluid/Boundary conditions/outflow", "Capacitance"]),
        ("backflow stabilization on a Dirichlet boundary",
         ["--set", "Fluid/Boundary conditions/inflow/Backflow stabilization=0.5",
          a.prm],
         ["Fluid/Boundary conditions/inflow", "Backflow stabilization"]),
        ("pipe generator in 2D",
         ["--set", "Geometry/Generator=pipe", a.prm],
         ["Geometry", "Generator", "3D"]),
        ("fully distributed mesh from a generator",
         ["--set", "Geometry/Triangulation=fully distributed", a.prm],
         ["Geometry", "Triangulation", "Source = file"]),
        ("fully distributed: missing mesh file (read on rank 0 only)",
         ["--set", "Geometry/Triangulation=fully distributed",
          variant("fdmesh", "set Source              = generator",
                  "set Source = file\n  set Mesh file = missing.msh")],
         ["fdmesh.prm", "Geometry", "Mesh file", "missing.msh"]),
        ("--write-mesh to a file that is not .msh",
         ["--write-mesh", os.path.join(tmp, "mesh.vtk"), a.prm],
         ["--write-mesh", "mesh.vtk"]),
        ("--write-mesh of a mesh with hanging nodes (or on 2 ranks)",
         ["--write-mesh", os.path.join(tmp, "mesh.msh"),
          "--set", "Geometry/Local refinement/Boundaries=cylinder",
          "--set", "Geometry/Local refinement/Boundary steps=1", a.prm],
         ["--write-mesh"]),
        ("matrix-free Jacobian with a Nitsche condition",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Boundary conditions/cylinder/Type=weak dirichlet",
          a.prm],
         ["Fluid", "Jacobian operator", "Nitsche"]),
        ("matrix-free Jacobian with the direct solver",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Linear solver/Solver=direct", a.prm],
         ["Fluid", "Jacobian operator", "gmres"]),
        ("Q1 iso Q2 preconditioner with the assembled Jacobian",
         ["--set", "Fluid/Preconditioner matrix=Q1 iso Q2", a.prm],
         ["Fluid", "Preconditioner matrix", "matrix-free"]),
        ("Q1 iso Q2 preconditioner with Q1",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Degree=1",
          "--set", "Fluid/Preconditioner matrix=Q1 iso Q2", a.prm],
         ["Fluid", "Preconditioner matrix", "Degree = 2"]),
        ("p-multigrid with the assembled Jacobian",
         ["--set", "Fluid/Linear solver/Preconditioner=p-multigrid", a.prm],
         ["Fluid/Linear solver", "Preconditioner", "matrix-free"]),
        ("p-multigrid with Q1",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Degree=1",
          "--set", "Fluid/Linear solver/Preconditioner=p-multigrid", a.prm],
         ["Fluid/Linear solver", "Preconditioner", "Degree >= 2"]),
        ("p-multigrid with a pressure pin",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Pressure constraint/Type=point",
          "--set", "Fluid/Pressure constraint/Point=0.1, 0.2",
          "--set", "Fluid/Linear solver/Preconditioner=p-multigrid", a.prm],
         ["Fluid/Linear solver", "Preconditioner", "Pressure constraint"]),
        ("p-multigrid with the Q1 iso Q2 matrix",
         ["--set", "Fluid/Jacobian operator=matrix-free",
          "--set", "Fluid/Preconditioner matrix=Q1 iso Q2",
          "--set", "Fluid/Linear solver/Preconditioner=p-multigrid", a.prm],
         ["Fluid/Linear solver", "Preconditioner",
          "Preconditioner matrix = Jacobian"]),
        ("unclosed subsection",
         [variant("unclosed", "subsection Time\n  set Mode = steady\nend",
                  "subsection Time\n  set Mode = steady\n")],
         ["unclosed.prm", "not closed"]),
    ]
    if a.wall_prm:
        cases += [
            ("adaptive time step in a scene without the fluid",
             ["--set", "Time/Mode=transient",
              "--set", "Time/Adaptive time step=true", a.wall_prm],
             ["Time", "Adaptive time step", "fluid"]),
            ("wall: Material ids without a fluid",
             ["--set", "Wall/Material ids=1", a.wall_prm],
             ["Wall", "Material ids"]),
            ("wall: zero shear modulus",
             ["--set", "Wall/Elastic constants=mu and kappa",
              "--set", "Wall/Shear modulus=0", a.wall_prm],
             ["Wall", "Shear modulus"]),
            ("wall: displacement point without coordinates",
             ["--set", "Wall/Displacement points=A: 0.6", a.wall_prm],
             ["Wall", "Displacement points", "coordinates"]),
            ("wall: displacement point outside the body",
             ["--set", "Wall/Displacement points=A: 5, 5", a.wall_prm],
             ["Wall", "Displacement points", "outside"]),
            ("wall: block preconditioner on the one-block wall system",
             ["--set", "Wall/Linear solver/Solver=gmres",
              "--set", "Wall/Linear solver/Preconditioner=block", a.wall_prm],
             ["Wall/Linear solver", "Preconditioner", "block"]),
            ("wall: bad body force",
             ["--set", "Wall/Body force=0; -g", a.wall_prm],
             ["Wall", "Body force"]),
        ]
    if a.fsi_prm:
        cases += [
            ("fsi: traction condition on a conforming wall",
             ["--set", "Wall/Boundary conditions/ring/Type=traction",
              a.fsi_prm],
             ["Wall/Boundary conditions/ring", "Type", "traction"]),
            ("fsi: matrix-free Jacobian with a conforming wall",
             ["--set", "Fluid/Jacobian operator=matrix-free",
              "--set", "Fluid/Linear solver/Solver=gmres", a.fsi_prm],
             ["Fluid", "Jacobian operator", "wall"]),
            ("fsi: p-multigrid for the wall",
             ["--set", "Wall/Linear solver/Solver=gmres",
              "--set", "Wall/Linear solver/Preconditioner=p-multigrid",
              a.fsi_prm],
             ["Wall/Linear solver", "Preconditioner", "p-multigrid"]),
            ("fsi: steady fluid-wall scene",
             ["--set", "Time/Mode=steady", a.fsi_prm],
             ["Time", "Mode", "transient"]),
            ("fsi: wall degree differs from the fluid's",
             ["--set", "Wall/Degree=1", a.fsi_prm],
             ["Wall", "Degree"]),
            ("fsi: conforming wall without mesh motion",
             ["--set", "Scene/Components=fluid, wall", a.fsi_prm],
             ["Scene", "Components", "mesh motion"]),
            ("fsi: no cell with the wall's material ids",
             ["--set", "Wall/Material ids=7", a.fsi_prm],
             ["Wall", "Material ids"]),
            ("mesh motion: tolerance neither 'auto' nor a positive number",
             ["--set", "Mesh motion/Solver tolerance=fast", a.fsi_prm],
             ["Mesh motion", "Solver tolerance", "auto"]),
            ("mesh motion: negative tolerance",
             ["--set", "Mesh motion/Solver tolerance=-1e-8", a.fsi_prm],
             ["Mesh motion", "Solver tolerance", "positive"]),
        ]
    ok = True
    for np_ in (1, 2):
        for name, args, words in cases:
            cmd = ([a.mpiexec, "-np", str(np_)] if np_ > 1 else []) + \
                [a.exe, "--output-dir", os.path.join(tmp, "out")] + args
            proc = subprocess.run(cmd, stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, universal_newlines=True)
            err = [l for l in proc.stderr.splitlines() if l.strip()]
            # mpirun adds its own lines about the non-zero exit; ours start
            # with "valvefsi:".
            ours = [l for l in err if l.startswith("valvefsi:")]
            message = ours[0] if ours else ""
            problems = []
            if proc.returncode != 1:
                problems.append("exit code %d, expected 1" % proc.returncode)
            if len(ours) != 1:
                problems.append("%d error lines from valvefsi, expected 1" % len(ours))
            for w in words:
                if w not in message:
                    problems.append("message lacks '%s'" % w)
            if re.search(r"Stacktrace|Aborting|core dumped|Segmentation", proc.stderr):
                problems.append("crash output")
            good = not problems
            ok = ok and good
            print("%s np=%d %-45s %s" % ("PASS" if good else "FAIL", np_, name,
                                         message if good else "; ".join(problems) +
                                         "\n      stderr: " + proc.stderr.strip()[:600]))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
