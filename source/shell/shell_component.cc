#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/linear_algebra/newton_solver.h>
#include <valvefsi/shell/patch_generators.h>
#include <valvefsi/shell/patch_io.h>
#include <valvefsi/shell/shell_assembly.h>
#include <valvefsi/shell/shell_component.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace valvefsi
{
  namespace shell
  {
    namespace
    {
      // K += factor M for a matrix M whose pattern is part of K's.
      void
      add_scaled(dealii::SparseMatrix<double>       &K,
                 const double                        factor,
                 const dealii::SparseMatrix<double> &M)
      {
        for (unsigned int i = 0; i < M.m(); ++i)
          for (auto it = M.begin(i); it != M.end(i); ++it)
            K.add(i, it->column(), factor * it->value());
      }

    } // namespace



    template <int dim>
    ShellComponent<dim>::ShellComponent(const SceneContext<dim> &context)
      : context(context)
      , is_root(dealii::Utilities::MPI::this_mpi_process(
                  context.mpi_communicator) == 0)
    {}



    template <int dim>
    void
    ShellComponent<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                            const InputFile &)
    {
      ShellParameters::declare_parameters(prm);
    }



    template <int dim>
    void
    ShellComponent<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      check_input(dim == 3,
                  "Scene",
                  "Dimension",
                  "the shell component is a surface in 3D and needs "
                  "Dimension = 3.");
      params.parse_parameters(prm);
    }



    template <int dim>
    void
    ShellComponent<dim>::setup()
    {
      // the patches
      std::vector<NurbsPatch> patches;
      try
        {
          using Source = ShellParameters::Source;
          if (params.source == Source::generator)
            patches.push_back(
              generators::create(params.generator, params.arguments));
          else if (params.source == Source::patch_file)
            patches = read_patch_file(
              resolve_path(params.file, context.input_directory));
          else
            {
              const auto star = params.file.find('*');
              check_input(star != std::string::npos,
                          "Shell/Geometry",
                          "File",
                          "the smesh file name needs a '*' for the patch "
                          "number (e.g. smesh.*.txt).");
              for (unsigned int i = 1; i <= params.n_files; ++i)
                {
                  std::string f = params.file;
                  f.replace(star, 1, std::to_string(i));
                  patches.push_back(
                    read_smesh_file(resolve_path(f, context.input_directory)));
                }
            }
        }
      catch (const std::invalid_argument &e)
        {
          throw InputError("Shell/Geometry",
                           params.source == ShellParameters::Source::generator ?
                             "Arguments" :
                             "File",
                           e.what());
        }
      for (unsigned int k = 0; k < patches.size(); ++k)
        {
          auto &p = patches[k];
          try
            {
              p.refine(params.elevate, params.subdivide);
            }
          catch (const std::invalid_argument &e)
            {
              throw InputError("Shell/Geometry", "Degree elevation", e.what());
            }
          // Kirchhoff-Love needs square-integrable second derivatives: C1
          // inside every patch
          for (unsigned int d = 0; d < 2; ++d)
            {
              const auto &kv = p.knots(d);
              check_input(kv.degree() >= 2,
                          "Shell/Geometry",
                          "Degree elevation",
                          "patch " + std::to_string(k) + " has degree " +
                            std::to_string(kv.degree()) + " in direction " +
                            (d == 0 ? "u" : "v") +
                            " after refinement, but the Kirchhoff-Love shell "
                            "needs degree 2 or more (raise it with Degree "
                            "elevation).");
              const auto &t = kv.knots();
              for (unsigned int i = kv.degree() + 1;
                   i + kv.degree() + 1 < t.size();
                   ++i)
                {
                  unsigned int m = 1;
                  while (i + m + kv.degree() + 1 < t.size() + 1 &&
                         t[i + m] == t[i])
                    ++m;
                  check_input(m < kv.degree(),
                              "Shell/Geometry",
                              "File",
                              "patch " + std::to_string(k) +
                                " repeats an interior knot " +
                                std::to_string(m) + " times in direction " +
                                (d == 0 ? "u" : "v") +
                                ": the surface is only C0 there, and the "
                                "Kirchhoff-Love shell needs C1 inside a patch "
                                "(split it into patches with smooth joints).");
                  i += m - 1;
                }
            }
          shell_model.add_patch(p);
        }
      shell_model.distribute_dofs(params.merge_tolerance);
      shell_model.setup_quadrature(params.extra_quadrature);

      if (is_root && !params.patch_output_file.empty())
        {
          std::ofstream           out(context.output_directory + "/" +
                            params.patch_output_file);
          std::vector<NurbsPatch> refined;
          for (unsigned int k = 0; k < shell_model.n_patches(); ++k)
            refined.push_back(shell_model.patch(k));
          write_patches(out, refined);
        }

      constraints = std::make_unique<ShellConstraints>(params,
                                                       shell_model,
                                                       context.constants);
      loads =
        std::make_unique<ShellLoads>(params, shell_model, context.constants);
      if (params.contact)
        contact = std::make_unique<ShellContact>(shell_model,
                                                 params.contact_penalty,
                                                 params.contact_distance,
                                                 params.contact_search);
      // the output points and reaction locations (input errors before the
      // run, and no parsing in the time loop)
      for (const auto &item : split_items(params.points, false))
        {
          const auto as = split_assignment(item, "Shell/Output", "Points");
          check_input(!as.second.empty(),
                      "Shell/Output",
                      "Points",
                      "the item '" + item + "' names no point.");
          const auto loc = parse_location(
            as.second, shell_model, "Shell/Output", "Points", true);
          check_input(loc.kind != Location::Kind::edge,
                      "Shell/Output",
                      "Points",
                      "'" + as.second + "' is an edge, not a point.");
          output_points.push_back(
            OutputPoint{as.first, loc.patch, loc.u, loc.v});
        }
      for (const auto &item : split_items(params.reactions, false))
        {
          const auto as = split_assignment(item, "Shell/Output", "Reactions");
          check_input(!as.second.empty(),
                      "Shell/Output",
                      "Reactions",
                      "the item '" + item + "' names no location.");
          const auto loc = parse_location(
            as.second, shell_model, "Shell/Output", "Reactions", false);
          output_reactions.push_back(
            OutputReaction{as.first, location_nodes(shell_model, loc)});
        }

      const unsigned int     n = shell_model.n_dofs();
      dealii::Vector<double> zero_state(n);
      constraints->make_increment_constraints(
        context.time.start_time, 1.0, zero_state, true, structure);
      dealii::DynamicSparsityPattern dsp(n, n);
      shell_model.add_sparsity(dsp);
      structure.condense(dsp);
      sparsity.copy_from(dsp);
      mass.reinit(sparsity);
      if (params.dynamic)
        assemble_mass(shell_model,
                      params.material.density * params.material.thickness,
                      mass);
      tangent.reinit(sparsity);
      if (params.linear)
        {
          dealii::Timer timer;
          linear_stiffness.reinit(sparsity);
          dealii::Vector<double> zero(n), f(n);
          assemble_internal(
            shell_model, params.material, zero, f, &linear_stiffness, 1.0);
          assembly_time += timer.wall_time();
        }
      for (auto *vec :
           {&u, &v, &a, &u_old, &v_old, &a_old, &residual, &f_int, &f_ext})
        vec->reinit(n);
      output = std::make_unique<ShellOutput>(context.output_directory, "shell");

      if (is_root && context.verbosity >= 1)
        std::cout << "shell: " << description() << std::endl;
    }



    template <int dim>
    void
    ShellComponent<dim>::rebuild_sparsity()
    {
      const unsigned int             n = shell_model.n_dofs();
      dealii::DynamicSparsityPattern dsp(n, n);
      shell_model.add_sparsity(dsp);
      contact->add_sparsity(dsp);
      structure.condense(dsp);
      // the new pattern is used by the tangent only; mass and linear
      // stiffness keep theirs (added entry by entry)
      tangent.clear();
      contact_sparsity.copy_from(dsp);
      tangent.reinit(contact_sparsity);
    }



    template <int dim>
    void
    ShellComponent<dim>::initialize(const double t0)
    {
      const std::string section = "Shell/Initial conditions";
      Expression<3>     u0(params.initial_displacement,
                       3,
                       context.constants,
                       section,
                       "Displacement");
      Expression<3>     v0(
        params.initial_velocity, 3, context.constants, section, "Velocity");
      u0.function().set_time(t0);
      v0.function().set_time(t0);
      dealii::Vector<double> val(3);
      for (unsigned int n = 0; n < shell_model.n_nodes(); ++n)
        {
          if (!u0.is_zero())
            {
              u0.function().vector_value(shell_model.reference_position(n),
                                         val);
              for (unsigned int c = 0; c < 3; ++c)
                u[3 * n + c] = val[c];
            }
          if (!v0.is_zero())
            {
              v0.function().vector_value(shell_model.reference_position(n),
                                         val);
              for (unsigned int c = 0; c < 3; ++c)
                v[3 * n + c] = val[c];
            }
        }
      // a steady scene ramps prescribed displacements with its load steps
      const double start_factor =
        context.time.mode == TimeParameters::Mode::steady ? 0.0 : 1.0;
      for (const auto &c : constraints->values(t0, start_factor))
        u[c.first] = c.second;
      a = 0;
      if (contact)
        contact->accept(u);
      if (params.dynamic &&
          context.time.mode == TimeParameters::Mode::transient)
        {
          // consistent initial acceleration M a0 = f_ext - f_int - c M v0
          Target target{t0, 1.0, nullptr};
          a = 0;
          assemble(target, false);
          dealii::Vector<double> rhs(residual);
          rhs *= -1;
          dealii::Vector<double> mv(u.size());
          mass.vmult(mv, v);
          rhs.add(-params.mass_damping, mv);
          tangent = 0;
          add_scaled(tangent, 1.0, mass);
          structure.condense(tangent, rhs);
          direct.initialize(tangent);
          direct.vmult(a, rhs);
          structure.distribute(a);
        }
      u_old = u;
      v_old = v;
      a_old = a;
      ++version;
    }



    template <int dim>
    double
    ShellComponent<dim>::assemble(const Target &target, const bool with_tangent)
    {
      dealii::Timer      timer;
      const unsigned int n = u.size();
      f_int                = 0;
      f_ext                = 0;
      if (with_tangent)
        tangent = 0;
      dealii::SparseMatrix<double> *K = with_tangent ? &tangent : nullptr;

      // the state where the forces are evaluated
      const TimeStepInfo    *step = target.step;
      const double           af   = step ? step->scheme.alpha_f : 1.0;
      dealii::Vector<double> u_eval(u);
      if (step)
        {
          u_eval = u_old;
          u_eval.add(af, u, -af, u_old);
        }
      if (params.linear)
        {
          linear_stiffness.vmult(f_int, u_eval);
          if (K)
            add_scaled(*K, af, linear_stiffness);
        }
      else
        assemble_internal(shell_model, params.material, u_eval, f_int, K, af);
      const double t = step ? step->t_alpha_f() : target.time;
      loads->assemble(
        t, target.load_factor, u_eval, params.linear, f_ext, K, af);
      // (the immersed load is the difference of two large terms, the
      // penalty force on the fluid's and on the shell's velocity: its
      // round-off is relative to the larger one)
      const double immersed_scale = assemble_immersed_load(K);
      double       scale =
        std::max({f_int.l2_norm(), f_ext.l2_norm(), immersed_scale});
      residual = f_int;
      residual -= f_ext;
      if (contact)
        contact->assemble(u_eval, residual, K, af);
      if (step)
        {
          const auto  &s  = step->scheme;
          const double dt = step->dt;
          // a_{n+am}, v_{n+af} of the Newmark update of the iterate u
          dealii::Vector<double> acc(n), vel(n), ma(n);
          for (unsigned int i = 0; i < n; ++i)
            {
              const double a1 =
                (u[i] - u_old[i] - dt * v_old[i]) / (s.beta * dt * dt) -
                (0.5 / s.beta - 1) * a_old[i];
              const double v1 =
                v_old[i] + dt * ((1 - s.gamma) * a_old[i] + s.gamma * a1);
              acc[i] = a_old[i] + s.alpha_m * (a1 - a_old[i]);
              vel[i] = v_old[i] + s.alpha_f * (v1 - v_old[i]);
              a[i]   = a1;
              v[i]   = v1;
            }
          acc.add(params.mass_damping, vel);
          mass.vmult(ma, acc);
          residual += ma;
          // with the immersed load the residual is a balance of inertia
          // and penalty forces that may both be much larger than f_int
          // and f_ext: its round-off is relative to the inertia too
          if (!immersed_load.force.empty())
            scale = std::max(scale, ma.l2_norm());
          if (K)
            add_scaled(*K,
                       s.alpha_m / (s.beta * dt * dt) + params.mass_damping *
                                                          s.alpha_f * s.gamma /
                                                          (s.beta * dt),
                       mass);
        }
      assembly_time += timer.wall_time();
      return scale;
    }



    /**
     * The shell problem of one (load or time) step for the NewtonSolver.
     * Every residual evaluation first searches the contact pairs at the
     * iterate (they decide the sparsity of the tangent), then assembles the
     * residual with the tangent, and makes the increment constraints that
     * take the iterate to the prescribed displacements. Converged when the
     * residual of the free DoFs is small relative to the magnitude of the
     * forces, max(|f_int|, |f_ext|), and the prescribed displacements are
     * reached. The update is a direct solve; a singular tangent (a
     * mechanism, a buckled state) stops the iteration as diverged.
     */
    template <int dim>
    class ShellComponent<dim>::NewtonAdapter : public NewtonProblem
    {
    public:
      NewtonAdapter(ShellComponent<dim> &shell, const Target &target)
        : shell(shell)
        , target(target)
        , time(target.step ? target.step->t_new : target.time)
        , du(shell.u.size())
        , rhs(shell.u.size())
      {}

      std::string
      name() const override
      {
        return "shell";
      }

      bool
      jacobian_with_every_residual() const override
      {
        return true;
      }

      double
      residual(const bool with_jacobian) override
      {
        if (shell.contact)
          {
            dealii::Vector<double> u_eval(shell.u);
            if (target.step)
              {
                const double af = target.step->scheme.alpha_f;
                u_eval          = shell.u_old;
                u_eval.add(af, shell.u, -af, shell.u_old);
              }
            shell.contact->search(u_eval);
            shell.rebuild_sparsity();
          }
        scale = shell.assemble(target, with_jacobian);
        // the residual of the free DoFs (tied ones added to their masters)
        rhs = shell.residual;
        shell.structure.condense(rhs);
        const double norm = rhs.l2_norm();
        shell.constraints->make_increment_constraints(
          time, target.load_factor, shell.u, false, shell.increment);
        violation = 0;
        for (unsigned int i = 0; i < shell.u.size(); ++i)
          if (shell.increment.is_inhomogeneously_constrained(i))
            violation =
              std::max(violation,
                       std::abs(shell.increment.get_inhomogeneity(i)));
        return norm;
      }

      double
      reference_norm(const double) const override
      {
        return scale;
      }

      bool
      constraints_satisfied() const override
      {
        return violation <= 1e-14 * std::max(1.0, shell.u.linfty_norm());
      }

      LinearSolve
      solve_for_update(const double, const bool) override
      {
        rhs = shell.residual;
        rhs *= -1;
        du = 0;
        shell.increment.condense(shell.tangent, rhs);
        dealii::Timer timer;
        LinearSolve   result;
        try
          {
            shell.direct.initialize(shell.tangent);
            shell.direct.vmult(du, rhs);
          }
        catch (const std::exception &)
          {
            result.failure =
              "the shell's tangent matrix is singular (a mechanism: check "
              "the boundary conditions and patch joints)";
            return result;
          }
        shell.increment.distribute(du);
        shell.solve_time += timer.wall_time();
        result.iterations = 1;
        return result;
      }

      void
      save_iterate() override
      {
        saved = shell.u;
      }

      void
      set_iterate(const double alpha) override
      {
        shell.u = saved;
        shell.u.add(alpha, du);
      }

    private:
      ShellComponent<dim>   &shell;
      const Target           target;
      const double           time; ///< of the prescribed displacements
      dealii::Vector<double> du, rhs, saved;
      double                 scale     = 0; ///< of the last residual
      double                 violation = 0; ///< of the last residual
    };



    template <int dim>
    SolveReport
    ShellComponent<dim>::newton(const Target &target)
    {
      NewtonParameters np;
      np.max_iterations     = params.max_iterations;
      np.absolute_tolerance = params.absolute_tolerance;
      np.relative_tolerance = params.relative_tolerance;
      np.line_search        = false;
      np.accept_unconverged = false;
      np.jacobian_update    = NewtonParameters::JacobianUpdate::every_iteration;
      NewtonAdapter      problem(*this, target);
      const NewtonSolver newton_solver(np,
                                       ForcingTerm(),
                                       context.verbosity >= 2 && is_root ?
                                         &std::cout :
                                         nullptr);
      return newton_solver.solve(problem);
    }



    template <int dim>
    SolveReport
    ShellComponent<dim>::solve_steady()
    {
      SolveReport total;
      for (unsigned int k = 1; k <= params.load_steps; ++k)
        {
          const Target      target{context.time.start_time,
                              static_cast<double>(k) / params.load_steps,
                              nullptr};
          const SolveReport r = newton(target);
          total.nonlinear_iterations += r.nonlinear_iterations;
          total.linear_iterations += r.linear_iterations;
          if (k == 1)
            total.initial_residual = r.initial_residual;
          total.final_residual = r.final_residual;
          if (!r.accepted)
            {
              total.converged = false;
              total.accepted  = false;
              total.diverged  = r.diverged;
              total.message   = "load step " + std::to_string(k) + " of " +
                              std::to_string(params.load_steps) + ": " +
                              r.message;
              u = u_old;
              return total;
            }
          loads->accept(u);
          if (contact)
            contact->accept(u);
          u_old = u;
        }
      last_iterations = total.nonlinear_iterations;
      return total;
    }



    template <int dim>
    SolveReport
    ShellComponent<dim>::predict(const TimeStepInfo &step)
    {
      // the iterate starts from the last state (constant displacement)
      u                 = u_old;
      coupling_step     = step;
      has_coupling_step = true;
      ++version;
      return SolveReport();
    }



    template <int dim>
    SolveReport
    ShellComponent<dim>::solve_step(const TimeStepInfo &step)
    {
      ++version; // (the iterate moves)
      if (params.dynamic)
        {
          const Target target{step.t_new, 1.0, &step};
          const auto   r  = newton(target);
          last_iterations = r.nonlinear_iterations;
          return r;
        }
      // quasi-static: equilibrium at the loads of t_{n+1}, with the
      // increment from t_n halved if Newton fails (Step halvings)
      SolveReport            total;
      double                 t0 = step.t_old, t1 = step.t_new;
      unsigned int           halvings = 0;
      dealii::Vector<double> u_start(u);
      while (true)
        {
          const Target      target{t1, 1.0, nullptr};
          const SolveReport r = newton(target);
          total.nonlinear_iterations += r.nonlinear_iterations;
          total.linear_iterations += r.linear_iterations;
          total.final_residual = r.final_residual;
          if (r.accepted)
            {
              if (t1 >= step.t_new)
                break;
              loads->accept(u);
              if (contact)
                contact->accept(u);
              u_start = u;
              t0      = t1;
              t1      = step.t_new;
              continue;
            }
          if (halvings >= params.max_step_halvings)
            {
              total.converged = false;
              total.accepted  = false;
              total.diverged  = r.diverged;
              total.message   = r.message;
              break;
            }
          ++halvings;
          u  = u_start;
          t1 = 0.5 * (t0 + t1);
        }
      last_iterations = total.nonlinear_iterations;
      return total;
    }



    template <int dim>
    double
    ShellComponent<dim>::immersed_kinematics(
      dealii::Vector<double> &u_eval,
      dealii::Vector<double> &v_eval,
      dealii::Vector<double> &v_new) const
    {
      if (!has_coupling_step)
        {
          // before the first step: the initial state
          u_eval = u;
          v_eval = v;
          v_new  = v;
          return 0;
        }
      const TimeStepInfo &step = coupling_step;
      const auto         &s    = step.scheme;
      const double        dt   = step.dt;
      const unsigned int  n    = u.size();
      u_eval.reinit(n);
      v_eval.reinit(n);
      v_new.reinit(n);
      if (!params.dynamic)
        {
          // statics: the velocity of the step's displacement increment
          u_eval = u;
          for (unsigned int i = 0; i < n; ++i)
            v_eval[i] = v_new[i] = (u[i] - u_old[i]) / dt;
          return 1.0 / dt;
        }
      const double af = s.alpha_f;
      for (unsigned int i = 0; i < n; ++i)
        {
          const double a1 =
            (u[i] - u_old[i] - dt * v_old[i]) / (s.beta * dt * dt) -
            (0.5 / s.beta - 1) * a_old[i];
          v_new[i]  = v_old[i] + dt * ((1 - s.gamma) * a_old[i] + s.gamma * a1);
          v_eval[i] = v_old[i] + af * (v_new[i] - v_old[i]);
          u_eval[i] = u_old[i] + af * (u[i] - u_old[i]);
        }
      return af * s.gamma / (s.beta * dt);
    }



    template <int dim>
    unsigned int
    ShellComponent<dim>::n_immersed_points() const
    {
      return shell_model.n_quadrature_points();
    }



    template <int dim>
    void
    ShellComponent<dim>::immersed_points(Points &points) const
    {
      dealii::Vector<double> u_eval, v_eval, v_new;
      immersed_kinematics(u_eval, v_eval, v_new);
      const unsigned int n = n_immersed_points();
      points.position.resize(n);
      points.normal.resize(n);
      points.weight.resize(n);
      points.velocity.resize(n);
      points.new_velocity.resize(n);
      unsigned int i = 0;
      for (const auto &e : shell_model.elements())
        for (const auto &p : e.points)
          {
            const auto           q = shell_model.current_q(e, p, u_eval);
            dealii::Tensor<1, 3> xu, xv;
            for (unsigned int c = 0; c < 3; ++c)
              {
                xu[c] = q[c];
                xv[c] = q[3 + c];
              }
            const dealii::Tensor<1, 3> normal =
              dealii::cross_product_3d(xu, xv);
            const double jac   = normal.norm();
            points.position[i] = shell_model.current_point(e, p, u_eval);
            points.normal[i]   = normal / jac;
            points.weight[i]   = p.weight * jac;
            dealii::Tensor<1, 3> v, vn;
            for (unsigned int a = 0; a < e.nodes.size(); ++a)
              for (unsigned int c = 0; c < 3; ++c)
                {
                  v[c] += p.d[a][0] * v_eval[3 * e.nodes[a] + c];
                  vn[c] += p.d[a][0] * v_new[3 * e.nodes[a] + c];
                }
            points.velocity[i]     = v;
            points.new_velocity[i] = vn;
            ++i;
          }
    }



    template <int dim>
    void
    ShellComponent<dim>::set_immersed_load(const Load &load)
    {
      Assert(load.force.size() == n_immersed_points() &&
               load.stiffness.size() == n_immersed_points(),
             dealii::ExcInternalError());
      immersed_load = load;
    }



    template <int dim>
    double
    ShellComponent<dim>::assemble_immersed_load(dealii::SparseMatrix<double> *K)
    {
      if (immersed_load.force.empty())
        return 0;
      dealii::Timer          timer;
      dealii::Vector<double> gross(f_ext.size());
      dealii::Vector<double> u_eval, v_eval, v_new;
      const double           cv = immersed_kinematics(u_eval, v_eval, v_new);
      unsigned int           i  = 0;
      for (const auto &e : shell_model.elements())
        for (const auto &p : e.points)
          {
            const auto          &k = immersed_load.stiffness[i];
            dealii::Tensor<1, 3> v;
            for (unsigned int a = 0; a < e.nodes.size(); ++a)
              for (unsigned int c = 0; c < 3; ++c)
                v[c] += p.d[a][0] * v_eval[3 * e.nodes[a] + c];
            // f = force - stiffness v(u): into f_ext; -df/du into K
            const dealii::Tensor<1, 3> f = immersed_load.force[i] - k * v;
            for (unsigned int a = 0; a < e.nodes.size(); ++a)
              {
                const double Na = p.d[a][0];
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    f_ext[3 * e.nodes[a] + c] += Na * f[c];
                    gross[3 * e.nodes[a] + c] += Na * immersed_load.force[i][c];
                  }
                if (K != nullptr)
                  for (unsigned int b = 0; b < e.nodes.size(); ++b)
                    {
                      const double NN = Na * p.d[b][0] * cv;
                      for (unsigned int c = 0; c < 3; ++c)
                        for (unsigned int d = 0; d < 3; ++d)
                          if (k[c][d] != 0)
                            K->add(3 * e.nodes[a] + c,
                                   3 * e.nodes[b] + d,
                                   NN * k[c][d]);
                    }
              }
            ++i;
          }
      immersed_time += timer.wall_time();
      return gross.l2_norm();
    }



    template <int dim>
    dealii::Tensor<1, 3>
    ShellComponent<dim>::immersed_force() const
    {
      dealii::Tensor<1, 3> total;
      if (immersed_load.force.empty())
        return total;
      dealii::Vector<double> u_eval, v_eval, v_new;
      immersed_kinematics(u_eval, v_eval, v_new);
      unsigned int i = 0;
      for (const auto &e : shell_model.elements())
        for (const auto &p : e.points)
          {
            dealii::Tensor<1, 3> v;
            for (unsigned int a = 0; a < e.nodes.size(); ++a)
              for (unsigned int c = 0; c < 3; ++c)
                v[c] += p.d[a][0] * v_eval[3 * e.nodes[a] + c];
            total += immersed_load.force[i] - immersed_load.stiffness[i] * v;
            ++i;
          }
      return total;
    }



    template <int dim>
    double
    ShellComponent<dim>::coupling_residual(const TimeStepInfo &step)
    {
      if (immersed_load.force.empty())
        return -1;
      // the residual of the free DoFs at the iterate with the coupling's
      // latest load (assemble() only refreshes caches derived from u)
      const Target target = params.dynamic ? Target{step.t_new, 1.0, &step} :
                                             Target{step.t_new, 1.0, nullptr};
      assemble(target, false);
      dealii::Vector<double> rhs(residual);
      structure.condense(rhs);
      for (unsigned int i = 0; i < rhs.size(); ++i)
        if (constraints->is_constrained(i))
          rhs[i] = 0;
      return rhs.l2_norm();
    }



    template <int dim>
    void
    ShellComponent<dim>::accept_step(const TimeStepInfo &)
    {
      loads->accept(u);
      if (contact)
        contact->accept(u);
      u_old = u;
      v_old = v;
      a_old = a;
    }



    template <int dim>
    void
    ShellComponent<dim>::reject_step()
    {
      ++version;
      u = u_old;
      v = v_old;
      a = a_old;
    }



    template <int dim>
    FunctionalValues
    ShellComponent<dim>::functionals(const TimeStepInfo &)
    {
      FunctionalValues values;
      for (const auto &p : output_points)
        {
          const auto d = shell_model.displacement(p.patch, p.u, p.v, u);
          values.emplace_back(p.name + "_ux", d[0]);
          values.emplace_back(p.name + "_uy", d[1]);
          values.emplace_back(p.name + "_uz", d[2]);
        }
      for (const auto &r : output_reactions)
        {
          dealii::Tensor<1, 3> sum;
          for (const unsigned int n : r.nodes)
            for (unsigned int c = 0; c < 3; ++c)
              sum[c] += residual[3 * n + c];
          values.emplace_back(r.name + "_Rx", sum[0]);
          values.emplace_back(r.name + "_Ry", sum[1]);
          values.emplace_back(r.name + "_Rz", sum[2]);
        }
      // the maximum in-plane principal strain on both faces
      max_mipe_top = max_mipe_bottom = -1e300;
      const double h                 = params.material.thickness;
      for (const auto &e : shell_model.elements())
        for (const auto &p : e.points)
          {
            const auto q = shell_model.current_q(e, p, u);
            max_mipe_top =
              std::max(max_mipe_top,
                       max_principal_strain(p.reference, q, h / 2));
            max_mipe_bottom =
              std::max(max_mipe_bottom,
                       max_principal_strain(p.reference, q, -h / 2));
          }
      values.emplace_back("shell_mipe_top", max_mipe_top);
      values.emplace_back("shell_mipe_bottom", max_mipe_bottom);
      if (params.energy_output)
        {
          dealii::Vector<double> mv(u.size());
          mass.vmult(mv, v);
          values.emplace_back("kinetic_energy", 0.5 * (v * mv));
          dealii::Vector<double> ku(u.size());
          const double           kinetic = 0.5 * (v * mv);
          double                 strain  = 0;
          if (params.linear)
            {
              linear_stiffness.vmult(ku, u);
              strain = 0.5 * (u * ku);
            }
          else
            strain = strain_energy(shell_model, params.material, u);
          values.emplace_back("strain_energy", strain);
          values.emplace_back("total_energy", kinetic + strain);
        }
      if (contact)
        {
          const auto &f = contact->patch_forces();
          for (unsigned int k = 0; k < f.size(); ++k)
            for (unsigned int c = 0; c < 3; ++c)
              values.emplace_back("contact_force_" + std::to_string(k) + "_" +
                                    std::string(1, 'x' + c),
                                  f[k][c]);
          values.emplace_back("contact_min_distance", contact->min_distance());
          values.emplace_back("contact_points", contact->n_active());
        }
      values.emplace_back("shell_newton", last_iterations);
      return values;
    }



    template <int dim>
    void
    ShellComponent<dim>::write_output(const unsigned int output_index,
                                      const double       time,
                                      const std::string &suffix)
    {
      if (!is_root || context.output_format == OutputFormat::none)
        return;
      output->write(shell_model,
                    params.material,
                    suffix == "_last_good" ? u_old : u,
                    params.output_subdivisions,
                    output_index,
                    time,
                    suffix);
    }



    template <int dim>
    std::string
    ShellComponent<dim>::step_summary() const
    {
      std::ostringstream s;
      s << "shell MIPE " << std::setprecision(3) << max_mipe_top << "/"
        << max_mipe_bottom;
      if (contact)
        s << " contact " << contact->n_active();
      return s.str();
    }



    template <int dim>
    std::map<std::string, unsigned long long>
    ShellComponent<dim>::n_dofs() const
    {
      return {{"shell", shell_model.n_dofs()}};
    }



    template <int dim>
    std::string
    ShellComponent<dim>::description() const
    {
      unsigned int p_min = 100, p_max = 0;
      for (unsigned int k = 0; k < shell_model.n_patches(); ++k)
        for (unsigned int d = 0; d < 2; ++d)
          {
            p_min = std::min(p_min, shell_model.patch(k).knots(d).degree());
            p_max = std::max(p_max, shell_model.patch(k).knots(d).degree());
          }
      std::ostringstream s;
      s << shell_model.n_patches() << " patch(es), "
        << shell_model.elements().size() << " elements of degree " << p_min
        << (p_max != p_min ? "-" + std::to_string(p_max) : std::string())
        << ", " << shell_model.n_nodes() << " control points, "
        << shell_model.n_dofs() << " DoFs ("
        << (constraints ? constraints->n_constrained() : 0U)
        << " constrained), " << shell_model.n_quadrature_points()
        << " Gauss points" << (params.linear ? ", linear" : "")
        << (params.dynamic ? ", dynamic" : ", static")
        << (params.contact ? ", contact" : "")
        << "; solved whole on every rank";
      return s.str();
    }



    template <int dim>
    std::map<std::string, double>
    ShellComponent<dim>::phase_times() const
    {
      std::map<std::string, double> t{{"shell assembly", assembly_time},
                                      {"shell immersed load assembly",
                                       immersed_time},
                                      {"shell solve", solve_time}};
      if (contact)
        t["shell contact search"] = contact->search_time();
      return t;
    }



    template class ShellComponent<2>;
    template class ShellComponent<3>;
  } // namespace shell



  namespace
  {
    template <int dim>
    struct RegisterShellComponent
    {
      RegisterShellComponent()
      {
        ComponentEntry<dim> entry;
        entry.description =
          "Kirchhoff-Love isogeometric shells (B-spline/NURBS patches, "
          "St. Venant-Kirchhoff or Lee-Sacks, statics and dynamics, "
          "leaflet contact); needs no fluid mesh.";
        entry.declare    = &shell::ShellComponent<dim>::declare_parameters;
        entry.needs_mesh = false;
        entry.create     = [](const SceneContext<dim> &context) {
          return std::unique_ptr<Component<dim>>(
            new shell::ShellComponent<dim>(context));
        };
        ComponentRegistry<dim>::instance().add("shell", entry);
      }
    };
    RegisterShellComponent<2> register_shell_2d;
    RegisterShellComponent<3> register_shell_3d;
  } // namespace
} // namespace valvefsi
