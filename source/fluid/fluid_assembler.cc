#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>

#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/fluid/stabilization.h>

namespace valvefsi
{
  using dealii::Tensor;

  template <int dim>
  FluidAssembler<dim>::FluidAssembler(
    const FluidParameters                               &params,
    const dealii::Mapping<dim>                          &mapping,
    const dealii::DoFHandler<dim>                       &dof_handler,
    const std::map<dealii::types::boundary_id,
                   const FluidBoundaryCondition<dim> *> &boundary_conditions,
    const ExpressionConstants                           &constants)
    : params(params)
    , mapping(mapping)
    , dof_handler(dof_handler)
    , boundary_conditions(boundary_conditions)
    , fe_scalar(params.degree)
    , cell_quadrature(params.quadrature_points > 0 ? params.quadrature_points :
                                                     params.degree + 1)
    , face_quadrature(params.quadrature_points > 0 ? params.quadrature_points :
                                                     params.degree + 1)
  {
    body_force = std::make_unique<Expression<dim>>(
      params.body_force, dim, constants, "Fluid", "Body force");
    scaling = std::make_unique<Expression<dim>>(params.stabilization.scaling,
                                                1,
                                                constants,
                                                "Fluid/Stabilization",
                                                "Scaling");
  }



  template <int dim>
  void
  FluidAssembler<dim>::set_wall(const ConformingWall<dim>  *wall,
                                const dealii::Mapping<dim> *reference)
  {
    this->wall        = wall;
    reference_mapping = reference;
  }



  template <int dim>
  const dealii::Quadrature<dim> &
  FluidAssembler<dim>::quadrature() const
  {
    return cell_quadrature;
  }



