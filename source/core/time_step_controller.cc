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
    const auto clamp = [&](const double x) {
      return std::min(max_dt, std::max(min_dt, x));
    };
    // A smaller step exists only if the reduced size is smaller: at the
    // minimum (up to the rounding of t_{n+1} - t_n) it is not.
    const auto reducible = [&](const double smaller) {
      return smaller < dt * (1 - 1e-6);
    };
    if (!solved)
      {
        d.accept     = false;
        d.next_dt    = clamp(0.5 * dt);
        d.at_minimum = !reducible(d.next_dt);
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
    if (error > rejection_factor * tolerance)
      {
        const double smaller = clamp(dt * std::max(0.2, std::min(factor, 0.9)));
        if (reducible(smaller))
          {
            d.accept  = false;
            d.next_dt = smaller;
            return d;
          }
        d.at_minimum = true;
      }
    d.next_dt = clamp(dt * std::max(0.2, std::min(factor, max_growth)));
    return d;
  }
} // namespace valvefsi
