#!/usr/bin/env python3
"""Write three cylindrical leaflet patches (ValveFSI patch format).

Leaflet k spans the azimuth [120 k + g, 120 (k + 1) - g] degrees of the
cylinder of radius R around the z axis, z in [0, H] (a gap of 2 g degrees
between neighbours at the commissures, so that the pinned edges of two
leaflets are not in contact): one quadratic NURBS arc (exact
circle, weights 1, cos 60, 1) in u, linear in v. The outward normal is
x_u x x_v, so a negative Pressure pushes the leaflets towards the axis.
Usage: three_leaflets.py [R] [H] [g] > three-leaflets.patch
"""
import math
import sys

R = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
H = float(sys.argv[2]) if len(sys.argv) > 2 else 1.5
G = float(sys.argv[3]) if len(sys.argv) > 3 else 3.0
print("# Three cylindrical leaflets, R = %g, H = %g, gap %g degrees "
      "(contrib/shell/three_leaflets.py)" % (R, H, 2 * G))
for k in range(3):
    a0, a1 = math.radians(120 * k + G), math.radians(120 * (k + 1) - G)
    m, h = 0.5 * (a0 + a1), 0.5 * (a1 - a0)
    arc = [(math.cos(a0), math.sin(a0), 1.0),
           (math.cos(m) / math.cos(h), math.sin(m) / math.cos(h), math.cos(h)),
           (math.cos(a1), math.sin(a1), 1.0)]
    print("patch leaflet-%d" % k)
    print("degrees 2 1")
    print("knots_u 0 0 0 1 1 1")
    print("knots_v 0 0 1 1")
    print("control_points 3 2")
    for z in (0.0, H):
        for x, y, w in arc:
            print("%.17g %.17g %.17g %.17g" % (R * x, R * y, z, w))
    print("end")
