#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/geometry/mesh_factory.h>
#include <valvefsi/geometry/mesh_generator_registry.h>
#include <valvefsi/geometry/pipe_generator.h>

#include <cmath>

namespace valvefsi
{
  void
  PipeParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Geometry");
    prm.enter_subsection("Pipe");
    prm.declare_entry("Radius", "1", Double(0), "Inner radius of the pipe.");
    prm.declare_entry("Length", "5", Double(0), "Length along z.");
    prm.declare_entry("Core cells",
                      "2",
                      Integer(1, 1000),
                      "Cells along a side of the square core; the wall has "
                      "4 * Core cells cells around.");
    prm.declare_entry("Radial cells",
                      "3",
                      Integer(1, 1000),
                      "Cell layers between the core and the wall.");
    prm.declare_entry("Axial cells",
                      "10",
                      Integer(1, 100000),
                      "Cells along z.");
    prm.declare_entry("Wall grading",
                      "0.5",
                      Double(0.01, 100),
                      "Ratio of the thickness of the layer at the wall to "
                      "that of the innermost layer (< 1 clusters cells toward "
                      "the wall).");
    prm.declare_entry("Wall thickness",
                      "0.15",
                      Double(0),
                      "Generator 'artery': thickness of the wall around the "
                      "lumen (the paper's artery: 0.15 cm).");
    prm.declare_entry("Wall cells",
                      "2",
                      Integer(1, 100),
                      "Generator 'artery': cell layers through the wall.");
    prm.declare_entry("Core size",
                      "0.4",
                      Double(0.05, 0.69),
                      "Half-width of the square core relative to Radius.");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  void
  PipeParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Geometry");
    prm.enter_subsection("Pipe");
    radius         = prm.get_double("Radius");
    length         = prm.get_double("Length");
    core_cells     = prm.get_integer("Core cells");
    radial_cells   = prm.get_integer("Radial cells");
    axial_cells    = prm.get_integer("Axial cells");
    wall_grading   = prm.get_double("Wall grading");
    core_size      = prm.get_double("Core size");
    wall_thickness = prm.get_double("Wall thickness");
    wall_cells     = prm.get_integer("Wall cells");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  namespace
  {
    /// The O-grid cross-section in the plane (with duplicate vertices
    /// merged).
    void
    make_cross_section(dealii::Triangulation<2> &tria, const PipeParameters &p)
    {
      using dealii::Point;
      const unsigned int               n = p.core_cells, m = p.radial_cells;
      const double                     a = p.core_size * p.radius;
      std::vector<Point<2>>            vertices;
      std::vector<dealii::CellData<2>> cells;
      const auto                       add_quad = [&](const Point<2> &p0,
                                const Point<2> &p1,
                                const Point<2> &p2,
                                const Point<2> &p3) {
        // p0 p1 bottom, p2 p3 top (deal.II lexicographic order)
        dealii::CellData<2> c;
        for (unsigned int v = 0; v < 4; ++v)
          c.vertices[v] = vertices.size() + v;
        vertices.push_back(p0);
        vertices.push_back(p1);
        vertices.push_back(p2);
        vertices.push_back(p3);
        cells.push_back(c);
      };
      // core
      const auto core = [&](const unsigned int i, const unsigned int j) {
        return Point<2>(-a + 2 * a * i / n, -a + 2 * a * j / n);
      };
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          add_quad(core(i, j),
                   core(i + 1, j),
                   core(i, j + 1),
                   core(i + 1, j + 1));
      // layer positions 0 = core boundary, 1 = wall; thickness ratio
      // between neighbours g = grading^(1/(m-1))
      std::vector<double> xi(m + 1, 0.0);
      {
        const double g = m > 1 ? std::pow(p.wall_grading, 1.0 / (m - 1)) : 1.0;
        double       t = 1, sum = 0;
        for (unsigned int j = 0; j < m; ++j)
          {
            sum += t;
            xi[j + 1] = sum;
            t *= g;
          }
        for (auto &x : xi)
          x /= sum;
      }
      // ring: four sides, rotated copies of the side x = a
      for (unsigned int side = 0; side < 4; ++side)
        {
          const double c = std::cos(side * M_PI / 2),
                       s = std::sin(side * M_PI / 2);
          const auto rot = [&](const Point<2> &q) {
            return Point<2>(c * q[0] - s * q[1], s * q[0] + c * q[1]);
          };
          const auto point = [&](const unsigned int i, const unsigned int j) {
            const double   t = -1.0 + 2.0 * i / n; // along the side
            const Point<2> inner(a, a * t);
            const double   theta = t * M_PI / 4;
            const Point<2> outer(p.radius * std::cos(theta),
                                 p.radius * std::sin(theta));
            return rot(inner + xi[j] * (outer - inner));
          };
          for (unsigned int j = 0; j < m; ++j)
            for (unsigned int i = 0; i < n; ++i)
              // radial direction first so that the cell is right-handed
              add_quad(point(i, j),
                       point(i, j + 1),
                       point(i + 1, j),
                       point(i + 1, j + 1));
        }
      if (p.artery && p.with_wall)
        for (unsigned int side = 0; side < 4; ++side)
          {
            const double c   = std::cos(side * M_PI / 2),
                         s   = std::sin(side * M_PI / 2);
            const auto point = [&](const unsigned int i, const unsigned int j) {
              const double   theta = (-1.0 + 2.0 * i / n) * M_PI / 4;
              const double   r = p.radius + p.wall_thickness * j / p.wall_cells;
              const Point<2> q(r * std::cos(theta), r * std::sin(theta));
              return Point<2>(c * q[0] - s * q[1], s * q[0] + c * q[1]);
            };
            for (unsigned int j = 0; j < p.wall_cells; ++j)
              for (unsigned int i = 0; i < n; ++i)
                add_quad(point(i, j),
                         point(i, j + 1),
                         point(i + 1, j),
                         point(i + 1, j + 1));
          }
      dealii::SubCellData       subcell;
      std::vector<unsigned int> considered;
      dealii::GridTools::delete_duplicated_vertices(
        vertices, cells, subcell, considered, 1e-10 * p.radius);
      dealii::GridTools::consistently_order_cells(cells);
      tria.create_triangulation(vertices, cells, subcell);
    }
  } // namespace



