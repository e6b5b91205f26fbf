#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/utilities.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/numerics/vector_tools_evaluate.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/fluid/fluid_functionals.h>

#include <limits>

namespace valvefsi
{
  namespace
  {
    const std::string section = "Fluid/Functionals";
  } // namespace



  void
  FluidFunctionalParameters::declare_parameters(dealii::ParameterHandler &prm,
                                                const unsigned int        dim)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Functionals");
    prm.declare_entry(
      "Force boundaries",
      "",
      Anything(),
      "Groups of boundaries on which the fluid force is computed, groups "
      "separated by ';', names in a group by ',' (e.g. 'cylinder; cylinder, "
      "flag'); the name 'interface' stands for the fluid-wall interface of "
      "a conforming wall (e.g. 'cylinder, interface': the Turek-Hron "
      "cylinder with its elastic flag). The force is the consistent reaction (residual) force, exact "
      "for strong and weak Dirichlet conditions alike. Columns F_x(<group>), "
      "F_y(<group>)[, F_z(<group>)], drag(<group>), lift(<group>) and, with a "
      "Reference velocity, c_D(<group>) and c_L(<group>); <group> is the "
      "names joined by '+'.");
    prm.declare_entry("Drag direction",
                      dim == 2 ? "1, 0" : "1, 0, 0",
                      Anything(),
                      "Unit vector of the drag force.");
    prm.declare_entry("Lift direction",
                      dim == 2 ? "0, 1" : "0, 1, 0",
                      Anything(),
                      "Unit vector of the lift force.");
    prm.declare_entry("Reference velocity",
                      "0",
                      Double(0),
                      "U_ref of c = 2 F / (rho U_ref^2 L_ref); 0: no "
                      "coefficient columns.");
    prm.declare_entry("Reference length",
                      "1",
                      Double(0),
                      "L_ref of the coefficients (a length per unit depth in "
                      "2D, an area in 3D).");
    prm.declare_entry("Pressure points",
                      "",
                      Anything(),
                      "Points where the pressure is written, separated by "
                      "';', each '[name:] x, y(, z)'; columns p(<name>), "
                      "default names p_1, p_2, ...");
    prm.declare_entry("Pressure differences",
                      "",
                      Anything(),
                      "Pressure differences p(A) - p(B), separated by ';', "
                      "each '[name:] xA, yA | xB, yB'; columns dp(<name>), "
                      "default names dp_1, ...");
    prm.declare_entry("Velocity points",
                      "",
                      Anything(),
                      "Points where the velocity is written, separated by "
                      "';', each '[name:] x, y(, z)'; columns u(<name>), "
                      "v(<name>)[, w(<name>)], default names u_1, ...");
    prm.declare_entry("Flow rate boundaries",
                      "",
                      Anything(),
                      "Boundaries (comma-separated) whose flow rate int u.n "
                      "(outward normal) is written as Q(<name>).");
    prm.declare_entry("Mean pressure boundaries",
                      "",
                      Anything(),
                      "Boundaries whose mean pressure is written as "
                      "p_mean(<name>).");
    prm.enter_subsection("Exact solution");
    prm.declare_entry("Enable",
                      "false",
                      Bool(),
                      "Write L2_u_error, H1_u_error (H1 seminorm) and "
                      "L2_p_error against the exact solution below.");
    prm.declare_entry("Velocity",
                      zero_expression(dim),
                      Anything(),
                      "Exact velocity (expression of x, y(, z), t).");
    prm.declare_entry("Pressure", "0", Anything(), "Exact pressure.");
    prm.declare_entry("Interval",
                      "1",
                      Integer(1),
                      "Compute the errors every this many steps and at the "
                      "last step (the columns hold nan in between); the "
                      "errors cost more than a residual evaluation.");
    prm.declare_entry("Pressure up to a constant",
                      "true",
                      Bool(),
                      "Compare pressures after subtracting their means "
                      "(for problems where the pressure is unique only up to "
                      "a constant).");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  void
  FluidFunctionalParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Functionals");
    force_groups             = prm.get("Force boundaries");
    drag_direction           = prm.get("Drag direction");
    lift_direction           = prm.get("Lift direction");
    reference_velocity       = prm.get_double("Reference velocity");
    reference_length         = prm.get_double("Reference length");
    pressure_points          = prm.get("Pressure points");
    pressure_differences     = prm.get("Pressure differences");
    velocity_points          = prm.get("Velocity points");
    flow_rate_boundaries     = prm.get("Flow rate boundaries");
    mean_pressure_boundaries = prm.get("Mean pressure boundaries");
    prm.enter_subsection("Exact solution");
    exact_enabled                 = prm.get_bool("Enable");
    exact_velocity                = prm.get("Velocity");
    exact_pressure                = prm.get("Pressure");
    exact_pressure_up_to_constant = prm.get_bool("Pressure up to a constant");
    exact_interval                = prm.get_integer("Interval");
    prm.leave_subsection();
    prm.leave_subsection();
  }



  template <int dim>
  FluidFunctionals<dim>::FluidFunctionals(
    const FluidFunctionalParameters &params,
    const FluidParameters           &fluid_params,
    const BoundaryNames             &names,
    const ExpressionConstants       &constants,
    MPI_Comm                         comm)
    : params(params)
    , fluid_params(fluid_params)
    , names(names)
    , comm(comm)
  {
    parse_force_groups();
    const auto direction = [&](const std::string &text,
                               const std::string &entry) {
      const auto p = parse_point<dim>(text, section, entry);
      check_input(p.norm() > 0, section, entry, "must not be zero.");
      return dealii::Tensor<1, dim>(p / p.norm());
    };
    drag_dir = direction(params.drag_direction, "Drag direction");
    lift_dir = direction(params.lift_direction, "Lift direction");

    pressure_points = parse_point_list<dim>(
      params.pressure_points, section, "Pressure points", 1, "p_");
    pressure_differences = parse_point_list<dim>(
      params.pressure_differences, section, "Pressure differences", 2, "dp_");
    velocity_points = parse_point_list<dim>(
      params.velocity_points, section, "Velocity points", 1, "u_");
    for (const auto &np : pressure_points)
      all_points.insert(all_points.end(), np.points.begin(), np.points.end());
    for (const auto &np : pressure_differences)
      all_points.insert(all_points.end(), np.points.begin(), np.points.end());
    for (const auto &np : velocity_points)
      all_points.insert(all_points.end(), np.points.begin(), np.points.end());

    flow_boundaries =
      parse_boundary_list(params.flow_rate_boundaries, "Flow rate boundaries");
    mean_pressure_boundaries =
      parse_boundary_list(params.mean_pressure_boundaries,
                          "Mean pressure boundaries");

    if (params.exact_enabled)
      {
        // (each part on its own first, so that an error names its entry)
        Expression<dim>(params.exact_velocity,
                        dim,
                        constants,
                        section + "/Exact solution",
                        "Velocity");
        Expression<dim>(params.exact_pressure,
                        1,
                        constants,
                        section + "/Exact solution",
                        "Pressure");
        exact = std::make_unique<Expression<dim>>(params.exact_velocity + ";" +
                                                    params.exact_pressure,
                                                  dim + 1,
                                                  constants,
                                                  section + "/Exact solution",
                                                  "Velocity");
      }
  }



  template <int dim>
  void
  FluidFunctionals<dim>::parse_force_groups()
  {
    // Groups separated by ';', boundary names in a group by ','.
    for (const auto &group :
         dealii::Utilities::split_string_list(params.force_groups, ';'))
      {
        if (group.empty())
          continue;
        ForceGroup g;
        for (const auto &name :
             dealii::Utilities::split_string_list(group, ','))
          {
            if (name == "interface")
              g.interface = true;
            else
              {
                const auto &ids = names.ids(name, section, "Force boundaries");
                g.ids.insert(ids.begin(), ids.end());
              }
            g.name += (g.name.empty() ? "" : "+") + name;
          }
        forces.push_back(g);
      }
  }



  template <int dim>
  std::vector<std::string>
  FluidFunctionals<dim>::parse_boundary_list(const std::string &list,
                                             const std::string &entry) const
  {
    std::vector<std::string> out;
    for (const auto &b : dealii::Utilities::split_string_list(list, ','))
      if (!b.empty())
        {
          names.ids(b, section, entry); // (checks the name)
          out.push_back(b);
        }
    return out;
  }



  template <int dim>
  void
  FluidFunctionals<dim>::setup(FluidSolver<dim> &solver)
  {
    const auto &dof_handler = solver.dof_handler();
    const auto &fe          = dof_handler.get_fe();
    const auto &owned       = solver.locally_owned_dofs();
    std::vector<dealii::types::global_dof_index> face_dofs(
      fe.n_dofs_per_face());
    std::vector<dealii::types::global_dof_index> cell_dofs(
      fe.n_dofs_per_cell());

    const ConformingWall<dim> *wall    = solver.conforming_wall();
    const auto                 is_wall = [&](const auto &c) {
      return wall != nullptr && wall->is_wall_cell(c->material_id());
    };
    for (auto &g : forces)
      {
        check_input(!g.interface || wall != nullptr,
                    section,
                    "Force boundaries",
                    "'interface' (the fluid-wall interface) needs a wall "
                    "component in the scene.");
        // Velocity DoFs on the group, from owned and ghost cells.
        std::map<dealii::types::global_dof_index, unsigned int> boundary_dofs;
        if (g.interface)
          for (const auto &cell : dof_handler.active_cell_iterators())
            if (!cell->is_artificial() && !is_wall(cell))
              for (const auto f : cell->face_indices())
                // (the neighbour may be refined, i.e. not active: its
                // material id is that of its children)
                if (!cell->face(f)->at_boundary() && is_wall(cell->neighbor(f)))
                  {
                    cell->face(f)->get_dof_indices(face_dofs);
                    for (unsigned int k = 0; k < face_dofs.size(); ++k)
                      {
                        const unsigned int c =
                          fe.face_system_to_component_index(k).first;
                        if (c < dim)
                          boundary_dofs[face_dofs[k]] = c;
                      }
                  }
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
            for (const auto f : cell->face_indices())
              if (cell->face(f)->at_boundary() &&
                  g.ids.count(cell->face(f)->boundary_id()))
                {
                  cell->face(f)->get_dof_indices(face_dofs);
                  for (unsigned int k = 0; k < face_dofs.size(); ++k)
                    {
                      const unsigned int c =
                        fe.face_system_to_component_index(k).first;
                      if (c < dim)
                        boundary_dofs[face_dofs[k]] = c;
                    }
                }
        // A hanging unknown on the group carries no residual of its own: its
        // masters (on the same coarse face) do.
        const auto &hanging = solver.hanging_node_constraints();
        {
          std::map<dealii::types::global_dof_index, unsigned int> masters;
          for (const auto &d : boundary_dofs)
            if (const auto *entries = hanging.get_constraint_entries(d.first))
              for (const auto &e : *entries)
                masters[e.first] = d.second;
          boundary_dofs.insert(masters.begin(), masters.end());
        }
        g.dofs.clear();
        for (const auto &d : boundary_dofs)
          if (owned.is_element(d.first))
            g.dofs.emplace_back(d.first, d.second);
        g.cell_filter.assign(dof_handler.get_triangulation().n_active_cells(),
                             false);
        // A cell contributes to the reaction at a boundary DoF if it has
        // that DoF, or a hanging DoF constrained to it.
        const auto touches = [&](const dealii::types::global_dof_index d) {
          if (boundary_dofs.count(d))
            return true;
          if (const auto *entries = hanging.get_constraint_entries(d))
            for (const auto &e : *entries)
              if (boundary_dofs.count(e.first))
                return true;
          return false;
        };
        // (the force of the fluid: the residual of fluid cells only)
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (cell->is_locally_owned() && !is_wall(cell))
            {
              cell->get_dof_indices(cell_dofs);
              for (const auto d : cell_dofs)
                if (touches(d))
                  {
                    g.cell_filter[cell->active_cell_index()] = true;
                    break;
                  }
            }
      }

    points_ready = false;
    // (on a moving mesh the points are located when the first functionals
    // are evaluated: the moving configuration does not exist yet)
    if (!all_points.empty() && solver.mesh_velocity() == nullptr)
      {
        point_cache.reinit(all_points,
                           dof_handler.get_triangulation(),
                           solver.mapping());
        check_input(point_cache.all_points_found(),
                    section,
                    "Pressure points",
                    "a point of Pressure points, Pressure differences or "
                    "Velocity points lies outside the mesh.");
        points_ready = true;
      }
  }



  template <int dim>
  FunctionalValues
  FluidFunctionals<dim>::evaluate(FluidSolver<dim>   &solver,
                                  const TimeStepInfo &step)
  {
    FunctionalValues values;
    add_forces(solver, step.steady ? 0.0 : step.dt, values);
    add_point_values(solver, values);
    add_boundary_integrals(solver, values);
    add_exact_errors(solver, step, values);
    return values;
  }



  template <int dim>
  void
  FluidFunctionals<dim>::add_forces(FluidSolver<dim> &solver,
                                    const double      dt,
                                    FunctionalValues &values)
  {
    const double rho = fluid_params.density;
    for (auto &g : forces)
      {
        solver.reaction_residual(g.ids, g.cell_filter, dt, reaction);
        dealii::Tensor<1, dim> F;
        for (const auto &d : g.dofs)
          F[d.second] -= reaction[d.first];
        for (unsigned int c = 0; c < dim; ++c)
          F[c] = dealii::Utilities::MPI::sum(F[c], comm);
        const char *axis[] = {"x", "y", "z"};
        for (unsigned int c = 0; c < dim; ++c)
          values.emplace_back(std::string("F_") + axis[c] + "(" + g.name + ")",
                              F[c]);
        const double drag = F * drag_dir, lift = F * lift_dir;
        values.emplace_back("drag(" + g.name + ")", drag);
        values.emplace_back("lift(" + g.name + ")", lift);
        if (params.reference_velocity > 0)
          {
            const double scale =
              2.0 / (rho * params.reference_velocity *
                     params.reference_velocity * params.reference_length);
            values.emplace_back("c_D(" + g.name + ")", scale * drag);
            values.emplace_back("c_L(" + g.name + ")", scale * lift);
          }
      }
  }



  template <int dim>
  void
  FluidFunctionals<dim>::add_point_values(FluidSolver<dim> &solver,
                                          FunctionalValues &values)
  {
    const auto &dof_handler = solver.dof_handler();
    // Point pressures (located again whenever the mesh moved)
    if (!all_points.empty() &&
        (!points_ready || solver.geometry_version() != points_version))
      {
        point_cache.reinit(all_points,
                           dof_handler.get_triangulation(),
                           solver.mapping());
        check_input(point_cache.all_points_found(),
                    "Fluid/Functionals",
                    "Pressure points",
                    "a point of Pressure points, Pressure differences or "
                    "Velocity points lies outside the (moved) mesh.");
        points_ready   = true;
        points_version = solver.geometry_version();
      }
    if (!points_ready)
      return;
    const auto   v = dealii::VectorTools::point_values<dim + 1>(point_cache,
                                                              dof_handler,
                                                              solver.state());
    unsigned int k = 0;
    for (const auto &np : pressure_points)
      values.emplace_back("p(" + np.name + ")", v[k++][dim]);
    for (const auto &np : pressure_differences)
      {
        const double pa = v[k++][dim];
        const double pb = v[k++][dim];
        values.emplace_back("dp(" + np.name + ")", pa - pb);
      }
    const char *axis[] = {"u", "v", "w"};
    for (const auto &np : velocity_points)
      {
        for (unsigned int c = 0; c < dim; ++c)
          values.emplace_back(std::string(axis[c]) + "(" + np.name + ")",
                              v[k][c]);
        ++k;
      }
  }



  template <int dim>
  void
  FluidFunctionals<dim>::add_boundary_integrals(FluidSolver<dim> &solver,
                                                FunctionalValues &values) const
  {
    if (flow_boundaries.empty() && mean_pressure_boundaries.empty())
      return;
    const auto                              &dof_handler = solver.dof_handler();
    const auto                              &state       = solver.state();
    const auto                              &fe          = dof_handler.get_fe();
    const dealii::QGauss<dim - 1>            qf(fe.degree + 1);
    dealii::FEFaceValues<dim>                fv(solver.mapping(),
                                 fe,
                                 qf,
                                 dealii::update_values |
                                   dealii::update_normal_vectors |
                                   dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::FEValuesExtractors::Scalar pressure(dim);
    std::vector<dealii::Tensor<1, dim>>      u(qf.size());
    std::vector<double>                      p(qf.size());
    // Flow rate int u.n ds (flow) or mean pressure int p ds / int ds
    const auto integrate = [&](const std::string &name, const bool flow) {
      const auto &ids =
        names.ids(name,
                  section,
                  flow ? "Flow rate boundaries" : "Mean pressure boundaries");
      double integral = 0, area = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && cell->at_boundary())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary() &&
                ids.count(cell->face(f)->boundary_id()))
              {
                fv.reinit(cell, f);
                if (flow)
                  fv[velocities].get_function_values(state, u);
                else
                  fv[pressure].get_function_values(state, p);
                for (unsigned int q = 0; q < qf.size(); ++q)
                  {
                    integral +=
                      (flow ? u[q] * fv.normal_vector(q) : p[q]) * fv.JxW(q);
                    area += fv.JxW(q);
                  }
              }
      integral = dealii::Utilities::MPI::sum(integral, comm);
      area     = dealii::Utilities::MPI::sum(area, comm);
      return flow ? integral :
                    (area > 0 ? integral / area :
                                std::numeric_limits<double>::quiet_NaN());
    };
    for (const auto &b : flow_boundaries)
      values.emplace_back("Q(" + b + ")", integrate(b, true));
    for (const auto &b : mean_pressure_boundaries)
      values.emplace_back("p_mean(" + b + ")", integrate(b, false));
  }



  template <int dim>
  void
  FluidFunctionals<dim>::add_exact_errors(FluidSolver<dim>   &solver,
                                          const TimeStepInfo &step,
                                          FunctionalValues   &values) const
  {
    if (!exact)
      return;
    if (!step.final && step.step % params.exact_interval != 0)
      {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        values.emplace_back("L2_u_error", nan);
        values.emplace_back("H1_u_error", nan);
        values.emplace_back("L2_p_error", nan);
        return;
      }
    exact->function().set_time(solver.time());
    const auto                              &dof_handler = solver.dof_handler();
    const auto                              &state       = solver.state();
    const auto                              &fe          = dof_handler.get_fe();
    const dealii::QGauss<dim>                quad(fe.degree + 2);
    dealii::FEValues<dim>                    fv(solver.mapping(),
                             fe,
                             quad,
                             dealii::update_values | dealii::update_gradients |
                               dealii::update_quadrature_points |
                               dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector velocities(0);
    const dealii::FEValuesExtractors::Scalar pressure(dim);
    std::vector<dealii::Tensor<1, dim>>      u(quad.size());
    std::vector<dealii::Tensor<2, dim>>      grad_u(quad.size());
    std::vector<double>                      p(quad.size());
    std::vector<dealii::Vector<double>>      ex(quad.size(),
                                           dealii::Vector<double>(dim + 1));
    std::vector<std::vector<dealii::Tensor<1, dim>>> ex_grad(
      quad.size(), std::vector<dealii::Tensor<1, dim>>(dim + 1));
    double e_u = 0, e_grad = 0, e_p = 0, e_p_sum = 0, volume = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fv.reinit(cell);
          fv[velocities].get_function_values(state, u);
          fv[velocities].get_function_gradients(state, grad_u);
          fv[pressure].get_function_values(state, p);
          exact->function().vector_value_list(fv.get_quadrature_points(), ex);
          exact->function().vector_gradient_list(fv.get_quadrature_points(),
                                                 ex_grad);
          for (unsigned int q = 0; q < quad.size(); ++q)
            {
              const double w = fv.JxW(q);
              for (unsigned int i = 0; i < dim; ++i)
                {
                  e_u +=
                    dealii::Utilities::fixed_power<2>(u[q][i] - ex[q][i]) * w;
                  for (unsigned int k = 0; k < dim; ++k)
                    e_grad += dealii::Utilities::fixed_power<2>(
                                grad_u[q][i][k] - ex_grad[q][i][k]) *
                              w;
                }
              const double ep = p[q] - ex[q][dim];
              e_p += ep * ep * w;
              e_p_sum += ep * w;
              volume += w;
            }
        }
    e_u     = dealii::Utilities::MPI::sum(e_u, comm);
    e_grad  = dealii::Utilities::MPI::sum(e_grad, comm);
    e_p     = dealii::Utilities::MPI::sum(e_p, comm);
    e_p_sum = dealii::Utilities::MPI::sum(e_p_sum, comm);
    volume  = dealii::Utilities::MPI::sum(volume, comm);
    // (a pressure up to a constant: the error of the best constant shift)
    if (params.exact_pressure_up_to_constant)
      e_p -= e_p_sum * e_p_sum / volume;
    values.emplace_back("L2_u_error", std::sqrt(std::max(e_u, 0.0)));
    values.emplace_back("H1_u_error", std::sqrt(std::max(e_grad, 0.0)));
    values.emplace_back("L2_p_error", std::sqrt(std::max(e_p, 0.0)));
  }



  template class FluidFunctionals<2>;
  template class FluidFunctionals<3>;
} // namespace valvefsi
