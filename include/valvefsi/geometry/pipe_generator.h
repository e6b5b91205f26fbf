#ifndef valvefsi_geometry_pipe_generator_h
#define valvefsi_geometry_pipe_generator_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>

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
   *
   * Generator 'artery': the same lumen inside a wall of Wall thickness with
   * Wall cells layers (material id 1; the lumen has 0), conforming with the
   * lumen. Boundary ids: 0 inflow and 1 outflow (lumen ends), 2 outer (the
   * wall's outer surface), 3 ring (the wall's ends), 4 lumen (the lumen's
   * surface, a boundary only when the wall is left out). The wall is built
   * only when the scene has a wall component (with_wall): without it the
   * same scene runs the fluid alone in the rigid lumen.
   */
  struct PipeParameters
  {
    double       radius         = 1;
    double       length         = 5;
    unsigned int core_cells     = 2;
    unsigned int radial_cells   = 3;
    unsigned int axial_cells    = 10;
    double       wall_grading   = 0.5;
    double       core_size      = 0.4;
    double       wall_thickness = 0.15; ///< artery
    unsigned int wall_cells     = 2;    ///< artery: layers through the wall
    bool         artery         = false;
    bool         with_wall      = false; ///< artery with a wall component

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /// Build the pipe (or artery) of @p params into @p tria (3D only).
  template <int dim>
  void
  make_pipe(dealii::Triangulation<dim> &tria, const PipeParameters &params);
} // namespace valvefsi

#endif
