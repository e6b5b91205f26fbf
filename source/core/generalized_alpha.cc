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
    prm.leave_subsection();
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
      }
  }
} // namespace valvefsi
