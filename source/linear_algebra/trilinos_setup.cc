#include <deal.II/dofs/dof_tools.h>
#include <deal.II/lac/sparsity_tools.h>

#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

namespace valvefsi
{
  template <int dim>
  dealii::DynamicSparsityPattern
  make_distributed_sparsity_pattern(
    const dealii::DoFHandler<dim>                &dof_handler,
    const dealii::AffineConstraints<double>      &constraints,
    const bool                                    keep_constrained_dofs,
    const dealii::IndexSet                       &owned,
    const dealii::IndexSet                       &relevant,
    const MPI_Comm                                comm,
    const std::vector<std::vector<unsigned int>> *groups)
  {
    Assert(owned.n_elements() == dof_handler.locally_owned_dofs().n_elements(),
           dealii::ExcMessage("The owned index set must be the locally owned "
                              "DoFs of the DoF handler."));
    // Rows of the locally relevant DoFs: the locally owned cells couple
    // owned DoFs with ghost DoFs, whose rows the owners need.
    dealii::DynamicSparsityPattern dsp(relevant);
    if (groups == nullptr)
      dealii::DoFTools::make_sparsity_pattern(dof_handler,
                                              dsp,
                                              constraints,
                                              keep_constrained_dofs);
    else
      {
        std::vector<dealii::types::global_dof_index> cell_dofs(
          dof_handler.get_fe().n_dofs_per_cell());
        std::vector<dealii::types::global_dof_index> group_dofs;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(cell_dofs);
              for (const auto &group : *groups)
                {
                  group_dofs.resize(group.size());
                  for (unsigned int i = 0; i < group.size(); ++i)
                    group_dofs[i] = cell_dofs[group[i]];
                  constraints.add_entries_local_to_global(
                    group_dofs, dsp, keep_constrained_dofs);
                }
            }
      }
    dealii::SparsityTools::distribute_sparsity_pattern(dsp,
                                                       owned,
                                                       comm,
                                                       relevant);
    return dsp;
  }



  template <int dim>
  void
  reinit_distributed_matrix(
    dealii::TrilinosWrappers::SparseMatrix       &matrix,
    const dealii::DoFHandler<dim>                &dof_handler,
    const dealii::AffineConstraints<double>      &constraints,
    const bool                                    keep_constrained_dofs,
    const dealii::IndexSet                       &owned,
    const dealii::IndexSet                       &relevant,
    const MPI_Comm                                comm,
    const std::vector<std::vector<unsigned int>> *groups)
  {
    const dealii::DynamicSparsityPattern dsp =
      make_distributed_sparsity_pattern(dof_handler,
                                        constraints,
                                        keep_constrained_dofs,
                                        owned,
                                        relevant,
                                        comm,
                                        groups);
    matrix.reinit(owned, owned, dsp, comm);
  }



  void
  reinit_owned_vectors(
    std::initializer_list<dealii::TrilinosWrappers::MPI::Vector *> vectors,
    const dealii::IndexSet                                        &owned,
    const MPI_Comm                                                 comm)
  {
    for (auto *v : vectors)
      v->reinit(owned, comm);
  }



  void
  reinit_ghosted_vectors(
    std::initializer_list<dealii::TrilinosWrappers::MPI::Vector *> vectors,
    const dealii::IndexSet                                        &owned,
    const dealii::IndexSet                                        &relevant,
    const MPI_Comm                                                 comm)
  {
    for (auto *v : vectors)
      v->reinit(owned, relevant, comm);
  }



#define VALVEFSI_INSTANTIATE(dim)                                            \
  template dealii::DynamicSparsityPattern make_distributed_sparsity_pattern< \
    dim>(const dealii::DoFHandler<dim> &,                                    \
         const dealii::AffineConstraints<double> &,                          \
         const bool,                                                         \
         const dealii::IndexSet &,                                           \
         const dealii::IndexSet &,                                           \
         const MPI_Comm,                                                     \
         const std::vector<std::vector<unsigned int>> *);                    \
  template void reinit_distributed_matrix<dim>(                              \
    dealii::TrilinosWrappers::SparseMatrix &,                                \
    const dealii::DoFHandler<dim> &,                                         \
    const dealii::AffineConstraints<double> &,                               \
    const bool,                                                              \
    const dealii::IndexSet &,                                                \
    const dealii::IndexSet &,                                                \
    const MPI_Comm,                                                          \
    const std::vector<std::vector<unsigned int>> *);

  VALVEFSI_INSTANTIATE(2)
  VALVEFSI_INSTANTIATE(3)
#undef VALVEFSI_INSTANTIATE
  void
  initialize_amg(
    dealii::TrilinosWrappers::PreconditionAMG                       &amg,
    const Epetra_RowMatrix                                          &matrix,
    const dealii::TrilinosWrappers::PreconditionAMG::AdditionalData &data,
    const std::string &coarse_smoother)
  {
    Teuchos::ParameterList              list;
    std::unique_ptr<Epetra_MultiVector> modes; // alive until the setup is done
    data.set_parameters(list, modes, matrix);
    if (!coarse_smoother.empty())
      for (int level = 1; level < list.get("max levels", 10); ++level)
        list.set("smoother: type (level " + std::to_string(level) + ")",
                 coarse_smoother);
    amg.initialize(matrix, list);
  }
} // namespace valvefsi
