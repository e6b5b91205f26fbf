#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/input_error.h>

namespace valvefsi
{
  GeneralizedAlpha::GeneralizedAlpha(const double rho_inf)
    : alpha_m(0.5 * (3.0 - rho_inf) / (1.0 + rho_inf))
    , alpha_f(1.0 / (1.0 + rho_inf))
    , gamma(0.5 + alpha_m - alpha_f)
    , beta(0.25 * (1.0 + alpha_m - alpha_f) * (1.0 + alpha_m - alpha_f))
    , rho_infinity(rho_inf)
  {}



  void
  TimeParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("Time");
    prm.declare_entry("Mode",
                      "steady",
                      Selection("steady|transient"),
                      "'steady': solve the steady equations by Newton's "
                      "method; 'transient': march in time with "
                      "generalized-alpha.");
    prm.declare_entry("Start time", "0", Double(), "Initial time t0.");
    prm.declare_entry("End time", "1", Double(), "Final time.");
    prm.declare_entry("Time step", "0.1", Double(0), "Time-step size.");
    prm.declare_entry(
      "Spectral radius",
      "0.5",
      Double(0, 1),
      "rho_infinity of generalized-alpha (Jansen, Whiting & Hulbert 2000): "
      "1 = midpoint rule (no numerical dissipation), 0 = maximal damping "
      "of the highest frequencies; 0.5 as in Hsu et al. 2015.");
    prm.declare_entry(
      "Adaptive time step",
      "false",
      Bool(),
      "Choose each step's size from an estimate of its local time error: "
      "the difference between the step's fluid velocity and the quadratic "
      "extrapolation of the last three accepted ones, scaled to dt^3 "
      "|u'''| (the local error of the second-order scheme, up to its "
      "constant), in the RMS norm over the velocity unknowns relative to "
      "the largest of the step's RMS velocity, the largest RMS velocity "
      "reached so far and Error velocity scale. The next step is dt times "
      "0.9 (Error tolerance / e)^(1/3), between 0.2 and Maximum growth, "
      "within Minimum/Maximum time step. A step with e > 2 Error tolerance, or "
      "whose solve failed, is rejected and retried smaller (half the size "
      "after a failure). Time step is the size of the first steps; the "
      "first two keep it (the estimate needs three earlier states). The "
      "fluid's tau_M then takes Time step as its time scale, not the "
      "current step, so that the stabilized equations do not change with "
      "the step size. Only the fluid gives an estimate (doc/time.md).");
    prm.declare_entry("Error tolerance",
                      "1e-4",
                      Double(0),
                      "Adaptive time step: the target of the relative local "
                      "error estimate of each step.");
    prm.declare_entry(
      "Error velocity scale",
      "0",
      Double(0),
      "Adaptive time step: a floor of the velocity the error is relative "
      "to (0: the largest RMS velocity reached so far alone). Set it for a "
      "flow that starts from rest and whose early motion need not be "
      "followed closely.");
    prm.declare_entry("Minimum time step",
                      "0",
                      Double(0),
                      "Adaptive time step: the smallest step (0: Time step / "
                      "1000). A step that fails at this size stops the run "
                      "as diverged; one whose estimate exceeds the rejection "
                      "threshold is accepted, with a warning.");
    prm.declare_entry("Maximum time step",
                      "0",
                      Double(0),
                      "Adaptive time step: the largest step (0: 10 Time "
                      "step).");
    prm.declare_entry("Maximum growth",
                      "2",
                      Double(1),
                      "Adaptive time step: the largest ratio of a step to "
                      "the previous one.");
    prm.declare_entry("Maximum steps",
                      "0",
                      Integer(0),
                      "Stop after this many steps (0: no limit).");
    prm.leave_subsection();
  }



  void
  TimeParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    mode         = prm.get("Mode") == "steady" ? Mode::steady : Mode::transient;
    start_time   = prm.get_double("Start time");
    end_time     = prm.get_double("End time");
    time_step    = prm.get_double("Time step");
    rho_infinity = prm.get_double("Spectral radius");
    max_steps    = prm.get_integer("Maximum steps");
    // (a steady solve has no steps: the entry is then ignored)
    adaptive = prm.get_bool("Adaptive time step") && mode == Mode::transient;
    error_tolerance = prm.get_double("Error tolerance");
    error_velocity  = prm.get_double("Error velocity scale");
    min_time_step   = prm.get_double("Minimum time step");
    max_time_step   = prm.get_double("Maximum time step");
    max_growth      = prm.get_double("Maximum growth");
    prm.leave_subsection();
    if (min_time_step == 0)
      min_time_step = 1e-3 * time_step;
    if (max_time_step == 0)
      max_time_step = 10 * time_step;
    if (mode == Mode::transient)
      {
        check_input(time_step > 0,
                    "Time",
                    "Time step",
                    "a transient run needs a positive time step.");
        check_input(end_time > start_time,
                    "Time",
                    "End time",
                    "the end time must be larger than the start time.");
        if (adaptive)
          {
            check_input(error_tolerance > 0,
                        "Time",
                        "Error tolerance",
                        "adaptive time stepping needs a positive error "
                        "tolerance.");
            check_input(min_time_step <= time_step,
                        "Time",
                        "Minimum time step",
                        "the minimum time step must not exceed Time step, "
                        "the size of the first steps.");
            check_input(max_time_step >= time_step,
                        "Time",
                        "Maximum time step",
                        "the maximum time step must not be below Time step, "
                        "the size of the first steps.");
          }
      }
  }
} // namespace valvefsi
