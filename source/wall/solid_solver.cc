#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/linear_algebra/newton_solver.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>
#include <valvefsi/wall/solid_solver.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace valvefsi
{
  namespace
  {
    /// s f(x) for the inhomogeneities of a load step
    template <int dim>
    class ScaledFunction : public dealii::Function<dim>
    {
    public:
      ScaledFunction(const dealii::Function<dim> &f, const double s)
        : dealii::Function<dim>(f.n_components)
        , f(f)
        , s(s)
      {}

      double
      value(const dealii::Point<dim> &p, const unsigned int c) const override
      {
        return s * f.value(p, c);
      }

      void
      vector_value(const dealii::Point<dim> &p,
                   dealii::Vector<double>   &v) const override
      {
        f.vector_value(p, v);
        v *= s;
      }

    private:
      const dealii::Function<dim> &f;
      const double                 s;
    };
  } // namespace



  template <int dim>
  SolidSolver<dim>::SolidSolver(const SceneContext<dim>     &context,
                                const WallParameters        &params,
                                const SolidMaterial<dim>    &material,
                                const WallBoundaryData<dim> &boundaries)
    : context(context)
    , params(params)
    , boundaries(boundaries)
    , degree(params.degree > 0 ? params.degree : 2)
    , body_force(std::make_unique<Expression<dim>>(params.body_force,
                                                   dim,
                                                   context.constants,
                                                   "Wall",
                                                   "Body force"))
    , cell_assembler(material,
                     params.density,
                     params.damping,
                     body_force->is_zero() ? nullptr : &body_force->function())
    , fe_scalar(degree)
    , fe(dealii::FE_Q<dim>(degree), dim)
    , reference_mapping(degree)
    , quadrature(degree + 1)
    , face_quadrature(degree + 1)
    , dofs(context.triangulation)
    , solver(params.linear)
  {}



  template <int dim>
  void
  SolidSolver<dim>::setup()
  {
    const MPI_Comm comm = context.mpi_communicator;
    dofs.distribute_dofs(fe);
    owned      = dofs.locally_owned_dofs();
    relevant   = dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    fixed_dofs = fixed_region_dofs<dim>(dofs,
                                        reference_mapping,
                                        boundaries,
                                        [](const auto) { return true; });
    make_constraints(context.time.start_time);

    solver.invalidate();
    reinit_distributed_matrix(
      matrix, dofs, zero_constraints, false, owned, relevant, comm);
    reinit_owned_vectors({&x,
                          &d_old,
                          &v_old,
                          &a_old,
                          &v_new,
                          &a_new,
                          &residual,
                          &update,
                          &previous,
                          &work},
                         owned,
                         comm);
    reinit_ghosted_vectors({&d_step, &v_step, &a_step, &d_current, &v_current},
                           owned,
                           relevant,
                           comm);
    std::vector<std::vector<bool>> modes;
    dealii::DoFTools::extract_constant_modes(dofs,
                                             dealii::ComponentMask(dim, true),
                                             modes);
    solver.set_constant_modes(modes, degree > 1);
  }



  template <int dim>
  void
  SolidSolver<dim>::make_constraints(const double time, const double scale)
  {
    dealii::AffineConstraints<double> hanging(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dofs, hanging);
    hanging.close();
    for (auto *c : {&zero_constraints, &nonzero_constraints})
      {
        c->clear();
        c->reinit(relevant);
        c->merge(hanging);
      }
    for (const auto &b : boundaries.displacement)
      {
        b.second->function().set_time(time);
        dealii::VectorTools::interpolate_boundary_values(
          reference_mapping,
          dofs,
          b.first,
          dealii::Functions::ZeroFunction<dim>(dim),
          zero_constraints);
        dealii::VectorTools::interpolate_boundary_values(
          reference_mapping,
          dofs,
          b.first,
          ScaledFunction<dim>(b.second->function(), scale),
          nonzero_constraints);
      }
    for (const auto i : fixed_dofs)
      for (auto *c : {&zero_constraints, &nonzero_constraints})
        if (c->can_store_line(i) && !c->is_constrained(i))
          c->add_line(i);
    if (!boundaries.slide.empty())
      for (auto *c : {&zero_constraints, &nonzero_constraints})
        dealii::VectorTools::compute_no_normal_flux_constraints(
          dofs, 0, boundaries.slide, *c, reference_mapping);
    zero_constraints.close();
    nonzero_constraints.close();
  }



  template <int dim>
  typename SolidSolver<dim>::Evaluation
  SolidSolver<dim>::evaluation(const TimeStepInfo *step) const
  {
    Evaluation e;
    e.d = &d_step;
    if (step == nullptr)
      {
        e.factors = {1.0, 0.0, 0.0, load_factor};
        e.time    = context.time.start_time;
        return e;
      }
    const auto  &s    = step->scheme;
    const double beta = s.beta;
    const double dt   = step->dt;
    e.v               = &v_step;
    e.a               = &a_step;
    e.factors.cd      = s.alpha_f;
    e.factors.cv      = s.alpha_f * s.gamma / (beta * dt);
    e.factors.ca      = s.alpha_m / (beta * dt * dt);
    e.time            = step->t_alpha_f();
    return e;
  }



  template <int dim>
  void
  SolidSolver<dim>::compute_fields(const TimeStepInfo *step)
  {
    if (step == nullptr)
      {
        d_step = x;
        return;
      }
    const auto  &s    = step->scheme;
    const double beta = s.beta;
    const double dt   = step->dt;
    // a_{n+1} = (d_{n+1} - d_n - dt v_n) / (beta dt^2)
    //           - (1 - 2 beta) / (2 beta) a_n
    a_new = x;
    a_new -= d_old;
    a_new.add(-dt, v_old);
    a_new *= 1.0 / (beta * dt * dt);
    a_new.add(-(1.0 - 2.0 * beta) / (2.0 * beta), a_old);
    // v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})
    v_new = v_old;
    v_new.add(dt * (1.0 - s.gamma), a_old, dt * s.gamma, a_new);

    work.equ(1.0 - s.alpha_f, d_old);
    work.add(s.alpha_f, x);
    d_step = work;
    work.equ(1.0 - s.alpha_f, v_old);
    work.add(s.alpha_f, v_new);
    v_step = work;
    work.equ(1.0 - s.alpha_m, a_old);
    work.add(s.alpha_m, a_new);
    a_step = work;
  }



  template <int dim>
  double
  SolidSolver<dim>::assemble(const Evaluation &ev,
                             const bool        with_matrix,
                             const dealii::AffineConstraints<double> *lifting)
  {
    const dealii::AffineConstraints<double> &constraints =
      lifting != nullptr ? *lifting : zero_constraints;
    dealii::Timer timer;
    if (with_matrix)
      matrix = 0;
    residual = 0;
    if (!body_force->is_zero())
      body_force->function().set_time(ev.time);
    for (const auto &t : boundaries.traction)
      t.second->function().set_time(ev.time);

    const unsigned int                       n_s = fe_scalar.n_dofs_per_cell();
    dealii::FEValues<dim>                    fv(reference_mapping,
                             fe_scalar,
                             quadrature,
                             dealii::update_values | dealii::update_gradients |
                               dealii::update_JxW_values |
                               dealii::update_quadrature_points);
    dealii::FEFaceValues<dim>                ffv(reference_mapping,
                                  fe_scalar,
                                  face_quadrature,
                                  dealii::update_values |
                                    dealii::update_JxW_values |
                                    dealii::update_quadrature_points);
    std::vector<std::array<double, dim + 1>> D(n_s), V(n_s), A(n_s);
    std::vector<double>        R(dim * n_s), K(dim * dim * n_s * n_s);
    const unsigned int         n = fe.n_dofs_per_cell();
    dealii::FullMatrix<double> local_matrix(n, n);
    dealii::Vector<double>     local_rhs(n), values(n);
    std::vector<dealii::types::global_dof_index> indices(n);
    dealii::Vector<double>                       t_values(dim);
    typename SolidCellAssembler<dim>::CellFields fields;
    fields.displacement = &D;
    fields.velocity     = ev.v != nullptr ? &V : nullptr;
    fields.acceleration = ev.a != nullptr ? &A : nullptr;

    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(indices);
          const auto gather =
            [&](const dealii::TrilinosWrappers::MPI::Vector *vec,
                std::vector<std::array<double, dim + 1>>    &out) {
              if (vec == nullptr)
                return;
              cell->get_dof_values(*vec, values);
              for (unsigned int i = 0; i < n; ++i)
                {
                  const auto ci            = fe.system_to_component_index(i);
                  out[ci.second][ci.first] = values[i];
                }
            };
          gather(ev.d, D);
          gather(ev.v, V);
          gather(ev.a, A);
          fv.reinit(
            static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
              cell));
          std::fill(R.begin(), R.end(), 0.0);
          if (with_matrix)
            std::fill(K.begin(), K.end(), 0.0);
          cell_assembler.add_cell(
            fv, fields, ev.factors, dim, with_matrix, R, K);

          if (cell->at_boundary())
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary())
                {
                  const auto it =
                    boundaries.traction.find(cell->face(f)->boundary_id());
                  if (it == boundaries.traction.end())
                    continue;
                  ffv.reinit(
                    static_cast<
                      typename dealii::Triangulation<dim>::cell_iterator>(cell),
                    f);
                  for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                    {
                      it->second->function().vector_value(
                        ffv.quadrature_point(q), t_values);
                      for (unsigned int i = 0; i < dim; ++i)
                        for (unsigned int a = 0; a < n_s; ++a)
                          R[i * n_s + a] -= ev.factors.load *
                                            ffv.shape_value(a, q) *
                                            t_values[i] * ffv.JxW(q);
                    }
                }

          for (unsigned int i = 0; i < n; ++i)
            {
              const auto ci = fe.system_to_component_index(i);
              local_rhs(i)  = -R[ci.first * n_s + ci.second];
              if (with_matrix)
                for (unsigned int j = 0; j < n; ++j)
                  {
                    const auto cj = fe.system_to_component_index(j);
                    local_matrix(i, j) =
                      K[((ci.first * dim + cj.first) * n_s + cj.second) * n_s +
                        ci.second];
                  }
            }
          if (with_matrix)
            constraints.distribute_local_to_global(local_matrix,
                                                   local_rhs,
                                                   indices,
                                                   matrix,
                                                   residual,
                                                   lifting != nullptr);
          else
            constraints.distribute_local_to_global(local_rhs,
                                                   indices,
                                                   residual);
        }
    if (with_matrix)
      matrix.compress(dealii::VectorOperation::add);
    residual.compress(dealii::VectorOperation::add);
    assembly_time += timer.wall_time();
    return residual.l2_norm();
  }



  /**
   * The wall problem of one step (or one load step) for the NewtonSolver.
   * The iterate is SolidSolver::x (d_{n+1}); v, a and the step-level fields
   * follow it in set_iterate(). The wall's residual vector holds -R, the
   * right-hand side of the update.
   */
  template <int dim>
  class SolidSolver<dim>::NewtonAdapter : public NewtonProblem
  {
  public:
    /// @p lifted_residual: the residual with the new boundary values put
    /// into the iterate (the reference of the relative tolerance of a
    /// lifted first iteration; 0: none).
    NewtonAdapter(SolidSolver<dim>   &wall,
                  const TimeStepInfo *step,
                  const double        lifted_residual)
      : wall(wall)
      , step(step)
      , lifted_residual(lifted_residual)
    {}

    std::string
    name() const override
    {
      return "wall";
    }

    double
    residual(const bool with_jacobian) override
    {
      return wall.assemble(wall.evaluation(step), with_jacobian);
    }

    double
    reference_norm(const double initial_residual) const override
    {
      return std::max(initial_residual, lifted_residual);
    }

    LinearSolve
    solve_for_update(const double tolerance,
                     const bool   first_iteration) override
    {
      dealii::Timer timer;
      const auto    lin = wall.solver.solve(
        wall.matrix, wall.update, wall.residual, first_iteration, tolerance);
      wall.solve_time += timer.wall_time();
      wall.zero_constraints.distribute(wall.update);
      return lin.newton_outcome();
    }

    void
    save_iterate() override
    {
      wall.previous = wall.x;
    }

    void
    set_iterate(const double alpha) override
    {
      wall.x = wall.previous;
      wall.x.add(alpha, wall.update);
      wall.compute_fields(step);
    }

  private:
    SolidSolver<dim>         &wall;
    const TimeStepInfo *const step;
    const double              lifted_residual;
  };



  template <int dim>
  SolveReport
  SolidSolver<dim>::newton(const TimeStepInfo *step, const bool lifted)
  {
    const bool verbose =
      context.verbosity >= 2 &&
      dealii::Utilities::MPI::this_mpi_process(context.mpi_communicator) == 0;
    SolveReport lifting; // the iteration counts of the lifted iteration
    double      r_lift = 0;
    if (lifted)
      {
        // The reference residual for the tolerance: with the new boundary
        // values put into the iterate.
        previous = x;
        nonzero_constraints.distribute(x);
        compute_fields(step);
        r_lift = assemble(evaluation(step), false);
        x      = previous;
        compute_fields(step);
        // The first iteration takes the boundary-value increment g - x as
        // inhomogeneous constraints of the Newton update: a smooth first
        // iterate instead of a boundary layer of huge strains.
        dealii::AffineConstraints<double> increment(relevant);
        for (const auto &line : nonzero_constraints.get_lines())
          {
            // x_k = sum c_j x_j + b: the update must make up the defect of
            // the current iterate, b - (x_k - sum c_j x_j)
            double defect = d_step(line.index);
            for (const auto &e : line.entries)
              defect -= e.second * d_step(e.first);
            increment.add_line(line.index);
            increment.add_entries(line.index, line.entries);
            increment.set_inhomogeneity(line.index,
                                        line.inhomogeneity - defect);
          }
        increment.close();
        assemble(evaluation(step), true, &increment);
        const auto lin = solver.solve(matrix, update, residual, true, 1e-12);
        lifting.linear_iterations += lin.iterations;
        increment.distribute(update);
        x += update;
        ++lifting.nonlinear_iterations;
      }
    if (verbose && lifted)
      std::cout << "    wall: |R| = " << std::scientific << std::setprecision(3)
                << r_lift << " with the new boundary values, before the "
                << "lifted first iteration" << std::endl;
    compute_fields(step);
    NewtonAdapter      problem(*this, step, r_lift);
    const NewtonSolver newton_solver(params.newton,
                                     ForcingTerm(solver.parameters()),
                                     verbose ? &std::cout : nullptr);
    SolveReport        report = newton_solver.solve(problem);
    report.nonlinear_iterations += lifting.nonlinear_iterations;
    report.linear_iterations += lifting.linear_iterations;
    report.initial_residual = problem.reference_norm(report.initial_residual);
    if (report.accepted)
      {
        d_current = x;
        if (step == nullptr)
          v_current = 0;
        else
          v_current = v_new;
      }
    return report;
  }



  template <int dim>
  void
  SolidSolver<dim>::initialize(const double t0)
  {
    Expression<dim> d0(params.initial_displacement,
                       dim,
                       context.constants,
                       "Wall",
                       "Initial displacement");
    Expression<dim> v0(params.initial_velocity,
                       dim,
                       context.constants,
                       "Wall",
                       "Initial velocity");
    d0.function().set_time(t0);
    v0.function().set_time(t0);
    dealii::VectorTools::interpolate(reference_mapping, dofs, d0.function(), x);
    dealii::VectorTools::interpolate(reference_mapping,
                                     dofs,
                                     v0.function(),
                                     v_old);
    make_constraints(t0);
    // (steady: the load steps bring in the boundary values through the
    // Newton updates)
    if (context.time.mode == TimeParameters::Mode::transient)
      nonzero_constraints.distribute(x);
    d_old     = x;
    d_current = x;
    v_current = v_old;
    a_old     = 0;
    if (context.time.mode == TimeParameters::Mode::transient)
      {
        // M a_0 = f - F_int(d_0) - damping: the equation of motion at t_0,
        // which is linear in a (one Newton step with d a/dx = 1).
        d_step = d_old;
        v_step = v_old;
        a_step = 0;
        Evaluation e;
        e.d       = &d_step;
        e.v       = &v_step;
        e.a       = &a_step;
        e.factors = {0.0, 0.0, 1.0, 1.0};
        e.time    = t0;
        assemble(e, true);
        solver.invalidate();
        solver.solve(matrix, a_old, residual, true, 1e-12);
        zero_constraints.distribute(a_old);
        solver.invalidate();
      }
    v_new = v_old;
    a_new = a_old;
  }



  template <int dim>
  SolveReport
  SolidSolver<dim>::solve_steady()
  {
    SolveReport total;
    for (unsigned int k = 1; k <= params.load_steps; ++k)
      {
        load_factor = static_cast<double>(k) / params.load_steps;
        make_constraints(context.time.start_time, load_factor);
        const SolveReport r = newton(nullptr, true);
        total.nonlinear_iterations += r.nonlinear_iterations;
        total.linear_iterations += r.linear_iterations;
        if (k == 1)
          total.initial_residual = r.initial_residual;
        total.final_residual = r.final_residual;
        total.converged      = r.converged;
        total.diverged       = r.diverged;
        total.accepted       = r.accepted;
        total.message        = r.message;
        if (!r.accepted)
          {
            if (params.load_steps > 1)
              total.message += " in load step " + std::to_string(k) + " of " +
                               std::to_string(params.load_steps);
            break;
          }
      }
    return total;
  }



  template <int dim>
  void
  SolidSolver<dim>::predict(const TimeStepInfo &step)
  {
    make_constraints(step.t_new);
    // constant acceleration: d = d_n + dt v_n + dt^2/2 a_n
    x = d_old;
    x.add(step.dt, v_old, 0.5 * step.dt * step.dt, a_old);
    nonzero_constraints.distribute(x);
  }



  template <int dim>
  SolveReport
  SolidSolver<dim>::solve_step(const TimeStepInfo &step)
  {
    return newton(&step, false);
  }



  template <int dim>
  void
  SolidSolver<dim>::accept_step()
  {
    d_old = x;
    v_old = v_new;
    a_old = a_new;
  }



  template <int dim>
  void
  SolidSolver<dim>::reject_step()
  {
    x         = d_old;
    d_current = d_old;
    v_current = v_old;
  }



  template <int dim>
  std::pair<double, double>
  SolidSolver<dim>::energies() const
  {
    const unsigned int                       n_s = fe_scalar.n_dofs_per_cell();
    const unsigned int                       n   = fe.n_dofs_per_cell();
    dealii::FEValues<dim>                    fv(reference_mapping,
                             fe_scalar,
                             quadrature,
                             dealii::update_values | dealii::update_gradients |
                               dealii::update_JxW_values);
    std::vector<std::array<double, dim + 1>> D(n_s), V(n_s);
    dealii::Vector<double>                   dv(n), vv(n);
    typename SolidCellAssembler<dim>::CellFields fields;
    fields.displacement = &D;
    fields.velocity     = &V;
    double W = 0, T = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_values(d_current, dv);
          cell->get_dof_values(v_current, vv);
          for (unsigned int i = 0; i < n; ++i)
            {
              const auto ci          = fe.system_to_component_index(i);
              D[ci.second][ci.first] = dv[i];
              V[ci.second][ci.first] = vv[i];
            }
          fv.reinit(
            static_cast<typename dealii::Triangulation<dim>::cell_iterator>(
              cell));
          const auto e = cell_assembler.cell_energies(fv, fields);
          W += e.first;
          T += e.second;
        }
    return {dealii::Utilities::MPI::sum(W, context.mpi_communicator),
            dealii::Utilities::MPI::sum(T, context.mpi_communicator)};
  }



  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  SolidSolver<dim>::displacement() const
  {
    return d_current;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  SolidSolver<dim>::velocity() const
  {
    return v_current;
  }

  template <int dim>
  const dealii::DoFHandler<dim> &
  SolidSolver<dim>::dof_handler() const
  {
    return dofs;
  }

  template <int dim>
  const dealii::Mapping<dim> &
  SolidSolver<dim>::mapping() const
  {
    return reference_mapping;
  }

  template <int dim>
  unsigned long long
  SolidSolver<dim>::n_dofs() const
  {
    return dofs.n_dofs();
  }



  template class SolidSolver<2>;
  template class SolidSolver<3>;
} // namespace valvefsi
