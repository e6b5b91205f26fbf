#ifndef valvefsi_fluid_fluid_assembler_h
#define valvefsi_fluid_fluid_assembler_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_q_iso_q1.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/core/expression.h>
#include <valvefsi/coupling/conforming_wall.h>
#include <valvefsi/coupling/fluid_cell_terms.h>
#include <valvefsi/fluid/boundary_condition.h>
#include <valvefsi/fluid/fluid_parameters.h>
#include <valvefsi/fluid/vms_linearization.h>

#include <map>
#include <memory>
#include <set>
#include <vector>

namespace valvefsi
{
  template <int dim>
  class MatrixFreeVms;

  /**
   * Residual and Jacobian of the ALE-VMS incompressible Navier-Stokes
   * equations (Hsu et al. 2015, Eqs. (11)-(18)) on the equal-order
   * Q_k-Q_k element. With a = u - uhat (uhat the mesh velocity),
   * r_M = rho (du/dt + grad u a - f) - div sigma, r_C = div u,
   * u' = -tau_M r_M / rho and p' = -rho tau_C r_C, the residual for the
   * test functions (w, q) is
   *
   *   (w, rho (du/dt + grad u a - f)) + (eps(w), 2 mu eps(u)) - (div w, p)
   *   + (q, div u)
   *   - (rho a.grad w + grad q, u')               SUPG / PSPG
   *   - (div w, p')                                LSIC
   *   + (w, rho grad u u')                         cross term
   *   - (grad w, rho u' x u')                      Reynolds stress
   *   + (rho taubar u'.grad w, u'.grad u)          taubar term
   *   + boundary terms of the boundary conditions.
   *
   * The unknowns are u_{n+1} and the pressure; the residual is evaluated
   * with the velocity at t_{n+alpha_f}, the rate at t_{n+alpha_m} and the
   * pressure unknown. The Jacobian is the exact derivative of this residual
   * with respect to u_{n+1} and the pressure, including the dependence of
   * tau_M and tau_C on the advective velocity and of taubar on u' (so
   * Newton converges quadratically; tests/fluid/tangent checks it against
   * finite differences).
   *
   * Element loops evaluate a scalar FE_Q(k) and assemble the system blocks
   * component by component, which is (dim+1)^2 times cheaper than looping
   * over the shape functions of the vector element.
   *
   * One cell is assembled in steps with one job each:
   *  1. gather_cell(): the cell's coefficients (state, rate, mesh velocity,
   *     wall displacement) from the ghosted vectors;
   *  2. on fluid cells, for every quadrature point gather_point() (shape
   *     values, gradients, hessians and the fields at the point) and the
   *     point kernel VmsKernel (fluid/vms_kernel.h), which knows nothing of
   *     FEValues;
   *  3. on wall cells (conforming FSI) assemble_wall_cell(): the wall's
   *     ConformingRegionKernel instead;
   *  4. add_cell_terms(): the extra FluidCellTerms (add_cell_terms()),
   *     e.g. the immersed shell's point forcing;
   *  5. assemble_faces(): the face integrals of the boundary conditions;
   * and distribute_local_to_global with the constraints.
   */
  template <int dim>
  class FluidAssembler
  {
  public:
    /// Ghosted vectors the residual depends on.
    struct Fields
    {
      /// velocity at t_{n+alpha_f} (steady: u) and pressure unknown
      const dealii::TrilinosWrappers::MPI::Vector *state = nullptr;
      /// du/dt at t_{n+alpha_m}; nullptr for a steady problem
      const dealii::TrilinosWrappers::MPI::Vector *rate = nullptr;
      /// mesh velocity in the velocity components; nullptr for a fixed mesh
      const dealii::TrilinosWrappers::MPI::Vector *mesh_velocity = nullptr;
      /// conforming wall: its displacement at t_{n+alpha_f} in the
      /// velocity components (nullptr: no wall)
      const dealii::TrilinosWrappers::MPI::Vector *wall_displacement = nullptr;
    };

