#ifndef valvefsi_core_time_step_controller_h
#define valvefsi_core_time_step_controller_h

#include <valvefsi/core/generalized_alpha.h>

namespace valvefsi
{
  /**
   * The step-size rule of adaptive time stepping (Time/Adaptive time step):
   * from the size of the step just solved and its error estimate e
   * (an estimate of the local error dt^3 |u'''| of the second-order scheme,
   * relative, see ExtrapolationErrorEstimator), it decides whether the step
   * is accepted and the size of the next attempt,
   *   dt_next = dt * clamp(0.9 (tol / e)^(1/3), 0.2, Maximum growth),
   * bounded by Minimum and Maximum time step. A step is rejected when
   * e > 2 tol, or when its solve failed (then dt_next = dt / 2), unless it
   * is already at the minimum step. A step without an estimate (the first
   * two: the estimate needs three earlier states) keeps its size.
   */
  class TimeStepController
  {
  public:
    explicit TimeStepController(const TimeParameters &params);

    struct Decision
    {
      bool   accept  = true;
      double next_dt = 0; ///< of the next step, or of the retry
      /// the step fails or exceeds the rejection threshold and cannot be
      /// made smaller (it is at Minimum time step, up to rounding)
      bool at_minimum = false;
    };

    /**
     * @p error < 0: no estimate. @p solved false: the step's solve failed
     * (Newton, linear solver, an inverted cell).
     */
    Decision
    decide(const double dt, const double error, const bool solved) const;

    /// A step is rejected when its estimate exceeds this factor times the
    /// tolerance.
    static constexpr double rejection_factor = 2.0;

  private:
    double tolerance;
    double min_dt;
    double max_dt;
    double max_growth;
  };
} // namespace valvefsi

#endif
