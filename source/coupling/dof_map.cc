#include <deal.II/fe/fe.h>

#include <valvefsi/coupling/dof_map.h>

namespace valvefsi
{
  template <int dim>
  DoFMap<dim>::DoFMap(const dealii::DoFHandler<dim>   &a,
                      const dealii::DoFHandler<dim>   &b,
                      const std::vector<unsigned int> &component_map,
                      const dealii::IndexSet          &a_dofs,
                      const CellFilter                &cell_filter,
                      const bool with_coarser_neighbor_faces)
  {
    const auto &fe_a = a.get_fe();
    const auto &fe_b = b.get_fe();
    Assert(&a.get_triangulation() == &b.get_triangulation(),
           dealii::ExcMessage("The two DoF handlers of a DoFMap must be on "
                              "the same triangulation."));
    AssertDimension(component_map.size(), fe_a.n_components());
    for (unsigned int c = 0; c < component_map.size(); ++c)
      if (component_map[c] != dealii::numbers::invalid_unsigned_int)
        {
          Assert(component_map[c] < fe_b.n_components(),
                 dealii::ExcIndexRange(component_map[c],
                                       0,
                                       fe_b.n_components()));
          Assert(fe_a.base_element(fe_a.component_to_base_index(c).first)
                     .n_dofs_per_cell() ==
                   fe_b
                     .base_element(
                       fe_b.component_to_base_index(component_map[c]).first)
                     .n_dofs_per_cell(),
                 dealii::ExcMessage("Paired components of a DoFMap must "
                                    "have the same scalar element."));
        }

    std::vector<bool> done(a_dofs.n_elements(), false);
    std::vector<dealii::types::global_dof_index> local_a(
      fe_a.n_dofs_per_cell()),
      local_b(fe_b.n_dofs_per_cell());
    // local DoF i of the cells in local_a / local_b, once
    const auto pair = [&](const unsigned int i) {
      const auto ci = fe_a.system_to_component_index(i);
      if (component_map[ci.first] == dealii::numbers::invalid_unsigned_int ||
          !a_dofs.is_element(local_a[i]))
        return;
      const auto position = a_dofs.index_within_set(local_a[i]);
      if (done[position])
        return;
      done[position] = true;
      dof_pairs.emplace_back(local_a[i],
                             local_b[fe_b.component_to_system_index(
                               component_map[ci.first], ci.second)]);
    };

    auto cell_b = b.begin_active();
    for (auto cell_a = a.begin_active(); cell_a != a.end(); ++cell_a, ++cell_b)
      if (cell_filter(cell_a))
        {
          Assert(!cell_a->is_artificial(), dealii::ExcInternalError());
          cell_a->get_dof_indices(local_a);
          cell_b->get_dof_indices(local_b);
          for (unsigned int i = 0; i < local_a.size(); ++i)
            pair(i);
          if (!with_coarser_neighbor_faces)
            continue;
          for (const auto f : cell_a->face_indices())
            if (!cell_a->at_boundary(f) && cell_a->neighbor_is_coarser(f) &&
                !cell_a->neighbor(f)->is_artificial())
              {
                const unsigned int nf =
                  cell_a->neighbor_of_coarser_neighbor(f).first;
                cell_a->neighbor(f)->get_dof_indices(local_a);
                cell_b->neighbor(f)->get_dof_indices(local_b);
                for (unsigned int i = 0; i < local_a.size(); ++i)
                  if (fe_a.has_support_on_face(i, nf))
                    pair(i);
              }
        }
  }



  template class DoFMap<2>;
  template class DoFMap<3>;
} // namespace valvefsi
