#include <deal.II/base/vectorization.h>
#include <deal.II/matrix_free/fe_evaluation.h>

#include <valvefsi/fluid/matrix_free_jacobian.h>

namespace valvefsi
{
  template <int dim>
  void
  MatrixFreeJacobian<dim>::reinit(
    const dealii::Mapping<dim>              &mapping,
    const dealii::DoFHandler<dim>           &dof_handler,
    const dealii::AffineConstraints<double> &constraints,
    const unsigned int                       n_q_1d)
  {
    typename dealii::MatrixFree<dim, double>::AdditionalData data;
    data.tasks_parallel_scheme =
      dealii::MatrixFree<dim, double>::AdditionalData::none;
    data.mapping_update_flags =
      dealii::update_values | dealii::update_gradients |
      dealii::update_JxW_values | dealii::update_hessians;
    matrix_free.reinit(
      mapping, dof_handler, constraints, dealii::QGauss<1>(n_q_1d), data);
    matrix_free.initialize_dof_vector(src_mf);
    matrix_free.initialize_dof_vector(dst_mf);
    owned = dof_handler.locally_owned_dofs();
    constrained.clear();
    unsigned int k = 0;
    for (const auto i : owned)
      {
        if (constraints.is_constrained(i))
          constrained.push_back(k);
        ++k;
      }
    constrained_diagonal.assign(constrained.size(), 1.0);
    linearization = nullptr;
  }



  template <int dim>
  void
  MatrixFreeJacobian<dim>::set_linearization(
    const VmsLinearization<dim>                  &lin,
    const dealii::TrilinosWrappers::SparseMatrix &matrix)
  {
    linearization = &lin;
    for (unsigned int c = 0; c < constrained.size(); ++c)
      constrained_diagonal[c] =
        matrix.diag_element(owned.nth_index_in_set(constrained[c]));
  }



  template <int dim>
  void
  MatrixFreeJacobian<dim>::vmult(
    dealii::TrilinosWrappers::MPI::Vector       &dst,
    const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    Assert(linearization != nullptr, dealii::ExcInternalError());
    const unsigned int n = owned.n_elements();
    Assert(src.locally_owned_size() == n, dealii::ExcInternalError());
    const double *s = src.begin();
    for (unsigned int i = 0; i < n; ++i)
      src_mf.local_element(i) = s[i];
    matrix_free.cell_loop(
      &MatrixFreeJacobian<dim>::apply_cells, this, dst_mf, src_mf, true);
    double *d = dst.begin();
    for (unsigned int i = 0; i < n; ++i)
      d[i] = dst_mf.local_element(i);
    for (unsigned int c = 0; c < constrained.size(); ++c)
      d[constrained[c]] = constrained_diagonal[c] * s[constrained[c]];
  }



  template <int dim>
  void
  MatrixFreeJacobian<dim>::apply_cells(
    const dealii::MatrixFree<dim, double>       &data,
    Vector                                      &dst,
    const Vector                                &src,
    const std::pair<unsigned int, unsigned int> &range) const
  {
    using VA = dealii::VectorizedArray<double>;
    constexpr unsigned int                        n_lane = VA::size();
    dealii::FEEvaluation<dim, -1, 0, dim, double> velocity(data, 0, 0, 0);
    dealii::FEEvaluation<dim, -1, 0, 1, double>   pressure(data, 0, 0, dim);
    const auto                                   &lin = *linearization;
    const VmsKernel<dim>                          kernel(lin.coefficients);
    const unsigned int                            n_q = lin.n_q;
    Assert(velocity.n_q_points == n_q, dealii::ExcInternalError());
    using dealii::EvaluationFlags::gradients;
    using dealii::EvaluationFlags::hessians;
    using dealii::EvaluationFlags::values;

    for (unsigned int batch = range.first; batch < range.second; ++batch)
      {
        velocity.reinit(batch);
        pressure.reinit(batch);
        velocity.read_dof_values(src);
        pressure.read_dof_values(src);
        velocity.evaluate(values | gradients | hessians);
        pressure.evaluate(values | gradients);
        const unsigned int n_cells =
          data.n_active_entries_per_cell_batch(batch);
        std::array<std::size_t, n_lane> first{};
        for (unsigned int l = 0; l < n_cells; ++l)
          {
            const auto c =
              data.get_cell_iterator(batch, l)->active_cell_index();
            Assert(lin.fluid_cell[c], dealii::ExcInternalError());
            first[l] = c * n_q;
          }

        for (unsigned int q = 0; q < n_q; ++q)
          {
            const auto u  = velocity.get_value(q);
            const auto gu = velocity.get_gradient(q);
            const auto hu = velocity.get_hessian(q);
            const auto p  = pressure.get_value(q);
            const auto gp = pressure.get_gradient(q);

            dealii::Tensor<1, dim, VA> dA, dvp;
            dealii::Tensor<2, dim, VA> dB;
            VA                         dC = 0;
            for (unsigned int l = 0; l < n_cells; ++l)
              {
                VmsPointVariation<dim> d;
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    d.du[i]      = u[i][l];
                    d.grad_dp[i] = gp[i][l];
                    double lap = 0, grad_div = 0;
                    for (unsigned int k = 0; k < dim; ++k)
                      {
                        d.grad_du[i][k] = gu[i][k][l];
                        lap += hu[i][k][k][l];
                        grad_div += hu[k][i][k][l];
                      }
                    d.visc[i] = lap + grad_div;
                  }
                d.dp = p[l];
                VmsFluxVariation<dim> out;
                const std::size_t     at = first[l] + q;
                kernel.linearized_fluxes(lin.values[at],
                                         lin.fluxes[at],
                                         d,
                                         out);
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    dA[i][l]  = out.dA[i];
                    dvp[i][l] = -out.dvp[i];
                    for (unsigned int k = 0; k < dim; ++k)
                      dB[i][k][l] = out.dB[i][k];
                  }
                dC[l] = out.dC;
              }
            velocity.submit_value(dA, q);
            velocity.submit_gradient(dB, q);
            pressure.submit_value(dC, q);
            pressure.submit_gradient(dvp, q);
          }
        velocity.integrate(values | gradients);
        pressure.integrate(values | gradients);
        velocity.distribute_local_to_global(dst);
        pressure.distribute_local_to_global(dst);
      }
  }



  template <int dim>
  std::size_t
  MatrixFreeJacobian<dim>::memory_consumption() const
  {
    std::size_t bytes = matrix_free.memory_consumption() +
                        src_mf.memory_consumption() +
                        dst_mf.memory_consumption();
    if (linearization != nullptr)
      bytes += linearization->values.capacity() * sizeof(VmsPointValues<dim>) +
               linearization->fluxes.capacity() * sizeof(VmsPointFluxes<dim>);
    return bytes;
  }



  template class MatrixFreeJacobian<2>;
  template class MatrixFreeJacobian<3>;
} // namespace valvefsi
