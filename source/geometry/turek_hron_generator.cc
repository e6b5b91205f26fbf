#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/geometry/mesh_factory.h>
#include <valvefsi/geometry/mesh_generator_registry.h>
#include <valvefsi/geometry/turek_hron_generator.h>

#include <cmath>

namespace valvefsi
{
  namespace
  {
    using dealii::Point;

    struct Builder
    {
      std::vector<Point<2>>            vertices;
      std::vector<dealii::CellData<2>> cells;
      std::vector<bool>                flag; ///< per cell

      /// p0..p3 in deal.II's lexicographic order
      void
      add(const Point<2> &p0,
          const Point<2> &p1,
          const Point<2> &p2,
          const Point<2> &p3,
          const bool      is_flag)
      {
        dealii::CellData<2> c;
        for (unsigned int v = 0; v < 4; ++v)
          c.vertices[v] = vertices.size() + v;
        vertices.insert(vertices.end(), {p0, p1, p2, p3});
        cells.push_back(c);
        flag.push_back(is_flag);
      }
    };
  } // namespace



  template <int dim>
  void
  make_turek_hron(dealii::Triangulation<dim> &tria, const bool with_wall)
  {
    check_input(dim == 2,
                "Geometry",
                "Generator",
                "the generator 'turek-hron' builds a 2D mesh; set Dimension "
                "= 2.");
    if constexpr (dim == 2)
      {
        const Point<2> C(0.2, 0.2);
        const double   r = 0.05, H = 0.41, L = 2.5;
        const double   t = std::asin(0.01 / r); // flag half-thickness angle
        Builder        b;

        // Ring around the cylinder: circle point k to box point k.
        const double   angles[9] = {-t,
                                    t,
                                    M_PI / 4,
                                    M_PI / 2,
                                    3 * M_PI / 4,
                                    M_PI,
                                    5 * M_PI / 4,
                                    3 * M_PI / 2,
                                    7 * M_PI / 4};
        const Point<2> box[9]    = {{0.3, 0.19},
                                    {0.3, 0.21},
                                    {0.3, 0.3},
                                    {0.2, 0.3},
                                    {0.1, 0.3},
                                    {0.1, 0.2},
                                    {0.1, 0.1},
                                    {0.2, 0.1},
                                    {0.3, 0.1}};
        const auto     circle    = [&](const unsigned int k) {
          return C + r * Point<2>(std::cos(angles[k]), std::sin(angles[k]));
        };
        for (unsigned int k = 0; k < 9; ++k)
          {
            const unsigned int l = (k + 1) % 9;
            b.add(circle(k), box[k], circle(l), box[l], k == 0);
          }
        // Left column and the cells above and below the box.
        const double yl[5] = {0, 0.1, 0.2, 0.3, H};
        for (unsigned int j = 0; j < 4; ++j)
          b.add(
            {0, yl[j]}, {0.1, yl[j]}, {0, yl[j + 1]}, {0.1, yl[j + 1]}, false);
        for (const double x0 : {0.1, 0.2})
          {
            b.add({x0, 0}, {x0 + 0.1, 0}, {x0, 0.1}, {x0 + 0.1, 0.1}, false);
            b.add({x0, 0.3}, {x0 + 0.1, 0.3}, {x0, H}, {x0 + 0.1, H}, false);
          }
        // Columns behind the cylinder: the flag's band up to x = 0.6, then
        // widening.
        const double xs[] = {
          0.3, 0.4, 0.5, 0.6, 0.7, 0.85, 1.0, 1.25, 1.5, 2.0, L};
        const auto band = [](const double x) {
          if (x <= 0.6 + 1e-12)
            return 0.01;
          if (x <= 0.7 + 1e-12)
            return 0.02;
          if (x <= 0.85 + 1e-12)
            return 0.035;
          return 0.05;
        };
        for (unsigned int i = 0; i + 1 < sizeof(xs) / sizeof(xs[0]); ++i)
          {
            const double x0 = xs[i], x1 = xs[i + 1];
            const double y0[6] = {
              0, 0.1, 0.2 - band(x0), 0.2 + band(x0), 0.3, H};
            const double y1[6] = {
              0, 0.1, 0.2 - band(x1), 0.2 + band(x1), 0.3, H};
            for (unsigned int j = 0; j < 5; ++j)
              b.add({x0, y0[j]},
                    {x1, y1[j]},
                    {x0, y0[j + 1]},
                    {x1, y1[j + 1]},
                    j == 2 && x1 <= 0.6 + 1e-12);
          }

        // Without the wall the flag is a hole.
        std::vector<dealii::CellData<2>> cells;
        std::vector<bool>                is_flag;
        for (unsigned int c = 0; c < b.cells.size(); ++c)
          if (with_wall || !b.flag[c])
            {
              cells.push_back(b.cells[c]);
              cells.back().material_id = b.flag[c] ? 1 : 0;
              is_flag.push_back(b.flag[c]);
            }
        dealii::SubCellData       subcell;
        std::vector<unsigned int> considered;
        auto                      vertices = b.vertices;
        dealii::GridTools::delete_duplicated_vertices(
          vertices, cells, subcell, considered, 1e-10);
        dealii::GridTools::consistently_order_cells(cells);
        dealii::Triangulation<2> coarse;
        coarse.create_triangulation(vertices, cells, subcell);

        const auto on_circle = [&](const Point<2> &p) {
          return std::abs(p.distance(C) - r) < 1e-8;
        };
        for (const auto &cell : coarse.active_cell_iterators())
          {
            // the ring: the cells with a vertex on the circle
            bool ring = false;
            for (const auto v : cell->vertex_indices())
              ring = ring || on_circle(cell->vertex(v));
            if (ring)
              cell->set_all_manifold_ids(2);
          }
        for (const auto &cell : coarse.active_cell_iterators())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const auto x = cell->face(f)->center();
                if (std::abs(x[0]) < 1e-10)
                  cell->face(f)->set_boundary_id(0);
                else if (std::abs(x[0] - L) < 1e-10)
                  cell->face(f)->set_boundary_id(1);
                else if (std::abs(x[1]) < 1e-10 || std::abs(x[1] - H) < 1e-10)
                  cell->face(f)->set_boundary_id(2);
                else if (on_circle(cell->face(f)->vertex(0)) &&
                         on_circle(cell->face(f)->vertex(1)))
                  {
                    cell->face(f)->set_boundary_id(3);
                    cell->face(f)->set_manifold_id(1);
                  }
                else
                  cell->face(f)->set_boundary_id(4);
              }
        tria.copy_triangulation(coarse);
        tria.set_manifold(1, dealii::PolarManifold<2>(C));
        dealii::TransfiniteInterpolationManifold<2> tfi;
        tfi.initialize(tria);
        tria.set_manifold(2, tfi);
      }
  }



  template void
  make_turek_hron<2>(dealii::Triangulation<2> &, const bool);
  template void
  make_turek_hron<3>(dealii::Triangulation<3> &, const bool);



  namespace
  {
    MeshGeneratorEntry
    turek_hron_entry()
    {
      MeshGeneratorEntry e;
      e.description =
        "2D: the Turek-Hron FSI channel with cylinder and elastic flag, the "
        "flag of material id 1 with a wall component and a hole otherwise; "
        "ids 0 inflow, 1 outflow, 2 walls, 3 cylinder, 4 flag";
      e.default_boundary_names =
        "inflow:0, outflow:1, walls:2, cylinder:3, flag:4";
      // without a wall the flag is a hole, with one 'flag' is interior
      e.optional_surfaces = true;
      e.create_2d         = [](auto &tria, const MeshParameters &params) {
        make_turek_hron(tria, params.pipe.with_wall);
      };
      e.create_3d = [](auto &tria, const MeshParameters &params) {
        make_turek_hron(tria, params.pipe.with_wall);
      };
      return e;
    }

    const MeshGeneratorRegistration register_turek_hron("turek-hron",
                                                        turek_hron_entry());
  } // namespace
} // namespace valvefsi
