#ifndef valvefsi_core_generalized_alpha_h
#define valvefsi_core_generalized_alpha_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace valvefsi
{
  /**
   * Generalized-alpha for first-order systems (Jansen, Whiting & Hulbert,
   * CMAME 190, 2000), parametrized by the spectral radius of the
   * amplification matrix at infinite time step:
   *   alpha_m = (3 - rho_inf) / (2 (1 + rho_inf)),
   *   alpha_f = 1 / (1 + rho_inf),
   *   gamma   = 1/2 + alpha_m - alpha_f   (second-order accuracy),
   *   beta    = (1 + alpha_m - alpha_f)^2 / 4 (the Newmark parameter of a
   *             second-order field such as a solid's displacement,
   *             Bazilevs et al. 2008).
   * For a field y with rate ydot:
   *   y_{n+1}        = y_n + dt ydot_n + gamma dt (ydot_{n+1} - ydot_n),
   *   ydot_{n+alpha_m} = ydot_n + alpha_m (ydot_{n+1} - ydot_n),
   *   y_{n+alpha_f}    = y_n + alpha_f (y_{n+1} - y_n).
   * rho_inf = 1 is the (non-dissipative) midpoint rule; rho_inf = 0
   * annihilates the highest frequencies in one step.
   */
  class GeneralizedAlpha
  {
  public:
    explicit GeneralizedAlpha(const double rho_infinity = 0.5);

    double alpha_m;
    double alpha_f;
    double gamma;
    double beta;
    double rho_infinity;
  };

  /**
   * The time-stepping parameters of a scene (subsection "Time").
   */
  struct TimeParameters
  {
    enum class Mode
    {
      steady,
      transient
    };

    Mode         mode         = Mode::steady;
    double       start_time   = 0.0;
    double       end_time     = 1.0;
    double       time_step    = 0.1;
    double       rho_infinity = 0.5;
    unsigned int max_steps    = 0;
    /// adaptive time stepping (TimeStepController); false in steady mode
    bool   adaptive        = false;
    double error_tolerance = 1e-4;
    double min_time_step   = 0.0; ///< never 0 after parsing
    double max_time_step   = 0.0; ///< never 0 after parsing
    double max_growth      = 2.0;
    double error_velocity  = 0.0; ///< floor of the velocity scale

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * What a component needs to know about the step being computed.
   */
  struct TimeStepInfo
  {
    bool             steady = true;
    unsigned int     step  = 0; ///< number of the step being computed (1-based)
    bool             final = true; ///< the last step of the run
    double           t_old = 0.0;  ///< t_n
    double           t_new = 0.0;  ///< t_{n+1}
    double           dt    = 0.0;
    GeneralizedAlpha scheme;

    /// t_{n+alpha_f}, where residuals are evaluated.
    double
    t_alpha_f() const
    {
      return steady ? t_new : t_old + scheme.alpha_f * dt;
    }
  };
} // namespace valvefsi

#endif
