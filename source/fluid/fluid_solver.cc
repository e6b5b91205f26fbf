#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/point_list.h>
#include <valvefsi/coupling/dof_map.h>
#include <valvefsi/coupling/wall_dof_classification.h>
#include <valvefsi/fluid/fluid_solver.h>
#include <valvefsi/linear_algebra/newton_solver.h>
#include <valvefsi/linear_algebra/trilinos_setup.h>

#include <algorithm>
#include <cmath>

namespace valvefsi
{
  template <int dim>
  FluidSolver<dim>::FluidSolver(
    const SceneContext<dim>      &context,
    const FluidParameters        &params,
    const LinearSolverParameters &linear_params,
    const FluidGeometry<dim>     &geometry,
    const std::map<dealii::types::boundary_id, FluidBoundaryCondition<dim> *>
      &boundary_conditions)
    : context(context)
    , params(params)
    , geometry(geometry)
    , bcs(boundary_conditions)
    , fe(dealii::FE_Q<dim>(params.degree),
         dim,
         dealii::FE_Q<dim>(params.degree),
         1)
    , dofs(context.triangulation)
    , solver(linear_params)
  {
    for (const auto &b : bcs)
      const_bcs[b.first] = b.second;
  }



  template <int dim>
  void
  FluidSolver<dim>::setup()
  {
    distribute_dofs();
    if (wall != nullptr)
      classify_wall_dofs();
    has_pin = params.pressure_pin;
    if (has_pin)
      pinned_dof = find_pressure_pin();
    make_zero_constraints();
    check_input(params.matrix_free || !solver.two_level(),
                "Fluid/Linear solver",
                "Preconditioner",
                "'p-multigrid' smooths with the matrix-free operator; it "
                "needs Fluid/Jacobian operator = matrix-free.");
    fluid_assembler = std::make_unique<FluidAssembler<dim>>(
      params, *geometry.step, dofs, const_bcs, context.constants);
    fluid_assembler->set_wall(wall, geometry.reference);
    if (params.q1_iso_preconditioner)
      preconditioner_assembler = std::make_unique<FluidAssembler<dim>>(
        params,
        *geometry.step,
        dofs,
        const_bcs,
        context.constants,
        FluidAssembler<dim>::Discretization::q1_on_subcells);
    setup_system();

    constraints_time = -1e300;

    if (geometry.kinematics != nullptr)
      setup_mesh_velocity();
    if (params.matrix_free)
      setup_matrix_free();
  }



  template <int dim>
  void
  FluidSolver<dim>::setup_matrix_free()
  {
    const std::string entry = "Jacobian operator";
    check_input(solver.parameters().solver ==
                  LinearSolverParameters::Solver::gmres,
                "Fluid",
                entry,
                "'matrix-free' needs Fluid/Linear solver/Solver = gmres.");
    check_input(wall == nullptr,
                "Fluid",
                entry,
                "'matrix-free' applies the fluid cells' terms only; a scene "
                "with a conforming wall needs 'matrix'.");
    for (const auto &b : bcs)
      check_input(!b.second->face_terms_in_matrix(),
                  "Fluid",
                  entry,
                  "'matrix-free' applies no boundary terms; the Nitsche "
                  "condition or backflow stabilization on boundary " +
                    std::to_string(b.first) + " needs 'matrix'.");
    const unsigned int n_q_1d = static_cast<unsigned int>(
      std::lround(std::pow(fluid_assembler->quadrature().size(), 1.0 / dim)));
    matrix_free_vms  = std::make_unique<MatrixFreeVms<dim>>();
    matrix_free_q_1d = n_q_1d;
    // (a moving mesh's geometry is not there before the first step's:
    // update_mesh_velocity() initializes it then)
    if (geometry.kinematics == nullptr)
      matrix_free_vms->reinit(*geometry.step, dofs, zero_constraints, n_q_1d);
    preconditioner_residual.reinit(owned, context.mpi_communicator);
    if (multigrid())
      setup_coarse_level();
  }



  template <int dim>
  void
  FluidSolver<dim>::setup_coarse_level()
  {
    const std::string section = "Fluid/Linear solver";
    check_input(!params.q1_iso_preconditioner,
                section,
                "Preconditioner",
                "'p-multigrid' builds its own coarse matrix; it needs "
                "Fluid/Preconditioner matrix = Jacobian.");
    check_input(!has_pin,
                section,
                "Preconditioner",
                "'p-multigrid' does not support Fluid/Pressure constraint/"
                "Type = point (a pressure level fixed by no boundary); use "
                "ilu or amg.");
    check_input(params.degree > 1,
                section,
                "Preconditioner",
                "'p-multigrid' needs Fluid/Degree >= 2 (its coarse level is "
                "Q1).");
    coarse_level = std::make_unique<FluidCoarseLevel<dim>>(
      params, *geometry.step, dofs, const_bcs, context.constants);
    coarse_level->setup(
      [this](const dealii::DoFHandler<dim> &dh,
             const dealii::IndexSet &,
             dealii::AffineConstraints<double> &c) {
        add_update_constraints(c, dh);
      },
      zero_constraints);
    TwoLevelPreconditioner::Levels levels;
    auto                          *coarse = coarse_level.get();
    levels.restrict_to_coarse = [coarse](auto &dst, const auto &src) {
      coarse->restrict_to_coarse(dst, src);
    };
    levels.prolongate = [coarse](auto &dst, const auto &src) {
      coarse->prolongate(dst, src);
    };
    levels.diagonal = [this](auto &diagonal) {
      matrix_free_vms->compute_diagonal(diagonal);
    };
    levels.smoothing_operator = [this](auto &dst, const auto &src) {
      matrix_free_vms->vmult_first_derivatives(dst, src);
    };
    levels.fine_owned   = owned;
    levels.coarse_owned = coarse->locally_owned();
    levels.comm         = context.mpi_communicator;
    solver.set_two_level(levels, coarse->constant_modes());
  }



