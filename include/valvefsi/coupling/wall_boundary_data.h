#ifndef valvefsi_coupling_wall_boundary_data_h
#define valvefsi_coupling_wall_boundary_data_h

#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>

#include <valvefsi/core/boundary_displacement.h>
#include <valvefsi/core/expression.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace valvefsi
{
  /**
   * Boundary data of the wall resolved to boundary ids: the per-boundary
   * conditions (Wall/Boundary conditions, see BoundaryDisplacementData)
   * and the Fixed region.
   */
  template <int dim>
  struct WallBoundaryData : public BoundaryDisplacementData<dim>
  {
    /// nodes of wall cells where this is positive are held fixed
    std::unique_ptr<Expression<dim>> fixed_region;
  };

  /**
   * The DoFs of the first dim components (displacement or velocity) at the
   * support points of the cells with @p is_wall whose reference position
   * lies in @p data.fixed_region, for zero constraints (none without a
   * region).
   */
  template <int dim>
  std::vector<dealii::types::global_dof_index>
  fixed_region_dofs(
    const dealii::DoFHandler<dim>                               &dofs,
    const dealii::Mapping<dim>                                  &mapping,
    const WallBoundaryData<dim>                                 &data,
    const std::function<bool(const dealii::types::material_id)> &is_wall);

} // namespace valvefsi

#endif
