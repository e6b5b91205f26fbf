#ifndef valvefsi_geometry_turek_hron_generator_h
#define valvefsi_geometry_turek_hron_generator_h

#include <deal.II/grid/tria.h>

namespace valvefsi
{
  /**
   * Generator 'turek-hron' (2D): the Turek & Hron (2006) FSI benchmark
   * geometry. Channel [0, 2.5] x [0, 0.41], cylinder of radius 0.05 centred
   * at (0.2, 0.2), elastic flag [0.2 + sqrt(0.05^2 - 0.01^2), 0.6] x
   * [0.19, 0.21] attached to the cylinder (its left end is the cylinder's
   * arc). The coarse mesh has 67 cells: one ring of 9 cells around the
   * cylinder (the one between the flag's edges is the flag's root), a
   * column left of it, and columns of 5 cells behind it whose middle cells
   * are the flag up to x = 0.6 and then widen toward the outflow.
   *
   * With @p with_wall the flag's cells have material id 1 (the wall
   * component's default); without, they are left out and the flag is the
   * boundary 'flag' (the rigid-flag CFD benchmarks).
   *
   * Boundary ids: 0 inflow (x = 0), 1 outflow (x = 2.5), 2 walls (y = 0,
   * 0.41), 3 cylinder (the arc, including the flag's root), 4 flag. The arc
   * carries a polar manifold (id 1), the ring cells a transfinite
   * interpolation (id 2).
   */
  template <int dim>
  void
  make_turek_hron(dealii::Triangulation<dim> &tria, const bool with_wall);
} // namespace valvefsi

#endif
