#include <deal.II/base/utilities.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/input_file.h>
#include <valvefsi/core/time_series.h>
#include <valvefsi/fluid/boundary_condition.h>

#include <cmath>

namespace valvefsi
{
  using dealii::Tensor;

  // ----------------------------------------------------------------------
  // Base class defaults
  // ----------------------------------------------------------------------
  template <int dim>
  void
  FluidBoundaryCondition<dim>::set_time(const double)
  {}

  template <int dim>
  const dealii::Function<dim> *
  FluidBoundaryCondition<dim>::strong_velocity() const
  {
    return nullptr;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::has_face_terms() const
  {
    return false;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::face_terms_in_matrix() const
  {
    return backflow > 0;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::is_time_dependent() const
  {
    return false;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::no_normal_flux() const
  {
    return false;
  }

  template <int dim>
  void
  FluidBoundaryCondition<dim>::assemble_face_point(const FacePointData<dim> &,
                                                   LocalSystem<dim> &,
                                                   const bool) const
  {}

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::follows_mesh() const
  {
    return false;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::zero_tangential_velocity() const
  {
    return false;
  }

  template <int dim>
  bool
  FluidBoundaryCondition<dim>::needs_flow_rate() const
  {
    return false;
  }

  template <int dim>
  void
  FluidBoundaryCondition<dim>::set_flow_rate(const double)
  {}

  template <int dim>
  double
  FluidBoundaryCondition<dim>::flow_rate_stiffness() const
  {
    return 0;
  }

  template <int dim>
  double
  FluidBoundaryCondition<dim>::flow_rate_pressure() const
  {
    return 0;
  }

  template <int dim>
  void
  FluidBoundaryCondition<dim>::begin_step(const TimeStepInfo *)
  {}

  template <int dim>
  void
  FluidBoundaryCondition<dim>::end_step()
  {}

  template <int dim>
  void
  FluidBoundaryCondition<dim>::initialize_state(const double)
  {}

  template <int dim>
  std::vector<std::pair<std::string, double>>
  FluidBoundaryCondition<dim>::functionals(const std::string &) const
  {
    return {};
  }

  template <int dim>
  void
  FluidBoundaryCondition<dim>::parse_common_parameters(
    dealii::ParameterHandler       &prm,
    const BoundaryConditionContext &context)
  {
    backflow = prm.get_double("Backflow stabilization");
    check_input(backflow == 0 || strong_velocity() == nullptr,
                context.section,
                "Backflow stabilization",
                "the velocity of this boundary is imposed strongly, so "
                "backflow stabilization has no effect; set it to 0 or use "
                "an outflow type (traction, do-nothing, resistance, rcr).");
  }

  template <int dim>
  double
  FluidBoundaryCondition<dim>::backflow_coefficient() const
  {
    return backflow;
  }



  template <int dim>
  void
  add_backflow_stabilization(const FacePointData<dim> &d,
                             const double              gamma,
                             LocalSystem<dim>         &local,
                             const bool                with_matrix)
  {
    const double an = d.a * d.normal;
    if (an >= 0)
      return;
    // residual: - gamma rho (a.n) (w.u) on inflow parts (a.n < 0)
    const double c = -gamma * d.density * d.JxW;
    const auto  &N = *d.N;
    for (unsigned int a = 0; a < local.n_s; ++a)
      for (unsigned int i = 0; i < dim; ++i)
        local.res(i, a) += c * an * d.u[i] * N[a];
    if (!with_matrix)
      return;
    // d/du_{n+1}: c cf [(N_b n_j) u_i + (a.n) delta_ij N_b] N_a
    const double cc = c * d.cf;
    for (unsigned int a = 0; a < local.n_s; ++a)
      for (unsigned int b = 0; b < local.n_s; ++b)
        {
          const double nn = cc * N[a] * N[b];
          for (unsigned int i = 0; i < dim; ++i)
            {
              for (unsigned int j = 0; j < dim; ++j)
                local(i, a, j, b) += nn * d.u[i] * d.normal[j];
              local(i, a, i, b) += nn * an;
            }
        }
  }



  template <int dim>
  VelocityFunction<dim>::VelocityFunction(dealii::Function<dim> &velocity)
    : dealii::Function<dim>(dim + 1)
    , velocity(velocity)
  {}

  template <int dim>
  double
  VelocityFunction<dim>::value(const dealii::Point<dim> &p,
                               const unsigned int        component) const
  {
    return component < dim ? velocity.value(p, component) : 0.0;
  }

  template <int dim>
  void
  VelocityFunction<dim>::vector_value(const dealii::Point<dim> &p,
                                      dealii::Vector<double>   &values) const
  {
    for (unsigned int c = 0; c < dim; ++c)
      values[c] = velocity.value(p, c);
    values[dim] = 0;
  }

  template <int dim>
  void
  VelocityFunction<dim>::set_time(const double t)
  {
    dealii::Function<dim>::set_time(t);
    velocity.set_time(t);
  }



  namespace
  {
    const std::vector<std::string> penalty_variables = {"h", "mu", "rho", "k"};

    // ----------------------------------------------------------------------
    // Strong Dirichlet velocity
    // ----------------------------------------------------------------------
    template <int dim>
    class DirichletCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const BoundaryConditionContext &context) override
      {
        velocity = std::make_unique<Expression<dim>>(prm.get("Velocity"),
                                                     dim,
                                                     *context.constants,
                                                     context.section,
                                                     "Velocity");
        wrapper = std::make_unique<VelocityFunction<dim>>(velocity->function());
      }

      void
      set_time(const double t) override
      {
        wrapper->set_time(t);
      }

      const dealii::Function<dim> *
      strong_velocity() const override
      {
        return wrapper.get();
      }

      bool
      is_time_dependent() const override
      {
        return !velocity->is_time_independent();
      }

    private:
      std::unique_ptr<Expression<dim>>       velocity;
      std::unique_ptr<VelocityFunction<dim>> wrapper;
    };



    // ----------------------------------------------------------------------
    // Free slip: u.n = 0 imposed strongly (deal.II's no-normal-flux
    // constraints, with normals averaged at edges and corners), zero
    // tangential traction (natural).
    // ----------------------------------------------------------------------
    template <int dim>
    class SlipCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler &,
                       const BoundaryConditionContext &) override
      {}

      bool
      no_normal_flux() const override
      {
        return true;
      }
    };



    // ----------------------------------------------------------------------
    // Do-nothing (natural) boundary: no terms at all.
    // ----------------------------------------------------------------------
    template <int dim>
    class DoNothingCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler &,
                       const BoundaryConditionContext &) override
      {}
    };



