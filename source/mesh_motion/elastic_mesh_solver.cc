#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

#include <valvefsi/linear_algebra/trilinos_setup.h>
#include <valvefsi/mesh_motion/elastic_mesh_solver.h>

#include <cmath>
#include <sstream>

namespace valvefsi
{
  template <int dim>
  ElasticMeshSolver<dim>::ElasticMeshSolver(
    const dealii::DoFHandler<dim> &dof_handler,
    const dealii::Mapping<dim>    &reference_mapping,
    const Parameters              &params,
    MPI_Comm                       comm)
    : dof_handler(dof_handler)
    , mapping(reference_mapping)
    , params(params)
    , comm(comm)
    , projection(params.projection_vectors)
  {}



  template <int dim>
  void
  ElasticMeshSolver<dim>::set_boundary_distance(
    const BoundaryDistance<dim> &distance)
  {
    boundary_distance = &distance;
  }



  template <int dim>
  double
  ElasticMeshSolver<dim>::distance_scale() const
  {
    return used_distance_scale;
  }



  template <int dim>
  void
  ElasticMeshSolver<dim>::setup(
    const dealii::IndexSet                  &owned,
    const dealii::IndexSet                  &relevant,
    const dealii::AffineConstraints<double> &hanging,
    const dealii::AffineConstraints<double> &homogeneous)
  {
    dealii::Timer timer;
    // One pattern for both matrices: the full one (hanging-node
    // constraints only) and the one with the boundary constraints too, so
    // the entries of constrained DoFs are kept.
    const dealii::DynamicSparsityPattern dsp =
      make_distributed_sparsity_pattern(
        dof_handler, hanging, true, owned, relevant, comm);
    full_matrix.reinit(owned, owned, dsp, comm);
    matrix.reinit(owned, owned, dsp, comm);
    reinit_owned_vectors({&rhs, &increment}, owned, comm);

    hanging_constraints     = &hanging;
    homogeneous_constraints = &homogeneous;

    // J0: the mean Jacobian determinant of the undeformed cells (the scale
    // of s(x) is arbitrary; this keeps the matrix entries of order one).
    const dealii::QGauss<dim> quadrature(dof_handler.get_fe().degree + 1);
    dealii::FEValues<dim>     fe_values(mapping,
                                    dof_handler.get_fe(),
                                    quadrature,
                                    dealii::update_JxW_values);
    double                    sum_j = 0, count = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              sum_j += fe_values.JxW(q) / quadrature.weight(q);
              count += 1;
            }
        }
    sum_j = dealii::Utilities::MPI::sum(sum_j, comm);
    count = dealii::Utilities::MPI::sum(count, comm);
    j0    = sum_j / std::max(count, 1.0);

    // The distance factor of every undeformed quadrature point (the total
    // formulation assembles on the undeformed mesh; the incremental one
    // keeps the factors of the undeformed points as well).
    distance_factor.clear();
    if (params.distance_exponent > 0)
      {
        Assert(boundary_distance != nullptr, dealii::ExcInternalError());
        used_distance_scale = params.distance_scale > 0 ?
                                params.distance_scale :
                                boundary_distance->min_face_size();
        distance_factor.assign(
          dof_handler.get_triangulation().n_active_cells() * quadrature.size(),
          1.0);
        dealii::FEValues<dim> points(mapping,
                                     dof_handler.get_fe(),
                                     quadrature,
                                     dealii::update_quadrature_points);
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              points.reinit(cell);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                {
                  const double d =
                    boundary_distance->distance(points.quadrature_point(q));
                  distance_factor[cell->active_cell_index() *
                                    quadrature.size() +
                                  q] =
                    std::pow(used_distance_scale / (d + used_distance_scale),
                             params.distance_exponent);
                }
            }
      }
    setup_time += timer.wall_time();
    assemble(mapping, mapping);
  }



  template <int dim>
  void
  ElasticMeshSolver<dim>::assemble(const dealii::Mapping<dim> &configuration,
                                   const dealii::Mapping<dim> &stiffening)
  {
    dealii::Timer timer;
    full_matrix                       = 0;
    matrix                            = 0;
    const auto           &hanging     = *hanging_constraints;
    const auto           &homogeneous = *homogeneous_constraints;
    const auto           &fe          = dof_handler.get_fe();
    const unsigned int    k           = fe.degree;
    dealii::QGauss<dim>   quadrature(k + 1);
    dealii::FEValues<dim> fe_values(configuration,
                                    fe,
                                    quadrature,
                                    dealii::update_gradients |
                                      dealii::update_JxW_values);
    const bool            same = &stiffening == &configuration;
    if (!same &&
        filtered_j.size() !=
          dof_handler.get_triangulation().n_active_cells() * quadrature.size())
      filtered_j.assign(dof_handler.get_triangulation().n_active_cells() *
                          quadrature.size(),
                        0.0);
    dealii::FEValues<dim>                    stiffening_values(stiffening,
                                            fe,
                                            quadrature,
                                            dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector displacement(0);

    const double nu     = params.poisson_ratio;
    const double mu     = 1.0;
    const double lambda = 2.0 * mu * nu / (1.0 - 2.0 * nu);

    const unsigned int                           n = fe.n_dofs_per_cell();
    dealii::FullMatrix<double>                   local(n, n);
    dealii::Vector<double>                       local_rhs(n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    std::vector<dealii::SymmetricTensor<2, dim>> eps(n);
    std::vector<double>                          div(n);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          if (!same)
            stiffening_values.reinit(cell);
          local = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              double j = (same ? fe_values.JxW(q) : stiffening_values.JxW(q)) /
                         quadrature.weight(q);
              if (!same)
                {
                  // low-pass filter of the J of the stiffening over the
                  // steps (relaxation 1: the J of this configuration)
                  double &jf =
                    filtered_j[cell->active_cell_index() * quadrature.size() +
                               q];
                  if (jf <= 0)
                    jf = fe_values.JxW(q) / quadrature.weight(q);
                  jf = (1.0 - params.relaxation) * jf + params.relaxation * j;
                  j  = jf;
                }
              // (J0/J_ref)^chi_size (J_ref/J)^chi: the size and the
              // compression of the cell (chi_size = chi: (J0/J)^chi)
              double stiffness = std::pow(j0 / j, params.stiffening_exponent);
              if (!same && params.size_exponent >= 0)
                {
                  // the configuration of a split stiffening is the
                  // undeformed mesh (total formulation)
                  Assert(!params.incremental, dealii::ExcInternalError());
                  const double j_ref = fe_values.JxW(q) / quadrature.weight(q);
                  stiffness = std::pow(j0 / j_ref, params.size_exponent) *
                              std::pow(j_ref / j, params.stiffening_exponent);
                }
              if (!distance_factor.empty())
                stiffness *= distance_factor[cell->active_cell_index() *
                                               quadrature.size() +
                                             q];
              const double s = stiffness * fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                {
                  eps[i] = fe_values[displacement].symmetric_gradient(i, q);
                  div[i] = fe_values[displacement].divergence(i, q);
                }
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int l = 0; l <= i; ++l)
                  {
                    const double v = s * (2.0 * mu * (eps[i] * eps[l]) +
                                          lambda * div[i] * div[l]);
                    local(i, l) += v;
                    if (l != i)
                      local(l, i) += v;
                  }
            }
          cell->get_dof_indices(dofs);
          hanging.distribute_local_to_global(local, dofs, full_matrix);
          homogeneous.distribute_local_to_global(local, dofs, matrix);
        }
    full_matrix.compress(dealii::VectorOperation::add);
    matrix.compress(dealii::VectorOperation::add);
    projection.clear();

    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic              = true;
    data.higher_order_elements = k > 1;
    data.smoother_sweeps       = 2;
    data.aggregation_threshold = 0.02;
    std::vector<std::vector<bool>> modes;
    dealii::DoFTools::extract_constant_modes(dof_handler,
                                             dealii::ComponentMask(dim, true),
                                             modes);
    data.constant_modes = modes;
    amg.initialize(matrix, data);
    setup_time += timer.wall_time();
  }



  template <int dim>
  unsigned int
  ElasticMeshSolver<dim>::solve(
    const dealii::AffineConstraints<double>     &constraints,
    const dealii::AffineConstraints<double>     &homogeneous,
    dealii::TrilinosWrappers::MPI::Vector       &x,
    const dealii::TrilinosWrappers::MPI::Vector *base)
  {
    dealii::Timer timer;
    // x = the change of the boundary data from the base (zero elsewhere),
    // then solve K0 dx = -K x on the unconstrained DoFs; x += base.
    if (base != nullptr)
      x = *base;
    else
      x = 0;
    constraints.distribute(x);
    if (base != nullptr)
      x -= *base;
    full_matrix.vmult(rhs, x);
    rhs *= -1.0;
    for (const auto i : rhs.locally_owned_elements())
      if (homogeneous.is_constrained(i))
        rhs[i] = 0;
    rhs.compress(dealii::VectorOperation::insert);
    const double norm = rhs.l2_norm();
    unsigned int its  = 0;
    if (norm > 0)
      {
        dealii::SolverControl control(params.max_iterations,
                                      params.tolerance * norm,
                                      false,
                                      false);
        dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(control);
        projection.guess(rhs, increment);
        try
          {
            cg.solve(matrix, increment, rhs, amg);
          }
        catch (const dealii::SolverControl::NoConvergence &e)
          {
            std::ostringstream m;
            m << "the mesh-motion CG solver did not converge in " << e.last_step
              << " iterations (residual " << e.last_residual << ")";
            throw std::runtime_error(m.str());
          }
        its = control.last_step();
        homogeneous.set_zero(increment);
        projection.add(matrix, increment);
        x += increment;
      }
    if (base != nullptr)
      x += *base;
    constraints.distribute(x);
    solve_time += timer.wall_time();
    return its;
  }



  template class ElasticMeshSolver<2>;
  template class ElasticMeshSolver<3>;
} // namespace valvefsi