    struct Options
    {
      bool   matrix = true;
      double cf     = 1.0; ///< d u_{n+alpha_f} / d u_{n+1}
      double cm     = 0.0; ///< d udot_{n+alpha_m} / d u_{n+1}
      double dt     = 0.0; ///< 0: steady (no C_t / dt^2 in tau_M)
      double time   = 0.0; ///< time of the body force
      /// boundaries whose face terms are left out (force functionals)
      const std::set<dealii::types::boundary_id> *skip_faces = nullptr;
      /// only cells with cell_filter[active_cell_index] (nullptr: all)
      const std::vector<bool> *cell_filter = nullptr;
      /// the configuration to assemble on (nullptr: the constructor's)
      const dealii::Mapping<dim> *mapping = nullptr;
      /// derivatives of the wall's displacement, velocity and acceleration
      /// with respect to the unknown u_{n+1}
      typename ConformingRegionKernel<dim>::Factors wall_factors;
      /// if set (no matrix, no wall, no extra cell terms): the fluid cells'
      /// VMS terms are evaluated by it, which also stores their
      /// linearization for its Jacobian product, and the element loop
      /// visits only the boundary cells for the face terms
      MatrixFreeVms<dim> *matrix_free = nullptr;
    };

    /// Flow rate Q = int (u - uhat).n ds through the boundaries of one
    /// flow-rate coupled condition, and v_i = int N_i n ds (the derivative
    /// of Q with respect to the velocity at the residual's time level).
    struct FlowRate
    {
      double                                flow_rate = 0;
      dealii::TrilinosWrappers::MPI::Vector derivative;
    };

    /**
     * Compute FlowRate for every condition with needs_flow_rate(); the
     * derivative vectors (owned, @p constraints applied) only if
     * @p with_derivative.
     */
    void
    flow_rates(
      const Fields                                            &fields,
      const Options                                           &options,
      const dealii::AffineConstraints<double>                 &constraints,
      const bool                                               with_derivative,
      std::map<const FluidBoundaryCondition<dim> *, FlowRate> &result) const;

    /// What the assembler integrates on the DoF handler's unknowns.
    enum class Discretization
    {
      /// the equal-order Q_k-Q_k element of the DoF handler
      native,
      /// Q1 iso Q_k (k = 2): the Q1-Q1 equations on the 2^dim sub-cells
      /// whose vertices are the nodes of the Q2 cell, with the Q2 cell's
      /// stabilization (tau_M, tau_C, taubar from its metric G and C_I):
      /// the same unknowns, a matrix of 3^dim instead of up to 5^dim nodal
      /// couplings per row (the preconditioner of Fluid/Preconditioner
      /// matrix); two Gauss points per sub-cell and direction
      q1_on_subcells
    };

    FluidAssembler(
      const FluidParameters                               &params,
      const dealii::Mapping<dim>                          &mapping,
      const dealii::DoFHandler<dim>                       &dof_handler,
      const std::map<dealii::types::boundary_id,
                     const FluidBoundaryCondition<dim> *> &boundary_conditions,
      const ExpressionConstants                           &constants,
      const Discretization discretization = Discretization::native);

    /**
     * The groups of a cell's local DoFs that the matrix couples: one group
     * of all DoFs for the native element, one per sub-cell for
     * q1_on_subcells (for make_distributed_sparsity_pattern()).
     */
    std::vector<std::vector<unsigned int>>
    coupled_dof_groups() const;

    /**
     * Assemble into @p residual (and @p matrix unless nullptr) with
     * @p constraints applied (distribute_local_to_global). The vectors are
     * zeroed first.
     */
    void
    assemble(const Fields                            &fields,
             const Options                           &options,
             const dealii::AffineConstraints<double> &constraints,
             dealii::TrilinosWrappers::SparseMatrix  *matrix,
             dealii::TrilinosWrappers::MPI::Vector   &residual) const;

    const dealii::Quadrature<dim> &
    quadrature() const;

    /**
     * Conforming FSI: the cells of @p wall are assembled as the wall's
     * total-Lagrangian elastodynamics in terms of the same velocity field,
     * on the undeformed configuration @p reference (their pressure rows
     * stay empty: the caller constrains the pressure unknowns that no fluid
     * cell touches); fluid cells as before.
     */
    void
    set_wall(const ConformingWall<dim>  *wall,
             const dealii::Mapping<dim> *reference);

