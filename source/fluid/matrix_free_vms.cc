#include <deal.II/base/vectorization.h>
#include <deal.II/lac/vector.h>
#include <deal.II/matrix_free/fe_evaluation.h>

#include <valvefsi/fluid/matrix_free_vms.h>

namespace valvefsi
{
  namespace
  {
    using VA                       = dealii::VectorizedArray<double>;
    constexpr unsigned int n_lanes = VA::size();
    using dealii::EvaluationFlags::gradients;
    using dealii::EvaluationFlags::hessians;
    using dealii::EvaluationFlags::values;

    /**
     * The velocity's FEEvaluation with the one second-derivative quantity
     * the VMS residual needs, div(grad u + grad u^T) = lap u + grad div u,
     * computed from the reference hessians and gradients without forming
     * the real hessian tensor (which get_hessian() does, at about three
     * times the operations).
     */
    template <int dim>
    class VelocityEvaluation
      : public dealii::FEEvaluation<dim, -1, 0, dim, double>
    {
    public:
      using Base = dealii::FEEvaluation<dim, -1, 0, dim, double>;
      using Base::Base;

      /// lap u + grad div u at point @p q (after evaluate() with hessians).
      dealii::Tensor<1, dim, VA>
      viscous_term(const unsigned int q) const;
    };

    /// Position of the (d, e) entry in deal.II's symmetric storage: the
    /// diagonal first, then (0,1), (0,2), (1,2).
    template <int dim>
    constexpr unsigned int
    symmetric_index(const unsigned int d, const unsigned int e)
    {
      if (d == e)
        return d;
      const unsigned int a = d < e ? d : e, b = d < e ? e : d;
      return dim == 2 ? 2 : (a == 0 ? 2 + b : 5);
    }

    template <int dim>
    dealii::Tensor<1, dim, VA>
    VelocityEvaluation<dim>::viscous_term(const unsigned int q) const
    {
      // With J the inverse transpose Jacobian, the real hessian of
      // component c is J H_c J^T + sum_f j_f (dhat u_c)_f, with H_c and
      // dhat u_c the reference hessian and gradient and j_f the derivatives
      // of J (general cells only). Its traces:
      //   lap u_i      = (J^T J) : H_i + (sum_k j_kk) . dhat u_i,
      //   grad div u_i = sum_f J_if sum_k (H_k J^T)_fk + sum_k j_ik . dhat u_k.
      using dealii::internal::MatrixFreeFunctions::affine;
      using dealii::internal::MatrixFreeFunctions::general;
      constexpr unsigned int hdim = dim * (dim + 1) / 2;
      const std::size_t      nqp  = this->n_quadrature_points;
      const auto &J = this->jacobian[this->cell_type <= affine ? 0 : q];
      VA          H[dim][hdim];
      for (unsigned int c = 0; c < dim; ++c)
        for (unsigned int k = 0; k < hdim; ++k)
          H[c][k] = this->hessians_quad[(c * hdim + k) * nqp + q];

      VA M[hdim]; // J^T J in symmetric storage, off-diagonals doubled
      for (unsigned int f = 0; f < dim; ++f)
        for (unsigned int g = f; g < dim; ++g)
          {
            VA s = J[0][f] * J[0][g];
            for (unsigned int d = 1; d < dim; ++d)
              s += J[d][f] * J[d][g];
            M[symmetric_index<dim>(f, g)] = f == g ? s : 2.0 * s;
          }
      VA T[dim]; // sum_k (H_k J^T)_fk
      for (unsigned int f = 0; f < dim; ++f)
        {
          T[f] = 0.0;
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int g = 0; g < dim; ++g)
              T[f] += H[k][symmetric_index<dim>(f, g)] * J[k][g];
        }
      dealii::Tensor<1, dim, VA> out;
      for (unsigned int i = 0; i < dim; ++i)
        {
          VA s = H[i][0] * M[0];
          for (unsigned int k = 1; k < hdim; ++k)
            s += H[i][k] * M[k];
          for (unsigned int f = 0; f < dim; ++f)
            s += J[i][f] * T[f];
          out[i] = s;
        }
      if (this->cell_type == general)
        {
          const auto &jg = this->jacobian_gradients[q];
          VA          g[dim][dim]; // reference gradients
          for (unsigned int c = 0; c < dim; ++c)
            for (unsigned int f = 0; f < dim; ++f)
              g[c][f] = this->gradients_quad[(c * dim + f) * nqp + q];
          for (unsigned int i = 0; i < dim; ++i)
            for (unsigned int k = 0; k < dim; ++k)
              for (unsigned int f = 0; f < dim; ++f)
                out[i] += jg[k][f] * g[i][f] +
                          jg[symmetric_index<dim>(i, k)][f] * g[k][f];
        }
      return out;
    }
    template <int dim>
    using PressureEvaluation = dealii::FEEvaluation<dim, -1, 0, 1, double>;