  template <int dim>
  void
  FluidAssembler<dim>::update_local_indices(
    const dealii::TrilinosWrappers::MPI::Vector &ghosted) const
  {
    const auto &map = ghosted.trilinos_vector().Map();
    if (indexed_cells == dof_handler.get_triangulation().n_active_cells() &&
        indexed_dofs == dof_handler.n_dofs() &&
        indexed_local == map.NumMyElements())
      {
        Assert(local_indices_map == nullptr || map.SameAs(*local_indices_map),
               dealii::ExcInternalError());
        return;
      }
    const unsigned int dpc = dof_handler.get_fe().n_dofs_per_cell();
    local_indices.assign(dof_handler.get_triangulation().n_active_cells() * dpc,
                         -1);
    std::vector<dealii::types::global_dof_index> dofs(dpc);
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dpc; ++i)
            {
              const int l = map.LID(static_cast<long long>(dofs[i]));
              Assert(l >= 0, dealii::ExcInternalError());
              local_indices[cell->active_cell_index() * dpc + i] = l;
            }
        }
    indexed_cells     = dof_handler.get_triangulation().n_active_cells();
    indexed_dofs      = dof_handler.n_dofs();
    indexed_local     = map.NumMyElements();
    local_indices_map = &map;
  }



  namespace
  {
    /// G = (dxi/dx)^T (dxi/dx) for the parent element [-1,1]^dim, from
    /// deal.II's inverse Jacobian of the map from [0,1]^dim.
    template <int dim>
    inline Tensor<2, dim>
    element_metric(const dealii::DerivativeForm<1, dim, dim> &inverse_jacobian)
    {
      Tensor<2, dim> G;
      for (unsigned int k = 0; k < dim; ++k)
        for (unsigned int l = 0; l < dim; ++l)
          {
            double s = 0;
            for (unsigned int m = 0; m < dim; ++m)
              s += inverse_jacobian[m][k] * inverse_jacobian[m][l];
            G[k][l] = 4.0 * s;
          }
      return G;
    }
  } // namespace



  template <int dim>
  void
  FluidAssembler<dim>::assemble(
    const Fields                            &fields,
    const Options                           &options,
    const dealii::AffineConstraints<double> &constraints,
    dealii::TrilinosWrappers::SparseMatrix  *matrix,
    dealii::TrilinosWrappers::MPI::Vector   &residual) const
  {
    Assert(fields.state != nullptr, dealii::ExcInternalError());
    const bool with_matrix = options.matrix && matrix != nullptr;
    if (with_matrix)
      *matrix = 0;
    residual = 0;

    const auto                 &fe  = dof_handler.get_fe();
    const unsigned int          n_s = fe_scalar.n_dofs_per_cell();
    const unsigned int          n_q = cell_quadrature.size();
    const dealii::Mapping<dim> &mapping =
      options.mapping != nullptr ? *options.mapping : this->mapping;

    dealii::FEValues<dim>     fe_values(mapping,
                                    fe_scalar,
                                    cell_quadrature,
                                    dealii::update_values |
                                      dealii::update_gradients |
                                      dealii::update_hessians |
                                      dealii::update_JxW_values |
                                      dealii::update_quadrature_points |
                                      dealii::update_inverse_jacobians);
    dealii::FEFaceValues<dim> fe_face_values(
      mapping,
      fe_scalar,
      face_quadrature,
      dealii::update_values | dealii::update_gradients |
        dealii::update_JxW_values | dealii::update_quadrature_points |
        dealii::update_normal_vectors | dealii::update_inverse_jacobians);

    std::unique_ptr<dealii::FEValues<dim>> wall_values;
    if (wall != nullptr)
      wall_values = std::make_unique<dealii::FEValues<dim>>(
        *reference_mapping,
        fe_scalar,
        cell_quadrature,
        dealii::update_values | dealii::update_gradients |
          dealii::update_JxW_values | dealii::update_quadrature_points);
    std::vector<std::array<double, dim + 1>> W;

    LocalSystem<dim> local(n_s);
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto ci                    = fe.system_to_component_index(i);
        local.index[ci.first][ci.second] = i;
      }

    const double rho = params.density;
    const double mu  = params.viscosity;
    const double nu  = mu / rho;
    const double cf  = options.cf;
    const double cm  = options.cm;
    const double Ct_over_dt2 =
      options.dt > 0 ? params.stabilization.C_t / (options.dt * options.dt) :
                       0.0;
    const double C_I         = params.stabilization.C_I;
    const bool   cross       = params.stabilization.cross_terms;
    const bool   reynolds    = params.stabilization.reynolds_stress;
    const bool   tau_bar_on  = params.stabilization.tau_bar_term;
    const bool   has_force   = !body_force->is_zero();
    const bool   has_scaling = scaling->text() != "1";
    if (has_force)
      body_force->function().set_time(options.time);
    if (has_scaling)
      scaling->function().set_time(options.time);

    std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::vector<double> state_values(fe.n_dofs_per_cell());
    std::vector<double> rate_values(fe.n_dofs_per_cell());
    std::vector<double> mesh_values(fe.n_dofs_per_cell());
    // U[c][a]: coefficient of scalar shape function a in component c
    std::vector<std::array<double, dim + 1>> U(n_s), D(n_s), M(n_s);

    std::vector<double>         N(n_s);
    std::vector<Tensor<1, dim>> dN(n_s);
    std::vector<Tensor<2, dim>> HN(n_s);
    // Structure-of-arrays copies (N * JxW and dN_k * JxW) and contiguous
    // block storage K[c][d][b][a], R[c][a] so that the innermost loops over
    // the test functions a are unit-stride and vectorize.
    constexpr unsigned int               n_c = dim + 1;
    std::vector<double>                  Nw(n_s);
    std::array<std::vector<double>, dim> dNw;
    for (auto &v : dNw)
      v.resize(n_s);
    std::vector<double>         K(n_c * n_c * n_s * n_s);
    std::vector<double>         Rv(n_c * n_s);
    dealii::Vector<double>      force_values(dim);
    std::vector<double>         Nf(n_s);
    std::vector<Tensor<1, dim>> dNf(n_s);

    update_local_indices(*fields.state);
    const double *state_data = (*fields.state).trilinos_vector()[0];
    const double *rate_data =
      fields.rate != nullptr ? (*fields.rate).trilinos_vector()[0] : nullptr;
    const double *mesh_data = fields.mesh_velocity != nullptr ?
                                (*fields.mesh_velocity).trilinos_vector()[0] :
                                nullptr;
    const double *wall_data =
      fields.wall_displacement != nullptr ?
        (*fields.wall_displacement).trilinos_vector()[0] :
        nullptr;
    Assert(wall == nullptr || wall_data != nullptr, dealii::ExcInternalError());
    if (wall != nullptr)
      W.resize(n_s);
    Assert(fields.rate == nullptr ||
             fields.rate->trilinos_vector().Map().SameAs(
               fields.state->trilinos_vector().Map()),
           dealii::ExcInternalError());
    Assert(fields.mesh_velocity == nullptr ||
             fields.mesh_velocity->trilinos_vector().Map().SameAs(
               fields.state->trilinos_vector().Map()),
           dealii::ExcInternalError());

    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        if (options.cell_filter != nullptr &&
            !(*options.cell_filter)[cell->active_cell_index()])
          continue;

        cell->get_dof_indices(dofs);
        // Read the local values through the ghosted vectors' local indices
        // (all ghosted vectors of this DoF handler share one layout).
        const int *lid =
          &local_indices[cell->active_cell_index() * fe.n_dofs_per_cell()];
        for (unsigned int i = 0; i < dofs.size(); ++i)
          state_values[i] = state_data[lid[i]];
        if (rate_data != nullptr)
          for (unsigned int i = 0; i < dofs.size(); ++i)
            rate_values[i] = rate_data[lid[i]];
        if (mesh_data != nullptr)
          for (unsigned int i = 0; i < dofs.size(); ++i)
            mesh_values[i] = mesh_data[lid[i]];
        for (unsigned int i = 0; i < dofs.size(); ++i)
          {
            const auto ci          = fe.system_to_component_index(i);
            U[ci.second][ci.first] = state_values[i];
            D[ci.second][ci.first] =
              fields.rate != nullptr ? rate_values[i] : 0.0;
            M[ci.second][ci.first] =
              fields.mesh_velocity != nullptr ? mesh_values[i] : 0.0;
          }

        if (with_matrix)
          local.matrix = 0;
        local.residual = 0;
        std::fill(Rv.begin(), Rv.end(), 0.0);
        if (with_matrix)
          std::fill(K.begin(), K.end(), 0.0);
        const bool wall_cell =
          wall != nullptr && wall->is_wall_cell(cell->material_id());
        if (wall_cell)
          {
            // The wall: d at t_{n+alpha_f}, v = u_{n+alpha_f}, a = the rate
            // at t_{n+alpha_m}, on the undeformed configuration.
            for (unsigned int i = 0; i < dofs.size(); ++i)
              {
                const auto ci          = fe.system_to_component_index(i);
                W[ci.second][ci.first] = wall_data[lid[i]];
              }
            wall_values->reinit(
              static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
                cell));
            typename ConformingRegionKernel<dim>::CellFields wf;
            wf.displacement = &W;
            wf.velocity     = &U;
            wf.acceleration = fields.rate != nullptr ? &D : nullptr;
            wall->region_kernel().add_cell(
              *wall_values, wf, options.wall_factors, n_c, with_matrix, Rv, K);
          }
        else
          fe_values.reinit(
            static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
              cell));

        for (unsigned int q = 0; q < (wall_cell ? 0 : n_q); ++q)
          {
            for (unsigned int a = 0; a < n_s; ++a)
              {
                N[a]  = fe_values.shape_value(a, q);
                dN[a] = fe_values.shape_grad(a, q);
                HN[a] = fe_values.shape_hessian(a, q);
              }
            const double JxW = fe_values.JxW(q);
            for (unsigned int a = 0; a < n_s; ++a)
              {
                Nw[a] = N[a] * JxW;
                for (unsigned int k = 0; k < dim; ++k)
                  dNw[k][a] = dN[a][k] * JxW;
              }

            // Solution at the quadrature point.
            Tensor<1, dim> u, udot, uhat, grad_p, visc;
            Tensor<2, dim> grad_u;
            double         p = 0;
            for (unsigned int a = 0; a < n_s; ++a)
              {
                const double lap = dealii::trace(HN[a]);
                for (unsigned int i = 0; i < dim; ++i)
                  {
                    u[i] += U[a][i] * N[a];
                    udot[i] += D[a][i] * N[a];
                    uhat[i] += M[a][i] * N[a];
                    for (unsigned int k = 0; k < dim; ++k)
                      {
                        grad_u[i][k] += U[a][i] * dN[a][k];
                        // div(grad u + grad u^T) = lap u + grad div u
                        visc[i] += U[a][k] * HN[a][i][k];
                      }
                    visc[i] += U[a][i] * lap;
                  }
                p += U[a][dim] * N[a];
                grad_p += U[a][dim] * dN[a];
              }
            Tensor<1, dim> f;
            if (has_force)
              {
                body_force->function().vector_value(
                  fe_values.quadrature_point(q), force_values);
                for (unsigned int i = 0; i < dim; ++i)
                  f[i] = force_values[i];
              }
            const double s =
              has_scaling ?
                scaling->function().value(fe_values.quadrature_point(q)) :
                1.0;

            const Tensor<1, dim> adv = u - uhat;
            const Tensor<2, dim> G =
              element_metric<dim>(fe_values.inverse_jacobian(q));
            const double tau_m =
              compute_tau_m<dim>(adv, G, nu, Ct_over_dt2, C_I, s);
            const double tau_c =
              1.0 / (params.stabilization.C_c * tau_m * dealii::trace(G));

            const Tensor<1, dim> r_m =
              rho * (udot + grad_u * adv - f) + grad_p - mu * visc;
            const double         div_u = dealii::trace(grad_u);
            const Tensor<1, dim> vp    = -tau_m / rho * r_m;   // u'
            const double         pp    = -rho * tau_c * div_u; // p'
            const double         vGv   = vp * (G * vp);
            // (taubar vanishes with u'; below 1e-200 it is left out to
            // avoid overflow in its derivative)
            const double tau_bar =
              (tau_bar_on && vGv > 1e-200) ? 1.0 / std::sqrt(vGv) : 0.0;
            const Tensor<1, dim> grad_u_vp = grad_u * vp;

            // Residual: R_{i,a} = N_a A_i + dN_a . B_i,
            //           R_{p,a} = N_a div u - dN_a . u'
            Tensor<1, dim> A = rho * (udot + grad_u * adv - f);
            if (cross)
              A += rho * grad_u_vp;
            Tensor<2, dim> B = mu * (grad_u + dealii::transpose(grad_u));
            for (unsigned int i = 0; i < dim; ++i)
              {
                B[i][i] -= p + pp;
                for (unsigned int k = 0; k < dim; ++k)
                  {
                    B[i][k] -= rho * adv[k] * vp[i];
                    if (reynolds)
                      B[i][k] -= rho * vp[k] * vp[i];
                    if (tau_bar > 0)
                      B[i][k] += rho * tau_bar * vp[k] * grad_u_vp[i];
                  }
              }
            for (unsigned int i = 0; i < dim; ++i)
              {
                double *r = &Rv[i * n_s];
                for (unsigned int a = 0; a < n_s; ++a)
                  {
                    double v = Nw[a] * A[i];
                    for (unsigned int k = 0; k < dim; ++k)
                      v += dNw[k][a] * B[i][k];
                    r[a] += v;
                  }
              }
            {
              double *r = &Rv[dim * n_s];
              for (unsigned int a = 0; a < n_s; ++a)
                {
                  double v = Nw[a] * div_u;
                  for (unsigned int k = 0; k < dim; ++k)
                    v -= dNw[k][a] * vp[k];
                  r[a] += v;
                }
            }

            if (!with_matrix)
              continue;

            // Jacobian. Exact linearization, including the dependence of
            // tau_M, tau_C (through the advective velocity) and of taubar
            // (through u') on the unknowns.
            const double         tm_rho = tau_m / rho;
            const Tensor<1, dim> Ga     = G * adv;
            const Tensor<1, dim> Gvp    = G * vp;
            // d tau_M = -tau_M^3 / s^2 (G a) . d a
            const double dtau_factor = -tau_m * tau_m * tau_m / (s * s);
            const double tau_bar3    = tau_bar * tau_bar * tau_bar;

            // Contributions of one trial function, given the variations of
            // u' (dvp), p' (dpp), grad u u' (dg), taubar (dtb) and the
            // direct parts dA0, dB0.
            const auto add_trial = [&](const unsigned int    j,
                                       const unsigned int    b,
                                       const Tensor<1, dim> &dvp,
                                       const Tensor<1, dim> &dg,
                                       const double          dtb,
                                       Tensor<1, dim>        dA,
                                       Tensor<2, dim>        dB,
                                       const double          dC) {
              if (cross)
                dA += rho * dg;
              for (unsigned int i = 0; i < dim; ++i)
                for (unsigned int k = 0; k < dim; ++k)
                  {
                    dB[i][k] -= rho * adv[k] * dvp[i];
                    if (reynolds)
                      dB[i][k] -= rho * (dvp[k] * vp[i] + vp[k] * dvp[i]);
                    if (tau_bar > 0)
                      dB[i][k] +=
                        rho *
                        (dtb * vp[k] * grad_u_vp[i] +
                         tau_bar * (dvp[k] * grad_u_vp[i] + vp[k] * dg[i]));
                  }
              for (unsigned int i = 0; i < dim; ++i)
                {
                  double *k_ij = &K[((i * n_c + j) * n_s + b) * n_s];
                  for (unsigned int a = 0; a < n_s; ++a)
                    {
                      double v = Nw[a] * dA[i];
                      for (unsigned int k = 0; k < dim; ++k)
                        v += dNw[k][a] * dB[i][k];
                      k_ij[a] += v;
                    }
                }
              double *k_pj = &K[((dim * n_c + j) * n_s + b) * n_s];
              for (unsigned int a = 0; a < n_s; ++a)
                {
                  double v = Nw[a] * dC;
                  for (unsigned int k = 0; k < dim; ++k)
                    v -= dNw[k][a] * dvp[k];
                  k_pj[a] += v;
                }
            };

            for (unsigned int b = 0; b < n_s; ++b)
              {
                const double Nb     = N[b];
                const auto  &dNb    = dN[b];
                const auto  &HNb    = HN[b];
                const double lap_b  = dealii::trace(HNb);
                const double a_dNb  = adv * dNb;
                const double vp_dNb = vp * dNb;
                const double diag_rm =
                  rho * cm * Nb + rho * cf * a_dNb - cf * mu * lap_b;
                for (unsigned int j = 0; j < dim; ++j)
                  {
                    Tensor<1, dim> drm;
                    for (unsigned int i = 0; i < dim; ++i)
                      drm[i] = cf * (rho * Nb * grad_u[i][j] - mu * HNb[i][j]);
                    drm[j] += diag_rm;
                    const double         dtau_m = dtau_factor * cf * Nb * Ga[j];
                    const Tensor<1, dim> dvp =
                      (dtau_m / tau_m) * vp - tm_rho * drm;
                    const double dtau_c = -tau_c * dtau_m / tau_m;
                    const double dpp =
                      -rho * (dtau_c * div_u + tau_c * cf * dNb[j]);
                    Tensor<1, dim> dg = grad_u * dvp;
                    dg[j] += cf * vp_dNb;
                    const double dtb = -tau_bar3 * (Gvp * dvp);

                    Tensor<1, dim> dA;
                    for (unsigned int i = 0; i < dim; ++i)
                      dA[i] = rho * cf * Nb * grad_u[i][j];
                    dA[j] += rho * cm * Nb + rho * cf * a_dNb;

                    Tensor<2, dim> dB;
                    for (unsigned int k = 0; k < dim; ++k)
                      {
                        dB[j][k] += cf * mu * dNb[k];
                        dB[k][j] += cf * mu * dNb[k];
                        dB[k][k] -= dpp;
                      }
                    for (unsigned int i = 0; i < dim; ++i)
                      dB[i][j] -= rho * cf * Nb * vp[i]; // d a in SUPG
                    add_trial(j, b, dvp, dg, dtb, dA, dB, cf * dNb[j]);
                  }

                // pressure trial function
                const Tensor<1, dim> dvp = -tm_rho * dNb;
                const Tensor<1, dim> dg  = grad_u * dvp;
                const double         dtb = -tau_bar3 * (Gvp * dvp);
                Tensor<2, dim>       dB;
                for (unsigned int i = 0; i < dim; ++i)
                  dB[i][i] -= Nb;
                add_trial(dim, b, dvp, dg, dtb, Tensor<1, dim>(), dB, 0.0);
              }
          }

        for (unsigned int ci = 0; ci < n_c; ++ci)
          for (unsigned int a = 0; a < n_s; ++a)
            local.res(ci, a) += Rv[ci * n_s + a];
        if (with_matrix)
          for (unsigned int ci = 0; ci < n_c; ++ci)
            for (unsigned int cj = 0; cj < n_c; ++cj)
              for (unsigned int b = 0; b < n_s; ++b)
                {
                  const double *k = &K[((ci * n_c + cj) * n_s + b) * n_s];
                  for (unsigned int a = 0; a < n_s; ++a)
                    local(ci, a, cj, b) += k[a];
                }

        // Boundary terms (of the fluid's conditions, on fluid cells).
        if (cell->at_boundary() && !wall_cell)
          for (const unsigned int f : cell->face_indices())
            {
              if (!cell->face(f)->at_boundary())
                continue;
              const auto id = cell->face(f)->boundary_id();
              if (options.skip_faces != nullptr &&
                  options.skip_faces->count(id))
                continue;
              const auto it = boundary_conditions.find(id);
              if (it == boundary_conditions.end())
                continue;
              const double backflow = it->second->backflow_coefficient();
              if (!it->second->has_face_terms() && backflow == 0)
                continue;
              fe_face_values.reinit(
                static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
                  cell),
                f);
              FacePointData<dim> data;
              data.N         = &Nf;
              data.dN        = &dNf;
              data.density   = rho;
              data.viscosity = mu;
              data.cf        = cf;
              data.degree    = params.degree;
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                {
                  for (unsigned int a = 0; a < n_s; ++a)
                    {
                      Nf[a]  = fe_face_values.shape_value(a, q);
                      dNf[a] = fe_face_values.shape_grad(a, q);
                    }
                  Tensor<1, dim> u, uhat;
                  Tensor<2, dim> grad_u;
                  double         p = 0;
                  for (unsigned int a = 0; a < n_s; ++a)
                    {
                      for (unsigned int i = 0; i < dim; ++i)
                        {
                          u[i] += U[a][i] * Nf[a];
                          uhat[i] += M[a][i] * Nf[a];
                          for (unsigned int k = 0; k < dim; ++k)
                            grad_u[i][k] += U[a][i] * dNf[a][k];
                        }
                      p += U[a][dim] * Nf[a];
                    }
                  data.JxW    = fe_face_values.JxW(q);
                  data.x      = fe_face_values.quadrature_point(q);
                  data.normal = fe_face_values.normal_vector(q);
                  data.u      = u;
                  data.a      = u - uhat;
                  data.grad_u = grad_u;
                  data.p      = p;
                  const Tensor<2, dim> G =
                    element_metric<dim>(fe_face_values.inverse_jacobian(q));
                  data.h_n = 2.0 / std::sqrt(data.normal * (G * data.normal));
                  if (it->second->has_face_terms())
                    it->second->assemble_face_point(data, local, with_matrix);
                  if (backflow > 0)
                    add_backflow_stabilization(data,
                                               backflow,
                                               local,
                                               with_matrix);
                }
            }

        if (with_matrix)
          constraints.distribute_local_to_global(
            local.matrix, local.residual, dofs, *matrix, residual);
        else
          constraints.distribute_local_to_global(local.residual,
                                                 dofs,
                                                 residual);
      }

    if (with_matrix)
      matrix->compress(dealii::VectorOperation::add);
    residual.compress(dealii::VectorOperation::add);
  }



  template <int dim>
  void
  FluidAssembler<dim>::flow_rates(
    const Fields                                            &fields,
    const Options                                           &options,
    const dealii::AffineConstraints<double>                 &constraints,
    const bool                                               with_derivative,
    std::map<const FluidBoundaryCondition<dim> *, FlowRate> &result) const
  {
    std::map<dealii::types::boundary_id, const FluidBoundaryCondition<dim> *>
      coupled;
    for (const auto &b : boundary_conditions)
      if (b.second->needs_flow_rate())
        coupled[b.first] = b.second;
    if (coupled.empty())
      return;
    const dealii::Mapping<dim> &mapping =
      options.mapping != nullptr ? *options.mapping : this->mapping;
    const auto &owned = dof_handler.locally_owned_dofs();
    const auto  comm  = dof_handler.get_communicator();
    for (const auto &c : coupled)
      {
        auto &r     = result[c.second];
        r.flow_rate = 0;
        if (with_derivative)
          {
            if (r.derivative.size() != dof_handler.n_dofs())
              r.derivative.reinit(owned, comm);
            r.derivative = 0;
          }
      }
    const auto                                  &fe = dof_handler.get_fe();
    const unsigned int                           n  = fe.n_dofs_per_cell();
    dealii::FEFaceValues<dim>                    fv(mapping,
                                 fe,
                                 face_quadrature,
                                 dealii::update_values |
                                   dealii::update_normal_vectors |
                                   dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector     velocities(0);
    std::vector<Tensor<1, dim>>                  u(face_quadrature.size());
    std::vector<Tensor<1, dim>>                  uhat(face_quadrature.size());
    dealii::Vector<double>                       local(n);
    std::vector<dealii::types::global_dof_index> dofs(n);
    std::map<const FluidBoundaryCondition<dim> *, double> sums;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && cell->at_boundary())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto it = coupled.find(cell->face(f)->boundary_id());
              if (it == coupled.end())
                continue;
              fv.reinit(cell, f);
              fv[velocities].get_function_values(*fields.state, u);
              if (fields.mesh_velocity != nullptr)
                fv[velocities].get_function_values(*fields.mesh_velocity, uhat);
              double q_sum = 0;
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                q_sum += ((u[q] - (fields.mesh_velocity != nullptr ?
                                     uhat[q] :
                                     Tensor<1, dim>())) *
                          fv.normal_vector(q)) *
                         fv.JxW(q);
              sums[it->second] += q_sum;
              if (with_derivative)
                {
                  local = 0;
                  for (unsigned int i = 0; i < n; ++i)
                    for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                      local(i) += fv[velocities].value(i, q) *
                                  fv.normal_vector(q) * fv.JxW(q);
                  cell->get_dof_indices(dofs);
                  constraints.distribute_local_to_global(
                    local, dofs, result[it->second].derivative);
                }
            }
    for (auto &r : result)
      {
        r.second.flow_rate = dealii::Utilities::MPI::sum(sums[r.first], comm);
        if (with_derivative)
          r.second.derivative.compress(dealii::VectorOperation::add);
      }
  }



  template class FluidAssembler<2>;
  template class FluidAssembler<3>;
} // namespace valvefsi
