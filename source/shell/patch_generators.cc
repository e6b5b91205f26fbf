#include <deal.II/base/utilities.h>

#include <valvefsi/shell/patch_generators.h>

#include <cmath>
#include <stdexcept>

namespace valvefsi
{
  namespace shell
  {
    namespace generators
    {
      namespace
      {
        // A circular arc as one quadratic NURBS segment: the three control
        // points on (or tangent to) the unit circle and their weights, for
        // angles a0 < a1 (radians) with a1 - a0 < pi.
        void
        unit_arc(const double         a0,
                 const double         a1,
                 std::vector<double> &cx,
                 std::vector<double> &cy,
                 std::vector<double> &w)
        {
          const double h = 0.5 * (a1 - a0), m = 0.5 * (a0 + a1);
          cx = {std::cos(a0), std::cos(m) / std::cos(h), std::cos(a1)};
          cy = {std::sin(a0), std::sin(m) / std::cos(h), std::sin(a1)};
          w  = {1.0, std::cos(h), 1.0};
        }

        constexpr double deg = M_PI / 180.0;
      } // namespace



      NurbsPatch
      plate(const double lx, const double ly)
      {
        if (!(lx > 0 && ly > 0))
          throw std::invalid_argument("The plate's side lengths must be "
                                      "positive.");
        const KnotVector lin(1, {0, 0, 1, 1});
        return NurbsPatch({{lin, lin}},
                          {dealii::Point<3>(0, 0, 0),
                           dealii::Point<3>(lx, 0, 0),
                           dealii::Point<3>(0, ly, 0),
                           dealii::Point<3>(lx, ly, 0)},
                          {1, 1, 1, 1},
                          "plate");
      }



      NurbsPatch
      cylinder_sector(const double r,
                      const double l,
                      const double phi0,
                      const double phi1)
      {
        if (!(r > 0 && l > 0))
          throw std::invalid_argument("The radius and length of the cylinder "
                                      "sector must be positive.");
        if (!(phi1 > phi0 && phi1 - phi0 < 180))
          throw std::invalid_argument("The cylinder sector needs "
                                      "phi0 < phi1 < phi0 + 180 degrees.");
        std::vector<double> cx, cy, w;
        unit_arc(phi0 * deg, phi1 * deg, cx, cy, w);
        std::vector<dealii::Point<3>> P;
        std::vector<double>           W;
        for (unsigned int j = 0; j < 2; ++j)
          for (unsigned int i = 0; i < 3; ++i)
            {
              // angle measured from +z towards +x: x = r sin, z = r cos
              P.emplace_back(r * cy[i], j * l, r * cx[i]);
              W.push_back(w[i]);
            }
        return NurbsPatch({{KnotVector(2, {0, 0, 0, 1, 1, 1}),
                            KnotVector(1, {0, 0, 1, 1})}},
                          P,
                          W,
                          "cylinder sector");
      }



      NurbsPatch
      hemisphere(const double r, const double hole, const double azimuth)
      {
        if (!(r > 0))
          throw std::invalid_argument("The sphere's radius must be "
                                      "positive.");
        if (!(hole > 0 && hole < 90))
          throw std::invalid_argument("The hole angle of the hemisphere must "
                                      "be in (0, 90) degrees.");
        if (!(azimuth > 0 && azimuth < 180))
          throw std::invalid_argument("The azimuth range of the hemisphere "
                                      "must be in (0, 180) degrees.");
        std::vector<double> az_x, az_y, az_w, la_c, la_s, la_w;
        unit_arc(0, azimuth * deg, az_x, az_y, az_w);
        unit_arc(0, (90 - hole) * deg, la_c, la_s, la_w);
        std::vector<dealii::Point<3>> P;
        std::vector<double>           W;
        for (unsigned int j = 0; j < 3; ++j)
          for (unsigned int i = 0; i < 3; ++i)
            {
              P.emplace_back(r * la_c[j] * az_x[i],
                             r * la_c[j] * az_y[i],
                             r * la_s[j]);
              W.push_back(la_w[j] * az_w[i]);
            }
        const KnotVector quad(2, {0, 0, 0, 1, 1, 1});
        return NurbsPatch({{quad, quad}}, P, W, "hemisphere");
      }



      NurbsPatch
      annulus(const double r0,
              const double r1,
              const double phi0,
              const double phi1)
      {
        if (!(r0 >= 0 && r1 > r0))
          throw std::invalid_argument("The annulus needs 0 <= r0 < r1.");
        if (!(phi1 > phi0 && phi1 - phi0 < 180))
          throw std::invalid_argument("The annulus sector needs "
                                      "phi0 < phi1 < phi0 + 180 degrees.");
        std::vector<double> cx, cy, w;
        unit_arc(phi0 * deg, phi1 * deg, cx, cy, w);
        std::vector<dealii::Point<3>> P;
        std::vector<double>           W;
        for (const double r : {r0, r1})
          for (unsigned int i = 0; i < 3; ++i)
            {
              P.emplace_back(r * cx[i], r * cy[i], 0);
              W.push_back(w[i]);
            }
        return NurbsPatch({{KnotVector(2, {0, 0, 0, 1, 1, 1}),
                            KnotVector(1, {0, 0, 1, 1})}},
                          P,
                          W,
                          "annulus");
      }



      NurbsPatch
      create(const std::string &name, const std::string &arguments)
      {
        std::vector<double> a;
        for (const auto &s : dealii::Utilities::split_string_list(arguments))
          {
            try
              {
                std::size_t pos = 0;
                a.push_back(std::stod(s, &pos));
                if (pos != s.size())
                  throw std::invalid_argument("");
              }
            catch (...)
              {
                throw std::invalid_argument("the argument '" + s +
                                            "' of the generator '" + name +
                                            "' is not a number.");
              }
          }
        auto need = [&](const unsigned int n, const std::string &list) {
          if (a.size() != n)
            throw std::invalid_argument(
              "the generator '" + name + "' takes " + std::to_string(n) +
              " arguments (" + list + "), but " + std::to_string(a.size()) +
              " were given.");
        };
        if (name == "plate")
          {
            need(2, "lx, ly");
            return plate(a[0], a[1]);
          }
        if (name == "cylinder sector")
          {
            need(4, "r, l, phi0, phi1");
            return cylinder_sector(a[0], a[1], a[2], a[3]);
          }
        if (name == "hemisphere")
          {
            need(3, "r, hole, azimuth");
            return hemisphere(a[0], a[1], a[2]);
          }
        if (name == "annulus")
          {
            need(4, "r0, r1, phi0, phi1");
            return annulus(a[0], a[1], a[2], a[3]);
          }
        throw std::invalid_argument("there is no patch generator named '" +
                                    name + "'.");
      }



      std::string
      documentation()
      {
        return "'plate': lx, ly (rectangle [0,lx]x[0,ly] in z = 0, u along "
               "x); 'cylinder sector': r, l, phi0, phi1 (around the y axis, "
               "y in [0,l], x = r sin(phi), z = r cos(phi), angles in "
               "degrees, u along phi); 'hemisphere': r, hole, azimuth "
               "(spherical zone from the equator z = 0 to the latitude "
               "90 - hole, azimuth in [0, azimuth] from +x, u along the "
               "azimuth); 'annulus': r0, r1, phi0, phi1 (in z = 0, u along "
               "phi, v along r).";
      }
    } // namespace generators
  }   // namespace shell
} // namespace valvefsi