  template <int dim>
  const dealii::TrilinosWrappers::SparseMatrix &
  FluidSolver<dim>::jacobian_for_preconditioner(const TimeStepInfo *step)
  {
    // The current iterate's fields are in place (compute_fields ran in
    // set_iterate); the Newton residual must survive: assemble into a
    // separate vector.
    if (coarse_level != nullptr)
      {
        dealii::TimerOutput::Scope            scope(context.timer,
                                         "fluid: assemble Jacobian");
        dealii::Timer                         timer;
        typename FluidAssembler<dim>::Fields  fields;
        typename FluidAssembler<dim>::Options options;
        assembly_inputs(step, fields, options);
        const auto &matrix = coarse_level->assemble_jacobian(fields, options);
        ++n_jacobians;
        assembly_time += timer.wall_time();
        return matrix;
      }
    std::swap(residual, preconditioner_residual);
    assemble_matrix = true;
    assemble_residual(step, true);
    assemble_matrix = false;
    std::swap(residual, preconditioner_residual);
    matrix_free_vms->set_constrained_diagonal(jacobian);
    return jacobian;
  }



  template <int dim>
  void
  FluidSolver<dim>::distribute_dofs()
  {
    dofs.distribute_dofs(fe);
    dealii::DoFRenumbering::Cuthill_McKee(dofs);
    owned    = dofs.locally_owned_dofs();
    relevant = dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    const dealii::FEValuesExtractors::Scalar pressure(dim);
    owned_pressure =
      dealii::DoFTools::extract_dofs(dofs, fe.component_mask(pressure));
    pressure_local.clear();
    for (const auto i : owned_pressure)
      pressure_local.push_back(owned.index_within_set(i));

    hanging.clear();
    hanging.reinit(relevant);
    dealii::DoFTools::make_hanging_node_constraints(dofs, hanging);
    hanging.close();
  }



  template <int dim>
  void
  FluidSolver<dim>::classify_wall_dofs()
  {
    check_input(context.time.mode == TimeParameters::Mode::transient,
                "Time",
                "Mode",
                "a scene with a fluid and a wall is solved in time (the "
                "wall's displacement is integrated from the velocity); "
                "use Mode = transient and run to a steady state.");
    const WallDofClassification<dim> classification(dofs,
                                                    hanging,
                                                    *wall,
                                                    *geometry.reference,
                                                    owned,
                                                    relevant,
                                                    context.mpi_communicator);
    wall_zero_dofs   = classification.zero_dofs();
    n_wall_zero_dofs = dealii::Utilities::MPI::sum(
      static_cast<unsigned long long>(
        std::count_if(wall_zero_dofs.begin(),
                      wall_zero_dofs.end(),
                      [this](const auto i) { return owned.is_element(i); })),
      context.mpi_communicator);
    non_wall_local = classification.non_wall_owned_positions();

    // Boundaries without fluid faces belong to the wall: the fluid drops
    // its conditions there. Where there are fluid faces, the fluid's
    // condition holds and the wall's must be 'free'.
    std::vector<dealii::types::boundary_id> ids;
    for (const auto &b : bcs)
      ids.push_back(b.first);
    const std::vector<bool> has_fluid_face =
      classification.have_fluid_faces(ids);
    for (unsigned int k = 0; k < ids.size(); ++k)
      if (!has_fluid_face[k])
        {
          bcs.erase(ids[k]);
          const_bcs.erase(ids[k]);
        }
      else
        {
          const auto &data = wall->boundary_data();
          check_input(data.displacement.count(ids[k]) == 0 &&
                        data.slide.count(ids[k]) == 0,
                      "Wall/Boundary conditions/" +
                        context.boundary_names.name_of(ids[k]),
                      "Type",
                      "this boundary has faces of fluid cells, which "
                      "follow the fluid's condition; a wall condition "
                      "applies only to boundaries of wall cells alone "
                      "(leave it 'free').");
        }
  }



  template <int dim>
  dealii::types::global_dof_index
  FluidSolver<dim>::find_pressure_pin() const
  {
    // The pressure node closest to Fluid/Pressure constraint/Point.
    const dealii::Point<dim> target =
      parse_point<dim>(params.pressure_point,
                       "Fluid/Pressure constraint",
                       "Point");
    const dealii::FEValuesExtractors::Scalar                      pressure(dim);
    std::map<dealii::types::global_dof_index, dealii::Point<dim>> points;
    dealii::DoFTools::map_dofs_to_support_points(*geometry.reference,
                                                 dofs,
                                                 points,
                                                 fe.component_mask(pressure));
    // Candidates: owned pressure nodes that are not hanging. The choice
    // must not depend on the partition, so ties in the distance are
    // broken by the coordinates (not by DoF numbers).
    struct Candidate
    {
      double                          distance;
      std::array<double, dim>         x;
      dealii::types::global_dof_index dof;
    };
    const auto less = [](const Candidate &a, const Candidate &b) {
      const double tol = 1e-10 * (1.0 + std::abs(a.distance));
      if (std::abs(a.distance - b.distance) > tol)
        return a.distance < b.distance;
      for (unsigned int d = 0; d < dim; ++d)
        if (std::abs(a.x[d] - b.x[d]) > tol)
          return a.x[d] < b.x[d];
      return false;
    };
    Candidate best{std::numeric_limits<double>::max(), {}, 0};
    for (const auto &p : points)
      if (owned.is_element(p.first) && !hanging.is_constrained(p.first))
        {
          Candidate c{p.second.distance(target), {}, p.first};
          for (unsigned int d = 0; d < dim; ++d)
            c.x[d] = p.second[d];
          if (less(c, best))
            best = c;
        }
    const auto all =
      dealii::Utilities::MPI::all_gather(context.mpi_communicator, best);
    best = all[0];
    for (const auto &c : all)
      if (less(c, best))
        best = c;
    return best.dof;
  }



