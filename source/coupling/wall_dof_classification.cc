#include <deal.II/fe/fe.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/coupling/wall_boundary_data.h>
#include <valvefsi/coupling/wall_dof_classification.h>

namespace valvefsi
{
  template <int dim>
  WallDofClassification<dim>::WallDofClassification(
    const dealii::DoFHandler<dim>           &dof_handler,
    const dealii::AffineConstraints<double> &hanging,
    const ConformingWall<dim>               &wall,
    const dealii::Mapping<dim>              &reference_mapping,
    const dealii::IndexSet                  &owned,
    const dealii::IndexSet                  &relevant,
    const MPI_Comm                           comm)
    : dof_handler(dof_handler)
    , wall(wall)
    , comm(comm)
  {
    const auto &fe = dof_handler.get_fe();
    Assert(fe.n_components() == dim + 1,
           dealii::ExcMessage("The fluid's element has dim velocity "
                              "components and one pressure component."));

    // Unknowns touched by some fluid cell / some wall cell, summed over
    // the owners of those cells (consistent on every rank).
    dealii::TrilinosWrappers::MPI::Vector touched_fluid;
    touched_fluid.reinit(owned, relevant, comm, true);
    dealii::TrilinosWrappers::MPI::Vector touched_wall;
    touched_wall.reinit(owned, relevant, comm, true);
    std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(local);
          const bool is_wall = wall.is_wall_cell(cell->material_id());
          auto      &v       = is_wall ? touched_wall : touched_fluid;
          for (const auto i : local)
            {
              v[i] += 1.0;
              // the masters of a wall cell's hanging unknowns carry the
              // wall's motion too (a coarser fluid neighbour's face)
              if (is_wall && hanging.is_constrained(i))
                for (const auto &e : *hanging.get_constraint_entries(i))
                  v[e.first] += 1.0;
            }
        }
    touched_fluid.compress(dealii::VectorOperation::add);
    touched_wall.compress(dealii::VectorOperation::add);
    // (the ghost values of the counts: a relevant unknown may be owned by
    // another rank)
    dealii::TrilinosWrappers::MPI::Vector fluid_marks(owned, relevant, comm);
    fluid_marks = touched_fluid;

    // The pressure unknowns among the relevant ones of no fluid cell.
    std::vector<bool> is_pressure(relevant.n_elements(), false);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(local);
          for (unsigned int i = 0; i < local.size(); ++i)
            if (fe.system_to_component_index(i).first == dim)
              is_pressure[relevant.index_within_set(local[i])] = true;
        }
    for (const auto i : relevant)
      if (fluid_marks[i] == 0.0 && is_pressure[relevant.index_within_set(i)])
        zero.push_back(i);

    // The velocity unknowns of the Fixed region (fixed in time).
    for (const auto i :
         fixed_region_dofs<dim>(dof_handler,
                                reference_mapping,
                                wall.boundary_data(),
                                [&wall](const dealii::types::material_id id) {
                                  return wall.is_wall_cell(id);
                                }))
      zero.push_back(i);

    // Owned unknowns of no wall cell: zero wall displacement.
    for (const auto i : owned)
      if (touched_wall[i] == 0.0)
        non_wall.push_back(owned.index_within_set(i));
  }



  template <int dim>
  std::vector<bool>
  WallDofClassification<dim>::have_fluid_faces(
    const std::vector<dealii::types::boundary_id> &boundaries) const
  {
    std::vector<double> has_fluid_face(boundaries.size(), 0.0);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary() &&
          !wall.is_wall_cell(cell->material_id()))
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            for (unsigned int k = 0; k < boundaries.size(); ++k)
              if (boundaries[k] == cell->face(f)->boundary_id())
                has_fluid_face[k] = 1.0;
    dealii::Utilities::MPI::max(has_fluid_face, comm, has_fluid_face);
    std::vector<bool> result(boundaries.size());
    for (unsigned int k = 0; k < boundaries.size(); ++k)
      result[k] = has_fluid_face[k] > 0.0;
    return result;
  }



  template class WallDofClassification<2>;
  template class WallDofClassification<3>;
} // namespace valvefsi