    /// Lane @p l of a velocity (or its variation) at a point: value,
    /// gradient and div(grad u + grad u^T) = lap u + grad div u.
    template <int dim, typename Value, typename Gradient>
    void
    velocity_lane(const Value            &u,
                  const Gradient         &gu,
                  const Value            &vu,
                  const unsigned int      l,
                  dealii::Tensor<1, dim> &value,
                  dealii::Tensor<2, dim> &gradient,
                  dealii::Tensor<1, dim> &visc)
    {
      for (unsigned int i = 0; i < dim; ++i)
        {
          value[i] = u[i][l];
          visc[i]  = vu[i][l];
          for (unsigned int k = 0; k < dim; ++k)
            gradient[i][k] = gu[i][k][l];
        }
    }

    /**
     * The fluxes of one point for all lanes, in the form the kernel gives
     * them (A, B against the velocity test functions' values and gradients,
     * C and -w against the pressure test functions'), submitted together.
     */
    template <int dim>
    struct PointFluxes
    {
      dealii::Tensor<1, dim, VA> A, w;
      dealii::Tensor<2, dim, VA> B;
      VA                         C = 0;

      void
      set_lane(const unsigned int            l,
               const dealii::Tensor<1, dim> &a,
               const dealii::Tensor<2, dim> &b,
               const double                  c,
               const dealii::Tensor<1, dim> &vp)
      {
        for (unsigned int i = 0; i < dim; ++i)
          {
            A[i][l] = a[i];
            w[i][l] = -vp[i];
            for (unsigned int k = 0; k < dim; ++k)
              B[i][k][l] = b[i][k];
          }
        C[l] = c;
      }

      void
      submit(VelocityEvaluation<dim> &velocity,
             PressureEvaluation<dim> &pressure,
             const unsigned int       q) const
      {
        velocity.submit_value(A, q);
        velocity.submit_gradient(B, q);
        pressure.submit_value(C, q);
        pressure.submit_gradient(w, q);
      }
    };

    /// Integrate the submitted fluxes and add them to @p dst.
    template <int dim, typename Vector>
    void
    integrate_into(VelocityEvaluation<dim> &velocity,
                   PressureEvaluation<dim> &pressure,
                   Vector                  &dst)
    {
      velocity.integrate(values | gradients);
      pressure.integrate(values | gradients);
      velocity.distribute_local_to_global(dst);
      pressure.distribute_local_to_global(dst);
    }

