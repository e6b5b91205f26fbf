#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>

#include <valvefsi/fluid/fluid_assembler.h>
#include <valvefsi/fluid/matrix_free_vms.h>
#include <valvefsi/fluid/stabilization.h>
#include <valvefsi/fluid/vms_kernel.h>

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
    const ExpressionConstants                           &constants,
    const Discretization                                 discretization)
    : params(params)
    , mapping(mapping)
    , dof_handler(dof_handler)
    , boundary_conditions(boundary_conditions)
    , subcells(
        discretization == Discretization::q1_on_subcells ? params.degree : 1)
  {
    const unsigned int n_q = params.quadrature_points > 0 ?
                               params.quadrature_points :
                               params.degree + 1;
    if (subcells == 1)
      {
        fe_scalar       = std::make_unique<dealii::FE_Q<dim>>(params.degree);
        cell_quadrature = dealii::QGauss<dim>(n_q);
        face_quadrature = dealii::QGauss<dim - 1>(n_q);
      }
    else
      {
        // Q1 on the k^dim sub-cells whose vertices are the nodes of Q_k:
        // for k = 2 the nodes of FE_Q_iso_Q1(2) are those of FE_Q(2), in
        // the same order, so the DoF handler's unknowns are its
        // coefficients. Two Gauss points per sub-cell and direction, as for
        // Q1.
        Assert(params.degree == 2, dealii::ExcNotImplemented());
        fe_scalar = std::make_unique<dealii::FE_Q_iso_Q1<dim>>(subcells);
        cell_quadrature =
          dealii::QIterated<dim>(dealii::QGauss<1>(2), subcells);
        face_quadrature =
          dealii::QIterated<dim - 1>(dealii::QGauss<1>(2), subcells);
        Assert(fe_scalar->get_unit_support_points() ==
                 dealii::FE_Q<dim>(params.degree).get_unit_support_points(),
               dealii::ExcInternalError());
      }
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
  void
  FluidAssembler<dim>::add_cell_terms(const FluidCellTerms<dim> *term)
  {
    Assert(term != nullptr, dealii::ExcInternalError());
    cell_terms.push_back(term);
  }



  template <int dim>
  void
  FluidAssembler<dim>::clear_cell_terms()
  {
    cell_terms.clear();
  }



  template <int dim>
  dealii::Tensor<1, dim>
  FluidAssembler<dim>::cell_terms_force(const Fields  &fields,
                                        const Options &options) const
  {
    dealii::Tensor<1, dim> force;
    if (cell_terms.empty())
      return force;
    ScratchData scratch(*this, fields, options);
    update_local_indices(*fields.state);
    const unsigned int n_s = fe_scalar->n_dofs_per_cell();
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned() ||
            (wall != nullptr && wall->is_wall_cell(cell->material_id())))
          continue;
        bool acts = false;
        for (const auto *term : cell_terms)
          acts = acts || term->acts_on(cell);
        if (!acts)
          continue;
        gather_cell(cell, false, scratch);
        std::fill(scratch.Rv.begin(), scratch.Rv.end(), 0.0);
        scratch.fe_values.reinit(
          static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
            cell));
        add_extra_cell_terms(cell, options, false, scratch);
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int a = 0; a < n_s; ++a)
            force[c] += scratch.Rv[c * n_s + a];
      }
    return force;
  }



  template <int dim>
  std::vector<std::vector<unsigned int>>
  FluidAssembler<dim>::coupled_dof_groups() const
  {
    const auto        &fe = dof_handler.get_fe();
    const unsigned int n  = fe.n_dofs_per_cell();
    if (subcells == 1)
      {
        std::vector<unsigned int> all(n);
        for (unsigned int i = 0; i < n; ++i)
          all[i] = i;
        return {all};
      }
    // The DoFs whose node lies in the closed sub-cell, for each sub-cell.
    const auto  &points = fe.get_unit_support_points();
    unsigned int n_sub  = 1;
    for (unsigned int d = 0; d < dim; ++d)
      n_sub *= subcells;
    std::vector<std::vector<unsigned int>> groups(n_sub);
    const double                           h = 1.0 / subcells;
    for (unsigned int g = 0; g < n_sub; ++g)
      {
        dealii::Point<dim> lower;
        for (unsigned int d = 0, r = g; d < dim; ++d, r /= subcells)
          lower[d] = (r % subcells) * h;
        for (unsigned int i = 0; i < n; ++i)
          {
            bool inside = true;
            for (unsigned int d = 0; d < dim; ++d)
              inside = inside && points[i][d] > lower[d] - 1e-12 &&
                       points[i][d] < lower[d] + h + 1e-12;
            if (inside)
              groups[g].push_back(i);
          }
      }
    return groups;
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



  template <int dim>
  struct FluidAssembler<dim>::ScratchData
  {
    ScratchData(const FluidAssembler<dim> &assembler,
                const Fields              &fields,
                const Options             &options);

    const dealii::Mapping<dim> &mapping;
    dealii::FEValues<dim>       fe_values;
    dealii::FEFaceValues<dim>   fe_face_values;
    /// the wall cells' values on the reference configuration
    std::unique_ptr<dealii::FEValues<dim>> wall_values;
    LocalSystem<dim>                       local;
    VmsCoefficients                        kernel_coefficients;
    VmsKernel<dim>                         kernel;
    double                                 cf; ///< d u_{n+alpha_f}/d u_{n+1}
    bool                                   has_force;
    bool                                   has_scaling;
    /// the extra cell terms' factor on tau_M on the current cell
    double cell_scaling = 1;

    /// the ghosted vectors' local arrays (one layout for all)
    const double *state_data = nullptr;
    const double *rate_data  = nullptr;
    const double *mesh_data  = nullptr;
    const double *wall_data  = nullptr;

    std::vector<dealii::types::global_dof_index> dofs;
    // U[a][c]: coefficient of scalar shape function a in component c
    // (state, rate D, mesh velocity M, wall displacement W)
    std::vector<std::array<double, dim + 1>> U, D, M, W;

    // Shape functions at one point, with structure-of-arrays copies
    // (N * JxW and dN_k * JxW) and contiguous block storage K[c][d][b][a],
    // Rv[c][a] so that the innermost loops over the test functions a are
    // unit-stride and vectorize.
    std::vector<double>                  N;
    std::vector<Tensor<1, dim>>          dN;
    std::vector<Tensor<2, dim>>          HN;
    std::vector<double>                  Nw;
    std::array<std::vector<double>, dim> dNw;
    VmsShapes<dim>                       shapes;
    VmsPointValues<dim>                  point;
    VmsPointFluxes<dim>                  fluxes;
    std::vector<double>                  K;
    std::vector<double>                  Rv;
    dealii::Vector<double>               force_values;
    std::vector<double>                  Nf;
    std::vector<Tensor<1, dim>>          dNf;
  };



  namespace
  {
    VmsCoefficients
    vms_coefficients(const FluidParameters &params,
                     const double           cf,
                     const double           cm,
                     const double           dt)
    {
      VmsCoefficients c;
      c.rho         = params.density;
      c.mu          = params.viscosity;
      c.nu          = c.mu / c.rho;
      c.cf          = cf;
      c.cm          = cm;
      c.Ct_over_dt2 = dt > 0 ? params.stabilization.C_t / (dt * dt) : 0.0;
      c.C_I         = params.stabilization.C_I;
      c.C_c         = params.stabilization.C_c;
      c.cross       = params.stabilization.cross_terms;
      c.reynolds    = params.stabilization.reynolds_stress;
      c.tau_bar_on  = params.stabilization.tau_bar_term;
      return c;
    }
  } // namespace



  template <int dim>
  FluidAssembler<dim>::ScratchData::ScratchData(
    const FluidAssembler<dim> &assembler,
    const Fields              &fields,
    const Options             &options)
    : mapping(options.mapping != nullptr ? *options.mapping : assembler.mapping)
    , fe_values(mapping,
                *assembler.fe_scalar,
                assembler.cell_quadrature,
                dealii::update_values | dealii::update_gradients |
                  dealii::update_hessians | dealii::update_JxW_values |
                  dealii::update_quadrature_points |
                  dealii::update_inverse_jacobians)
    , fe_face_values(mapping,
                     *assembler.fe_scalar,
                     assembler.face_quadrature,
                     dealii::update_values | dealii::update_gradients |
                       dealii::update_JxW_values |
                       dealii::update_quadrature_points |
                       dealii::update_normal_vectors |
                       dealii::update_inverse_jacobians)
    , local(assembler.fe_scalar->n_dofs_per_cell())
    , kernel_coefficients(
        vms_coefficients(assembler.params, options.cf, options.cm, options.dt))
    , kernel(kernel_coefficients)
    , cf(options.cf)
    , has_force(!assembler.body_force->is_zero())
    , has_scaling(assembler.scaling->text() != "1")
    , force_values(dim)
  {
    const auto            &fe  = assembler.dof_handler.get_fe();
    const unsigned int     n_s = assembler.fe_scalar->n_dofs_per_cell();
    constexpr unsigned int n_c = dim + 1;
    for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
      {
        const auto ci                    = fe.system_to_component_index(i);
        local.index[ci.first][ci.second] = i;
      }
    if (assembler.wall != nullptr)
      {
        wall_values = std::make_unique<dealii::FEValues<dim>>(
          *assembler.reference_mapping,
          *assembler.fe_scalar,
          assembler.cell_quadrature,
          dealii::update_values | dealii::update_gradients |
            dealii::update_JxW_values | dealii::update_quadrature_points);
        W.resize(n_s);
      }
    dofs.resize(fe.n_dofs_per_cell());
    U.resize(n_s);
    D.resize(n_s);
    M.resize(n_s);
    N.resize(n_s);
    dN.resize(n_s);
    HN.resize(n_s);
    Nw.resize(n_s);
    for (auto &v : dNw)
      v.resize(n_s);
    K.resize(n_c * n_c * n_s * n_s);
    Rv.resize(n_c * n_s);
    Nf.resize(n_s);
    dNf.resize(n_s);
    shapes.n_s = n_s;
    shapes.N   = N.data();
    shapes.dN  = dN.data();
    shapes.HN  = HN.data();
    shapes.Nw  = Nw.data();
    for (unsigned int k = 0; k < dim; ++k)
      shapes.dNw[k] = dNw[k].data();

    const auto data = [](const dealii::TrilinosWrappers::MPI::Vector *v) {
      return v != nullptr ? v->trilinos_vector()[0] : nullptr;
    };
    state_data = data(fields.state);
    rate_data  = data(fields.rate);
    mesh_data  = data(fields.mesh_velocity);
    wall_data  = data(fields.wall_displacement);
  }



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
    Assert(wall == nullptr || fields.wall_displacement != nullptr,
           dealii::ExcInternalError());
    Assert(fields.rate == nullptr ||
             fields.rate->trilinos_vector().Map().SameAs(
               fields.state->trilinos_vector().Map()),
           dealii::ExcInternalError());
    Assert(fields.mesh_velocity == nullptr ||
             fields.mesh_velocity->trilinos_vector().Map().SameAs(
               fields.state->trilinos_vector().Map()),
           dealii::ExcInternalError());
    const bool with_matrix = options.matrix && matrix != nullptr;
    if (with_matrix)
      *matrix = 0;
    residual = 0;

    ScratchData scratch(*this, fields, options);
    if (scratch.has_force)
      body_force->function().set_time(options.time);
    if (scratch.has_scaling)
      scaling->function().set_time(options.time);
    update_local_indices(*fields.state);
    MatrixFreeVms<dim> *const mf = options.matrix_free;
    Assert(mf == nullptr || (!with_matrix && wall == nullptr &&
                             cell_terms.empty() && options.mapping == nullptr &&
                             options.cell_filter == nullptr && subcells == 1),
           dealii::ExcInternalError());

    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        if (options.cell_filter != nullptr &&
            !(*options.cell_filter)[cell->active_cell_index()])
          continue;
        if (mf != nullptr && !cell->at_boundary())
          continue;
        const bool wall_cell =
          wall != nullptr && wall->is_wall_cell(cell->material_id());

        gather_cell(cell, wall_cell, scratch);
        if (with_matrix)
          std::fill(scratch.K.begin(), scratch.K.end(), 0.0);
        std::fill(scratch.Rv.begin(), scratch.Rv.end(), 0.0);
        if (wall_cell)
          assemble_wall_cell(cell, options, with_matrix, scratch);
        else if (mf == nullptr)
          {
            scratch.fe_values.reinit(
              static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
                cell));
            scratch.cell_scaling = 1;
            for (const auto *term : cell_terms)
              scratch.cell_scaling *= term->tau_m_scaling(cell);
            assemble_vms_cell(with_matrix, scratch);
            add_extra_cell_terms(cell, options, with_matrix, scratch);
          }
        blocks_to_local(with_matrix, scratch);
        if (cell->at_boundary() && !wall_cell)
          assemble_faces(cell, options, with_matrix, scratch);

        auto &local = scratch.local;
        if (with_matrix)
          constraints.distribute_local_to_global(
            local.matrix, local.residual, scratch.dofs, *matrix, residual);
        else
          constraints.distribute_local_to_global(local.residual,
                                                 scratch.dofs,
                                                 residual);
      }

    if (with_matrix)
      matrix->compress(dealii::VectorOperation::add);
    residual.compress(dealii::VectorOperation::add);

    if (mf != nullptr)
      {
        typename MatrixFreeVms<dim>::Fields mf_fields;
        mf_fields.state         = fields.state;
        mf_fields.rate          = fields.rate;
        mf_fields.mesh_velocity = fields.mesh_velocity;
        mf->add_cell_residual(scratch.kernel_coefficients,
                              mf_fields,
                              scratch.has_force ? &body_force->function() :
                                                  nullptr,
                              scratch.has_scaling ? &scaling->function() :
                                                    nullptr,
                              residual);
      }
  }



  template <int dim>
  void
  FluidAssembler<dim>::gather_cell(const CellIterator &cell,
                                   const bool          wall_cell,
                                   ScratchData        &s) const
  {
    const auto &fe = dof_handler.get_fe();
    cell->get_dof_indices(s.dofs);
    // Read the local values through the ghosted vectors' local indices
    // (all ghosted vectors of this DoF handler share one layout).
    const int *lid =
      &local_indices[cell->active_cell_index() * fe.n_dofs_per_cell()];
    for (unsigned int i = 0; i < s.dofs.size(); ++i)
      {
        const auto ci            = fe.system_to_component_index(i);
        s.U[ci.second][ci.first] = s.state_data[lid[i]];
        s.D[ci.second][ci.first] =
          s.rate_data != nullptr ? s.rate_data[lid[i]] : 0.0;
        s.M[ci.second][ci.first] =
          s.mesh_data != nullptr ? s.mesh_data[lid[i]] : 0.0;
      }
    if (wall_cell)
      for (unsigned int i = 0; i < s.dofs.size(); ++i)
        {
          const auto ci            = fe.system_to_component_index(i);
          s.W[ci.second][ci.first] = s.wall_data[lid[i]];
        }
  }



  namespace
  {
    /// G = (dxi/dx)^T (dxi/dx) for the parent element [-1,1]^dim, from
    /// deal.II's inverse Jacobian of the map from [0,1]^dim (Q1 iso Q_k:
    /// of the cell, not of its sub-cells).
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
  FluidAssembler<dim>::gather_point(const unsigned int q, ScratchData &s) const
  {
    const auto        &fv  = s.fe_values;
    const unsigned int n_s = s.N.size();
    for (unsigned int a = 0; a < n_s; ++a)
      {
        s.N[a]  = fv.shape_value(a, q);
        s.dN[a] = fv.shape_grad(a, q);
        s.HN[a] = fv.shape_hessian(a, q);
      }
    const double JxW = fv.JxW(q);
    for (unsigned int a = 0; a < n_s; ++a)
      {
        s.Nw[a] = s.N[a] * JxW;
        for (unsigned int k = 0; k < dim; ++k)
          s.dNw[k][a] = s.dN[a][k] * JxW;
      }

    // The fields at the point.
    auto &v = s.point;
    v       = VmsPointValues<dim>();
    for (unsigned int a = 0; a < n_s; ++a)
      {
        const auto  &U   = s.U[a];
        const auto  &HNa = s.HN[a];
        const double lap = dealii::trace(HNa);
        for (unsigned int i = 0; i < dim; ++i)
          {
            v.u[i] += U[i] * s.N[a];
            v.udot[i] += s.D[a][i] * s.N[a];
            v.uhat[i] += s.M[a][i] * s.N[a];
            for (unsigned int k = 0; k < dim; ++k)
              {
                v.grad_u[i][k] += U[i] * s.dN[a][k];
                // div(grad u + grad u^T) = lap u + grad div u
                v.visc[i] += U[k] * HNa[i][k];
              }
            v.visc[i] += U[i] * lap;
          }
        v.p += U[dim] * s.N[a];
        v.grad_p += U[dim] * s.dN[a];
      }
    if (s.has_force)
      {
        body_force->function().vector_value(fv.quadrature_point(q),
                                            s.force_values);
        for (unsigned int i = 0; i < dim; ++i)
          v.f[i] = s.force_values[i];
      }
    v.s =
      s.cell_scaling *
      (s.has_scaling ? scaling->function().value(fv.quadrature_point(q)) : 1.0);
    v.G = element_metric<dim>(fv.inverse_jacobian(q));
  }



  template <int dim>
  void
  FluidAssembler<dim>::assemble_vms_cell(const bool   with_matrix,
                                         ScratchData &s) const
  {
    for (unsigned int q = 0; q < cell_quadrature.size(); ++q)
      {
        gather_point(q, s);
        s.kernel.point_fluxes(s.point, s.fluxes);
        s.kernel.add_residual(s.fluxes, s.shapes, s.Rv.data());
        if (with_matrix)
          s.kernel.add_tangent(s.point, s.fluxes, s.shapes, s.K.data());
      }
  }



  template <int dim>
  void
  FluidAssembler<dim>::assemble_wall_cell(const CellIterator &cell,
                                          const Options      &options,
                                          const bool          with_matrix,
                                          ScratchData        &s) const
  {
    // The wall: d at t_{n+alpha_f}, v = u_{n+alpha_f}, a = the rate at
    // t_{n+alpha_m}, on the undeformed configuration.
    s.wall_values->reinit(
      static_cast<typename dealii::Triangulation<dim>::cell_iterator>(cell));
    typename ConformingRegionKernel<dim>::CellFields wf;
    wf.displacement = &s.W;
    wf.velocity     = &s.U;
    wf.acceleration = s.rate_data != nullptr ? &s.D : nullptr;
    wall->region_kernel().add_cell(*s.wall_values,
                                   wf,
                                   options.wall_factors,
                                   VmsKernel<dim>::n_c,
                                   with_matrix,
                                   s.Rv,
                                   s.K);
  }



  template <int dim>
  void
  FluidAssembler<dim>::add_extra_cell_terms(const CellIterator &cell,
                                            const Options      &options,
                                            const bool          with_matrix,
                                            ScratchData        &s) const
  {
    if (cell_terms.empty())
      return;
    typename FluidCellTerms<dim>::Cell data;
    data.cell          = cell;
    data.scalar_fe     = fe_scalar.get();
    data.mapping       = &s.mapping;
    data.fe_values     = &s.fe_values;
    data.dof_indices   = &s.dofs;
    data.system_index  = &s.local.index;
    data.state         = &s.U;
    data.rate          = s.rate_data != nullptr ? &s.D : nullptr;
    data.mesh_velocity = s.mesh_data != nullptr ? &s.M : nullptr;
    data.cf            = options.cf;
    data.cm            = options.cm;
    data.time          = options.time;
    data.n_s           = fe_scalar->n_dofs_per_cell();
    data.n_c           = VmsKernel<dim>::n_c;
    for (const auto *term : cell_terms)
      if (term->acts_on(cell))
        term->add_cell(data, with_matrix, s.Rv, s.K);
  }



  template <int dim>
  void
  FluidAssembler<dim>::blocks_to_local(const bool   with_matrix,
                                       ScratchData &s) const
  {
    constexpr unsigned int n_c   = VmsKernel<dim>::n_c;
    const unsigned int     n_s   = s.N.size();
    auto                  &local = s.local;
    if (with_matrix)
      local.matrix = 0;
    local.residual = 0;
    for (unsigned int ci = 0; ci < n_c; ++ci)
      for (unsigned int a = 0; a < n_s; ++a)
        local.res(ci, a) += s.Rv[ci * n_s + a];
    if (with_matrix)
      for (unsigned int ci = 0; ci < n_c; ++ci)
        for (unsigned int cj = 0; cj < n_c; ++cj)
          for (unsigned int b = 0; b < n_s; ++b)
            {
              const double *k = &s.K[((ci * n_c + cj) * n_s + b) * n_s];
              for (unsigned int a = 0; a < n_s; ++a)
                local(ci, a, cj, b) += k[a];
            }
  }



  template <int dim>
  void
  FluidAssembler<dim>::assemble_faces(const CellIterator &cell,
                                      const Options      &options,
                                      const bool          with_matrix,
                                      ScratchData        &s) const
  {
    for (const unsigned int f : cell->face_indices())
      {
        if (!cell->face(f)->at_boundary())
          continue;
        const auto id = cell->face(f)->boundary_id();
        if (options.skip_faces != nullptr && options.skip_faces->count(id))
          continue;
        const auto it = boundary_conditions.find(id);
        if (it == boundary_conditions.end())
          continue;
        if (!it->second->has_face_terms() &&
            it->second->backflow_coefficient() == 0)
          continue;
        s.fe_face_values.reinit(
          static_cast<typename dealii::Triangulation<dim>::cell_iterator>(cell),
          f);
        assemble_face(*it->second, with_matrix, s);
      }
  }



  template <int dim>
  void
  FluidAssembler<dim>::assemble_face(const FluidBoundaryCondition<dim> &bc,
                                     const bool   with_matrix,
                                     ScratchData &s) const
  {
    const auto        &fv       = s.fe_face_values;
    const unsigned int n_s      = s.Nf.size();
    const double       backflow = bc.backflow_coefficient();
    FacePointData<dim> data;
    data.N         = &s.Nf;
    data.dN        = &s.dNf;
    data.density   = params.density;
    data.viscosity = params.viscosity;
    data.cf        = s.cf;
    data.degree    = params.degree;
    for (unsigned int q = 0; q < face_quadrature.size(); ++q)
      {
        for (unsigned int a = 0; a < n_s; ++a)
          {
            s.Nf[a]  = fv.shape_value(a, q);
            s.dNf[a] = fv.shape_grad(a, q);
          }
        Tensor<1, dim> u, uhat;
        Tensor<2, dim> grad_u;
        double         p = 0;
        for (unsigned int a = 0; a < n_s; ++a)
          {
            for (unsigned int i = 0; i < dim; ++i)
              {
                u[i] += s.U[a][i] * s.Nf[a];
                uhat[i] += s.M[a][i] * s.Nf[a];
                for (unsigned int k = 0; k < dim; ++k)
                  grad_u[i][k] += s.U[a][i] * s.dNf[a][k];
              }
            p += s.U[a][dim] * s.Nf[a];
          }
        data.JxW               = fv.JxW(q);
        data.x                 = fv.quadrature_point(q);
        data.normal            = fv.normal_vector(q);
        data.u                 = u;
        data.a                 = u - uhat;
        data.grad_u            = grad_u;
        data.p                 = p;
        const Tensor<2, dim> G = element_metric<dim>(fv.inverse_jacobian(q));
        data.h_n = 2.0 / std::sqrt(data.normal * (G * data.normal));
        if (bc.has_face_terms())
          bc.assemble_face_point(data, s.local, with_matrix);
        if (backflow > 0)
          add_backflow_stabilization(data, backflow, s.local, with_matrix);
      }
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