  template <int dim>
  void
  FluidSolver<dim>::make_zero_constraints()
  {
    // Hanging nodes, homogeneous strong velocities, slip, the wall's zero
    // lines and the pressure pin: the constraints of every Newton update.
    zero_constraints.clear();
    zero_constraints.reinit(relevant);
    zero_constraints.merge(hanging);
    add_update_constraints(zero_constraints, dofs);
    add_wall_constraints(zero_constraints);
    if (has_pin && relevant.is_element(pinned_dof) &&
        !zero_constraints.is_constrained(pinned_dof))
      zero_constraints.add_line(pinned_dof);
    zero_constraints.close();
  }



  template <int dim>
  void
  FluidSolver<dim>::add_update_constraints(
    dealii::AffineConstraints<double> &constraints,
    const dealii::DoFHandler<dim>     &dof_handler) const
  {
    if (&dof_handler != &dofs)
      dealii::DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    dealii::ComponentMask velocities(dim + 1, true);
    velocities.set(dim, false);
    for (const auto &b : bcs)
      if (b.second->strong_velocity() != nullptr)
        dealii::VectorTools::interpolate_boundary_values(
          *geometry.reference,
          dof_handler,
          b.first,
          dealii::Functions::ZeroFunction<dim>(dim + 1),
          constraints,
          velocities);
    add_slip_constraints(constraints, dof_handler);
  }



  template <int dim>
  void
  FluidSolver<dim>::setup_system()
  {
    const MPI_Comm comm = context.mpi_communicator;
    solver.invalidate(); // before the matrix it was built from changes
    jacobian_key.valid = false;
    // (Q1 iso Q2: the matrix is the preconditioner's, on the sub-cells'
    // pattern)
    const auto groups = preconditioner_assembler != nullptr ?
                          preconditioner_assembler->coupled_dof_groups() :
                          std::vector<std::vector<unsigned int>>();
    // (p-multigrid: no Q_k matrix at all; the coarse level has its own)
    if (!multigrid())
      reinit_distributed_matrix(jacobian,
                                dofs,
                                zero_constraints,
                                false,
                                owned,
                                relevant,
                                comm,
                                groups.empty() ? nullptr : &groups);
    reinit_owned_vectors({&iterate,
                          &old_solution,
                          &old_rate,
                          &old_pressure,
                          &new_rate,
                          &residual,
                          &update,
                          &work,
                          &previous,
                          &new_state,
                          &wall_d_old,
                          &wall_d_new},
                         owned,
                         comm);
    reinit_ghosted_vectors({&state_ghosted,
                            &rate_ghosted,
                            &output_state,
                            &output_rate,
                            &output_old,
                            &wall_d_step,
                            &wall_d_current},
                           owned,
                           relevant,
                           comm);

    std::vector<std::vector<bool>> modes;
    dealii::DoFTools::extract_constant_modes(
      dofs, dealii::ComponentMask(dim + 1, true), modes);
    solver.set_constant_modes(modes, params.degree > 1);
    solver.set_blocks(owned, owned_pressure, comm);
  }



  template <int dim>
  void
  check_mesh_degree(const MeshKinematics<dim> &kinematics,
                    const unsigned int         degree)
  {
    const unsigned int mesh_degree =
      kinematics.displacement_dof_handler().get_fe().degree;
    check_input(mesh_degree == degree,
                "Mesh motion",
                "Degree",
                "the mesh displacement has degree " +
                  std::to_string(mesh_degree) +
                  " but the fluid velocity degree " + std::to_string(degree) +
                  "; the mesh velocity must live in the velocity space "
                  "(set Degree = 0).");
  }



  template <int dim>
  void
  FluidSolver<dim>::setup_mesh_velocity()
  {
    check_mesh_degree(*geometry.kinematics, params.degree);
    const auto &mesh_dofs = geometry.kinematics->displacement_dof_handler();
    // The owned velocity DoFs and the mesh DoFs of the same component at
    // the same node (the pressure has no mesh counterpart).
    std::vector<unsigned int> components(dim + 1,
                                         dealii::numbers::invalid_unsigned_int);
    for (unsigned int d = 0; d < dim; ++d)
      components[d] = d;
    mesh_dof_map =
      DoFMap<dim>(dofs, mesh_dofs, components, owned, [](const auto &cell) {
        return cell->is_locally_owned();
      }).pairs();
    reinit_ghosted_vectors({&mesh_velocity_step, &mesh_velocity_new},
                           owned,
                           relevant,
                           context.mpi_communicator);
    mesh_version = 0;
  }



  template <int dim>
  void
  FluidSolver<dim>::make_constraints(const double time)
  {
    // Rebuild only if some strongly imposed value depends on time.
    // (on a moving mesh the nodes and the wall velocity change every step)
    bool time_dependent = geometry.kinematics != nullptr;
    for (const auto &b : bcs)
      time_dependent = time_dependent || b.second->is_time_dependent();
    if (constraints_time > -1e300 && !time_dependent)
      return;
    const dealii::FEValuesExtractors::Vector velocities(0);
    nonzero_constraints.clear();
    nonzero_constraints.reinit(relevant);
    nonzero_constraints.merge(hanging);
    for (const auto &b : bcs)
      if (b.second->strong_velocity() != nullptr)
        {
          b.second->set_time(time);
          std::map<dealii::types::global_dof_index, double> values;
          dealii::VectorTools::interpolate_boundary_values(
            *geometry.current,
            dofs,
            b.first,
            *b.second->strong_velocity(),
            values,
            fe.component_mask(velocities));
          // no-slip on a moving wall: the mesh velocity at the nodes
          if (b.second->follows_mesh() && geometry.kinematics != nullptr)
            for (auto &v : values)
              v.second = mesh_velocity_new[v.first];
          for (const auto &v : values)
            if (nonzero_constraints.can_store_line(v.first) &&
                !nonzero_constraints.is_constrained(v.first))
              {
                nonzero_constraints.add_line(v.first);
                nonzero_constraints.set_inhomogeneity(v.first, v.second);
              }
        }
    add_slip_constraints(nonzero_constraints, dofs);
    add_wall_constraints(nonzero_constraints);
    // (the pressure pin is not in these constraints: set_pin() sets its value)
    nonzero_constraints.close();
    constraints_time = time;
  }



