#include <deal.II/base/utilities.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/point_list.h>
#include <valvefsi/coupling/mesh_kinematics.h>
#include <valvefsi/wall/wall_component.h>

namespace valvefsi
{
  template <int dim>
  WallComponent<dim>::WallComponent(const SceneContext<dim> &context)
    : context(context)
  {}



  template <int dim>
  void
  WallComponent<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                         const InputFile          &input)
  {
    WallParameters::declare_parameters(prm, input, dim);
  }



  template <int dim>
  std::string
  WallComponent<dim>::name() const
  {
    return "wall";
  }



  template <int dim>
  void
  WallComponent<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    params.parse_parameters(prm,
                            context.boundary_names,
                            context.time.mode == TimeParameters::Mode::steady);
    register_solid_materials<dim>();
    material = SolidMaterialRegistry<dim>::instance().create(params.material,
                                                             params.constants);
    const std::string section = "Wall";
    wall_boundaries.resolve(params.boundaries,
                            section,
                            context.boundary_names,
                            context.constants);

    if (!params.fixed_region.empty())
      wall_boundaries.fixed_region = std::make_unique<Expression<dim>>(
        params.fixed_region, 1, context.constants, section, "Fixed region");

    points = parse_point_list<dim>(params.displacement_points,
                                   section,
                                   "Displacement points");

    if (!params.exact_displacement.empty())
      exact = std::make_unique<Expression<dim>>(params.exact_displacement,
                                                dim,
                                                context.constants,
                                                section,
                                                "Exact displacement");

    check_input(params.density > 0 ||
                  context.time.mode == TimeParameters::Mode::steady,
                section,
                "Density",
                "must be positive for a transient run (the mass matrix).");
  }



  template <int dim>
  void
  WallComponent<dim>::configure_mode()
  {
    const std::string section = "Wall";
    if (!with_fluid)
      {
        check_input(params.material_ids.empty(),
                    section,
                    "Material ids",
                    "without a fluid every cell of the mesh belongs to the "
                    "wall; leave Material ids empty.");
        solver = std::make_unique<SolidSolver<dim>>(context,
                                                    params,
                                                    *material,
                                                    wall_boundaries);
        return;
      }

    // Conforming FSI: the fluid solves the wall's cells.
    const unsigned int fluid_degree = kinematics->velocity_degree();
    check_input(params.degree == 0 || params.degree == fluid_degree,
                section,
                "Degree",
                "with a fluid the velocity is one field across the interface: "
                "the wall's degree must be Fluid/Degree = " +
                  std::to_string(fluid_degree) + " (or 0).");
    check_input(!params.energy,
                section,
                "Energy",
                "the energy columns are available for the wall alone.");
    check_input(Expression<dim>(params.initial_displacement,
                                dim,
                                context.constants,
                                section,
                                "Initial displacement")
                    .is_zero() &&
                  Expression<dim>(params.initial_velocity,
                                  dim,
                                  context.constants,
                                  section,
                                  "Initial velocity")
                    .is_zero(),
                section,
                "Initial velocity",
                "with a fluid the wall starts undeformed with the fluid's "
                "initial velocity (Fluid/Initial conditions); leave Initial "
                "displacement and Initial velocity at zero.");
    check_input(params.exact_displacement.empty(),
                section,
                "Exact displacement",
                "the error columns are available for the wall alone.");
    using Type = BoundaryDisplacementParameters::Type;
    for (const auto &b : params.boundaries)
      check_input(b.second.type != Type::displacement &&
                    b.second.type != Type::traction,
                  section + "/Boundary conditions/" + b.first,
                  "Type",
                  "'" +
                    BoundaryDisplacementParameters::type_name(b.second.type) +
                    "' is available for the wall alone; with a fluid use "
                    "free, fixed or slide.");
    const std::string ids_text =
      params.material_ids.empty() ? std::string("1") : params.material_ids;
    for (const auto &t : dealii::Utilities::split_string_list(ids_text, ','))
      {
        int id = -1;
        try
          {
            id = dealii::Utilities::string_to_int(t);
          }
        catch (...)
          {}
        check_input(id >= 0,
                    section,
                    "Material ids",
                    "'" + t + "' is not a non-negative integer.");
        wall_ids.insert(static_cast<dealii::types::material_id>(id));
      }
    body_force = std::make_unique<Expression<dim>>(
      params.body_force, dim, context.constants, section, "Body force");
    fsi_assembler =
      std::make_unique<SolidCellAssembler<dim>>(*material,
                                                params.density,
                                                params.damping,
                                                body_force->is_zero() ?
                                                  nullptr :
                                                  &body_force->function());
  }



  template <int dim>
  void
  WallComponent<dim>::connect(const std::vector<Component<dim> *> &components)
  {
    // The mode follows from the interfaces found: a fluid that integrates
    // the wall's displacement (WallKinematics) means conforming FSI.
    bool mesh_moves = false;
    for (auto *c : components)
      {
        if (auto *k = dynamic_cast<const WallKinematics<dim> *>(c))
          kinematics = k;
        if (dynamic_cast<const MeshKinematics<dim> *>(c) != nullptr)
          mesh_moves = true;
      }
    with_fluid = kinematics != nullptr;
    configure_mode();
    if (with_fluid)
      {
        // the mesh must have wall cells
        unsigned int n = 0;
        for (const auto &cell : context.triangulation.active_cell_iterators())
          if (cell->is_locally_owned() && is_wall_cell(cell->material_id()))
            ++n;
        check_input(dealii::Utilities::MPI::sum(n, context.mpi_communicator) >
                      0,
                    "Wall",
                    "Material ids",
                    "no cell of the mesh has one of these material ids (a "
                    "generator with a wall, e.g. 'artery', marks its wall "
                    "cells with 1).");
      }
    check_input(!with_fluid || mesh_moves,
                "Scene",
                "Components",
                "a wall that shares its mesh with the fluid needs 'mesh "
                "motion' as well (the fluid's mesh follows the wall).");
  }



  template <int dim>
  bool
  WallComponent<dim>::is_wall_cell(const dealii::types::material_id id) const
  {
    return wall_ids.count(id) > 0;
  }

  template <int dim>
  const ConformingRegionKernel<dim> &
  WallComponent<dim>::region_kernel() const
  {
    return *fsi_assembler;
  }

  template <int dim>
  const WallBoundaryData<dim> &
  WallComponent<dim>::boundary_data() const
  {
    return wall_boundaries;
  }

  template <int dim>
  void
  WallComponent<dim>::set_time(const double time) const
  {
    if (!body_force->is_zero())
      body_force->function().set_time(time);
  }



  template <int dim>
  void
  WallComponent<dim>::setup()
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: setup");
    if (!solver) // conforming FSI: the fluid solves the wall
      return;
    solver->setup();
    output = std::make_unique<FieldOutput<dim>>(context.output_directory,
                                                "wall",
                                                context.output_format,
                                                context.mpi_communicator);
  }



  template <int dim>
  void
  WallComponent<dim>::initialize(const double t0)
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: solve");
    if (solver)
      solver->initialize(t0);
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::solve_steady()
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: solve");
    return solver ? solver->solve_steady() : SolveReport();
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::predict(const TimeStepInfo &step)
  {
    if (solver)
      solver->predict(step);
    return SolveReport();
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::solve_step(const TimeStepInfo &step)
  {
    if (!solver) // the fluid solves the conforming wall
      return SolveReport();
    dealii::TimerOutput::Scope scope(context.timer, "wall: solve");
    return solver->solve_step(step);
  }



  template <int dim>
  void
  WallComponent<dim>::accept_step(const TimeStepInfo &)
  {
    if (solver)
      solver->accept_step();
  }



  template <int dim>
  void
  WallComponent<dim>::reject_step()
  {
    if (solver)
      solver->reject_step();
  }



  template <int dim>
  FunctionalValues
  WallComponent<dim>::functionals(const TimeStepInfo &step)
  {
    FunctionalValues values;
    if (exact && solver)
      {
        exact->function().set_time(step.t_new);
        const auto               &dofs = solver->dof_handler();
        const dealii::QGauss<dim> quadrature(dofs.get_fe().degree + 2);
        dealii::Vector<float>     cell_errors(
          context.triangulation.n_active_cells());
        const auto norm = [&](const dealii::VectorTools::NormType type) {
          dealii::VectorTools::integrate_difference(solver->mapping(),
                                                    dofs,
                                                    solver->displacement(),
                                                    exact->function(),
                                                    cell_errors,
                                                    quadrature,
                                                    type);
          return dealii::VectorTools::compute_global_error(
            context.triangulation, cell_errors, type);
        };
        values.emplace_back("L2_d_error", norm(dealii::VectorTools::L2_norm));
        values.emplace_back("H1_d_error",
                            norm(dealii::VectorTools::H1_seminorm));
      }
    if (!points.empty())
      {
        if (!points_ready)
          {
            std::vector<dealii::Point<dim>> where;
            for (const auto &p : points)
              where.push_back(p.points[0]);
            point_cache.reinit(where,
                               context.triangulation,
                               solver ? solver->mapping() :
                                        kinematics->wall_reference_mapping());
            check_input(point_cache.all_points_found(),
                        "Wall",
                        "Displacement points",
                        "a point lies outside the wall's reference "
                        "configuration.");
            points_ready = true;
          }
        const char *names[3] = {"ux", "uy", "uz"};
        const auto  add      = [&](const auto &u) {
          for (unsigned int k = 0; k < points.size(); ++k)
            for (unsigned int d = 0; d < dim; ++d)
              values.emplace_back(std::string(names[d]) + "(" + points[k].name +
                                    ")",
                                  u[k][d]);
        };
        if (solver)
          add(dealii::VectorTools::point_values<dim>(point_cache,
                                                     solver->dof_handler(),
                                                     solver->displacement()));
        else
          add(dealii::VectorTools::point_values<dim + 1>(
            point_cache,
            kinematics->wall_dof_handler(),
            kinematics->wall_displacement()));
      }
    if (params.energy && solver)
      {
        const auto e = solver->energies();
        values.emplace_back("strain_energy", e.first);
        values.emplace_back("kinetic_energy", e.second);
        values.emplace_back("energy", e.first + e.second);
      }
    return values;
  }



  template <int dim>
  void
  WallComponent<dim>::write_output(const unsigned int output_index,
                                   const double       time,
                                   const std::string &suffix)
  {
    if (!solver) // conforming: the mesh output shows the wall's displacement
      return;
    dealii::TimerOutput::Scope scope(context.timer, "wall: output");
    output->write(solver->mapping(),
                  solver->dof_handler(),
                  solver->displacement(),
                  std::vector<std::string>(dim, "displacement"),
                  output_index,
                  time,
                  suffix);
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  WallComponent<dim>::n_dofs() const
  {
    // (conforming: the wall's unknowns are part of the fluid's)
    return {{"wall", solver ? solver->n_dofs() : 0ULL}};
  }



  template <int dim>
  std::string
  WallComponent<dim>::description() const
  {
    std::string ids;
    for (const auto id : wall_ids)
      ids += (ids.empty() ? "" : " ") + std::to_string(id);
    if (!solver)
      return params.material + " solid on material id(s) " + ids +
             ", conforming: solved with the fluid in one Newton system (no "
             "DoFs of its own), its displacement integrated from the shared "
             "velocity";
    return params.material + " solid, displacement Q" +
           std::to_string(solver->dof_handler().get_fe().degree) + ", " +
           std::to_string(solver->n_dofs()) + " DoFs, its own Newton solve" +
           (with_fluid ? " (material id(s) " + ids + ")" : "");
  }



  template <int dim>
  std::map<std::string, double>
  WallComponent<dim>::phase_times() const
  {
    if (!solver)
      return {};
    return {{"wall assembly", solver->assembly_time},
            {"wall linear solve", solver->solve_time}};
  }



  template class WallComponent<2>;
  template class WallComponent<3>;

  namespace
  {
    template <int dim>
    struct RegisterWallComponent
    {
      RegisterWallComponent()
      {
        ComponentEntry<dim> entry;
        entry.description =
          "hyperelastic solid (artery wall; subsection Wall): "
          "total-Lagrangian neo-Hookean or St. Venant-Kirchhoff "
          "elastodynamics with mass-proportional damping.";
        entry.declare = &WallComponent<dim>::declare_parameters;
        // generators with a solid part (artery, turek-hron) mesh it
        entry.needs_solid_region = true;
        entry.create             = [](const SceneContext<dim> &context) {
          return std::unique_ptr<Component<dim>>(
            new WallComponent<dim>(context));
        };
        ComponentRegistry<dim>::instance().add("wall", entry);
      }
    };
    RegisterWallComponent<2> register_wall_2d;
    RegisterWallComponent<3> register_wall_3d;
  } // namespace
} // namespace valvefsi
