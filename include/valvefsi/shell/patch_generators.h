#ifndef valvefsi_shell_patch_generators_h
#define valvefsi_shell_patch_generators_h

#include <valvefsi/shell/nurbs_patch.h>

#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Exact NURBS geometries of the benchmarks, each as one patch of the
     * lowest degree that represents it (bilinear or quadratic), to be
     * refined by NurbsPatch::refine(). Angles in degrees.
     */
    namespace generators
    {
      /// Rectangle [0, lx] x [0, ly] in the plane z = 0 (u along x).
      NurbsPatch
      plate(const double lx, const double ly);

      /**
       * Cylindrical sector of radius r around the y axis, y in [0, l],
       * x = r sin(phi), z = r cos(phi) for phi in [phi0, phi1]
       * (phi1 - phi0 < 180; u along phi, v along y).
       */
      NurbsPatch
      cylinder_sector(const double r,
                      const double l,
                      const double phi0,
                      const double phi1);

      /**
       * Spherical zone of radius r centred at the origin, from the equator
       * (z = 0) to latitude 90 - hole, azimuth in [0, azimuth]
       * (x = r cos(lat) cos(az), y = r cos(lat) sin(az), z = r sin(lat);
       * u along the azimuth, v along the latitude).
       */
      NurbsPatch
      hemisphere(const double r, const double hole, const double azimuth);

      /**
       * Annulus sector r in [r0, r1], phi in [phi0, phi1] in the plane
       * z = 0 (u along phi, v along r).
       */
      NurbsPatch
      annulus(const double r0,
              const double r1,
              const double phi0,
              const double phi1);

      /**
       * The generator @p name ("plate", "cylinder sector", "hemisphere",
       * "annulus") with its comma-separated numeric @p arguments (in the
       * order of the functions above); throws std::invalid_argument with a
       * sentence naming what is wrong.
       */
      NurbsPatch
      create(const std::string &name, const std::string &arguments);

      /// Documentation of the generators and their arguments.
      std::string
      documentation();
    } // namespace generators
  }   // namespace shell
} // namespace valvefsi

#endif