  template <int dim>
  void
  FluidSolver<dim>::set_pin(const TimeStepInfo *step)
  {
    if (!has_pin)
      return;
    // The pin fixes p_{n+1} = 0 at the pin node. The unknown there is P, and
    // p_{n+1} = (P - (1 - alpha_f) p_n) / alpha_f, so P = (1 - alpha_f) p_n.
    if (owned.is_element(pinned_dof))
      iterate[pinned_dof] = step == nullptr ? 0.0 :
                                              (1.0 - step->scheme.alpha_f) *
                                                old_pressure[pinned_dof];
    iterate.compress(dealii::VectorOperation::insert);
  }



  template <int dim>
  void
  FluidSolver<dim>::add_slip_constraints(
    dealii::AffineConstraints<double> &constraints,
    const dealii::DoFHandler<dim>     &dof_handler) const
  {
    std::set<dealii::types::boundary_id> slip;
    for (const auto &b : bcs)
      if (b.second->no_normal_flux())
        slip.insert(b.first);
    // the wall's 'slide' in the same call (one normal per node)
    if (wall != nullptr)
      slip.insert(wall->boundary_data().slide.begin(),
                  wall->boundary_data().slide.end());
    if (!slip.empty())
      dealii::VectorTools::compute_no_normal_flux_constraints(
        dof_handler, 0, slip, constraints, *geometry.reference);
    std::set<dealii::types::boundary_id> tangential;
    for (const auto &b : bcs)
      if (b.second->zero_tangential_velocity())
        tangential.insert(b.first);
    if (!tangential.empty())
      {
        const dealii::Functions::ZeroFunction<dim> zero(dim);
        std::map<dealii::types::boundary_id, const dealii::Function<dim> *>
          functions;
        for (const auto id : tangential)
          functions[id] = &zero;
        dealii::VectorTools::compute_nonzero_tangential_flux_constraints(
          dof_handler,
          0,
          tangential,
          functions,
          constraints,
          *geometry.reference);
      }
  }



  template <int dim>
  void
  FluidSolver<dim>::set_wall(const ConformingWall<dim> *w)
  {
    wall = w;
  }



  template <int dim>
  void
  FluidSolver<dim>::add_wall_constraints(
    dealii::AffineConstraints<double> &constraints) const
  {
    if (wall == nullptr)
      return;
    const dealii::FEValuesExtractors::Vector velocities(0);
    const auto                              &data = wall->boundary_data();
    for (const auto &b : data.displacement) // 'fixed': no velocity
      dealii::VectorTools::interpolate_boundary_values(
        *geometry.reference,
        dofs,
        b.first,
        dealii::Functions::ZeroFunction<dim>(dim + 1),
        constraints,
        fe.component_mask(velocities));
    // ('slide' is part of add_slip_constraints)
    for (const auto i : wall_zero_dofs)
      if (constraints.can_store_line(i) && !constraints.is_constrained(i))
        constraints.add_line(i);
  }



  template <int dim>
  void
  FluidSolver<dim>::initialize(const double t0)
  {
    const std::string section = "Fluid/Initial conditions";
    // Check each part on its own first, so that errors name the entry.
    Expression<dim>(
      params.initial_velocity, dim, context.constants, section, "Velocity");
    Expression<dim>(
      params.initial_pressure, 1, context.constants, section, "Pressure");
    Expression<dim>(params.initial_velocity_rate,
                    dim,
                    context.constants,
                    section,
                    "Velocity time derivative");
    Expression<dim> initial(params.initial_velocity + ";" +
                              params.initial_pressure,
                            dim + 1,
                            context.constants,
                            section,
                            "Velocity");
    Expression<dim> initial_rate(params.initial_velocity_rate + "; 0",
                                 dim + 1,
                                 context.constants,
                                 section,
                                 "Velocity time derivative");
    initial.function().set_time(t0);
    initial_rate.function().set_time(t0);
    update_mesh_velocity();
    dealii::VectorTools::interpolate(*geometry.current,
                                     dofs,
                                     initial.function(),
                                     iterate);
    dealii::VectorTools::interpolate(*geometry.current,
                                     dofs,
                                     initial_rate.function(),
                                     old_rate);
    if (geometry.kinematics != nullptr &&
        context.time.mode != TimeParameters::Mode::steady)
      add_mesh_convection_to_rate(initial.function());
    hanging.distribute(iterate);
    hanging.distribute(old_rate);
    // The initial velocity satisfies the strongly imposed values at t0.
    make_constraints(t0);
    nonzero_constraints.distribute(iterate);
    old_solution  = iterate;
    old_pressure  = iterate;
    new_rate      = old_rate;
    output_state  = iterate;
    output_old    = iterate;
    output_rate   = old_rate;
    current_time  = t0;
    accepted_time = t0;
    if (context.time.adaptive)
      {
        time_error.reinit(pressure_local, context.time.error_velocity);
        time_error.add(iterate, t0);
      }
    // the initial flow rates start the state of Windkessel outflows
    state_ghosted = iterate;
    update_flow_rates(nullptr, false);
    for (auto &b : flow)
      const_cast<FluidBoundaryCondition<dim> *>(b.first)->initialize_state(
        b.second.flow_rate);
  }



