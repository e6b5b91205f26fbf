#ifndef valvefsi_wall_conforming_wall_h
#define valvefsi_wall_conforming_wall_h

#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/wall/solid_cell_assembler.h>
#include <valvefsi/wall/solid_solver.h>

namespace valvefsi
{
  /**
   * What the fluid needs from a wall that shares its mesh (conforming FSI,
   * Hsu et al. 2015, Eq. (9)): which cells are wall cells, the element
   * residual of the wall in terms of the one velocity field, and the wall's
   * boundary conditions. Implemented by the wall component.
   */
  template <int dim>
  class ConformingWall
  {
  public:
    virtual ~ConformingWall() = default;

    virtual bool
    is_wall_cell(const dealii::types::material_id id) const = 0;

    virtual const SolidCellAssembler<dim> &
    cell_assembler() const = 0;

    virtual const WallBoundaryData<dim> &
    boundary_data() const = 0;

    /// Time of the body force.
    virtual void
    set_time(const double time) const = 0;
  };

  /**
   * The wall's displacement as the conforming fluid-wall system integrates
   * it from the velocity (implemented by the fluid component): a vector of
   * the fluid's DoF handler whose velocity components hold d_{n+1} on the
   * wall cells (zero elsewhere).
   */
  template <int dim>
  class WallKinematics
  {
  public:
    virtual ~WallKinematics() = default;

    virtual const dealii::DoFHandler<dim> &
    wall_dof_handler() const = 0;

    /// ghosted
    virtual const dealii::TrilinosWrappers::MPI::Vector &
    wall_displacement() const = 0;

    /// the undeformed configuration of the wall (total Lagrangian)
    virtual const dealii::Mapping<dim> &
    wall_reference_mapping() const = 0;
  };
} // namespace valvefsi

#endif
