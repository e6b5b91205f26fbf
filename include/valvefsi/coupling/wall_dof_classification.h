#ifndef valvefsi_coupling_wall_dof_classification_h
#define valvefsi_coupling_wall_dof_classification_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>

#include <valvefsi/coupling/conforming_wall.h>

#include <vector>

namespace valvefsi
{
  /**
   * Which unknowns of the fluid's DoF handler (velocity components 0 ..
   * dim-1, pressure component dim) belong to a conforming wall that shares
   * the fluid's mesh and velocity field (Hsu et al. 2015, Eq. (9)):
   *
   * - the <b>pressure unknowns of no fluid cell</b>: the wall has no
   *   pressure, so they get zero lines; those on the fluid-wall interface
   *   belong to fluid cells too and stay free (the fluid's pressure acts on
   *   the wall);
   * - the <b>velocity unknowns of the Fixed region</b> of the wall
   *   (WallBoundaryData::fixed_region): zero lines as well;
   * - the <b>owned unknowns of no wall cell</b>, where the wall's
   *   displacement is zero. The masters of a wall cell's hanging unknowns
   *   (on the face of a coarser fluid neighbour) count as wall unknowns:
   *   they carry the wall's motion too.
   *
   * "Touched by a fluid (wall) cell" is counted over the owners of those
   * cells and summed across ranks, so the classification is the same for
   * every partition. The constructor is collective.
   */
  template <int dim>
  class WallDofClassification
  {
  public:
    /**
     * @p hanging: the hanging-node constraints of @p dof_handler (closed);
     * @p reference_mapping: the undeformed configuration, where the Fixed
     * region is evaluated; @p owned and @p relevant: the locally owned and
     * relevant DoFs.
     */
    WallDofClassification(const dealii::DoFHandler<dim>           &dof_handler,
                          const dealii::AffineConstraints<double> &hanging,
                          const ConformingWall<dim>               &wall,
                          const dealii::Mapping<dim> &reference_mapping,
                          const dealii::IndexSet     &owned,
                          const dealii::IndexSet     &relevant,
                          const MPI_Comm              comm);

    /// Locally relevant DoFs that get zero lines: the pressure unknowns of
    /// no fluid cell, then the velocity unknowns of the Fixed region.
    const std::vector<dealii::types::global_dof_index> &
    zero_dofs() const
    {
      return zero;
    }

    /// The positions within the owned index set of the owned unknowns of
    /// no wall cell.
    const std::vector<unsigned int> &
    non_wall_owned_positions() const
    {
      return non_wall;
    }

    /**
     * For each of @p boundaries, whether some fluid (non-wall) cell has a
     * face on it, on any rank. Boundaries without one belong to the wall
     * alone and follow the wall's boundary conditions. Collective.
     */
    std::vector<bool>
    have_fluid_faces(
      const std::vector<dealii::types::boundary_id> &boundaries) const;

  private:
    const dealii::DoFHandler<dim>               &dof_handler;
    const ConformingWall<dim>                   &wall;
    const MPI_Comm                               comm;
    std::vector<dealii::types::global_dof_index> zero;
    std::vector<unsigned int>                    non_wall;
  };
} // namespace valvefsi

#endif