    /// The linearized fluxes of the evaluated variation at every point of
    /// a batch (@p first: the cells' first points in @p lin), submitted.
    template <int dim, bool second_derivatives = true>
    void
    linearized_points(VelocityEvaluation<dim>                &velocity,
                      PressureEvaluation<dim>                &pressure,
                      const VmsLinearization<dim>            &lin,
                      const VmsKernel<dim>                   &kernel,
                      const std::array<std::size_t, n_lanes> &first,
                      const unsigned int                      n_cells)
    {
      for (unsigned int q = 0; q < lin.n_q; ++q)
        {
          const auto u  = velocity.get_value(q);
          const auto gu = velocity.get_gradient(q);
          const auto vu = second_derivatives ? velocity.viscous_term(q) :
                                               dealii::Tensor<1, dim, VA>();
          const auto p  = pressure.get_value(q);
          const auto gp = pressure.get_gradient(q);

          PointFluxes<dim> out;
          for (unsigned int l = 0; l < n_cells; ++l)
            {
              VmsPointVariation<dim> d;
              velocity_lane(u, gu, vu, l, d.du, d.grad_du, d.visc);
              for (unsigned int i = 0; i < dim; ++i)
                d.grad_dp[i] = gp[i][l];
              d.dp = p[l];
              VmsFluxVariation<dim> dfl;
              kernel.linearized_fluxes(lin.points[first[l] + q], d, dfl);
              out.set_lane(l, dfl.dA, dfl.dB, dfl.dC, dfl.dvp);
            }
          out.submit(velocity, pressure, q);
        }
    }
  } // namespace


  template <int dim>
  void
  MatrixFreeVms<dim>::reinit(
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
      dealii::update_JxW_values | dealii::update_hessians |
      dealii::update_quadrature_points;
    matrix_free.reinit(
      mapping, dof_handler, constraints, dealii::QGauss<1>(n_q_1d), data);
    matrix_free.initialize_dof_vector(src_mf);
    matrix_free.initialize_dof_vector(dst_mf);
    matrix_free.initialize_dof_vector(state_mf);
    matrix_free.initialize_dof_vector(rate_mf);
    matrix_free.initialize_dof_vector(mesh_mf);
    ghosted_positions.clear();
    ghosted_map.reset();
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
    linearization  = VmsLinearization<dim>();
    is_initialized = true;
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::update_mapping(const dealii::Mapping<dim> &mapping)
  {
    Assert(is_initialized, dealii::ExcInternalError());
    matrix_free.update_mapping(mapping);
    linearization = VmsLinearization<dim>();
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::set_constrained_diagonal(
    const dealii::TrilinosWrappers::SparseMatrix &matrix)
  {
    for (unsigned int c = 0; c < constrained.size(); ++c)
      constrained_diagonal[c] =
        matrix.diag_element(owned.nth_index_in_set(constrained[c]));
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::copy_owned(const dealii::TrilinosWrappers::MPI::Vector &v,
                                 Vector &mf) const
  {
    const unsigned int n    = owned.n_elements();
    const auto        &map  = v.trilinos_vector().Map();
    const double      *data = v.trilinos_vector()[0];
    if (static_cast<unsigned int>(map.NumMyElements()) == n)
      for (unsigned int i = 0; i < n; ++i)
        mf.local_element(i) = data[i];
    else
      {
        // a ghosted layout: the owned entries' positions, computed once
        // per layout
        if (ghosted_map == nullptr || !map.SameAs(*ghosted_map))
          {
            ghosted_positions.resize(n);
            unsigned int k = 0;
            for (const auto i : owned)
              {
                ghosted_positions[k] = map.LID(static_cast<long long>(i));
                Assert(ghosted_positions[k] >= 0, dealii::ExcInternalError());
                ++k;
              }
            ghosted_map = std::make_unique<Epetra_BlockMap>(map);
          }
        for (unsigned int i = 0; i < n; ++i)
          mf.local_element(i) = data[ghosted_positions[i]];
      }
    mf.update_ghost_values();
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::add_cell_residual(
    const VmsCoefficients                 &coefficients,
    const Fields                          &fields,
    const dealii::Function<dim>           *force,
    const dealii::Function<dim>           *scaling,
    dealii::TrilinosWrappers::MPI::Vector &residual)
  {
    Assert(is_initialized && fields.state != nullptr,
           dealii::ExcInternalError());
    input.coefficients = &coefficients;
    input.force        = force;
    input.scaling      = scaling;
    input.rate         = fields.rate != nullptr;
    input.mesh         = fields.mesh_velocity != nullptr;
    copy_owned(*fields.state, state_mf);
    if (input.rate)
      copy_owned(*fields.rate, rate_mf);
    if (input.mesh)
      copy_owned(*fields.mesh_velocity, mesh_mf);

    const unsigned int n_q = matrix_free.get_n_q_points(0);
    const auto         n_cells =
      matrix_free.get_dof_handler().get_triangulation().n_active_cells();
    linearization.coefficients = coefficients;
    linearization.n_q          = n_q;
    linearization.points.resize(n_cells * n_q);
    linearization.fluid_cell.assign(n_cells, false);

    // (the ghosts are up to date: the loop must not zero or exchange them)
    matrix_free.cell_loop(
      &MatrixFreeVms<dim>::residual_cells, this, dst_mf, state_mf, true);
    const unsigned int n = owned.n_elements();
    double            *d = residual.begin();
    for (unsigned int i = 0; i < n; ++i)
      d[i] += dst_mf.local_element(i);
    input = ResidualInput();
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::residual_cells(
    const dealii::MatrixFree<dim, double>       &data,
    Vector                                      &dst,
    const Vector                                &src,
    const std::pair<unsigned int, unsigned int> &range)
  {
    VelocityEvaluation<dim> velocity(data, 0, 0, 0);
    PressureEvaluation<dim> pressure(data, 0, 0, dim);
    VelocityEvaluation<dim> rate(data, 0, 0, 0);
    VelocityEvaluation<dim> mesh(data, 0, 0, 0);
    const VmsKernel<dim>    kernel(*input.coefficients);
    const unsigned int      n_q = linearization.n_q;
    dealii::Vector<double>  force_values(dim);

    for (unsigned int batch = range.first; batch < range.second; ++batch)
      {
        // the fields as they are (read_dof_values_plain: the state carries
        // its boundary values, which the homogeneous constraints would zero)
        velocity.reinit(batch);
        pressure.reinit(batch);
        velocity.read_dof_values_plain(src);
        pressure.read_dof_values_plain(src);
        velocity.evaluate(values | gradients | hessians);
        pressure.evaluate(values | gradients);
        if (input.rate)
          {
            rate.reinit(batch);
            rate.read_dof_values_plain(rate_mf);
            rate.evaluate(values);
          }
        if (input.mesh)
          {
            mesh.reinit(batch);
            mesh.read_dof_values_plain(mesh_mf);
            mesh.evaluate(values);
          }
        const unsigned int n_cells =
          data.n_active_entries_per_cell_batch(batch);
        const auto first = first_points(batch);
        for (unsigned int l = 0; l < n_cells; ++l)
          linearization.fluid_cell[first[l] / n_q] = true;

        for (unsigned int q = 0; q < n_q; ++q)
          {
            const auto                 u   = velocity.get_value(q);
            const auto                 gu  = velocity.get_gradient(q);
            const auto                 vu  = velocity.viscous_term(q);
            const auto                 p   = pressure.get_value(q);
            const auto                 gp  = pressure.get_gradient(q);
            const auto                 JiT = velocity.inverse_jacobian(q);
            dealii::Tensor<1, dim, VA> ud, uh;
            if (input.rate)
              ud = rate.get_value(q);
            if (input.mesh)
              uh = mesh.get_value(q);
            dealii::Point<dim, VA> x;
            if (input.force != nullptr || input.scaling != nullptr)
              x = velocity.quadrature_point(q);

            PointFluxes<dim> out;
            for (unsigned int l = 0; l < n_cells; ++l)
              {
                VmsPointValues<dim> v;
                VmsPointFluxes<dim> fl;
                dealii::Point<dim>  xl;
                velocity_lane(u, gu, vu, l, v.u, v.grad_u, v.visc);
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    xl[i]       = x[i][l];
                    v.udot[i]   = ud[i][l];
                    v.uhat[i]   = uh[i][l];
                    v.grad_p[i] = gp[i][l];
                    // G = (dxi/dx)^T (dxi/dx) of the map from [-1,1]^dim
                    for (unsigned int k = 0; k < dim; ++k)
                      {
                        double s = 0;
                        for (unsigned int m = 0; m < dim; ++m)
                          s += JiT[i][m][l] * JiT[k][m][l];
                        v.G[i][k] = 4.0 * s;
                      }
                  }
                v.p = p[l];
                if (input.force != nullptr)
                  {
                    input.force->vector_value(xl, force_values);
                    for (unsigned int i = 0; i < dim; ++i)
                      v.f[i] = force_values[i];
                  }
                v.s = input.scaling != nullptr ? input.scaling->value(xl) : 1.0;
                kernel.point_fluxes(v, fl);
                kernel.point_tangent(v, fl, linearization.points[first[l] + q]);
                out.set_lane(l, fl.A, fl.B, fl.div_u, fl.vp);
              }
            out.submit(velocity, pressure, q);
          }
        integrate_into(velocity, pressure, dst);
      }
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::vmult(
    dealii::TrilinosWrappers::MPI::Vector       &dst,
    const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    apply(dst, src, true);
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::vmult_first_derivatives(
    dealii::TrilinosWrappers::MPI::Vector       &dst,
    const dealii::TrilinosWrappers::MPI::Vector &src) const
  {
    apply(dst, src, false);
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::apply(dealii::TrilinosWrappers::MPI::Vector       &dst,
                            const dealii::TrilinosWrappers::MPI::Vector &src,
                            const bool second_derivatives) const
  {
    Assert(has_linearization(), dealii::ExcInternalError());
    const unsigned int n = owned.n_elements();
    Assert(src.locally_owned_size() == n, dealii::ExcInternalError());
    const double *s = src.begin();
    for (unsigned int i = 0; i < n; ++i)
      src_mf.local_element(i) = s[i];
    if (second_derivatives)
      matrix_free.cell_loop(&MatrixFreeVms<dim>::template apply_cells<true>,
                            this,
                            dst_mf,
                            src_mf,
                            true);
    else
      matrix_free.cell_loop(&MatrixFreeVms<dim>::template apply_cells<false>,
                            this,
                            dst_mf,
                            src_mf,
                            true);
    double *d = dst.begin();
    for (unsigned int i = 0; i < n; ++i)
      d[i] = dst_mf.local_element(i);
    for (unsigned int c = 0; c < constrained.size(); ++c)
      d[constrained[c]] = constrained_diagonal[c] * s[constrained[c]];
  }



  template <int dim>
  template <bool second_derivatives>
  void
  MatrixFreeVms<dim>::apply_cells(
    const dealii::MatrixFree<dim, double>       &data,
    Vector                                      &dst,
    const Vector                                &src,
    const std::pair<unsigned int, unsigned int> &range) const
  {
    VelocityEvaluation<dim> velocity(data, 0, 0, 0);
    PressureEvaluation<dim> pressure(data, 0, 0, dim);
    const auto             &lin = linearization;
    const VmsKernel<dim>    kernel(lin.coefficients);
    Assert(velocity.n_q_points == lin.n_q, dealii::ExcInternalError());

    for (unsigned int batch = range.first; batch < range.second; ++batch)
      {
        velocity.reinit(batch);
        pressure.reinit(batch);
        velocity.read_dof_values(src);
        pressure.read_dof_values(src);
        velocity.evaluate(second_derivatives ? values | gradients | hessians :
                                               values | gradients);
        pressure.evaluate(values | gradients);
        const unsigned int n_cells =
          data.n_active_entries_per_cell_batch(batch);
        const auto first = first_points(batch);
        for (unsigned int l = 0; l < n_cells; ++l)
          Assert(lin.fluid_cell[first[l] / lin.n_q],
                 dealii::ExcInternalError());

        linearized_points<dim, second_derivatives>(
          velocity, pressure, lin, kernel, first, n_cells);
        integrate_into(velocity, pressure, dst);
      }
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::compute_diagonal(
    dealii::TrilinosWrappers::MPI::Vector &diagonal) const
  {
    Assert(has_linearization(), dealii::ExcInternalError());
    matrix_free.cell_loop(
      &MatrixFreeVms<dim>::diagonal_cells, this, dst_mf, src_mf, true);
    const unsigned int n = owned.n_elements();
    Assert(diagonal.locally_owned_size() == n, dealii::ExcInternalError());
    double *d = diagonal.begin();
    for (unsigned int i = 0; i < n; ++i)
      d[i] = dst_mf.local_element(i);
    for (unsigned int c = 0; c < constrained.size(); ++c)
      d[constrained[c]] = constrained_diagonal[c];
  }



  template <int dim>
  void
  MatrixFreeVms<dim>::diagonal_cells(
    const dealii::MatrixFree<dim, double> &data,
    Vector                                &dst,
    const Vector &,
    const std::pair<unsigned int, unsigned int> &range) const
  {
    VelocityEvaluation<dim>   velocity(data, 0, 0, 0);
    PressureEvaluation<dim>   pressure(data, 0, 0, dim);
    const VmsKernel<dim>      kernel(linearization.coefficients);
    const unsigned int        nv = velocity.dofs_per_cell;
    const unsigned int        np = pressure.dofs_per_cell;
    dealii::AlignedVector<VA> diagonal(nv + np);

    for (unsigned int batch = range.first; batch < range.second; ++batch)
      {
        velocity.reinit(batch);
        pressure.reinit(batch);
        const unsigned int n_cells =
          data.n_active_entries_per_cell_batch(batch);
        const auto first = first_points(batch);
        for (unsigned int j = 0; j < nv + np; ++j)
          {
            VA *vu = velocity.begin_dof_values();
            VA *vp = pressure.begin_dof_values();
            for (unsigned int i = 0; i < nv; ++i)
              vu[i] = i == j ? 1.0 : 0.0;
            for (unsigned int i = 0; i < np; ++i)
              vp[i] = nv + i == j ? 1.0 : 0.0;
            velocity.evaluate(values | gradients | hessians);
            pressure.evaluate(values | gradients);
            linearized_points(
              velocity, pressure, linearization, kernel, first, n_cells);
            velocity.integrate(values | gradients);
            pressure.integrate(values | gradients);
            diagonal[j] = j < nv ? velocity.begin_dof_values()[j] :
                                   pressure.begin_dof_values()[j - nv];
          }
        for (unsigned int i = 0; i < nv; ++i)
          velocity.begin_dof_values()[i] = diagonal[i];
        for (unsigned int i = 0; i < np; ++i)
          pressure.begin_dof_values()[i] = diagonal[nv + i];
        velocity.distribute_local_to_global(dst);
        pressure.distribute_local_to_global(dst);
      }
  }



  template <int dim>
  std::array<std::size_t, dealii::VectorizedArray<double>::size()>
  MatrixFreeVms<dim>::first_points(const unsigned int batch) const
  {
    std::array<std::size_t, n_lanes> first{};
    for (unsigned int l = 0;
         l < matrix_free.n_active_entries_per_cell_batch(batch);
         ++l)
      first[l] = matrix_free.get_cell_iterator(batch, l)->active_cell_index() *
                 matrix_free.get_n_q_points(0);
    return first;
  }



  template <int dim>
  std::size_t
  MatrixFreeVms<dim>::memory_consumption() const
  {
    std::size_t bytes = matrix_free.memory_consumption() +
                        src_mf.memory_consumption() +
                        dst_mf.memory_consumption();
    bytes += linearization.points.capacity() * sizeof(VmsPointTangent<dim>) +
             state_mf.memory_consumption() + rate_mf.memory_consumption() +
             mesh_mf.memory_consumption();
    return bytes;
  }



  template class MatrixFreeVms<2>;
  template class MatrixFreeVms<3>;
} // namespace valvefsi
