#ifndef valvefsi_fluid_matrix_free_vms_h
#define valvefsi_fluid_matrix_free_vms_h

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <valvefsi/fluid/vms_linearization.h>

#include <Epetra_BlockMap.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace valvefsi
{
  /**
   * The VMS cell terms of the fluid without a matrix: their residual and
   * their exact Jacobian, both by sum factorization (deal.II's MatrixFree /
   * FEEvaluation) and the point kernel VmsKernel, which the cell-based
   * FluidAssembler uses as well.
   *
   * - add_cell_residual(): the fields' values, gradients and hessians at the
   *   quadrature points, VmsKernel::point_fluxes() point by point (which
   *   also gives the linearization, stored in a VmsLinearization), and the
   *   fluxes integrated against the test functions. It equals the
   *   FEValues-based assembly of the same terms (unit/fluid/
   *   matrix_free_jacobian) at a fraction of its cost.
   * - vmult(): the variation's value, gradient and hessian at the points,
   *   VmsKernel::linearized_fluxes() with the stored linearization, the
   *   fluxes integrated. It equals the assembled Jacobian's product.
   *
   * Neither has face terms, wall cells or extra cell terms (the callers
   * refuse scenes that have them in the operator, and the assembler adds
   * the face terms of the residual itself).
   *
   * Rows of constrained unknowns (the Newton update's constraints) give
   * d_i x_i in vmult() with d_i the preconditioner matrix's diagonal entry,
   * as the matrix that AffineConstraints::distribute_local_to_global()
   * builds does; the residual has zeros there.
   */
  template <int dim>
  class MatrixFreeVms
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

    /// Whether reinit() has run.
    bool
    initialized() const
    {
      return is_initialized;
    }

    /**
     * The mesh has moved (same cells and unknowns, new geometry through
     * @p mapping): recompute the geometry data. The stored linearization
     * belongs to the old geometry and is dropped; the next
     * add_cell_residual() stores a new one.
     */
    void
    update_mapping(const dealii::Mapping<dim> &mapping);

    /// The fields of add_cell_residual() (ghosted vectors, the
    /// assembler's FluidAssembler::Fields without the wall).
    struct Fields
    {
      const dealii::TrilinosWrappers::MPI::Vector *state         = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *rate          = nullptr;
      const dealii::TrilinosWrappers::MPI::Vector *mesh_velocity = nullptr;
    };

    /**
     * @p residual += the VMS cell terms with @p coefficients (owned
     * entries; constrained rows untouched), with the body force per unit
     * mass @p force and the tau_M scaling @p scaling at the quadrature
     * points (nullptr: none and 1), both at their current time. Stores the
     * linearization that vmult() applies from then on.
     */
    void
    add_cell_residual(const VmsCoefficients                 &coefficients,
                      const Fields                          &fields,
                      const dealii::Function<dim>           *force,
                      const dealii::Function<dim>           *scaling,
                      dealii::TrilinosWrappers::MPI::Vector &residual);

    /// The diagonal of the constrained rows, taken from @p matrix
    /// (assembled with the same constraints).
    void
    set_constrained_diagonal(
      const dealii::TrilinosWrappers::SparseMatrix &matrix);

    /// Whether add_cell_residual() has stored a linearization.
    bool
    has_linearization() const
    {
      return linearization.n_q > 0;
    }

    /// The stored linearization (for tests).
    const VmsLinearization<dim> &
    stored_linearization() const
    {
      return linearization;
    }

    /// dst = J src.
    void
    vmult(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src) const;

    /**
     * dst = J' src, J' the Jacobian without the variation's second
     * derivatives (the viscous term mu div(grad du + grad du^T) of the
     * strong momentum residual in the stabilization): about a fifth
     * cheaper than vmult(), for smoothers.
     */
    void
    vmult_first_derivatives(
      dealii::TrilinosWrappers::MPI::Vector       &dst,
      const dealii::TrilinosWrappers::MPI::Vector &src) const;

    /**
     * @p diagonal (owned entries) = the diagonal of the operator that
     * vmult() applies, cell by cell (one product with each local unit
     * vector, about as costly as dofs-per-cell products of vmult());
     * constrained rows: the entries vmult() multiplies them with.
     */
    void
    compute_diagonal(dealii::TrilinosWrappers::MPI::Vector &diagonal) const;

    /// Bytes of the MatrixFree data, the work vectors and the
    /// linearization.
    std::size_t
    memory_consumption() const;

  private:
    /// The inputs of one residual evaluation for residual_cells().
    struct ResidualInput
    {
      const VmsCoefficients       *coefficients = nullptr;
      const dealii::Function<dim> *force        = nullptr;
      const dealii::Function<dim> *scaling      = nullptr;
      bool                         rate         = false;
      bool                         mesh         = false;
    };

    void
    residual_cells(const dealii::MatrixFree<dim, double>       &data,
                   Vector                                      &dst,
                   const Vector                                &src,
                   const std::pair<unsigned int, unsigned int> &range);

    /// vmult() (@p second_derivatives) or vmult_first_derivatives().
    void
    apply(dealii::TrilinosWrappers::MPI::Vector       &dst,
          const dealii::TrilinosWrappers::MPI::Vector &src,
          const bool second_derivatives) const;

    template <bool second_derivatives>
    void
    apply_cells(const dealii::MatrixFree<dim, double>       &data,
                Vector                                      &dst,
                const Vector                                &src,
                const std::pair<unsigned int, unsigned int> &range) const;

    void
    diagonal_cells(const dealii::MatrixFree<dim, double>       &data,
                   Vector                                      &dst,
                   const Vector                                &src,
                   const std::pair<unsigned int, unsigned int> &range) const;

    /// The linearization's index of the first point of each cell of
    /// @p batch (active_cell_index * n_q).
    std::array<std::size_t, dealii::VectorizedArray<double>::size()>
    first_points(const unsigned int batch) const;

    /// The owned entries of @p v (ghosted or not) into @p mf, with ghosts.
    void
    copy_owned(const dealii::TrilinosWrappers::MPI::Vector &v,
               Vector                                      &mf) const;

    bool                            is_initialized = false;
    dealii::MatrixFree<dim, double> matrix_free;
    VmsLinearization<dim>           linearization;
    ResidualInput                   input;
    mutable Vector                  src_mf, dst_mf;
    Vector                          state_mf, rate_mf, mesh_mf;
    /// owned positions of constrained unknowns and their diagonal entries
    std::vector<unsigned int> constrained;
    std::vector<double>       constrained_diagonal;
    dealii::IndexSet          owned;
    /// local positions of the owned entries in the ghosted vectors' layout
    mutable std::vector<int>                 ghosted_positions;
    mutable std::unique_ptr<Epetra_BlockMap> ghosted_map;
  };
} // namespace valvefsi

#endif
