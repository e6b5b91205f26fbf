#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/coupling/immersed_coupling.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace valvefsi
{
  void
  ImmersedCouplingParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Immersed coupling");
    prm.declare_entry(
      "Tangential penalty",
      "2e2",
      Double(),
      "tau_TAN > 0 of the penalty beta = tau_TAN (I - n x n) + tau_NOR n x n "
      "on the slip u_1 - u_2 of fluid and shell (force per area per "
      "velocity; Hsu et al. 2015: 2e2 g/(cm^2 s)).");
    prm.declare_entry("Normal penalty",
                      "2e3",
                      Double(),
                      "tau_NOR > 0 of the normal penalty, also the step of "
                      "the multiplier update (Hsu et al. 2015: 2e3 "
                      "g/(cm^2 s)).");
    prm.declare_entry(
      "Multiplier",
      "true",
      Bool(),
      "Use the scalar normal Lagrange multiplier lambda (dynamic augmented "
      "Lagrangian, updated after every step); false: penalty alone.");
    prm.declare_entry("Multiplier relaxation",
                      "0",
                      Double(0),
                      "r >= 0: lambda <- (lambda + tau_NOR (u_1 - u_2).n) / "
                      "(1 + r); 0: the paper's update.");
    prm.declare_entry("Tau_M scaling",
                      "1e6",
                      Double(1),
                      "s_shell >= 1 in the cells near the current shell: "
                      "tau_M = (s_shell (C_t/dt^2 + a.G a + C_I nu^2 "
                      "G:G))^(-1/2), i.e. tau_M / sqrt(s_shell), which "
                      "removes most of the pressure-stabilization flux "
                      "through the shell (Hsu et al. 2015, Eq. (15): 1e6); "
                      "1: no scaling.");
    prm.declare_entry("Band width",
                      "0.75",
                      Double(0),
                      "b: s_shell acts on the cells whose centre is closer "
                      "than b of their diameters to a shell point; between "
                      "b and 2 b the factor on tau_M returns log-linearly "
                      "to 1 (a cell crossing the edge of the band as the "
                      "shell or the mesh moves changes its stabilization "
                      "gradually). Wider bands (1 and more) leave so many "
                      "cells without pressure stabilization that spurious "
                      "pressure modes appear on moving meshes "
                      "(tests/prm/immersed-closed-plate-ale.prm).");
    prm.declare_entry(
      "Location tolerance",
      "1e-6",
      Double(0),
      "Tolerance (in reference coordinates of a cell) of the point location.");
    prm.declare_entry(
      "Point location",
      "incremental",
      Selection("incremental|full"),
      "'incremental': when the shell or the mesh moves, the points keep their "
      "cells and only their reference coordinates are recomputed, with a "
      "full location when a point left its cell; 'full': a full "
      "(RemotePointEvaluation) location at every move.");
    prm.leave_subsection();
  }



  void
  ImmersedCouplingParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    const std::string section = "Immersed coupling";
    prm.enter_subsection(section);
    tangential_penalty = prm.get_double("Tangential penalty");
    normal_penalty     = prm.get_double("Normal penalty");
    multiplier         = prm.get_bool("Multiplier");
    relaxation         = prm.get_double("Multiplier relaxation");
    tau_m_scaling      = prm.get_double("Tau_M scaling");
    band_width         = prm.get_double("Band width");
    location_tolerance = prm.get_double("Location tolerance");
    incremental        = prm.get("Point location") == "incremental";
    prm.leave_subsection();
    check_input(tangential_penalty > 0,
                section,
                "Tangential penalty",
                "the penalty must be a positive number.");
    check_input(normal_penalty > 0,
                section,
                "Normal penalty",
                "the penalty must be a positive number.");
  }



  template <int dim>
  ImmersedCoupling<dim>::ImmersedCoupling(const SceneContext<dim> &context)
    : context(context)
  {}



  template <int dim>
  void
  ImmersedCoupling<dim>::declare_parameters(dealii::ParameterHandler &prm,
                                            const InputFile &)
  {
    ImmersedCouplingParameters::declare_parameters(prm);
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::parse_parameters(dealii::ParameterHandler &prm)
  {
    check_input(dim == 3,
                "Scene",
                "Dimension",
                "the immersed coupling couples a shell (a surface in 3D) with "
                "the fluid and needs Dimension = 3.");
    check_input(context.time.mode == TimeParameters::Mode::transient,
                "Time",
                "Mode",
                "the immersed coupling advances fluid and shell in time and "
                "needs Mode = transient.");
    params.parse_parameters(prm);
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::connect(
    const std::vector<Component<dim> *> &components)
  {
    for (auto *c : components)
      {
        if (auto *f = dynamic_cast<ImmersedFluid<dim> *>(c))
          fluid = f;
        if (auto *s = dynamic_cast<ImmersedSurface *>(c))
          surface = s;
      }
    check_input(surface != nullptr,
                "Scene",
                "Components",
                "the immersed coupling needs a shell in the scene (add "
                "'shell' to the components).");
    check_input(fluid != nullptr,
                "Scene",
                "Components",
                "the immersed coupling needs a fluid in the scene (add "
                "'fluid' to the components).");
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::setup()
  {
    scalar_fe = std::make_unique<dealii::FE_Q<dim>>(
      fluid->immersed_dof_handler().get_fe().base_element(0).degree);
    location =
      std::make_unique<ImmersedPointLocation<dim>>(context.triangulation,
                                                   context.mpi_communicator,
                                                   params.location_tolerance);
    const unsigned int n = surface->n_immersed_points();
    lambda.assign(n, 0.0);
    lambda_next.assign(n, 0.0);
    u1.assign(n, dealii::Tensor<1, 3>());
    u1_new.assign(n, dealii::Tensor<1, 3>());
    // the shell must be in the fluid before anything is written
    check_placement();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::initialize(const double)
  {
    // located again on the fluid's configuration of t0
    surface_version = ~0UL;
    update_surface();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::check_placement()
  {
    // on the undeformed configuration (a moving mesh is not set up yet)
    update_surface(&fluid->immersed_reference_mapping());
    check_input(location->n_outside() < surface->n_immersed_points(),
                "Shell",
                "Geometry",
                "no point of the shell lies inside the fluid mesh: the "
                "immersed shell must be placed inside the fluid domain.");
  }



  template <int dim>
  SolveReport
  ImmersedCoupling<dim>::solve_steady()
  {
    // (parse_parameters() refuses steady scenes)
    return SolveReport();
  }



  template <int dim>
  SolveReport
  ImmersedCoupling<dim>::predict(const TimeStepInfo &)
  {
    return SolveReport();
  }



  template <int dim>
  SolveReport
  ImmersedCoupling<dim>::solve_step(const TimeStepInfo &)
  {
    return SolveReport();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::exchange(const Block next, const TimeStepInfo &step)
  {
    if (next == Block::flow)
      update_surface();
    else if (next == Block::structure)
      update_load(step);
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::follow_geometry(const TimeStepInfo &step)
  {
    // the fluid's residual sees the shell of this pass, the shell's the
    // fluid of this pass
    update_surface();
    update_load(step);
    measure_violation();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::finish_passes(const TimeStepInfo &step)
  {
    update_surface();
    update_load(step);
    measure_violation();
    dealii::Timer timer;
    // lambda_{n+1} = (lambda_n + tau_NOR (u_1 - u_2).n) / (1 + r), with the
    // slip at t_{n+alpha_f}, where the constraint acts in the residuals
    // (with the slip at t_{n+1} the update amplifies the step-to-step
    // oscillation of generalized-alpha: for alpha_f = 2/3 the error of
    // lambda grows by 1.37 per step)
    const auto &located = location->located();
    multiplier_change   = 0;
    for (unsigned int i = 0; i < lambda.size(); ++i)
      {
        lambda_next[i] = lambda[i];
        if (!params.multiplier || !located[i])
          continue;
        const double slip = (u1[i] - points.velocity[i]) * points.normal[i];
        lambda_next[i]    = (lambda[i] + params.normal_penalty * slip) /
                         (1.0 + params.relaxation);
        multiplier_change =
          std::max(multiplier_change, std::abs(lambda_next[i] - lambda[i]));
      }
    // force balance: what the fluid's residual and the shell's received
    fluid_force   = 0;
    const auto ff = fluid->immersed_force();
    for (unsigned int d = 0; d < dim && d < 3; ++d)
      fluid_force[d] = -ff[d];
    shell_force = surface->immersed_force();
    multiplier_time += timer.wall_time();
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::accept_step(const TimeStepInfo &)
  {
    lambda = lambda_next;
  }



  template <int dim>
  FunctionalValues
  ImmersedCoupling<dim>::functionals(const TimeStepInfo &)
  {
    FunctionalValues  v;
    const std::string p = "immersed ";
    v.emplace_back(p + "slip rms", violation_rms);
    v.emplace_back(p + "slip max", violation_max);
    v.emplace_back(p + "slip flux", slip_flux);
    double mean = 0, area = 0, lmax = 0;
    for (unsigned int i = 0; i < lambda.size(); ++i)
      if (location->located()[i])
        {
          mean += points.weight[i] * lambda[i];
          area += points.weight[i];
          lmax = std::max(lmax, std::abs(lambda[i]));
        }
    v.emplace_back(p + "multiplier mean", area > 0 ? mean / area : 0.0);
    v.emplace_back(p + "multiplier max", lmax);
    v.emplace_back(p + "multiplier change", multiplier_change);
    const char *xyz[] = {"x", "y", "z"};
    for (unsigned int d = 0; d < 3; ++d)
      v.emplace_back(p + "fluid force " + xyz[d], fluid_force[d]);
    for (unsigned int d = 0; d < 3; ++d)
      v.emplace_back(p + "shell force " + xyz[d], shell_force[d]);
    const double scale = std::max(fluid_force.norm(), shell_force.norm());
    v.emplace_back(p + "force balance",
                   scale > 0 ? (fluid_force + shell_force).norm() / scale :
                               0.0);
    v.emplace_back(p + "points outside", location->n_outside());
    v.emplace_back(p + "full locations", location->n_full_locations());
    v.emplace_back(p + "band cells", band_cells);
    return v;
  }



  template <int dim>
  void
  ImmersedCoupling<dim>::write_output(const unsigned int,
                                      const double,
                                      const std::string &)
  {}



  template <int dim>
  std::string
  ImmersedCoupling<dim>::step_summary() const
  {
    std::ostringstream s;
    s << "slip " << std::scientific << std::setprecision(2) << violation_rms;
    if (location->n_outside() > 0)
      s << " outside " << location->n_outside();
    return s.str();
  }



  template <int dim>
  std::map<std::string, unsigned long long>
  ImmersedCoupling<dim>::n_dofs() const
  {
    return {{"immersed points",
             surface != nullptr ? surface->n_immersed_points() : 0ULL}};
  }



  template <int dim>
  std::string
  ImmersedCoupling<dim>::description() const
  {
    return std::to_string(surface != nullptr ? surface->n_immersed_points() :
                                               0ULL) +
           " shell quadrature points located in the fluid cells; penalties "
           "tau_TAN, tau_NOR" +
           std::string(params.multiplier ? ", normal multiplier" : "") +
           ", tau_M scaled by s_shell in the band";
  }



  template <int dim>
  std::map<std::string, double>
  ImmersedCoupling<dim>::phase_times() const
  {
    return {{"immersed point location", location_time},
            {"immersed coupling assembly (fluid)", fluid_terms_time},
            {"immersed load transfer", load_time},
            {"immersed multiplier update", multiplier_time}};
  }



  template class ImmersedCoupling<2>;
  template class ImmersedCoupling<3>;

  VALVEFSI_REGISTER_COMPONENT(
    ImmersedCoupling,
    "immersed coupling",
    "the dynamic augmented Lagrangian coupling of an immersed shell with the "
    "fluid (subsection Immersed coupling; needs 'fluid' and 'shell', 3D).")
} // namespace valvefsi
