#include <valvefsi/core/input_error.h>
#include <valvefsi/fluid/fluid_component.h>
#include <valvefsi/geometry/mesh_generator_registry.h>

namespace valvefsi
{
  template <int dim>
  FluidComponent<dim>::FluidComponent(const SceneContext<dim> &context)
    : context(context)
  {}



  template <int dim>
  void
  FluidComponent<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                          const InputFile          &input)
  {
    FluidParameters::declare_parameters(prm, dim);
    prm.enter_subsection("Fluid");
    LinearSolverParameters::declare_parameters(prm);
    FluidFunctionalParameters::declare_parameters(prm, dim);
    prm.enter_subsection("Boundary conditions");
    for (const auto &name : names_to_declare(input))
      {
        prm.enter_subsection(name);
        declare_boundary_condition_parameters<dim>(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  std::string
  FluidComponent<dim>::name() const
  {
    return "fluid";
  }



  template <int dim>
  void
  FluidComponent<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    params.parse_parameters(prm);
    prm.enter_subsection("Fluid");
    linear_params.parse_parameters(prm,
                                   context.time.mode ==
                                     TimeParameters::Mode::steady);
    functional_params.parse_parameters(prm);
    prm.enter_subsection("Boundary conditions");
    for (const auto &name : context.boundary_names.names())
      {
        prm.enter_subsection(name);
        BoundaryConditionContext bc_context;
        bc_context.constants       = &context.constants;
        bc_context.section         = "Fluid/Boundary conditions/" + name;
        bc_context.input_directory = context.input_directory;
        bc_context.boundary_name   = name;
        bc_context.degree          = params.degree;
        bc_context.density         = params.density;
        bc_context.viscosity       = params.viscosity;
        auto bc =
          BoundaryConditionRegistry<dim>::instance().create(prm.get("Type"));
        bc->parse_parameters(prm, bc_context);
        bc->parse_common_parameters(prm, bc_context);
        for (const auto id :
             context.boundary_names.ids(name, bc_context.section, "Type"))
          by_id[id] = bc.get();
        conditions.push_back(std::move(bc));
        condition_names.push_back(name);
        prm.leave_subsection();
      }
    prm.leave_subsection();
    prm.leave_subsection();

    functional_evaluator =
      std::make_unique<FluidFunctionals<dim>>(functional_params,
                                              params,
                                              context.boundary_names,
                                              context.constants,
                                              context.mpi_communicator);
  }



  template <int dim>
  void
  FluidComponent<dim>::connect(const std::vector<Component<dim> *> &components)
  {
    for (auto *c : components)
      {
        if (auto *k = dynamic_cast<const MeshKinematics<dim> *>(c))
          kinematics = k;
        if (auto *w = dynamic_cast<const ConformingWall<dim> *>(c))
          wall = w;
        if (auto *t = dynamic_cast<const FluidCellTerms<dim> *>(c))
          cell_terms.push_back(t);
      }
    // ML's monolithic AMG does not converge with the immersed coupling's
    // reduced tau_M near the shell (thousands of GMRES iterations where
    // ILU needs a few): 'auto' is ILU then
    if (!cell_terms.empty() && linear_params.automatic_preconditioner)
      linear_params.preconditioner =
        LinearSolverParameters::Preconditioner::ilu;
  }



  template <int dim>
  void
  FluidComponent<dim>::setup()
  {
    // a mesh motion that never moves the mesh: the fixed-mesh path (its
    // degree is still checked, as for a moving mesh)
    if (kinematics != nullptr && !kinematics->moves())
      {
        check_mesh_degree(*kinematics, params.degree);
        kinematics = nullptr;
      }
    if (kinematics != nullptr)
      {
        geometry.reference = &kinematics->reference_mapping();
        geometry.current =
          &kinematics->mapping(MeshKinematics<dim>::Level::current);
        geometry.step = &kinematics->mapping(MeshKinematics<dim>::Level::step);
        geometry.kinematics = kinematics;
      }
    else
      {
        const unsigned int mapping_degree =
          context.mapping_degree > 0 ? context.mapping_degree : params.degree;
        // The mesh does not move: compute the mapping's support points
        // (from the manifolds of curved boundaries) once instead of on
        // every cell visit.
        mapping = std::make_unique<dealii::MappingQCache<dim>>(mapping_degree);
        mapping->initialize(dealii::MappingQ<dim>(mapping_degree),
                            context.triangulation);
        geometry.reference = geometry.current = geometry.step = mapping.get();
      }
    solver = std::make_unique<FluidSolver<dim>>(
      context, params, linear_params, geometry, by_id);
    solver->set_wall(wall);
    {
      dealii::TimerOutput::Scope scope(context.timer, "fluid: setup");
      solver->setup();
      for (const auto *t : cell_terms)
        solver->add_cell_terms(t);
      functional_evaluator->setup(*solver);
    }
    output = std::make_unique<FieldOutput<dim>>(context.output_directory,
                                                "fluid",
                                                context.output_format,
                                                context.mpi_communicator);
  }



  template <int dim>
  void
  FluidComponent<dim>::initialize(const double t0)
  {
    solver->initialize(t0);
  }



  template <int dim>
  SolveReport
  FluidComponent<dim>::solve_steady()
  {
    return solver->solve_steady();
  }



  template <int dim>
  SolveReport
  FluidComponent<dim>::predict(const TimeStepInfo &step)
  {
    solver->predict(step);
    return SolveReport();
  }



  template <int dim>
  SolveReport
  FluidComponent<dim>::solve_step(const TimeStepInfo &step)
  {
    return solver->solve_step(step);
  }



  template <int dim>
  void
  FluidComponent<dim>::accept_step(const TimeStepInfo &step)
  {
    solver->accept_step(step);
  }



  template <int dim>
  double
  FluidComponent<dim>::time_error_estimate(const TimeStepInfo &step) const
  {
    return solver->time_error_estimate(step);
  }



  template <int dim>
  void
  FluidComponent<dim>::reject_step()
  {
    solver->reject_step();
  }



  template <int dim>
  FunctionalValues
  FluidComponent<dim>::functionals(const TimeStepInfo &step)
  {
    dealii::TimerOutput::Scope scope(context.timer, "fluid: functionals");
    auto values = functional_evaluator->evaluate(*solver, step);
    for (unsigned int i = 0; i < conditions.size(); ++i)
      for (const auto &v : conditions[i]->functionals(condition_names[i]))
        values.push_back(v);
    return values;
  }



  template <int dim>
  void
  FluidComponent<dim>::write_output(const unsigned int output_index,
                                    const double       time,
                                    const std::string &suffix)
  {
    dealii::TimerOutput::Scope scope(context.timer, "fluid: output");
    std::vector<std::string>   names(dim, "velocity");
    names.emplace_back("pressure");
    output->write(solver->mapping(),
                  solver->dof_handler(),
                  solver->state(),
                  names,
                  output_index,
                  time,
                  suffix);
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  FluidComponent<dim>::n_dofs() const
  {
    return {{"fluid", solver ? solver->n_dofs() : 0ULL}};
  }



  template <int dim>
  std::string
  FluidComponent<dim>::description() const
  {
    const std::string k = std::to_string(params.degree);
    std::string       d =
      "velocity-pressure Q" + k + "/Q" + k + ", " +
      std::to_string(solver ? solver->n_dofs() : 0ULL) + " DoFs; " +
      (kinematics != nullptr ? "ALE on the moving mesh" : "fixed mesh");
    if (wall != nullptr)
      d += "; conforming wall: one velocity field on fluid and wall cells, " +
           std::to_string(solver ? solver->n_zero_dofs() : 0ULL) +
           " unknowns of no fluid cell (pressure; fixed region) held at "
           "zero";
    if (!cell_terms.empty())
      d += "; " + std::to_string(cell_terms.size()) + " immersed cell term(s)";
    d += "; linear solver: " +
         std::string(
           linear_params.solver == LinearSolverParameters::Solver::direct ?
             "direct" :
             "GMRES + " +
               LinearSolverParameters::name(linear_params.preconditioner));
    if (params.matrix_free)
      d += std::string(" on the matrix-free Jacobian (the matrix") +
           (params.q1_iso_preconditioner ? ", Q1 iso Q2," : "") +
           " only for the preconditioner)";
    return d;
  }



  template <int dim>
  std::map<std::string, double>
  FluidComponent<dim>::phase_times() const
  {
    return {{"fluid assembly", solver->assembly_time},
            {"fluid preconditioner setup", solver->linear_solver().setup_time},
            {"fluid linear solve", solver->linear_solver().solve_time}};
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  FluidComponent<dim>::counters() const
  {
    std::map<std::string, unsigned long long> c = {
      {"fluid preconditioner setups", solver->linear_solver().n_setups},
      {"fluid Jacobian assemblies", solver->n_jacobian_assemblies()}};
    // (only where there is one: p-multigrid with Coarse GMRES iterations)
    if (const auto n = solver->linear_solver().coarse_iterations; n > 0)
      c["fluid coarse GMRES iterations"] = n;
    // (only where a fresh ILU failed and was rebuilt with a larger shift)
    if (const auto n = solver->linear_solver().n_shift_increases; n > 0)
      c["fluid ILU shift increases"] = n;
    return c;
  }



  template <int dim>
  double
  FluidComponent<dim>::coupling_residual(const TimeStepInfo &step)
  {
    return solver->coupling_residual(step);
  }



  template <int dim>
  void
  FluidComponent<dim>::follow_geometry(const TimeStepInfo &step)
  {
    solver->follow_geometry(step);
  }



  template <int dim>
  const dealii::DoFHandler<dim> &
  FluidComponent<dim>::wall_dof_handler() const
  {
    return solver->dof_handler();
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidComponent<dim>::wall_displacement() const
  {
    return solver->wall_displacement();
  }

  template <int dim>
  const dealii::Mapping<dim> &
  FluidComponent<dim>::wall_reference_mapping() const
  {
    return *geometry.reference;
  }



  template <int dim>
  unsigned int
  FluidComponent<dim>::velocity_degree() const
  {
    return params.degree;
  }



  template <int dim>
  unsigned int
  FluidComponent<dim>::geometry_degree() const
  {
    return params.degree;
  }



  template <int dim>
  double
  FluidComponent<dim>::geometry_tolerance() const
  {
    // two orders below the Newton solver's relative tolerance: the geometry
    // error then moves the converged residual by about 1 % of what the
    // Newton iteration leaves (1e-10 with the default 1e-8)
    return 1e-2 * params.newton.relative_tolerance;
  }



  template <int dim>
  const dealii::DoFHandler<dim> &
  FluidComponent<dim>::immersed_dof_handler() const
  {
    return solver->dof_handler();
  }



  template <int dim>
  const dealii::Mapping<dim> &
  FluidComponent<dim>::immersed_mapping() const
  {
    return solver->step_mapping();
  }



  template <int dim>
  const dealii::Mapping<dim> &
  FluidComponent<dim>::immersed_reference_mapping() const
  {
    return *geometry.reference;
  }



  template <int dim>
  unsigned long
  FluidComponent<dim>::immersed_geometry_version() const
  {
    return solver->geometry_version();
  }



  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidComponent<dim>::immersed_state(
    const typename ImmersedFluid<dim>::Level level) const
  {
    return level == ImmersedFluid<dim>::Level::old ? solver->old_state() :
                                                     solver->state();
  }



  template <int dim>
  dealii::Tensor<1, dim>
  FluidComponent<dim>::immersed_force() const
  {
    return solver->cell_terms_force();
  }



  template class FluidComponent<2>;
  template class FluidComponent<3>;

  VALVEFSI_REGISTER_COMPONENT(
    FluidComponent,
    "fluid",
    "incompressible Navier-Stokes, ALE-VMS stabilized equal-order Q_k-Q_k "
    "elements (subsection Fluid).")
} // namespace valvefsi
