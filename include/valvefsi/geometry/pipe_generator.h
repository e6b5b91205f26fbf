#ifndef valvefsi_geometry_pipe_generator_h
#define valvefsi_geometry_pipe_generator_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

namespace valvefsi
{
  /**
   * Subsection "Geometry/Pipe": a straight circular tube along the z axis,
   * z in [0, Length], with an O-grid cross-section: a square core of
   * half-width Core size * Radius with Core cells x Core cells cells and a
   * ring of 4 Core cells x Radial cells cells between the core and the
   * wall, whose radial thickness shrinks geometrically toward the wall
   * (Wall grading = outermost / innermost ring cell thickness).
   *
   * Boundary ids: 0 inflow (z = 0), 1 outflow (z = Length), 2 wall. The
   * wall carries a cylindrical manifold and the ring cells a transfinite
   * interpolation manifold, so refinement and high-order mappings follow
   * the circle.
   */
  struct PipeParameters
  {
    double       radius       = 1;
    double       length       = 5;
    unsigned int core_cells   = 2;
    unsigned int radial_cells = 3;
    unsigned int axial_cells  = 10;
    double       wall_grading = 0.5;
    double       core_size    = 0.4;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /// Build the pipe of @p params into @p tria (3D only).
  template <int dim>
  void
  make_pipe(dealii::parallel::distributed::Triangulation<dim> &tria,
            const PipeParameters                              &params);
} // namespace valvefsi

#endif
