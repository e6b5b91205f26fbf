#include <valvefsi/core/time_step_controller.h>

#include <algorithm>
#include <cmath>

namespace valvefsi
{
  TimeStepController::TimeStepController(const TimeParameters &params)
    : tolerance(params.error_tolerance)
    , min_dt(params.min_time_step)
    , max_dt(params.max_time_step)
    , max_growth(params.max_growth)
  {}



  TimeStepController::Decision
  TimeStepController::decide(const double dt,
                             const double error,
                             const bool   solved) const
  {
    Decision   d;
    const bool at_min = dt <= min_dt * (1 + 1e-10);
    const auto clamp  = [&](const double x) {
      return std::min(max_dt, std::max(min_dt, x));
    };
    if (!solved)
      {
        d.accept     = false;
        d.at_minimum = at_min;
        d.next_dt    = clamp(0.5 * dt);
        return d;
      }
    if (error < 0)
      {
        d.next_dt = clamp(dt);
        return d;
      }
    // second order: the local error scales with dt^3
    const double factor =
      error > 0 ? 0.9 * std::cbrt(tolerance / error) : max_growth;
    if (error > rejection_factor * tolerance && !at_min)
      {
        d.accept  = false;
        d.next_dt = clamp(dt * std::max(0.2, std::min(factor, 0.9)));
        return d;
      }
    d.at_minimum = at_min && error > rejection_factor * tolerance;
    d.next_dt    = clamp(dt * std::max(0.2, std::min(factor, max_growth)));
    return d;
  }
} // namespace valvefsi
