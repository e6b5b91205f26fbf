#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_out.h>

#include <valvefsi/app/simulation.h>
#include <valvefsi/core/input_error.h>
#include <valvefsi/core/json_writer.h>
#include <valvefsi/core/time_step_controller.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace valvefsi
{
  // ----------------------------------------------------------------------
  // Simulation
  // ----------------------------------------------------------------------
  template <int dim>
  Simulation<dim>::Simulation(const CommandLine &cl,
                              const InputFile   &input,
                              MPI_Comm           comm)
    : cl(cl)
    , input(input)
    , comm(comm)
    , is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    , timer(comm,
            std::cout,
            dealii::TimerOutput::never,
            dealii::TimerOutput::wall_times)
  {}



  template <int dim>
  void
  Simulation<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                      const InputFile          &input)
  {
    const auto &registry = ComponentRegistry<dim>::instance();
    SceneParameters::declare_parameters(prm,
                                        registry.names_pattern(),
                                        registry.documentation());
    MeshParameters::declare_parameters(prm);
    TimeParameters::declare_parameters(prm);
    for (const auto &entry : registry.all())
      entry.second.declare(prm, input);
  }



  template <int dim>
  void
  Simulation<dim>::setup()
  {
    declare_parameters(prm, input);
    input.apply_to(prm);
    scene.parse_parameters(prm);
    if (!cl.output_dir.empty())
      scene.output_directory = cl.output_dir;
    mesh_params.parse_parameters(prm);
    mesh_params.mesh_file =
      resolve_path(mesh_params.mesh_file, input.directory());
    time_params.parse_parameters(prm);
    constants.parse(scene.constants, "Scene", "Constants");
    boundary_names = std::make_unique<BoundaryNames>(mesh_params.boundary_names,
                                                     "Geometry",
                                                     "Boundary names");

    // a scene of components that need no mesh (a shell alone) builds none;
    // a solid region is meshed when a component lives on it (the wall)
    bool needs_mesh = false;
    for (const auto &name : scene.components)
      {
        const auto it = ComponentRegistry<dim>::instance().all().find(name);
        if (it != ComponentRegistry<dim>::instance().all().end())
          {
            needs_mesh = needs_mesh || it->second.needs_mesh;
            mesh_params.pipe.with_wall =
              mesh_params.pipe.with_wall || it->second.needs_solid_region;
          }
      }
    if (needs_mesh)
      {
        dealii::TimerOutput::Scope scope(timer, "mesh");
        triangulation =
          create_mesh<dim>(comm, mesh_params, *boundary_names, constants);
      }
    else
      triangulation =
        std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(
          comm);

    if (!cl.write_mesh.empty())
      return; // (the components are not needed to write the mesh)

    context = std::make_unique<SceneContext<dim>>(
      SceneContext<dim>{comm,
                        *triangulation,
                        *boundary_names,
                        constants,
                        time_params,
                        input.directory(),
                        scene.output_directory,
                        scene.output_format,
                        scene.mapping_degree,
                        timer,
                        scene.verbosity});

    const auto &registry = ComponentRegistry<dim>::instance();
    for (const auto &name : scene.components)
      {
        const auto it = registry.all().find(name);
        Assert(it != registry.all().end(), dealii::ExcInternalError());
        components.push_back(it->second.create(*context));
        components.back()->parse_parameters(prm);
      }
    // The scene's order of components (setup, output, functionals columns):
    // by block of the block iteration, mesh motion, flow, structure, and
    // in the order of Scene/Components within a block.
    std::stable_sort(components.begin(),
                     components.end(),
                     [](const auto &a, const auto &b) {
                       return a->block() < b->block();
                     });
    std::vector<Component<dim> *> all;
    for (auto &c : components)
      all.push_back(c.get());
    for (auto &c : components)
      c->connect(all);
    if (time_params.adaptive)
      check_input(std::any_of(components.begin(),
                              components.end(),
                              [](const auto &c) {
                                return c->estimates_time_error();
                              }),
                  "Time",
                  "Adaptive time step",
                  "no component of this scene estimates its time error (the "
                  "fluid does); use fixed steps.");
    for (auto &c : components)
      c->setup();
  }



  template <int dim>
  void
  Simulation<dim>::record(const TimeStepInfo &step)
  {
    FunctionalValues values;
    if (time_params.adaptive && !step.steady)
      {
        values.emplace_back("dt", step.dt);
        values.emplace_back("time_error", last_error);
      }
    if (scene.coupling_iterations > 1 && !step.steady)
      {
        values.emplace_back("coupling_passes", last_passes);
        values.emplace_back("coupling_residual", last_coupled_residual);
      }
    for (auto &c : components)
      {
        const auto v = c->functionals(step);
        values.insert(values.end(), v.begin(), v.end());
      }
    functionals_writer->write(step.step, step.t_new, values);
  }



  template <int dim>
  void
  Simulation<dim>::write_run_json(const std::string &status,
                                  const std::string &message)
  {
    // Gather everything collectively first, then write on rank 0.
    JsonObject         dofs_json;
    unsigned long long total_dofs = 0;
    for (const auto &c : components)
      for (const auto &d : c->n_dofs())
        {
          dofs_json.add(d.first, d.second);
          total_dofs += d.second;
        }
    dofs_json.add("total", total_dofs);

    JsonObject phases;
    for (const auto &t :
         timer.get_summary_data(dealii::TimerOutput::total_wall_time))
      phases.add(t.first, dealii::Utilities::MPI::max(t.second, comm));
    for (const auto &c : components)
      for (const auto &t : c->phase_times())
        phases.add(t.first, dealii::Utilities::MPI::max(t.second, comm));

    JsonObject counters;
    for (const auto &c : components)
      for (const auto &n : c->counters())
        counters.add(n.first, n.second);
    JsonObject built;
    for (const auto &d : component_descriptions())
      built.add(d.first, d.second);

    const JsonObject final_values = final_functionals_json();

    const double wall =
      dealii::Utilities::MPI::max(wall_timer.wall_time(), comm);
    // Peak resident memory (VmHWM) of this process, in MB, and the part of
    // it that is the process's own: less the pages of mapped files (the
    // shared libraries' code, about 160 MB with Debian's deal.II, shared by
    // all ranks of a node) and of shared memory, as resident at the end
    // (they only grow during a run, so this is a lower bound of the private
    // memory at the peak, exact if no library page is first touched later).
    double peak = 0, shared = 0;
    {
      std::ifstream status("/proc/self/status");
      std::string   line;
      while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0)
          peak = std::stod(line.substr(6)) / 1024.0;
        else if (line.rfind("RssFile:", 0) == 0 ||
                 line.rfind("RssShmem:", 0) == 0)
          shared += std::stod(line.substr(line.find(':') + 1)) / 1024.0;
    }
    const double peak_max = dealii::Utilities::MPI::max(peak, comm);
    const double peak_sum = dealii::Utilities::MPI::sum(peak, comm);
    const double private_sum =
      dealii::Utilities::MPI::sum(std::max(0.0, peak - shared), comm);
    if (!is_root)
      return;

    std::ostringstream parameters;
    prm.print_parameters(parameters, dealii::ParameterHandler::ShortJSON);

    JsonObject run = run_summary(status, message);
    run.add("active_cells",
            static_cast<unsigned long long>(
              triangulation->n_levels() > 0 ?
                triangulation->n_global_active_cells() :
                0));
    run.add("components", built);
    run.add("dofs", dofs_json);
    run.add("nonlinear_iterations",
            static_cast<unsigned long long>(nonlinear_iterations));
    run.add("coupling_passes", coupling_passes);
    run.add("linear_iterations",
            static_cast<unsigned long long>(linear_iterations));
    run.add("wall_time", wall);
    run.add("peak_memory_MB_per_rank_max", peak_max);
    run.add("peak_memory_MB_total", peak_sum);
    run.add("peak_private_memory_MB_total", private_sum);
    run.add("wall_time_per_phase", phases);
    run.add("counters", counters);
    run.add("final_functionals", final_values);
    run.add_raw("parameters", parameters.str());

    std::ofstream out(scene.output_directory + "/run.json");
    out << run.str() << std::endl;
  }



  template <int dim>
  JsonObject
  Simulation<dim>::run_summary(const std::string &status,
                               const std::string &message) const
  {
    JsonObject run;
    run.add("status", status);
    run.add("message", message);
    run.add("parameter_file", input.filename());
    run.add("dimension", dim);
    run.add("mpi_ranks", dealii::Utilities::MPI::n_mpi_processes(comm));
    run.add("steps", steps_done);
    if (time_params.adaptive)
      {
        JsonObject adaptive;
        adaptive.add("rejected_steps", rejected_steps);
        adaptive.add("steps_over_tolerance", steps_over_tolerance);
        adaptive.add("smallest_time_step", steps_done > 0 ? min_dt_taken : 0.0);
        adaptive.add("largest_time_step", max_dt_taken);
        run.add("adaptive_time_step", adaptive);
      }
    run.add("time", current_time);
    return run;
  }



  template <int dim>
  JsonObject
  Simulation<dim>::final_functionals_json() const
  {
    JsonObject values;
    if (functionals_writer)
      for (const auto &v : functionals_writer->last())
        values.add(v.first, v.second);
    return values;
  }



  template <int dim>
  void
  Simulation<dim>::write_run_json_local(const std::string &status,
                                        const std::string &message)
  {
    JsonObject run = run_summary(status, message);
    run.add("wall_time", wall_timer.wall_time());
    run.add("final_functionals", final_functionals_json());
    std::ofstream out(scene.output_directory + "/run.json");
    out << run.str() << std::endl;
  }



  template <int dim>
  void
  Simulation<dim>::open_outputs()
  {
    // Root-only I/O: all ranks learn whether it worked, so that a failure
    // stops every rank with the same message instead of leaving the others
    // waiting in a collective call.
    std::string io_error;
    if (is_root)
      {
        std::error_code ec;
        std::filesystem::create_directories(scene.output_directory, ec);
        if (ec)
          io_error = "cannot create the output directory '" +
                     scene.output_directory + "': " + ec.message() + ".";
      }
    io_error = dealii::Utilities::MPI::broadcast(comm, io_error, 0);
    if (!io_error.empty())
      throw InputError("Scene", "Output directory", io_error);
    functionals_writer = std::make_unique<FunctionalsWriter>(
      scene.output_directory + "/functionals.csv", comm);
  }



  template <int dim>
  void
  Simulation<dim>::write_fields(const unsigned int index,
                                const std::string &suffix)
  {
    if (scene.output_format == OutputFormat::none)
      return;
    for (auto &c : components)
      c->write_output(index, current_time, suffix);
  }



  template <int dim>
  int
  Simulation<dim>::run()
  {
    dealii::ConditionalOStream pout(std::cout, is_root && scene.verbosity >= 1);
    open_outputs();

    unsigned long long total_dofs = 0;
    for (const auto &c : components)
      for (const auto &d : c->n_dofs())
        total_dofs += d.second;
    pout << "valvefsi: " << dim << "D scene '" << input.filename() << "', "
         << (triangulation->n_levels() > 0 ?
               triangulation->n_global_active_cells() :
               0)
         << " cells, " << total_dofs << " DoFs, "
         << dealii::Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s)"
         << std::endl;

    RunStatus status;
    current_time = time_params.start_time;
    try
      {
        for (auto &c : components)
          c->initialize(time_params.start_time);
        if (time_params.mode == TimeParameters::Mode::steady)
          run_steady(status);
        else
          run_transient(status);
      }
    catch (const std::exception &e)
      {
        // Not collective: the exception may have been thrown on some ranks
        // only. Rank 0 writes what it knows if it is among them.
        if (is_root)
          write_run_json_local("error", one_line_message(e));
        throw;
      }

    write_run_json(status.status, status.message);
    pout << "valvefsi: " << status.status << " after " << steps_done
         << " step(s), " << std::fixed << std::setprecision(1)
         << dealii::Utilities::MPI::max(wall_timer.wall_time(), comm)
         << " s; results in " << scene.output_directory << "/" << std::endl;
    return status.code;
  }



  template <int dim>
  void
  Simulation<dim>::run_steady(RunStatus &status)
  {
    dealii::ConditionalOStream pout(std::cout, is_root && scene.verbosity >= 1);
    TimeStepInfo               step;
    step.steady = true;
    step.step   = 1;
    step.t_old = step.t_new = time_params.start_time;
    for (auto &c : components)
      {
        const auto r = c->solve_steady();
        nonlinear_iterations += r.nonlinear_iterations;
        linear_iterations += r.linear_iterations;
        pout << "steady " << c->name() << ": " << r.nonlinear_iterations
             << " Newton iterations, " << r.linear_iterations
             << " linear iterations, |R| " << std::scientific
             << std::setprecision(2) << r.initial_residual << " -> "
             << r.final_residual << std::defaultfloat << std::endl;
        if (!r.accepted)
          status.diverged(r.message);
      }
    steps_done = 1;
    record(step);
    write_fields(0, status.code == exit_completed ? "" : "_last_good");
  }



  template <int dim>
  TimeStepInfo
  Simulation<dim>::next_step(const unsigned int      n,
                             const double            dt,
                             const unsigned int      n_steps,
                             const GeneralizedAlpha &scheme) const
  {
    const double t0    = time_params.start_time;
    const double t_end = time_params.end_time;
    TimeStepInfo step;
    step.steady = false;
    step.step   = n;
    step.t_old  = current_time;
    step.scheme = scheme;
    if (!time_params.adaptive)
      {
        // the last step ends exactly at the end time
        step.t_new = std::min(t0 + n * dt, t_end);
        step.final = n == n_steps || n == time_params.max_steps;
      }
    else
      {
        // no sliver of a step before the end time: a remainder below 2 dt
        // is taken in one step (up to 1.1 dt, within Maximum time step) or
        // in two equal ones
        const double left = t_end - current_time;
        step.t_new = left <= std::min(1.1 * dt, time_params.max_time_step) ?
                       t_end :
                     left < 2 * dt ? current_time + 0.5 * left :
                                     current_time + dt;
        step.final = step.t_new == t_end || n == time_params.max_steps;
      }
    step.dt = step.t_new - step.t_old;
    return step;
  }



  template <int dim>
  bool
  Simulation<dim>::retry_smaller(const TimeStepInfo &step,
                                 const bool          solved,
                                 const std::string  &failure,
                                 double             &dt)
  {
    double error = -1;
    if (solved)
      for (const auto &c : components)
        error = std::max(error, c->time_error_estimate(step));
    const TimeStepController controller(time_params);
    const auto decision = controller.decide(step.dt, error, solved);
    dealii::ConditionalOStream pout(std::cout, is_root && scene.verbosity >= 1);
    if (!decision.accept && !decision.at_minimum)
      {
        for (auto &c : components)
          c->reject_step();
        ++rejected_steps;
        dt = decision.next_dt;
        std::ostringstream why;
        if (solved)
          why << "error estimate " << std::scientific << std::setprecision(2)
              << error;
        else
          why << failure;
        pout << "step " << std::setw(5) << step.step
             << "  t = " << std::setprecision(6) << std::defaultfloat
             << step.t_new << "  rejected (" << why.str()
             << "); again with dt = " << std::setprecision(4) << dt
             << std::endl;
        return true;
      }
    if (solved && decision.at_minimum)
      {
        ++steps_over_tolerance;
        pout << "valvefsi: warning: step " << step.step
             << " at the minimum time step has the error estimate "
             << std::scientific << std::setprecision(2) << error
             << " above 2 x Time/Error tolerance; accepted" << std::defaultfloat
             << std::endl;
      }
    last_error = error;
    if (solved)
      dt = decision.next_dt;
    return false;
  }



  template <int dim>
  void
  Simulation<dim>::run_transient(RunStatus &status)
  {
    dealii::ConditionalOStream pout(std::cout, is_root && scene.verbosity >= 1);
    const GeneralizedAlpha     scheme(time_params.rho_infinity);
    const bool                 adaptive = time_params.adaptive;
    double                     dt       = time_params.time_step;
    // fixed steps: t_n = t0 + n dt; adaptive: the count is not known (0)
    const unsigned int n_steps =
      adaptive ?
        0 :
        static_cast<unsigned int>(std::ceil(
          (time_params.end_time - time_params.start_time) / dt - 1e-8));
    const unsigned int last_step  = time_params.max_steps > 0 && !adaptive ?
                                      std::min(n_steps, time_params.max_steps) :
                                      n_steps;
    const auto         more_steps = [&](const unsigned int n) {
      if (!adaptive)
        return n < last_step;
      return current_time <
               time_params.end_time -
                 1e-12 * (time_params.end_time - time_params.start_time) &&
             (time_params.max_steps == 0 || n < time_params.max_steps);
    };

    std::vector<Component<dim> *> all;
    for (auto &c : components)
      all.push_back(c.get());
    typename BlockIteration<dim>::Settings settings;
    settings.max_passes = scene.coupling_iterations;
    settings.tolerance  = scene.coupling_tolerance;
    settings.verbosity  = scene.verbosity;
    settings.is_root    = is_root;
    BlockIteration<dim> iteration(all, settings);

    unsigned int output_index = 0;
    if (scene.output_interval > 0)
      {
        write_fields(output_index, "");
        if (scene.output_format != OutputFormat::none)
          ++output_index;
      }
    dealii::Timer loop_timer;
    unsigned int  n = 0;
    while (more_steps(n))
      {
        dealii::Timer      step_timer;
        const TimeStepInfo step    = next_step(n + 1, dt, n_steps, scheme);
        const auto         outcome = iteration.advance(step);
        coupling_passes += outcome.passes;
        last_passes           = outcome.passes;
        last_coupled_residual = outcome.coupled_residual;
        nonlinear_iterations += outcome.nonlinear_iterations;
        linear_iterations += outcome.linear_iterations;
        if (adaptive &&
            retry_smaller(step, outcome.ok, outcome.failed.message, dt))
          continue;
        if (!outcome.ok)
          {
            status.diverged("step " + std::to_string(step.step) +
                            " (t = " + std::to_string(step.t_new) +
                            "): " + outcome.failed.message +
                            (adaptive ? "; the step is at Time/Minimum time "
                                        "step and cannot be reduced" :
                                        ""));
            pout << "valvefsi: " << status.message
                 << "; writing the last good state (t = " << std::defaultfloat
                 << std::setprecision(6) << current_time << ")" << std::endl;
            for (auto &c : components)
              c->reject_step();
            write_fields(output_index, "_last_good");
            return;
          }
        for (auto &c : components)
          c->accept_step(step);
        n            = step.step;
        current_time = step.t_new;
        steps_done   = n;
        min_dt_taken = std::min(min_dt_taken, step.dt);
        max_dt_taken = std::max(max_dt_taken, step.dt);
        record(step);
        print_progress(step,
                       outcome,
                       n_steps,
                       last_step,
                       step_timer.wall_time(),
                       loop_timer.wall_time());
        if ((scene.output_interval > 0 && n % scene.output_interval == 0) ||
            step.final)
          {
            write_fields(output_index, "");
            if (scene.output_format != OutputFormat::none)
              ++output_index;
          }
      }
  }



  template <int dim>
  void
  Simulation<dim>::print_progress(
    const TimeStepInfo                          &step,
    const typename BlockIteration<dim>::Outcome &outcome,
    const unsigned int                           n_steps,
    const unsigned int                           last_step,
    const double                                 step_time,
    const double                                 elapsed)
  {
    dealii::ConditionalOStream pout(std::cout, is_root && scene.verbosity >= 1);
    const unsigned int         n = step.step;
    pout << "step " << std::setw(5) << n;
    if (n_steps > 0)
      pout << "/" << n_steps;
    pout << "  t = " << std::setprecision(6) << std::defaultfloat << step.t_new;
    if (time_params.adaptive)
      pout << "  dt " << std::setprecision(3) << step.dt << "  error "
           << std::scientific << std::setprecision(2) << last_error
           << std::defaultfloat;
    pout << "  Newton " << outcome.nonlinear_iterations << "  linear "
         << outcome.linear_iterations << "  |R| " << std::scientific
         << std::setprecision(2) << outcome.last_residual << std::defaultfloat;
    if (scene.coupling_iterations > 1)
      pout << "  coupling " << outcome.passes << " |R_c| " << std::scientific
           << std::setprecision(2) << outcome.coupled_residual
           << std::defaultfloat;
    pout << "  " << std::fixed << std::setprecision(2) << step_time << " s"
         << std::defaultfloat;
    for (const auto &c : components)
      {
        const std::string summary = c->step_summary();
        if (!summary.empty())
          pout << "  " << summary;
      }
    // estimated time to the end from the mean time per step (adaptive:
    // per unit of simulated time)
    const double       left = time_params.adaptive ?
                                elapsed / (step.t_new - time_params.start_time) *
                            (time_params.end_time - step.t_new) :
                                elapsed / n * (last_step - n);
    const unsigned int secs = static_cast<unsigned int>(left);
    pout << "  ETA " << secs / 3600 << "h" << std::setw(2) << std::setfill('0')
         << (secs / 60) % 60 << "m" << std::setw(2) << secs % 60 << "s"
         << std::setfill(' ') << std::endl;
  }



  namespace
  {
    // Word-wrap a documentation string into '# ' comment lines.
    void
    print_comment(std::ostream      &out,
                  const std::string &text,
                  const std::string &indent)
    {
      std::istringstream words(text);
      std::string        word, line;
      while (words >> word)
        {
          if (!line.empty() && line.size() + word.size() + 1 > 76)
            {
              out << indent << "# " << line << "\n";
              line.clear();
            }
          line += (line.empty() ? "" : " ") + word;
        }
      if (!line.empty())
        out << indent << "# " << line << "\n";
    }

    void
    print_section(std::ostream                      &out,
                  const boost::property_tree::ptree &tree,
                  const std::string                 &indent)
    {
      // entries first, then subsections (as deal.II does)
      for (const auto &child : tree)
        if (child.second.get_optional<std::string>("value"))
          {
            const auto &e = child.second;
            print_comment(out, e.get<std::string>("documentation", ""), indent);
            out << indent
                << "# default: " << e.get<std::string>("default_value", "")
                << "; pattern: "
                << e.get<std::string>("pattern_description", "") << "\n";
            out << indent << "set " << child.first << " = "
                << e.get<std::string>("value", "") << "\n\n";
          }
      for (const auto &child : tree)
        if (!child.second.get_optional<std::string>("value"))
          {
            out << indent << "subsection " << child.first << "\n";
            print_section(out, child.second, indent + "  ");
            out << indent << "end\n\n";
          }
    }
  } // namespace



  template <int dim>
  void
  print_parameters(const InputFile &input)
  {
    dealii::ParameterHandler prm;
    Simulation<dim>::declare_parameters(prm, input);
    input.apply_to(prm);
    std::stringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    std::cout << "# All parameters of valvefsi (" << dim
              << "D), with the values of "
              << (input.filename().empty() ? std::string("the defaults") :
                                             "'" + input.filename() + "'")
              << ".\n# Each entry: documentation, default and pattern, then "
                 "'set Entry = value'.\n\n";
    print_section(std::cout, tree, "");
  }



  template <int dim>
  std::vector<std::pair<std::string, std::string>>
  Simulation<dim>::component_descriptions() const
  {
    std::vector<std::pair<std::string, std::string>> d;
    for (const auto &c : components)
      d.emplace_back(c->name(), c->description());
    return d;
  }



  template <int dim>
  void
  Simulation<dim>::write_mesh(const std::string &file) const
  {
    if (!ends_with(file, ".msh"))
      throw InputError("--write-mesh writes Gmsh files; the file name '" +
                       file + "' must end in .msh.");
    if (dealii::Utilities::MPI::n_mpi_processes(comm) != 1)
      throw InputError("--write-mesh writes the whole mesh from one MPI "
                       "rank; run it without mpirun (or with -np 1).");
    if (triangulation->n_levels() == 0)
      throw InputError("--write-mesh: the scene '" + input.filename() +
                       "' has no mesh (none of its components needs one).");
    // (a Gmsh file holds a conforming mesh: the cells of a locally refined
    // one would not meet at their hanging vertices when read back)
    for (const auto &cell : triangulation->active_cell_iterators())
      for (const auto f : cell->face_indices())
        if (!cell->at_boundary(f) && cell->neighbor_is_coarser(f))
          throw InputError(
            "--write-mesh writes conforming meshes, and Geometry/Local "
            "refinement leaves hanging nodes in the mesh of '" +
            input.filename() +
            "'; write the mesh without it and refine after reading.");
    const auto      parent = std::filesystem::path(file).parent_path();
    std::error_code ignored; // (a failure shows when the file is opened)
    if (!parent.empty())
      std::filesystem::create_directories(parent, ignored);
    std::ofstream out(file);
    if (!out)
      throw InputError("--write-mesh: cannot open '" + file +
                       "' for writing: " + std::strerror(errno) + ".");
    // faces: the boundary ids other than 0 (Gmsh's default on reading)
    out << std::setprecision(17);
    dealii::GridOut grid_out;
    grid_out.set_flags(dealii::GridOutFlags::Msh(true, false));
    grid_out.write_msh(*triangulation, out);
    out.close();
    if (!out)
      throw InputError("--write-mesh: writing '" + file +
                       "' failed: " + std::strerror(errno) + ".");
    std::cout << "valvefsi: wrote the mesh of " << input.filename() << " ("
              << triangulation->n_global_active_cells() << " cells) to " << file
              << "." << std::endl;
  }



  template <int dim>
  int
  run_scene(const CommandLine &cl, const InputFile &input, MPI_Comm comm)
  {
    // The simulation is destroyed before an exception propagates further,
    // so that no destructor runs during stack unwinding (TimerOutput would
    // complain).
    std::exception_ptr failure;
    int                code = exit_completed;
    {
      Simulation<dim> simulation(cl, input, comm);
      try
        {
          simulation.setup();
          if (!cl.write_mesh.empty())
            simulation.write_mesh(cl.write_mesh);
          else if (cl.validate_only)
            {
              if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
                {
                  std::cout << "valvefsi: " << input.filename()
                            << " is valid (parameters, mesh, boundary "
                               "conditions and functionals checked)."
                            << std::endl;
                  // what the scene builds (doc/scenes.md)
                  for (const auto &d : simulation.component_descriptions())
                    std::cout << "  " << d.first << ": " << d.second
                              << std::endl;
                }
            }
          else
            code = simulation.run();
        }
      catch (...)
        {
          failure = std::current_exception();
        }
    }
    if (failure)
      std::rethrow_exception(failure);
    return code;
  }



  template class Simulation<2>;
  template class Simulation<3>;
  template void
  print_parameters<2>(const InputFile &);
  template void
  print_parameters<3>(const InputFile &);
  template int
  run_scene<2>(const CommandLine &, const InputFile &, MPI_Comm);
  template int
  run_scene<3>(const CommandLine &, const InputFile &, MPI_Comm);
} // namespace valvefsi
