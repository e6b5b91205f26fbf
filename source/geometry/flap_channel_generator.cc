#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/geometry/mesh_factory.h>
#include <valvefsi/geometry/mesh_generator_registry.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace valvefsi
{
  namespace
  {
    /// n equal steps of total length @p length
    std::vector<double>
    steps(const double length, const double h)
    {
      const unsigned int n =
        std::max(1u, static_cast<unsigned int>(std::lround(length / h)));
      return std::vector<double>(n, length / n);
    }

    template <int dim>
    void
    make_flap_channel(dealii::Triangulation<dim> &tria,
                      const MeshParameters       &params)
    {
      const std::string section = "Geometry";
      check_input(dim == 3,
                  section,
                  "Generator",
                  "the generator 'flap-channel' makes a 3D slab channel and "
                  "needs Dimension = 3.");
      std::vector<double> a;
      {
        std::string text = params.generator_arguments;
        for (auto &c : text)
          if (c == ',')
            c = ' ';
        std::istringstream in(text);
        double             v;
        while (in >> v)
          a.push_back(v);
      }
      check_input(a.size() == 7,
                  section,
                  "Generator arguments",
                  "'flap-channel' takes 7 numbers: H, W, L_in, L_out, a, t, h "
                  "(channel height, slab width, lengths before and after the "
                  "flap, flap length and thickness, cell size).");
      const double H = a[0], W = a[1], L_in = a[2], L_out = a[3], len = a[4],
                   t = a[5], h = a[6];
      check_input(H > 0 && W > 0 && L_in > t && L_out > t && len > 0 &&
                    len < H && t > 0 && h > 0,
                  section,
                  "Generator arguments",
                  "'flap-channel' needs positive sizes with a < H and "
                  "L_in, L_out > t.");
      // x: [0, a] the flap, [a, H] the gap; y: one cell; z: upstream, the
      // flap's layer [-t/2, t/2], downstream
      std::vector<std::vector<double>> step_sizes(dim);
      step_sizes[0] = steps(len, h);
      for (const double s : steps(H - len, h))
        step_sizes[0].push_back(s);
      step_sizes[1] = {W};
      step_sizes[2] = steps(L_in - t / 2, h);
      step_sizes[2].push_back(t);
      for (const double s : steps(L_out - t / 2, h))
        step_sizes[2].push_back(s);
      dealii::Point<dim> p0, p1;
      p0[2] = -L_in;
      p1[0] = H;
      p1[1] = W;
      p1[2] = L_out;
      dealii::GridGenerator::subdivided_hyper_rectangle(
        tria, step_sizes, p0, p1, true);
      for (const auto &cell : tria.active_cell_iterators())
        {
          const auto c    = cell->center();
          const bool flap = c[0] < len && std::abs(c[dim - 1]) < t / 2;
          cell->set_material_id(flap && params.pipe.with_wall ? 1 : 0);
        }
    }

    MeshGeneratorEntry
    flap_channel_entry()
    {
      MeshGeneratorEntry e;
      e.description =
        "3D: a slab channel [0, H] x [0, W] x [-L_in, L_out] (arguments H, "
        "W, L_in, L_out, a, t, h) with a flap [0, a] x [0, W] x [-t/2, t/2] "
        "on the wall x = 0: cells of material id 1 with a wall component, "
        "fluid otherwise (an immersed shell at z = 0 then takes its place); "
        "cells of size about h, one across the slab and one through the "
        "flap; ids 0 x = 0, 1 x = H, 2 y = 0, 3 y = W, 4 inlet, 5 outlet";
      e.default_boundary_names = "x0:0, x1:1, y0:2, y1:3, inlet:4, outlet:5";
      e.create_2d              = [](auto &tria, const MeshParameters &params) {
        make_flap_channel(tria, params);
      };
      e.create_3d = [](auto &tria, const MeshParameters &params) {
        make_flap_channel(tria, params);
      };
      return e;
    }

    const MeshGeneratorRegistration register_flap_channel("flap-channel",
                                                          flap_channel_entry());
  } // namespace
} // namespace valvefsi
