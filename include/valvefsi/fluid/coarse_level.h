#ifndef valvefsi_fluid_coarse_level_h
#define valvefsi_fluid_coarse_level_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/multigrid/mg_transfer_global_coarsening.h>

#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/fluid/fluid_parameters.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <vector>

namespace valvefsi
{
  /**
   * The coarse level of the fluid's p-multigrid: the Q1-Q1 unknowns on the
   * cells of the Q_k-Q_k fluid, the transfer between the two (deal.II's
   * MGTwoLevelTransfer, polynomial: interpolation of Q1 into Q_k and its
   * transpose) and the Jacobian of the Q1-Q1 VMS equations at the fine
   * fields interpolated to the Q1 nodes, for the coarse level's AMG.
   *
   * deal.II's transfer needs one base element (FESystem(FE_Q(k), dim +
   * 1)); the fluid's element, FESystem(FE_Q(k), dim, FE_Q(k), 1), has two
   * with the same local order of the unknowns. The transfer therefore
   * runs on a view of the fine unknowns with the one-base element,
   * numbered as the fluid's (so that vectors carry over unchanged).
   *
   * The boundary terms are left out of the Q1 matrix (the matrix-free
   * operator has none in its matrix either); the Newton update's
   * constraints of the fine level are rebuilt for the Q1 unknowns by the
   * caller's rule (make_constraints in setup()).
   */
  template <int dim>
  class FluidCoarseLevel
  {
  public:
    using TrilinosVector = dealii::TrilinosWrappers::MPI::Vector;
    /// (dof handler, its locally relevant unknowns, the constraints to
    /// fill; reinit and close are the caller's)
    using ConstraintRule =
      std::function<void(const dealii::DoFHandler<dim> &,
                         const dealii::IndexSet &,
                         dealii::AffineConstraints<double> &)>;

    /**
     * @p params: the fluid's (the degree is replaced by 1); @p mapping and
     * @p fine (the fine DoF handler) must outlive this object.
     */
    FluidCoarseLevel(
      const FluidParameters                               &params,
      const dealii::Mapping<dim>                          &mapping,
      const dealii::DoFHandler<dim>                       &fine,
      const std::map<dealii::types::boundary_id,
                     const FluidBoundaryCondition<dim> *> &boundary_conditions,
      const ExpressionConstants                           &constants);

    /// Distribute the Q1 unknowns, their constraints by @p rule, the
    /// matrix and the transfer from @p fine_constraints.
    void
    setup(const ConstraintRule                    &rule,
          const dealii::AffineConstraints<double> &fine_constraints);

    /**
     * The Q1 Jacobian with @p options at the fine level's @p fields
     * (ghosted fine vectors; the fields are interpolated to the Q1 nodes).
     */
    const dealii::TrilinosWrappers::SparseMatrix &
    assemble_jacobian(const typename FluidAssembler<dim>::Fields  &fields,
                      const typename FluidAssembler<dim>::Options &options);

    /// @p coarse = R @p fine (owned vectors; R the transpose of P).
    void
    restrict_to_coarse(TrilinosVector       &coarse,
                       const TrilinosVector &fine) const;

    /// @p fine = P @p coarse (owned vectors; P the interpolation of Q1
    /// into Q_k, zero on the fine level's constrained unknowns).
    void
    prolongate(TrilinosVector &fine, const TrilinosVector &coarse) const;

    /// Constant modes of the dim + 1 components (for the AMG).
    std::vector<std::vector<bool>>
    constant_modes() const;

    const dealii::IndexSet &
    locally_owned() const
    {
      return owned;
    }

    dealii::types::global_dof_index
    n_dofs() const
    {
      return dofs.n_dofs();
    }

  private:
    using Distributed = dealii::LinearAlgebra::distributed::Vector<double>;

    /// @p coarse (ghosted Q1) = the interpolation of @p fine (ghosted).
    void
    interpolate(TrilinosVector &coarse, const TrilinosVector &fine) const;

    FluidParameters                              params; ///< with degree 1
    const dealii::DoFHandler<dim>               &fine;
    dealii::FESystem<dim>                        fine_fe; ///< FE_Q(k)^(dim+1)
    dealii::DoFHandler<dim>                      fine_view;
    dealii::FESystem<dim>                        fe; ///< FE_Q(1)^(dim+1)
    dealii::DoFHandler<dim>                      dofs;
    dealii::IndexSet                             owned, relevant;
    dealii::AffineConstraints<double>            constraints;
    std::unique_ptr<FluidAssembler<dim>>         assembler;
    dealii::TrilinosWrappers::SparseMatrix       matrix;
    TrilinosVector                               residual;
    TrilinosVector                               state, rate, mesh_velocity;
    dealii::MGTwoLevelTransfer<dim, Distributed> transfer;
    mutable Distributed                          fine_work, coarse_work;
    /// owned Q1 values, before they are copied into a ghosted field
    mutable TrilinosVector owned_work;
    /// every boundary id of the mesh: the coarse matrix has no face terms
    std::set<dealii::types::boundary_id> boundary_ids;
  };
} // namespace valvefsi

#endif