  template <int dim>
  void
  make_pipe(dealii::Triangulation<dim> &tria, const PipeParameters &params)
  {
    check_input(dim == 3,
                "Geometry",
                "Generator",
                "the generator 'pipe' builds a 3D mesh; set Dimension = 3.");
    check_input(!(params.artery && params.with_wall) ||
                  params.wall_thickness > 0,
                "Geometry/Pipe",
                "Wall thickness",
                "must be positive for the generator 'artery' with a wall.");
    if constexpr (dim == 3)
      {
        dealii::Triangulation<2> section;
        make_cross_section(section, params);
        dealii::Triangulation<3> pipe;
        dealii::GridGenerator::extrude_triangulation(section,
                                                     params.axial_cells + 1,
                                                     params.length,
                                                     pipe);
        const double tol  = 1e-8 * params.length;
        const double ring = 0.999 * params.core_size * params.radius;
        for (const auto &cell : pipe.active_cell_iterators())
          {
            const auto c = cell->center();
            if (std::max(std::abs(c[0]), std::abs(c[1])) > ring)
              cell->set_all_manifold_ids(2);
          }
        const auto radius = [](const dealii::Point<3> &x) {
          return std::sqrt(x[0] * x[0] + x[1] * x[1]);
        };
        // (a wall cell has all its vertices on or outside the lumen's
        // radius; its straight-sided center may lie inside)
        const auto is_wall = [&](const auto &cell) {
          for (const auto v : cell->vertex_indices())
            if (radius(cell->vertex(v)) < params.radius * (1 - 1e-10))
              return false;
          return true;
        };
        for (const auto &cell : pipe.active_cell_iterators())
          if (params.artery && is_wall(cell))
            {
              cell->set_material_id(1);
              cell->set_all_manifold_ids(1);
            }
        for (const auto &cell : pipe.active_cell_iterators())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const auto z    = cell->face(f)->center()[2];
                const bool wall = cell->material_id() == 1;
                if (std::abs(z) < tol)
                  cell->face(f)->set_boundary_id(wall ? 3 : 0);
                else if (std::abs(z - params.length) < tol)
                  cell->face(f)->set_boundary_id(wall ? 3 : 1);
                else
                  {
                    cell->face(f)->set_boundary_id(
                      !params.artery ? 2 : (wall ? 2 : 4));
                    cell->face(f)->set_all_manifold_ids(1);
                  }
              }
        tria.copy_triangulation(pipe);
        tria.set_manifold(1, dealii::CylindricalManifold<3>(2));
        dealii::TransfiniteInterpolationManifold<3> tfi;
        tfi.initialize(tria);
        tria.set_manifold(2, tfi);
      }
  }



  template void
  make_pipe<2>(dealii::Triangulation<2> &, const PipeParameters &);
  template void
  make_pipe<3>(dealii::Triangulation<3> &, const PipeParameters &);



  namespace
  {
    template <int dim>
    void
    make_artery(dealii::Triangulation<dim> &tria, const MeshParameters &params)
    {
      PipeParameters p = params.pipe;
      p.artery         = true;
      make_pipe(tria, p);
    }

    MeshGeneratorEntry
    pipe_entry()
    {
      MeshGeneratorEntry e;
      e.description = "3D O-grid tube, subsection Pipe; boundary ids 0 "
                      "inflow, 1 outflow, 2 wall";
      e.default_boundary_names = "inflow:0, outflow:1, wall:2";
      e.create_2d              = [](auto &tria, const MeshParameters &params) {
        make_pipe(tria, params.pipe);
      };
      e.create_3d = [](auto &tria, const MeshParameters &params) {
        make_pipe(tria, params.pipe);
      };
      return e;
    }

    MeshGeneratorEntry
    artery_entry()
    {
      MeshGeneratorEntry e;
      e.description =
        "the pipe's lumen inside a conforming wall of material id 1 when the "
        "scene has a wall component; ids 0 inflow, 1 outflow, 2 outer, 3 "
        "ring, 4 lumen";
      e.default_boundary_names =
        "inflow:0, outflow:1, outer:2, ring:3, lumen:4";
      // with a wall 'lumen' is interior, without one 'outer' and 'ring' do
      // not exist
      e.optional_surfaces = true;
      e.create_2d         = &make_artery<2>;
      e.create_3d         = &make_artery<3>;
      return e;
    }

    const MeshGeneratorRegistration register_pipe("pipe", pipe_entry());
    const MeshGeneratorRegistration register_artery("artery", artery_entry());
  } // namespace
} // namespace valvefsi