    // ----------------------------------------------------------------------
    // Traction h = Traction(x,t) - (Pressure(x,t) + table(t)) n
    // Residual: - int w . h
    // ----------------------------------------------------------------------
    template <int dim>
    class TractionCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const BoundaryConditionContext &context) override
      {
        traction        = std::make_unique<Expression<dim>>(prm.get("Traction"),
                                                     dim,
                                                     *context.constants,
                                                     context.section,
                                                     "Traction");
        pressure        = std::make_unique<Expression<dim>>(prm.get("Pressure"),
                                                     1,
                                                     *context.constants,
                                                     context.section,
                                                     "Pressure");
        tangential_zero = prm.get("Tangential velocity") == "zero";
        const std::string table =
          resolve_path(prm.get("Pressure table"), context.input_directory);
        if (!table.empty())
          series = TimeSeries(table,
                              prm.get("Pressure table column"),
                              prm.get_bool("Pressure table periodic"),
                              prm.get_double("Pressure table scale"),
                              context.section,
                              "Pressure table");
      }

      void
      set_time(const double t) override
      {
        traction->function().set_time(t);
        pressure->function().set_time(t);
        table_value = series.empty() ? 0.0 : series.value(t);
      }

      bool
      has_face_terms() const override
      {
        return !(traction->is_zero() && pressure->is_zero() &&
                 series.empty()) ||
               this->needs_flow_rate();
      }

      bool
      zero_tangential_velocity() const override
      {
        return tangential_zero;
      }

      void
      assemble_face_point(const FacePointData<dim> &d,
                          LocalSystem<dim>         &local,
                          const bool) const override
      {
        Tensor<1, dim> h;
        if (!traction->is_zero())
          for (unsigned int c = 0; c < dim; ++c)
            h[c] = traction->function().value(d.x, c);
        double p = table_value + this->flow_rate_pressure();
        if (!pressure->is_zero())
          p += pressure->function().value(d.x);
        h -= p * d.normal;
        const auto &N = *d.N;
        for (unsigned int a = 0; a < local.n_s; ++a)
          for (unsigned int i = 0; i < dim; ++i)
            local.res(i, a) -= N[a] * h[i] * d.JxW;
      }

    private:
      std::unique_ptr<Expression<dim>> traction;
      std::unique_ptr<Expression<dim>> pressure;
      TimeSeries                       series;
      double                           table_value     = 0;
      bool                             tangential_zero = false;
    };



    // ----------------------------------------------------------------------
    // No-slip on a (possibly moving) wall: u = mesh velocity, strongly.
    // ----------------------------------------------------------------------
    template <int dim>
    class NoSlipCondition : public FluidBoundaryCondition<dim>
    {
    public:
      NoSlipCondition()
        : zero(dim + 1)
      {}

      void
      parse_parameters(dealii::ParameterHandler &,
                       const BoundaryConditionContext &) override
      {}

      const dealii::Function<dim> *
      strong_velocity() const override
      {
        return &zero;
      }

      bool
      follows_mesh() const override
      {
        return true;
      }

    private:
      dealii::Functions::ZeroFunction<dim> zero;
    };



    // ----------------------------------------------------------------------
    // Resistance outflow: traction -(p0 + R Q) n (Hsu et al. 2015), p0 from
    // Pressure and Pressure table as for 'traction'.
    // ----------------------------------------------------------------------
    template <int dim>
    class ResistanceCondition : public TractionCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const BoundaryConditionContext &context) override
      {
        TractionCondition<dim>::parse_parameters(prm, context);
        resistance = prm.get_double("Resistance");
      }

      bool
      needs_flow_rate() const override
      {
        return true;
      }

      void
      set_flow_rate(const double q) override
      {
        flow_rate = q;
      }

      double
      flow_rate_stiffness() const override
      {
        return resistance;
      }

      double
      flow_rate_pressure() const override
      {
        return resistance * flow_rate;
      }

    private:
      double resistance = 0;
      double flow_rate  = 0;
    };



    // ----------------------------------------------------------------------
    // Three-element Windkessel (RCR): P = R_p Q + p_c,
    // C dp_c/dt = Q - (p_c - p_d) / R_d, integrated with the fluid's
    // generalized-alpha scheme (the ODE residual at t_{n+alpha_m} /
    // t_{n+alpha_f} like the fluid's), so the coupled step stays second
    // order. With x = pdot_{n+1}:
    //   C pdot_{n+alpha_m} = Q_{n+alpha_f} - (p_{n+alpha_f} - p_d) / R_d,
    //   p_{n+1} = p_n + dt (pdot_n + gamma (x - pdot_n)),
    // which is linear in Q: p_{n+alpha_f} = a + b Q.
    // ----------------------------------------------------------------------
    template <int dim>
    class RCRCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const BoundaryConditionContext &context) override
      {
        r_p             = prm.get_double("Proximal resistance");
        cap             = prm.get_double("Capacitance");
        r_d             = prm.get_double("Distal resistance");
        p_d             = prm.get_double("Distal pressure");
        p_c             = prm.get_double("Initial capacitor pressure");
        tangential_zero = prm.get("Tangential velocity") == "zero";
        check_input(cap > 0,
                    context.section,
                    "Capacitance",
                    "the capacitance of an 'rcr' outflow must be positive.");
        check_input(r_d > 0,
                    context.section,
                    "Distal resistance",
                    "the distal resistance of an 'rcr' outflow must be "
                    "positive.");
      }

      bool
      has_face_terms() const override
      {
        return true;
      }

      bool
      zero_tangential_velocity() const override
      {
        return tangential_zero;
      }

      bool
      needs_flow_rate() const override
      {
        return true;
      }

      void
      initialize_state(const double q) override
      {
        flow_rate = q;
        p_c_rate  = (q - (p_c - p_d) / r_d) / cap;
      }

      void
      begin_step(const TimeStepInfo *s) override
      {
        step = s == nullptr ? TimeStepInfo() : *s;
        if (s == nullptr)
          return;
        const auto  &g  = step.scheme;
        const double dt = step.dt;
        denominator     = cap * g.alpha_m + g.alpha_f * dt * g.gamma / r_d;
        // x(Q) = (Q - x0_num) / denominator
        x0_num =
          (p_c + g.alpha_f * dt * (1.0 - g.gamma) * p_c_rate - p_d) / r_d +
          cap * (1.0 - g.alpha_m) * p_c_rate;
      }

      void
      set_flow_rate(const double q) override
      {
        flow_rate = q;
      }

      double
      flow_rate_stiffness() const override
      {
        if (step.steady)
          return r_p + r_d;
        return r_p +
               step.scheme.alpha_f * step.dt * step.scheme.gamma / denominator;
      }

      double
      flow_rate_pressure() const override
      {
        return r_p * flow_rate + capacitor_pressure_at_alpha_f();
      }

      void
      end_step() override
      {
        if (step.steady)
          {
            p_c      = p_d + r_d * flow_rate;
            p_c_rate = 0;
            return;
          }
        const double x = rate_at_new_level();
        p_c            = capacitor_pressure_at(1.0);
        p_c_rate       = x;
      }

      void
      assemble_face_point(const FacePointData<dim> &d,
                          LocalSystem<dim>         &local,
                          const bool) const override
      {
        const double p = flow_rate_pressure();
        const auto  &N = *d.N;
        for (unsigned int a = 0; a < local.n_s; ++a)
          for (unsigned int i = 0; i < dim; ++i)
            local.res(i, a) += N[a] * p * d.normal[i] * d.JxW;
      }

      std::vector<std::pair<std::string, double>>
      functionals(const std::string &name) const override
      {
        return {{"p_c(" + name + ")", p_c}};
      }

    private:
      double
      capacitor_pressure_at_alpha_f() const
      {
        if (step.steady)
          return p_d + r_d * flow_rate;
        return capacitor_pressure_at(step.scheme.alpha_f);
      }

      /// pdot_{n+1} for the current flow rate (linear in Q).
      double
      rate_at_new_level() const
      {
        return (flow_rate - x0_num) / denominator;
      }

      /// p_c at t_{n+theta}: p_n + theta dt (pdot_n + gamma (pdot_{n+1} -
      /// pdot_n)) for the current flow rate.
      double
      capacitor_pressure_at(const double theta) const
      {
        return p_c + theta * step.dt *
                       (p_c_rate +
                        step.scheme.gamma * (rate_at_new_level() - p_c_rate));
      }

      double       r_p = 0, cap = 1, r_d = 1, p_d = 0;
      double       p_c = 0, p_c_rate = 0; ///< state at t_n
      double       flow_rate   = 0;
      double       denominator = 1, x0_num = 0;
      bool         tangential_zero = false;
      TimeStepInfo step;
    };



    // ----------------------------------------------------------------------
    // Weakly imposed Dirichlet velocity (Bazilevs & Hughes 2007; Hsu et al.
    // 2015, Eq. (10)), with e = u - g:
    //   - w.(sigma n) - (2 mu eps(w) n + q n).e - rho min(a.n,0) w.e
    //   + tau_T (w - (w.n)n).(e - (e.n)n) + tau_N (w.n)(e.n)
    // ----------------------------------------------------------------------
    template <int dim>
    class WeakDirichletCondition : public FluidBoundaryCondition<dim>
    {
    public:
      void
      parse_parameters(dealii::ParameterHandler       &prm,
                       const BoundaryConditionContext &context) override
      {
        velocity = std::make_unique<Expression<dim>>(prm.get("Velocity"),
                                                     dim,
                                                     *context.constants,
                                                     context.section,
                                                     "Velocity");
        tau_t    = std::make_unique<Formula>(prm.get("Tangential penalty"),
                                          penalty_variables,
                                          *context.constants,
                                          context.section,
                                          "Tangential penalty");
        tau_n    = std::make_unique<Formula>(prm.get("Normal penalty"),
                                          penalty_variables,
                                          *context.constants,
                                          context.section,
                                          "Normal penalty");
        // Check that the penalties are positive for a typical element.
        const std::vector<double> probe = {1.0,
                                           context.viscosity,
                                           context.density,
                                           double(context.degree)};
        check_input((*tau_t)(probe) > 0,
                    context.section,
                    "Tangential penalty",
                    "the penalty must be positive.");
        check_input((*tau_n)(probe) > 0,
                    context.section,
                    "Normal penalty",
                    "the penalty must be positive.");
      }

      void
      set_time(const double t) override
      {
        velocity->function().set_time(t);
      }

      bool
      has_face_terms() const override
      {
        return true;
      }

      bool
      face_terms_in_matrix() const override
      {
        return true;
      }

      void
      assemble_face_point(const FacePointData<dim> &d,
                          LocalSystem<dim>         &local,
                          const bool                with_matrix) const override
      {
        const auto  &N  = *d.N;
        const auto  &dN = *d.dN;
        const auto  &n  = d.normal;
        const double mu = d.viscosity, rho = d.density, cf = d.cf;

        Tensor<1, dim> g;
        if (!velocity->is_zero())
          for (unsigned int c = 0; c < dim; ++c)
            g[c] = velocity->function().value(d.x, c);
        const Tensor<1, dim> e = d.u - g;

        vars[0]         = d.h_n;
        vars[1]         = mu;
        vars[2]         = rho;
        vars[3]         = d.degree;
        const double tT = (*tau_t)(vars);
        const double tN = (*tau_n)(vars);

        const Tensor<2, dim> visc    = mu * (d.grad_u + transpose(d.grad_u));
        const Tensor<1, dim> sigma_n = visc * n - d.p * n;
        const double         an      = d.a * n;
        const double         beta    = an < 0 ? an : 0.0;
        const double         en      = e * n;
        const double         JxW     = d.JxW;

        for (unsigned int a = 0; a < local.n_s; ++a)
          {
            const double dNa_n = dN[a] * n;
            const double dNa_e = dN[a] * e;
            for (unsigned int i = 0; i < dim; ++i)
              local.res(i, a) +=
                (-N[a] * sigma_n[i] - mu * (e[i] * dNa_n + n[i] * dNa_e) -
                 rho * beta * N[a] * e[i] + tT * N[a] * e[i] +
                 (tN - tT) * N[a] * n[i] * en) *
                JxW;
            local.res(dim, a) -= N[a] * en * JxW;
          }

        if (!with_matrix)
          return;

        for (unsigned int b = 0; b < local.n_s; ++b)
          {
            const double dNb_n = dN[b] * n;
            for (unsigned int j = 0; j < dim; ++j)
              {
                // d(sigma n)_i / d u_{j,b} = cf mu (delta_ij dNb.n + dNb_i n_j)
                // d beta / d u_{j,b} = cf N_b n_j   (inflow part only)
                const double dbeta = an < 0 ? cf * N[b] * n[j] : 0.0;
                for (unsigned int a = 0; a < local.n_s; ++a)
                  {
                    const double dNa_n = dN[a] * n;
                    for (unsigned int i = 0; i < dim; ++i)
                      {
                        const double dij = (i == j) ? 1.0 : 0.0;
                        const double dsn =
                          cf * mu * (dij * dNb_n + dN[b][i] * n[j]);
                        const double val =
                          -N[a] * dsn -
                          mu * cf * N[b] * (dij * dNa_n + n[i] * dN[a][j]) -
                          rho * (beta * cf * N[b] * dij + dbeta * e[i]) * N[a] +
                          tT * N[a] * cf * N[b] * dij +
                          (tN - tT) * N[a] * n[i] * cf * N[b] * n[j];
                        local(i, a, j, b) += val * JxW;
                      }
                    local(dim, a, j, b) -= N[a] * cf * N[b] * n[j] * JxW;
                  }
              }
            // pressure trial: d(sigma n)_i / dp_b = -N_b n_i
            for (unsigned int a = 0; a < local.n_s; ++a)
              for (unsigned int i = 0; i < dim; ++i)
                local(i, a, dim, b) += N[a] * N[b] * n[i] * JxW;
          }
      }

    private:
      std::unique_ptr<Expression<dim>> velocity;
      std::unique_ptr<Formula>         tau_t;
      std::unique_ptr<Formula>         tau_n;
      mutable std::vector<double>      vars = std::vector<double>(4);
    };



    template <int dim>
    struct RegisterBoundaryConditions
    {
      RegisterBoundaryConditions()
      {
        auto &r = BoundaryConditionRegistry<dim>::instance();
        r.add("dirichlet",
              "velocity imposed strongly (nodal interpolation of Velocity "
              "at t_{n+1}).",
              [] { return std::make_unique<DirichletCondition<dim>>(); });
        r.add("slip",
              "free slip: zero normal velocity imposed strongly, zero "
              "tangential traction (symmetry planes, inviscid walls).",
              [] { return std::make_unique<SlipCondition<dim>>(); });
        r.add("do-nothing",
              "natural outflow condition (zero traction, no terms).",
              [] { return std::make_unique<DoNothingCondition<dim>>(); });
        r.add("traction",
              "prescribed traction h = Traction - (Pressure + table) n; the "
              "table is a CSV time series (Pressure table).",
              [] { return std::make_unique<TractionCondition<dim>>(); });
        r.add("no-slip",
              "the velocity equals the mesh velocity (zero on a fixed "
              "wall), imposed strongly at the nodes of the configuration "
              "at t_{n+1}.",
              [] { return std::make_unique<NoSlipCondition<dim>>(); });
        r.add("resistance",
              "resistance outflow: traction -(p0 + Resistance Q) n with Q "
              "the flow rate through the boundary, implicit in the Newton "
              "iteration (exact tangent as a rank-one term); p0 from "
              "Pressure and Pressure table as for 'traction'.",
              [] { return std::make_unique<ResistanceCondition<dim>>(); });
        r.add("rcr",
              "three-element Windkessel outflow: traction -P n, "
              "P = R_p Q + p_c, C dp_c/dt = Q - (p_c - p_d)/R_d, integrated "
              "with the fluid's generalized-alpha scheme and implicit in "
              "the Newton iteration.",
              [] { return std::make_unique<RCRCondition<dim>>(); });
        r.add("weak dirichlet",
              "Velocity imposed weakly by Nitsche's method with the "
              "consistency, adjoint-consistency, inflow and penalty terms "
              "of Bazilevs & Hughes (2007) / Hsu et al. (2015) Eq. (10); "
              "penalties Tangential penalty and Normal penalty.",
              [] { return std::make_unique<WeakDirichletCondition<dim>>(); });
      }
    };

    RegisterBoundaryConditions<2> register_bcs_2d;
    RegisterBoundaryConditions<3> register_bcs_3d;
  } // namespace



  template <int dim>
  void
  declare_boundary_condition_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    const auto &r = BoundaryConditionRegistry<dim>::instance();
    prm.declare_entry("Type",
                      "do-nothing",
                      Selection(r.names_list("|")),
                      "Boundary condition type. " + r.documentation());
    prm.declare_entry("Velocity",
                      zero_expression(dim),
                      Anything(),
                      "Velocity for 'dirichlet' and 'weak dirichlet': a "
                      "muParser expression of x, y(, z), t per component, "
                      "separated by ';'.");
    prm.declare_entry("Traction",
                      zero_expression(dim),
                      Anything(),
                      "Traction vector for 'traction' (force per area).");
    prm.declare_entry("Pressure",
                      "0",
                      Anything(),
                      "Normal pressure for 'traction': adds -Pressure n to "
                      "the traction (expression of x, y(, z), t).");
    prm.declare_entry("Pressure table",
                      "",
                      Anything(),
                      "CSV time series added to Pressure for 'traction' "
                      "(rows 't, value, ...', '#' comments, optional header "
                      "line). Empty: none.");
    prm.declare_entry("Pressure table column",
                      "1",
                      Anything(),
                      "Header name or number (1 = first column after time) of "
                      "the value column of Pressure table.");
    prm.declare_entry("Pressure table scale",
                      "1",
                      Double(),
                      "Factor applied to the table values (unit conversion, "
                      "e.g. 1333.22 from mmHg to dyn/cm^2).");
    prm.declare_entry("Pressure table periodic",
                      "true",
                      Bool(),
                      "Repeat the table with period t_last - t_first "
                      "(otherwise hold the end values).");
    prm.declare_entry(
      "Tangential velocity",
      "free",
      Selection("free|zero"),
      "For 'traction', 'resistance' and 'rcr': 'zero' also sets the "
      "velocity component tangential to the boundary to zero strongly "
      "(flat inlets and outlets of fully developed flow), 'free' leaves it "
      "to the traction.");
    prm.declare_entry("Resistance",
                      "0",
                      Double(0),
                      "R of 'resistance' (pressure per flow rate, e.g. "
                      "dyn s/cm^5; the paper: 70).");
    prm.declare_entry("Proximal resistance", "0", Double(0), "R_p of 'rcr'.");
    prm.declare_entry("Capacitance", "1", Double(0), "C of 'rcr'.");
    prm.declare_entry("Distal resistance", "1", Double(0), "R_d of 'rcr'.");
    prm.declare_entry("Distal pressure",
                      "0",
                      Double(),
                      "p_d of 'rcr' (the pressure the distal resistance "
                      "drains to).");
    prm.declare_entry("Initial capacitor pressure",
                      "0",
                      Double(),
                      "p_c at the start time for 'rcr'.");
    prm.declare_entry(
      "Backflow stabilization",
      "0",
      Double(0),
      "gamma of the backflow stabilization -gamma rho min((u - uhat).n, 0) u "
      "added to the traction of this boundary (Bazilevs et al. 2009; "
      "Esmaily-Moghadam et al. 2011); it acts only where fluid enters. The "
      "paper uses 0.5 at the inlet and the outlet; 0: none.");
    prm.declare_entry(
      "Tangential penalty",
      "4*k^2*mu/h",
      Anything(),
      "tau_B,TAN of 'weak dirichlet' (Hsu et al. 2015 Eq. (10)): a formula of "
      "the wall-normal element size h = 2 (n.G n)^{-1/2}, the dynamic "
      "viscosity mu, the density rho and the degree k, or a constant (the "
      "paper uses 2e2 in CGS units).");
    prm.declare_entry("Normal penalty",
                      "4*k^2*mu/h",
                      Anything(),
                      "tau_B,NOR of 'weak dirichlet' (the paper: 2e3 in CGS "
                      "units); same variables as Tangential penalty.");
  }



  template class FluidBoundaryCondition<2>;
  template class FluidBoundaryCondition<3>;
  template class VelocityFunction<2>;
  template class VelocityFunction<3>;
  template void
  add_backflow_stabilization<2>(const FacePointData<2> &,
                                const double,
                                LocalSystem<2> &,
                                const bool);
  template void
  add_backflow_stabilization<3>(const FacePointData<3> &,
                                const double,
                                LocalSystem<3> &,
                                const bool);
  template void
  declare_boundary_condition_parameters<2>(dealii::ParameterHandler &);
  template void
  declare_boundary_condition_parameters<3>(dealii::ParameterHandler &);
} // namespace valvefsi
