#!/usr/bin/env python3
"""Body force of a manufactured displacement for the wall's materials.

With --rotation THETA the displacement is given in coordinates rotated by
THETA (about z): d(X) = Q dt(Q^T X) with dt a function of the rotated
coordinates x, y(, z) of the --displacement text. For an isotropic law
f(X) = Q ft(Q^T X), so a displacement that is simple in the rotated frame
(e.g. each component a function of one coordinate, which keeps the
neo-Hookean body force short) is a full, sheared field in the mesh's frame.
The script prints the body force, then the exact displacement, both in the
mesh's coordinates.

For a displacement d(X) the static equilibrium -Div P = rho f with
P = F S(F^T F) gives the body force per unit mass f = -Div P / rho. This
script derives f symbolically (sympy) for the laws of
source/wall/solid_material.cc, in 2D plane strain (C_33 = 1) and 3D, and
prints it as a muParser expression (';' between components) to paste into
a scene (tests/prm/solid-mms-*.prm were made with it; CI does not run it).

  contrib/mms/solid_mms.py --material neo-Hookean --dim 2 \
      --displacement "A*sin(pi*x)*sin(pi*y); A*x*y*(1-x)" \
      --mu 1 --kappa 10 --rho 1 --constants A=0.1
"""
import argparse

import sympy as sp


def stress(material, C, dim, mu, kappa, lam):
    I = sp.eye(dim)
    if material == "St. Venant-Kirchhoff":
        E = (C - I) / 2
        return lam * E.trace() * I + 2 * mu * E
    J2 = C.det()
    I1 = C.trace() + (3 - dim)
    Ci = C.inv()
    return mu * J2 ** sp.Rational(-1, 3) * (I - I1 / 3 * Ci) + \
        kappa / 2 * (J2 - 1) * Ci


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--material", default="neo-Hookean")
    p.add_argument("--dim", type=int, default=2)
    p.add_argument("--displacement", required=True)
    p.add_argument("--mu", type=float, required=True)
    p.add_argument("--kappa", type=float, required=True)
    p.add_argument("--rho", type=float, default=1.0)
    p.add_argument("--constants", default="")
    p.add_argument("--rotation", type=float, default=0.0)
    a = p.parse_args()
    X = sp.symbols("x y z")[:a.dim]
    names = {str(s): s for s in X}
    names["pi"] = sp.pi
    for c in filter(None, a.constants.split(",")):
        k, v = c.split("=")
        names[k.strip()] = sp.Rational(v.strip())
    d = sp.Matrix([sp.sympify(e.replace("^", "**"), locals=names)
                   for e in a.displacement.split(";")])
    assert d.shape[0] == a.dim
    F = sp.eye(a.dim) + d.jacobian(X)
    C = F.T * F
    mu, kappa = sp.nsimplify(a.mu), sp.nsimplify(a.kappa)
    lam = kappa - 2 * mu / 3
    P = F * stress(a.material, C, a.dim, mu, kappa, lam)
    f = [-sum(sp.diff(P[i, k], X[k]) for k in range(a.dim)) / sp.nsimplify(a.rho)
         for i in range(a.dim)]
    # back to the mesh's frame
    th = sp.nsimplify(a.rotation)
    c, s_ = sp.cos(th), sp.sin(th)
    Q = sp.eye(a.dim)
    Q[0, 0], Q[0, 1], Q[1, 0], Q[1, 1] = c, -s_, s_, c
    Xm = sp.symbols("x y z")[:a.dim]
    rotated = Q.T * sp.Matrix(Xm)
    sub = {X[i]: sp.Symbol("r%d" % i) for i in range(a.dim)}
    back = {sp.Symbol("r%d" % i): rotated[i] for i in range(a.dim)}

    def to_mesh(vec):
        v = Q * sp.Matrix([sp.sympify(e).subs(sub) for e in vec])
        return [sp.N(vi, 17).subs(back) for vi in v]

    def text(vec):
        return "; ".join(sp.sstr(e).replace("**", "^") for e in vec)

    print(text(to_mesh(f)))
    print(text(to_mesh(list(d))))


if __name__ == "__main__":
    main()
