#include <valvefsi/linear_algebra/forcing_term.h>
#include <valvefsi/linear_algebra/linear_solver.h>

#include <algorithm>

namespace valvefsi
{
  ForcingTerm::ForcingTerm(const double minimum,
                           const bool   adaptive,
                           const double initial)
    : minimum(minimum)
    , adaptive(adaptive)
    , initial(initial)
  {}



  ForcingTerm::ForcingTerm(const LinearSolverParameters &linear)
    : ForcingTerm(linear.relative_tolerance,
                  linear.adaptive_tolerance,
                  linear.initial_tolerance)
  {}



  double
  ForcingTerm::value(const unsigned int iteration,
                     const double       residual,
                     const double       previous_residual,
                     const double       newton_tolerance)
  {
    const double eta_min = minimum;
    const double eta_max = 0.1;
    if (!adaptive)
      return eta_min;
    double eta = initial;
    if (iteration > 0 && previous_residual > 0)
      {
        const double ratio     = residual / previous_residual;
        eta                    = 0.9 * ratio * ratio;
        const double safeguard = 0.9 * last * last;
        if (safeguard > 0.1)
          eta = std::max(eta, safeguard);
      }
    eta = std::min(std::max(eta, eta_min), eta_max);
    // no oversolving: a reduction to half the Newton tolerance suffices
    if (residual > 0)
      eta = std::max(eta, std::min(eta_max, 0.5 * newton_tolerance / residual));
    last = eta;
    return eta;
  }
} // namespace valvefsi