  template <int dim>
  void
  FluidSolver<dim>::add_mesh_convection_to_rate(
    const dealii::Function<dim> &initial_velocity)
  {
    // The unknown rate is the time derivative at fixed referential
    // coordinates, d/dt u(x(X, t), t) = du/dt + (uhat . grad) u; the input
    // gives du/dt. The directional derivative of the initial velocity along
    // the mesh velocity at each node, by a central difference.
    const dealii::Quadrature<dim> nodes(fe.get_unit_support_points());
    dealii::FEValues<dim>         fv(*geometry.current,
                             fe,
                             nodes,
                             dealii::update_values |
                               dealii::update_quadrature_points);
    const dealii::FEValuesExtractors::Vector     velocities(0);
    std::vector<dealii::Tensor<1, dim>>          uhat(nodes.size());
    std::vector<dealii::types::global_dof_index> local(fe.n_dofs_per_cell());
    std::vector<bool> done(owned.n_elements(), false);
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fv.reinit(cell);
          fv[velocities].get_function_values(mesh_velocity_new, uhat);
          cell->get_dof_indices(local);
          const double h = cell->diameter();
          for (unsigned int q = 0; q < nodes.size(); ++q)
            {
              const auto ci = fe.system_to_component_index(q);
              if (ci.first >= dim || !owned.is_element(local[q]))
                continue;
              const auto l = owned.index_within_set(local[q]);
              if (done[l] || uhat[q].norm() == 0)
                continue;
              done[l]        = true;
              const double s = 1e-4 * h / uhat[q].norm();
              const auto  &x = fv.quadrature_point(q);
              old_rate[local[q]] +=
                (initial_velocity.value(x + s * uhat[q], ci.first) -
                 initial_velocity.value(x - s * uhat[q], ci.first)) /
                (2 * s);
            }
        }
    old_rate.compress(dealii::VectorOperation::insert);
  }



  template <int dim>
  void
  FluidSolver<dim>::update_mesh_velocity()
  {
    if (geometry.kinematics == nullptr ||
        (geometry.kinematics->version() == mesh_version &&
         (matrix_free_vms == nullptr || matrix_free_vms->initialized())))
      return;
    using Level = typename MeshKinematics<dim>::Level;
    for (const auto level : {Level::step, Level::current})
      {
        const auto &src = geometry.kinematics->velocity(level);
        for (const auto &m : mesh_dof_map)
          work[m.first] = src[m.second];
        work.compress(dealii::VectorOperation::insert);
        (level == Level::step ? mesh_velocity_step : mesh_velocity_new) = work;
      }
    // (the matrix-free cell terms keep their own copy of the geometry)
    if (matrix_free_vms != nullptr && matrix_free_vms->initialized())
      matrix_free_vms->update_mapping(*geometry.step);
    else if (matrix_free_vms != nullptr)
      matrix_free_vms->reinit(*geometry.step,
                              dofs,
                              zero_constraints,
                              matrix_free_q_1d);
    mesh_version = geometry.kinematics->version();
  }



  template <int dim>
  void
  FluidSolver<dim>::update_flow_rates(const TimeStepInfo *step,
                                      const bool          with_derivative)
  {
    bool any = false;
    for (const auto &b : bcs)
      any = any || b.second->needs_flow_rate();
    if (!any)
      return;
    typename FluidAssembler<dim>::Fields  fields;
    typename FluidAssembler<dim>::Options options;
    fields.state = &state_ghosted;
    if (geometry.kinematics != nullptr)
      fields.mesh_velocity =
        step != nullptr ? &mesh_velocity_step : &mesh_velocity_new;
    options.mapping = step != nullptr ? geometry.step : geometry.current;
    fluid_assembler->flow_rates(
      fields, options, zero_constraints, with_derivative, flow);
    if (with_derivative)
      low_rank.clear();
    const double cf = step != nullptr ? step->scheme.alpha_f : 1.0;
    for (auto &b : flow)
      {
        auto *bc = const_cast<FluidBoundaryCondition<dim> *>(b.first);
        bc->set_flow_rate(b.second.flow_rate);
        if (with_derivative && bc->flow_rate_stiffness() > 0)
          low_rank.push_back(
            {cf * bc->flow_rate_stiffness(), &b.second.derivative});
      }
  }



  template <int dim>
  void
  FluidSolver<dim>::compute_fields(const TimeStepInfo *step)
  {
    if (step == nullptr)
      {
        state_ghosted = iterate;
        return;
      }
    const auto  &s   = step->scheme;
    const double gdt = s.gamma * step->dt;
    // udot_{n+1} = (u_{n+1} - u_n) / (gamma dt) - (1 - gamma) / gamma udot_n
    new_rate = iterate;
    new_rate -= old_solution;
    new_rate *= 1.0 / gdt;
    new_rate.add(-(1.0 - s.gamma) / s.gamma, old_rate);
    for (const auto l : pressure_local) // the rate is a velocity rate only
      new_rate.begin()[l] = 0;

    // velocity at t_{n+alpha_f}, pressure unknown as is
    work.equ(1.0 - s.alpha_f, old_solution);
    work.add(s.alpha_f, iterate);
    {
      const double *it = iterate.begin();
      double       *w  = work.begin();
      for (const auto l : pressure_local)
        w[l] = it[l];
    }
    state_ghosted = work;

    // rate at t_{n+alpha_m}
    work.equ(1.0 - s.alpha_m, old_rate);
    work.add(s.alpha_m, new_rate);
    rate_ghosted = work;

    if (wall != nullptr)
      {
        // d_{n+1} = d_n + dt u_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1})
        const double beta = s.beta;
        const double dt   = step->dt;
        wall_d_new        = wall_d_old;
        wall_d_new.add(dt, old_solution, dt * dt * (0.5 - beta), old_rate);
        wall_d_new.add(dt * dt * beta, new_rate);
        for (const auto l : pressure_local)
          wall_d_new.begin()[l] = 0;
        for (const auto l : non_wall_local)
          wall_d_new.begin()[l] = 0;
        hanging.distribute(wall_d_new);
        work.equ(1.0 - s.alpha_f, wall_d_old);
        work.add(s.alpha_f, wall_d_new);
        wall_d_step = work;
      }
  }



  template <int dim>
  typename FluidSolver<dim>::JacobianKey
  FluidSolver<dim>::jacobian_key_of(const TimeStepInfo &step) const
  {
    return {true,
            step.scheme.alpha_f,
            step.scheme.alpha_m / (step.scheme.gamma * step.dt),
            tau_time_step(step.dt)};
  }



  template <int dim>
  void
  FluidSolver<dim>::assembly_inputs(
    const TimeStepInfo                    *step,
    typename FluidAssembler<dim>::Fields  &fields,
    typename FluidAssembler<dim>::Options &options)
  {
    fields.state = &state_ghosted;
    if (step != nullptr && geometry.kinematics != nullptr)
      fields.mesh_velocity = &mesh_velocity_step;
    if (step != nullptr)
      {
        fields.rate           = &rate_ghosted;
        const JacobianKey key = jacobian_key_of(*step);
        options.cf            = key.cf;
        options.cm            = key.cm;
        options.dt            = key.dt;
        options.time          = step->t_alpha_f();
        if (wall != nullptr)
          {
            const auto  &sc          = step->scheme;
            const double beta        = sc.beta;
            fields.wall_displacement = &wall_d_step;
            options.wall_factors.cd  = sc.alpha_f * beta * step->dt / sc.gamma;
            options.wall_factors.cv  = sc.alpha_f;
            options.wall_factors.ca  = options.cm;
            wall->set_time(options.time);
          }
      }
    else
      options.time = current_time;
    for (auto &b : bcs)
      if (b.second->has_face_terms())
        b.second->set_time(options.time);
  }



  template <int dim>
  double
  FluidSolver<dim>::assemble_residual(const TimeStepInfo *step,
                                      const bool          with_matrix)
  {
    // (matrix-free: the residual's cell terms are the matrix-free
    // evaluation's, which stores their linearization; the matrix is
    // assembled only for the preconditioner, when
    // jacobian_for_preconditioner() sets assemble_matrix, with the
    // element loop's residual)
    const bool matrix =
      with_matrix && (matrix_free_vms == nullptr || assemble_matrix);
    dealii::TimerOutput::Scope            scope(context.timer,
                                     matrix ? "fluid: assemble Jacobian" :
                                                         "fluid: assemble residual");
    dealii::Timer                         timer;
    typename FluidAssembler<dim>::Fields  fields;
    typename FluidAssembler<dim>::Options options;
    const bool                            preconditioner_only =
      matrix && preconditioner_assembler != nullptr;
    update_flow_rates(step, with_matrix);
    assembly_inputs(step, fields, options);
    options.matrix = matrix;
    if (matrix_free_vms != nullptr && !matrix)
      {
        // (its geometry follows the mesh in update_mesh_velocity())
        Assert(geometry.kinematics == nullptr ||
                 geometry.kinematics->version() == mesh_version,
               dealii::ExcInternalError());
        options.matrix_free = matrix_free_vms.get();
      }
    (preconditioner_only ? *preconditioner_assembler : *fluid_assembler)
      .assemble(fields,
                options,
                zero_constraints,
                options.matrix ? &jacobian : nullptr,
                residual);
    if (options.matrix)
      {
        jacobian_key = step != nullptr ? jacobian_key_of(*step) : JacobianKey();
        ++n_jacobians;
      }
    assembly_time += timer.wall_time();
    return residual.l2_norm();
  }



  /**
   * The fluid problem of one step (or the steady problem) for the
   * NewtonSolver. The iterate is FluidSolver::iterate; the fields of the
   * assembly (rates, velocities at the intermediate time levels) follow it
   * in set_iterate(). The fluid's residual vector holds R; the update
   * solves J dx = -R with the fluid's LinearSolver.
   */
  template <int dim>
  class FluidSolver<dim>::NewtonAdapter : public NewtonProblem
  {
  public:
    NewtonAdapter(FluidSolver<dim> &fluid, const TimeStepInfo *step)
      : fluid(fluid)
      , step(step)
    {}

    std::string
    name() const override
    {
      return "fluid";
    }

    double
    residual(const bool with_jacobian) override
    {
      return fluid.assemble_residual(step, with_jacobian);
    }

    /// Matrix-free: every residual stores the linearization the
    /// operator applies, so the Jacobian is always the current one.
    bool
    jacobian_with_every_residual() const override
    {
      return fluid.matrix_free_vms != nullptr;
    }

    /// The last Jacobian belongs to a time step with the same chain-rule
    /// factors and tau_M step size, on the same unknowns (the iterate and
    /// the geometry may have moved on: a chord step, which 'lagged'
    /// corrects by a new assembly when the residual falls too slowly);
    /// never with the matrix-free Jacobian, which is always current.
    bool
    jacobian_reusable() const override
    {
      const auto &k = fluid.jacobian_key;
      if (step == nullptr || !k.valid || fluid.matrix_free_vms != nullptr)
        return false;
      // (a fixed step size is t_{n+1} - t_n up to rounding)
      const auto same = [](const double a, const double b) {
        return std::abs(a - b) <= 1e-10 * std::abs(b);
      };
      const JacobianKey now = fluid.jacobian_key_of(*step);
      return same(k.cf, now.cf) && same(k.cm, now.cm) && same(k.dt, now.dt);
    }

    LinearSolve
    solve_for_update(const double tolerance,
                     const bool   first_iteration) override
    {
      fluid.residual *= -1.0;
      LinearSolver::Result lin;
      {
        dealii::TimerOutput::Scope scope(fluid.context.timer,
                                         "fluid: linear solve");
        if (fluid.matrix_free_vms != nullptr)
          {
            auto &mf = *fluid.matrix_free_vms;
            lin      = fluid.solver.solve(
              [&mf](dealii::TrilinosWrappers::MPI::Vector       &dst,
                    const dealii::TrilinosWrappers::MPI::Vector &src) {
                mf.vmult(dst, src);
              },
              [this]() -> const dealii::TrilinosWrappers::SparseMatrix      &{
                return fluid.jacobian_for_preconditioner(step);
              },
              fluid.update,
              fluid.residual,
              first_iteration,
              tolerance,
              fluid.low_rank);
          }
        else
          lin = fluid.solver.solve(fluid.jacobian,
                                   fluid.update,
                                   fluid.residual,
                                   first_iteration,
                                   tolerance,
                                   fluid.low_rank);
      }
      fluid.zero_constraints.distribute(fluid.update);
      return lin.newton_outcome();
    }

    void
    save_iterate() override
    {
      fluid.previous = fluid.iterate;
    }

    void
    set_iterate(const double alpha) override
    {
      fluid.iterate = fluid.previous;
      fluid.iterate.add(alpha, fluid.update);
      fluid.compute_fields(step);
    }

  private:
    FluidSolver<dim>         &fluid;
    const TimeStepInfo *const step;
  };



  template <int dim>
  SolveReport
  FluidSolver<dim>::newton(const TimeStepInfo *step)
  {
    const bool verbose =
      context.verbosity >= 2 &&
      dealii::Utilities::MPI::this_mpi_process(context.mpi_communicator) == 0;
    compute_fields(step);
    NewtonAdapter      problem(*this, step);
    const NewtonSolver newton_solver(params.newton,
                                     ForcingTerm(solver.parameters()),
                                     verbose ? &std::cout : nullptr);
    const SolveReport  report = newton_solver.solve(problem);
    if (report.accepted)
      update_state(step);
    return report;
  }



  template <int dim>
  void
  FluidSolver<dim>::update_state(const TimeStepInfo *step)
  {
    if (step == nullptr)
      {
        new_state    = iterate;
        output_state = iterate;
        output_rate  = 0;
        return;
      }
    const double af = step->scheme.alpha_f;
    new_state       = iterate;
    {
      const double *it = iterate.begin();
      const double *po = old_pressure.begin();
      double       *ns = new_state.begin();
      for (const auto l : pressure_local)
        ns[l] = (it[l] - (1.0 - af) * po[l]) / af;
    }
    hanging.distribute(new_state);
    output_state = new_state;
    output_rate  = new_rate;
    current_time = step->t_new;
    if (wall != nullptr)
      wall_d_current = wall_d_new;
  }



  template <int dim>
  SolveReport
  FluidSolver<dim>::solve_steady()
  {
    for (auto &b : bcs)
      b.second->begin_step(nullptr);
    make_constraints(current_time);
    nonzero_constraints.distribute(iterate);
    set_pin(nullptr);
    const auto report = newton(nullptr);
    if (report.accepted)
      for (auto &b : flow)
        const_cast<FluidBoundaryCondition<dim> *>(b.first)->end_step();
    return report;
  }



  template <int dim>
  void
  FluidSolver<dim>::predict(const TimeStepInfo &step)
  {
    update_mesh_velocity();
    for (auto &b : bcs)
      b.second->begin_step(&step);
    make_constraints(step.t_new);
    iterate = old_solution;
    if (params.newton.predictor == NewtonParameters::Predictor::constant_rate)
      {
        // u_{n+1} = u_n + dt udot_n on the velocity; the pressure unknown
        // keeps its value.
        work = old_rate;
        for (const auto l : pressure_local)
          work.begin()[l] = 0;
        iterate.add(step.dt, work);
      }
    nonzero_constraints.distribute(iterate);
    set_pin(&step);
  }



  template <int dim>
  SolveReport
  FluidSolver<dim>::solve_step(const TimeStepInfo &step)
  {
    follow_mesh(step);
    return newton(&step);
  }



  template <int dim>
  void
  FluidSolver<dim>::accept_step(const TimeStepInfo &step)
  {
    if (context.time.adaptive && !step.steady)
      time_error.add(iterate, step.t_new);
    // (the flow rates of the accepted iterate are the last ones computed)
    for (auto &b : flow)
      const_cast<FluidBoundaryCondition<dim> *>(b.first)->end_step();
    old_solution  = iterate;
    old_rate      = new_rate;
    old_pressure  = new_state; // u_{n+1}, p_{n+1} from update_state()
    output_old    = old_pressure;
    accepted_time = current_time;
    if (wall != nullptr)
      wall_d_old = wall_d_new;
  }



  template <int dim>
  void
  FluidSolver<dim>::follow_mesh(const TimeStepInfo &step)
  {
    if (geometry.kinematics == nullptr ||
        geometry.kinematics->version() == mesh_version)
      return;
    update_mesh_velocity();
    make_constraints(step.t_new);
    nonzero_constraints.distribute(iterate);
    set_pin(&step);
  }



  template <int dim>
  void
  FluidSolver<dim>::follow_geometry(const TimeStepInfo &step)
  {
    follow_mesh(step);
    // (the constraints on the moved mesh may have moved the iterate: the
    // state at t_{n+1} and the wall's displacement follow it)
    compute_fields(&step);
    update_state(&step);
  }



  template <int dim>
  double
  FluidSolver<dim>::coupling_residual(const TimeStepInfo &step)
  {
    // (recomputes the fields derived from the iterate, unchanged since
    // follow_geometry())
    compute_fields(&step);
    return assemble_residual(&step, false);
  }



  template <int dim>
  double
  FluidSolver<dim>::tau_time_step(const double dt) const
  {
    // Adaptive steps: the stabilized operator must not change with the step
    // size, or every change of dt moves the discrete solution by the change
    // of tau_M, which the time-error estimate then reads as a time error
    // (doc/time.md).
    return dt > 0 && context.time.adaptive ? context.time.time_step : dt;
  }



  template <int dim>
  double
  FluidSolver<dim>::time_error_estimate(const TimeStepInfo &step) const
  {
    if (!context.time.adaptive || step.steady)
      return -1.0;
    return time_error.estimate(iterate, step.t_new);
  }



  template <int dim>
  void
  FluidSolver<dim>::reject_step()
  {
    output_state   = old_pressure; // u_n, p_n
    output_rate    = old_rate;
    iterate        = old_solution;
    wall_d_new     = wall_d_old;
    wall_d_current = wall_d_old;
    current_time   = accepted_time;
  }



  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidSolver<dim>::wall_displacement() const
  {
    return wall_d_current;
  }



  template <int dim>
  void
  FluidSolver<dim>::reaction_residual(
    const std::set<dealii::types::boundary_id> &boundaries,
    const std::vector<bool>                    &cell_filter,
    const double                                dt,
    dealii::TrilinosWrappers::MPI::Vector      &result)
  {
    typename FluidAssembler<dim>::Fields  fields;
    typename FluidAssembler<dim>::Options options;
    fields.state = &output_state;
    fields.rate  = dt > 0 ? &output_rate : nullptr;
    fields.mesh_velocity =
      geometry.kinematics != nullptr ? &mesh_velocity_new : nullptr;
    options.mapping     = geometry.current;
    options.matrix      = false;
    options.dt          = tau_time_step(dt);
    options.time        = current_time;
    options.skip_faces  = &boundaries;
    options.cell_filter = &cell_filter;
    if (wall != nullptr)
      fields.wall_displacement = &wall_d_current;
    for (auto &b : bcs)
      if (b.second->has_face_terms())
        b.second->set_time(current_time);
    if (result.size() != dofs.n_dofs())
      result.reinit(owned, context.mpi_communicator);
    fluid_assembler->assemble(fields, options, hanging, nullptr, result);
  }



  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidSolver<dim>::state() const
  {
    return output_state;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidSolver<dim>::rate() const
  {
    return output_rate;
  }

  template <int dim>
  const dealii::DoFHandler<dim> &
  FluidSolver<dim>::dof_handler() const
  {
    return dofs;
  }

  template <int dim>
  const dealii::Mapping<dim> &
  FluidSolver<dim>::mapping() const
  {
    return *geometry.current;
  }

  template <int dim>
  const dealii::Mapping<dim> &
  FluidSolver<dim>::step_mapping() const
  {
    return *geometry.step;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector &
  FluidSolver<dim>::old_state() const
  {
    return output_old;
  }

  template <int dim>
  void
  FluidSolver<dim>::add_cell_terms(const FluidCellTerms<dim> *term)
  {
    Assert(fluid_assembler, dealii::ExcInternalError());
    check_input(matrix_free_vms == nullptr,
                "Fluid",
                "Jacobian operator",
                "'matrix-free' applies the VMS terms only; a scene with "
                "immersed terms in the fluid cells needs 'matrix'.");
    fluid_assembler->add_cell_terms(term);
  }

  template <int dim>
  dealii::Tensor<1, dim>
  FluidSolver<dim>::cell_terms_force() const
  {
    typename FluidAssembler<dim>::Fields  fields;
    typename FluidAssembler<dim>::Options options;
    fields.state    = &state_ghosted;
    options.mapping = geometry.step;
    auto force      = fluid_assembler->cell_terms_force(fields, options);
    for (unsigned int d = 0; d < dim; ++d)
      force[d] =
        dealii::Utilities::MPI::sum(force[d], context.mpi_communicator);
    return force;
  }

  template <int dim>
  unsigned long
  FluidSolver<dim>::geometry_version() const
  {
    return geometry.kinematics != nullptr ? geometry.kinematics->version() : 0;
  }

  template <int dim>
  const dealii::TrilinosWrappers::MPI::Vector *
  FluidSolver<dim>::mesh_velocity() const
  {
    return geometry.kinematics != nullptr ? &mesh_velocity_new : nullptr;
  }

  template <int dim>
  const FluidAssembler<dim> &
  FluidSolver<dim>::assembler() const
  {
    return *fluid_assembler;
  }

  template <int dim>
  const dealii::AffineConstraints<double> &
  FluidSolver<dim>::hanging_node_constraints() const
  {
    return hanging;
  }

  template <int dim>
  const dealii::IndexSet &
  FluidSolver<dim>::locally_owned_dofs() const
  {
    return owned;
  }

  template <int dim>
  const dealii::IndexSet &
  FluidSolver<dim>::locally_relevant_dofs() const
  {
    return relevant;
  }

  template <int dim>
  unsigned long long
  FluidSolver<dim>::n_dofs() const
  {
    return dofs.n_dofs();
  }

  template <int dim>
  double
  FluidSolver<dim>::time() const
  {
    return current_time;
  }

  template <int dim>
  const LinearSolver &
  FluidSolver<dim>::linear_solver() const
  {
    return solver;
  }



  template class FluidSolver<2>;
  template class FluidSolver<3>;
  template void
  check_mesh_degree(const MeshKinematics<2> &, const unsigned int);
  template void
  check_mesh_degree(const MeshKinematics<3> &, const unsigned int);
} // namespace valvefsi