    /**
     * Add @p term to the extra cell terms (none by default): on every fluid
     * cell with term->acts_on(cell), assemble() calls term->add_cell() after
     * the VMS terms. The term must outlive the assembler or be removed with
     * clear_cell_terms().
     */
    void
    add_cell_terms(const FluidCellTerms<dim> *term);

    void
    clear_cell_terms();

    /**
     * The sum of the extra cell terms' residual contributions in each
     * velocity component over the locally owned cells (no constraints, no
     * other terms): on this rank's cells, the total force the fluid's
     * residual receives from the terms (sum it over the ranks).
     */
    dealii::Tensor<1, dim>
    cell_terms_force(const Fields &fields, const Options &options) const;

  private:
    /// Everything assemble() reuses from cell to cell (defined in the .cc).
    struct ScratchData;

    using CellIterator = typename dealii::DoFHandler<dim>::active_cell_iterator;

    /// 1. The cell's DoF indices and coefficients U, D, M (and W on wall
    /// cells) from the ghosted vectors.
    void
    gather_cell(const CellIterator &cell,
                const bool          wall_cell,
                ScratchData        &scratch) const;

    /// 2a. Shape functions and fields at quadrature point @p q of the
    /// reinit'ed fe_values.
    void
    gather_point(const unsigned int q, ScratchData &scratch) const;

    /// 2b. The VMS residual (and tangent) of a fluid cell, point by point.
    void
    assemble_vms_cell(const bool with_matrix, ScratchData &scratch) const;

    /// 3. A wall cell: the wall's region kernel on the reference
    /// configuration.
    void
    assemble_wall_cell(const CellIterator &cell,
                       const Options      &options,
                       const bool          with_matrix,
                       ScratchData        &scratch) const;

    /// 4. The extra cell terms that act on @p cell.
    void
    add_extra_cell_terms(const CellIterator &cell,
                         const Options      &options,
                         const bool          with_matrix,
                         ScratchData        &scratch) const;

    /// 5. The face terms of the boundary conditions on @p cell.
    void
    assemble_faces(const CellIterator &cell,
                   const Options      &options,
                   const bool          with_matrix,
                   ScratchData        &scratch) const;

    /// The face terms of @p bc (and its backflow stabilization) on the face
    /// that scratch.fe_face_values was reinit'ed on.
    void
    assemble_face(const FluidBoundaryCondition<dim> &bc,
                  const bool                         with_matrix,
                  ScratchData                       &scratch) const;

    /// The block storage (Rv, K) into the cell's LocalSystem.
    void
    blocks_to_local(const bool with_matrix, ScratchData &scratch) const;

    /// Local indices (in the ghosted vectors) of the DoFs of every locally
    /// owned cell, rebuilt when the mesh or the DoFs change.
    void
    update_local_indices(
      const dealii::TrilinosWrappers::MPI::Vector &ghosted) const;

    mutable std::vector<int>       local_indices;
    mutable unsigned int           indexed_cells     = 0;
    mutable std::size_t            indexed_dofs      = 0;
    mutable int                    indexed_local     = -1;
    mutable const Epetra_BlockMap *local_indices_map = nullptr;

    const FluidParameters         &params;
    const dealii::Mapping<dim>    &mapping;
    const dealii::DoFHandler<dim> &dof_handler;
    std::map<dealii::types::boundary_id, const FluidBoundaryCondition<dim> *>
      boundary_conditions;

    /// 1, or k for Q1 on the k^dim sub-cells
    const unsigned int                                subcells;
    std::unique_ptr<const dealii::FiniteElement<dim>> fe_scalar;
    dealii::Quadrature<dim>                           cell_quadrature;
    dealii::Quadrature<dim - 1>                       face_quadrature;
    std::unique_ptr<Expression<dim>>                  body_force;
    std::unique_ptr<Expression<dim>>                  scaling;
    const ConformingWall<dim>                        *wall     = nullptr;
    const dealii::Mapping<dim>              *reference_mapping = nullptr;
    std::vector<const FluidCellTerms<dim> *> cell_terms;
  };
} // namespace valvefsi

#endif
