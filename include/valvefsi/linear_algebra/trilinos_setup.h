#ifndef valvefsi_linear_algebra_trilinos_setup_h
#define valvefsi_linear_algebra_trilinos_setup_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Epetra_RowMatrix.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * The sparsity pattern of a matrix distributed over the ranks of @p comm
   * (step-40): every rank adds the couplings of its locally owned cells
   * (with @p constraints eliminated as AffineConstraints::
   * distribute_local_to_global() will eliminate them, or kept if
   * @p keep_constrained_dofs), then the rows that belong to other ranks are
   * sent to their owners. The result holds the complete rows of the
   * locally owned DoFs and can be given to
   * TrilinosWrappers::SparseMatrix::reinit().
   *
   * @p owned and @p relevant are the locally owned and the locally relevant
   * DoFs of @p dof_handler (after any renumbering). With @p groups, a cell
   * couples only the local DoFs within each group (lists of local DoF
   * indices, e.g. the sub-cells of Q1 iso Q2); without, all of its DoFs.
   */
  template <int dim>
  dealii::DynamicSparsityPattern
  make_distributed_sparsity_pattern(
    const dealii::DoFHandler<dim>                &dof_handler,
    const dealii::AffineConstraints<double>      &constraints,
    const bool                                    keep_constrained_dofs,
    const dealii::IndexSet                       &owned,
    const dealii::IndexSet                       &relevant,
    const MPI_Comm                                comm,
    const std::vector<std::vector<unsigned int>> *groups = nullptr);

  /**
   * Build the ML preconditioner @p amg of @p matrix with the settings
   * @p data, the levels below the finest smoothed by @p coarse_smoother (an
   * ML smoother type; empty: data.smoother_type on every level). The
   * Galerkin products of smoothed aggregation make those levels nearly
   * dense (Q2 3D: 1,300 entries per row on level 1 against 210 on the
   * finest), where an ILU factorization costs as much as the rest of the
   * setup and a Gauss-Seidel sweep does not.
   */
  void
  initialize_amg(
    dealii::TrilinosWrappers::PreconditionAMG                       &amg,
    const Epetra_RowMatrix                                          &matrix,
    const dealii::TrilinosWrappers::PreconditionAMG::AdditionalData &data,
    const std::string &coarse_smoother);

  /**
   * Reinitialize @p matrix with the rows and columns @p owned and the
   * pattern of make_distributed_sparsity_pattern() (all entries zero).
   */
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
    const std::vector<std::vector<unsigned int>> *groups = nullptr);

  /**
   * Reinitialize each of @p vectors as a non-ghosted vector of the
   * locally owned entries @p owned (zero): the layout of right-hand sides,
   * updates and every vector a solver writes into.
   */
  void
  reinit_owned_vectors(
    std::initializer_list<dealii::TrilinosWrappers::MPI::Vector *> vectors,
    const dealii::IndexSet                                        &owned,
    const MPI_Comm                                                 comm);

  /**
   * Reinitialize each of @p vectors as a ghosted (read-only) vector that
   * holds the entries @p relevant on this rank, @p owned of them owned:
   * the layout that assembly and output read from (assign an owned vector
   * to it to import the ghost values).
   */
  void
  reinit_ghosted_vectors(
    std::initializer_list<dealii::TrilinosWrappers::MPI::Vector *> vectors,
    const dealii::IndexSet                                        &owned,
    const dealii::IndexSet                                        &relevant,
    const MPI_Comm                                                 comm);
} // namespace valvefsi

#endif
