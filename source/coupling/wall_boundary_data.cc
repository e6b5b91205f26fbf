#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>

#include <valvefsi/coupling/wall_boundary_data.h>

namespace valvefsi
{
  template <int dim>
  std::vector<dealii::types::global_dof_index>
  fixed_region_dofs(
    const dealii::DoFHandler<dim>                               &dofs,
    const dealii::Mapping<dim>                                  &mapping,
    const WallBoundaryData<dim>                                 &data,
    const std::function<bool(const dealii::types::material_id)> &is_wall)
  {
    std::vector<dealii::types::global_dof_index> result;
    if (!data.fixed_region)
      return result;
    const auto                   &fe = dofs.get_fe();
    const dealii::Quadrature<dim> nodes(fe.get_unit_support_points());
    dealii::FEValues<dim>         fv(mapping,
                             fe,
                             nodes,
                             dealii::update_quadrature_points);
    std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial() && is_wall(cell->material_id()))
        {
          fv.reinit(cell);
          cell->get_dof_indices(local);
          for (unsigned int i = 0; i < local.size(); ++i)
            if (fe.system_to_component_index(i).first < dim &&
                data.fixed_region->function().value(fv.quadrature_point(i)) > 0)
              result.push_back(local[i]);
        }
    return result;
  }



  template std::vector<dealii::types::global_dof_index>
  fixed_region_dofs<2>(
    const dealii::DoFHandler<2> &,
    const dealii::Mapping<2> &,
    const WallBoundaryData<2> &,
    const std::function<bool(const dealii::types::material_id)> &);
  template std::vector<dealii::types::global_dof_index>
  fixed_region_dofs<3>(
    const dealii::DoFHandler<3> &,
    const dealii::Mapping<3> &,
    const WallBoundaryData<3> &,
    const std::function<bool(const dealii::types::material_id)> &);

} // namespace valvefsi
