#include <deal.II/base/utilities.h>
#include <deal.II/numerics/vector_tools.h>

#include <valvefsi/core/input_error.h>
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
    params.parse_parameters(prm, context.boundary_names);
    register_solid_materials<dim>();
    material = SolidMaterialRegistry<dim>::instance().create(params.material,
                                                             params.constants);
    const std::string section = "Wall";
    for (const auto &b : params.boundaries)
      {
        const std::string bsection = section + "/Boundary conditions/" + b.first;
        for (const auto id :
             context.boundary_names.ids(b.first, bsection, "Type"))
          {
            if (b.second.type == "fixed")
              boundary_data.displacement[id] =
                std::make_unique<Expression<dim>>(zero_expression(dim),
                                                  dim,
                                                  context.constants,
                                                  bsection,
                                                  "Displacement");
            else if (b.second.type == "displacement")
              boundary_data.displacement[id] =
                std::make_unique<Expression<dim>>(b.second.displacement,
                                                  dim,
                                                  context.constants,
                                                  bsection,
                                                  "Displacement");
            else if (b.second.type == "slide")
              boundary_data.slide.insert(id);
            else if (b.second.type == "traction")
              boundary_data.traction[id] =
                std::make_unique<Expression<dim>>(b.second.traction,
                                                  dim,
                                                  context.constants,
                                                  bsection,
                                                  "Traction");
          }
      }

    // Displacement points "A: x, y; B: ..."
    for (const auto &item :
         dealii::Utilities::split_string_list(params.displacement_points, ';'))
      {
        if (item.empty())
          continue;
        const auto colon = item.find(':');
        check_input(colon != std::string::npos && colon > 0,
                    section,
                    "Displacement points",
                    "expected 'name: x, y" + std::string(dim == 3 ? ", z" : "") +
                      "' but found '" + item + "'.");
        NamedPoint np;
        np.name = dealii::Utilities::trim(item.substr(0, colon));
        const auto coordinates =
          dealii::Utilities::split_string_list(item.substr(colon + 1), ',');
        check_input(coordinates.size() == dim,
                    section,
                    "Displacement points",
                    "the point '" + np.name + "' needs " +
                      std::to_string(dim) + " coordinates.");
        for (unsigned int d = 0; d < dim; ++d)
          {
            try
              {
                np.point[d] = dealii::Utilities::string_to_double(coordinates[d]);
              }
            catch (...)
              {
                check_input(false,
                            section,
                            "Displacement points",
                            "'" + coordinates[d] + "' is not a number.");
              }
          }
        points.push_back(np);
      }

    if (!params.exact_displacement.empty())
      exact = std::make_unique<Expression<dim>>(params.exact_displacement,
                                                dim,
                                                context.constants,
                                                section,
                                                "Exact displacement");

    prm.enter_subsection("Scene");
    const auto components =
      dealii::Utilities::split_string_list(prm.get("Components"), ',');
    prm.leave_subsection();
    const bool with_fluid =
      std::find(components.begin(), components.end(), "fluid") !=
      components.end();
    check_input(!with_fluid,
                "Scene",
                "Components",
                "the conforming fluid-wall coupling is not available in this "
                "build: run the wall alone.");
    check_input(params.material_ids.empty(),
                section,
                "Material ids",
                "without a fluid every cell of the mesh belongs to the wall; "
                "leave Material ids empty.");
    solver = std::make_unique<SolidSolver<dim>>(context,
                                                params,
                                                *material,
                                                boundary_data);
  }



  template <int dim>
  void
  WallComponent<dim>::setup()
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: setup");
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
    solver->initialize(t0);
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::solve_steady()
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: solve");
    return solver->solve_steady();
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::predict(const TimeStepInfo &step)
  {
    solver->predict(step);
    return SolveReport();
  }



  template <int dim>
  SolveReport
  WallComponent<dim>::solve_step(const TimeStepInfo &step)
  {
    dealii::TimerOutput::Scope scope(context.timer, "wall: solve");
    return solver->solve_step(step);
  }



  template <int dim>
  void
  WallComponent<dim>::accept_step(const TimeStepInfo &)
  {
    solver->accept_step();
  }



  template <int dim>
  void
  WallComponent<dim>::reject_step()
  {
    solver->reject_step();
  }



  template <int dim>
  FunctionalValues
  WallComponent<dim>::functionals(const TimeStepInfo &step)
  {
    FunctionalValues values;
    if (exact)
      {
        exact->function().set_time(step.t_new);
        const auto &dofs = solver->dof_handler();
        const dealii::QGauss<dim> quadrature(dofs.get_fe().degree + 2);
        dealii::Vector<float> cell_errors(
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
              where.push_back(p.point);
            point_cache.reinit(where, context.triangulation, solver->mapping());
            check_input(point_cache.all_points_found(),
                        "Wall",
                        "Displacement points",
                        "a point lies outside the wall's reference "
                        "configuration.");
            points_ready = true;
          }
        const auto u = dealii::VectorTools::point_values<dim>(
          point_cache, solver->dof_handler(), solver->displacement());
        const char *names[3] = {"ux", "uy", "uz"};
        for (unsigned int k = 0; k < points.size(); ++k)
          for (unsigned int d = 0; d < dim; ++d)
            values.emplace_back(std::string(names[d]) + "(" + points[k].name +
                                  ")",
                                u[k][d]);
      }
    if (params.energy)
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
    return {{"wall", solver->n_dofs()}};
  }



  template <int dim>
  std::map<std::string, double>
  WallComponent<dim>::phase_times() const
  {
    return {{"wall assembly", solver->assembly_time},
            {"wall linear solve", solver->solve_time}};
  }



  template class WallComponent<2>;
  template class WallComponent<3>;

  VALVEFSI_REGISTER_COMPONENT(
    WallComponent,
    "wall",
    "hyperelastic solid (artery wall; subsection Wall): total-Lagrangian "
    "neo-Hookean or St. Venant-Kirchhoff elastodynamics with "
    "mass-proportional damping.")
} // namespace valvefsi
