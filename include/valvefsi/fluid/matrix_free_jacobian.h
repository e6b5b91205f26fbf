#ifndef valvefsi_fluid_matrix_free_jacobian_h
#define valvefsi_fluid_matrix_free_jacobian_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <valvefsi/fluid/vms_linearization.h>

#include <utility>
#include <vector>

namespace valvefsi
{
  /**
   * The Jacobian of the VMS cell terms applied without a matrix: on every
   * cell batch, sum factorization (deal.II's MatrixFree / FEEvaluation,
   * vectorized over cells) gives the variation's value, gradient and
   * hessian at the quadrature points; VmsKernel::linearized_fluxes()
   * contracts it with the stored linearization (VmsLinearization, written by
   * FluidAssembler::assemble()) point by point; the fluxes are integrated
   * against the test functions. The result equals the assembled Jacobian's
   * product (unit/fluid/matrix_free_jacobian) for the cell terms of fluid
   * cells; it has no face terms, no wall cells and no extra cell terms (the
   * caller refuses scenes that have them).
   *
   * Rows of constrained unknowns (the Newton update's constraints) give
   * d_i x_i with d_i the assembled matrix's diagonal entry, as the matrix
   * that AffineConstraints::distribute_local_to_global() builds does.
   */
  template <int dim>
  class MatrixFreeJacobian
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * MatrixFree on @p dof_handler (FESystem(FE_Q(k)^dim, FE_Q(k))) with
     * @p constraints (closed, on the locally relevant unknowns) and
     * Gauss quadrature of @p n_q_1d points per direction (the assembler's).
     */
    void
    reinit(const dealii::Mapping<dim>              &mapping,
           const dealii::DoFHandler<dim>           &dof_handler,
           const dealii::AffineConstraints<double> &constraints,
           const unsigned int                       n_q_1d);

    /**
     * The linearization to apply, kept by reference, and the diagonal of
     * the constrained rows taken from @p matrix (assembled with the same
     * constraints).
     */
    void
    set_linearization(const VmsLinearization<dim>                  &lin,
                      const dealii::TrilinosWrappers::SparseMatrix &matrix);

    /// dst = J src.
    void
    vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src) const;

    /// Bytes of the MatrixFree data, the work vectors and the
    /// linearization.
    std::size_t
    memory_consumption() const;

  private:
    void
    apply_cells(const dealii::MatrixFree<dim, double>       &data,
                Vector                                      &dst,
                const Vector                                &src,
                const std::pair<unsigned int, unsigned int> &range) const;

    dealii::MatrixFree<dim, double> matrix_free;
    const VmsLinearization<dim>    *linearization = nullptr;
    mutable Vector                  src_mf, dst_mf;
    /// owned positions of constrained unknowns and their diagonal entries
    std::vector<unsigned int> constrained;
    std::vector<double>       constrained_diagonal;
    dealii::IndexSet          owned;
  };
} // namespace valvefsi

#endif
