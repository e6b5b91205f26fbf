#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>

#include <valvefsi/fluid/coarse_level.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <algorithm>

namespace valvefsi
{
  namespace
  {
    FluidParameters
    q1_parameters(const FluidParameters &params)
    {
      FluidParameters q1   = params;
      q1.degree            = 1;
      q1.quadrature_points = 0;
      return q1;
    }

    /// The owned entries (as many as @p layout has) from @p src to @p dst.
    template <typename Layout>
    void
    copy_owned(const double *src, double *dst, const Layout &layout)
    {
      std::copy(src, src + layout.locally_owned_size(), dst);
    }
  } // namespace



  template <int dim>
  FluidCoarseLevel<dim>::FluidCoarseLevel(
    const FluidParameters                               &params_,
    const dealii::Mapping<dim>                          &mapping,
    const dealii::DoFHandler<dim>                       &fine_,
    const std::map<dealii::types::boundary_id,
                   const FluidBoundaryCondition<dim> *> &boundary_conditions,
    const ExpressionConstants                           &constants)
    : params(q1_parameters(params_))
    , fine(fine_)
    , fine_fe(dealii::FE_Q<dim>(params_.degree), dim + 1)
    , fine_view(fine_.get_triangulation())
    , fe(dealii::FE_Q<dim>(1), dim + 1)
    , dofs(fine_.get_triangulation())
  {
    dofs.distribute_dofs(fe);
    dealii::DoFRenumbering::Cuthill_McKee(dofs);
    assembler = std::make_unique<FluidAssembler<dim>>(
      params, mapping, dofs, boundary_conditions, constants);
  }



  template <int dim>
  void
  FluidCoarseLevel<dim>::setup(
    const ConstraintRule                    &rule,
    const dealii::AffineConstraints<double> &fine_constraints)
  {
    const MPI_Comm comm = fine.get_communicator();

    // the view of the fine unknowns, numbered as the fluid's
    fine_view.distribute_dofs(fine_fe);
    {
      const auto &fluid_fe = fine.get_fe();
      AssertThrow(fine_fe.n_dofs_per_cell() == fluid_fe.n_dofs_per_cell(),
                  dealii::ExcInternalError());
      for (unsigned int i = 0; i < fine_fe.n_dofs_per_cell(); ++i)
        AssertThrow(fine_fe.system_to_component_index(i) ==
                        fluid_fe.system_to_component_index(i) &&
                      fine_fe.get_unit_support_points()[i] ==
                        fluid_fe.get_unit_support_points()[i],
                    dealii::ExcInternalError());
      const dealii::IndexSet view_owned = fine_view.locally_owned_dofs();
      std::vector<dealii::types::global_dof_index> numbers(
        view_owned.n_elements(), dealii::numbers::invalid_dof_index);
      std::vector<dealii::types::global_dof_index> a(fine_fe.n_dofs_per_cell()),
        b(a.size());
      for (const auto &cell : fine.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const typename dealii::DoFHandler<dim>::active_cell_iterator view(
              &fine_view.get_triangulation(),
              cell->level(),
              cell->index(),
              &fine_view);
            view->get_dof_indices(a);
            cell->get_dof_indices(b);
            for (unsigned int i = 0; i < a.size(); ++i)
              if (view_owned.is_element(a[i]))
                numbers[view_owned.index_within_set(a[i])] = b[i];
          }
      fine_view.renumber_dofs(numbers);
      AssertThrow(fine_view.locally_owned_dofs() == fine.locally_owned_dofs(),
                  dealii::ExcInternalError());
    }

    owned    = dofs.locally_owned_dofs();
    relevant = dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    constraints.clear();
    constraints.reinit(relevant);
    rule(dofs, relevant, constraints);
    constraints.close();
    reinit_distributed_matrix(
      matrix, dofs, constraints, false, owned, relevant, comm);
    reinit_owned_vectors({&residual}, owned, comm);
    reinit_ghosted_vectors({&state, &rate, &mesh_velocity},
                           owned,
                           relevant,
                           comm);
    transfer.reinit_polynomial_transfer(fine_view,
                                        dofs,
                                        fine_constraints,
                                        constraints);
    fine_work.reinit(fine.locally_owned_dofs(), comm);
    coarse_work.reinit(owned, comm);
    owned_work.reinit(owned, comm);
    const auto ids = dofs.get_triangulation().get_boundary_ids();
    boundary_ids = std::set<dealii::types::boundary_id>(ids.begin(), ids.end());
  }



  template <int dim>
  void
  FluidCoarseLevel<dim>::interpolate(TrilinosVector       &coarse,
                                     const TrilinosVector &fine_vector) const
  {
    unsigned int k = 0;
    for (const auto i : fine.locally_owned_dofs())
      fine_work.local_element(k++) = fine_vector(i);
    coarse_work = 0;
    transfer.interpolate(coarse_work, fine_work);
    copy_owned(coarse_work.begin(), owned_work.begin(), coarse_work);
    coarse = owned_work;
  }



  template <int dim>
  const dealii::TrilinosWrappers::SparseMatrix &
  FluidCoarseLevel<dim>::assemble_jacobian(
    const typename FluidAssembler<dim>::Fields  &fields,
    const typename FluidAssembler<dim>::Options &options)
  {
    Assert(fields.wall_displacement == nullptr, dealii::ExcNotImplemented());
    typename FluidAssembler<dim>::Fields coarse_fields;
    interpolate(state, *fields.state);
    coarse_fields.state = &state;
    if (fields.rate != nullptr)
      {
        interpolate(rate, *fields.rate);
        coarse_fields.rate = &rate;
      }
    if (fields.mesh_velocity != nullptr)
      {
        interpolate(mesh_velocity, *fields.mesh_velocity);
        coarse_fields.mesh_velocity = &mesh_velocity;
      }
    // the cell terms only (see the class documentation)
    typename FluidAssembler<dim>::Options coarse_options = options;
    coarse_options.matrix                                = true;
    coarse_options.skip_faces                            = &boundary_ids;
    coarse_options.matrix_free                           = nullptr;
    assembler->assemble(
      coarse_fields, coarse_options, constraints, &matrix, residual);
    return matrix;
  }



  template <int dim>
  void
  FluidCoarseLevel<dim>::restrict_to_coarse(
    TrilinosVector       &coarse,
    const TrilinosVector &fine_vector) const
  {
    copy_owned(fine_vector.begin(), fine_work.begin(), fine_work);
    coarse_work = 0;
    transfer.restrict_and_add(coarse_work, fine_work);
    copy_owned(coarse_work.begin(), coarse.begin(), coarse_work);
  }



  template <int dim>
  void
  FluidCoarseLevel<dim>::prolongate(TrilinosVector       &fine_vector,
                                    const TrilinosVector &coarse) const
  {
    copy_owned(coarse.begin(), coarse_work.begin(), coarse_work);
    fine_work = 0;
    transfer.prolongate_and_add(fine_work, coarse_work);
    copy_owned(fine_work.begin(), fine_vector.begin(), fine_work);
  }



  template <int dim>
  std::vector<std::vector<bool>>
  FluidCoarseLevel<dim>::constant_modes() const
  {
    std::vector<std::vector<bool>> modes;
    dealii::DoFTools::extract_constant_modes(
      dofs, dealii::ComponentMask(dim + 1, true), modes);
    return modes;
  }



  template class FluidCoarseLevel<2>;
  template class FluidCoarseLevel<3>;
} // namespace valvefsi
