#include <deal.II/base/mpi.h>

#include <valvefsi/linear_algebra/extrapolation_error.h>

#include <algorithm>
#include <cmath>

namespace valvefsi
{
  void
  ExtrapolationErrorEstimator::reinit(const std::vector<unsigned int> &ex,
                                      const double scale_floor)
  {
    excluded  = ex;
    floor     = scale_floor;
    n_held    = 0;
    max_scale = 0;
  }



  double
  ExtrapolationErrorEstimator::rms(
    dealii::TrilinosWrappers::MPI::Vector &v) const
  {
    for (const auto l : excluded)
      v.begin()[l] = 0;
    const double n_local =
      static_cast<double>(v.locally_owned_size() - excluded.size());
    const double n =
      dealii::Utilities::MPI::sum(n_local, v.get_mpi_communicator());
    return n > 0 ? v.l2_norm() / std::sqrt(n) : 0.0;
  }



  void
  ExtrapolationErrorEstimator::add(
    const dealii::TrilinosWrappers::MPI::Vector &y,
    const double                                 t)
  {
    // rotate: the oldest slot receives the new state
    std::rotate(states.begin(), states.begin() + 2, states.end());
    std::rotate(times.begin(), times.begin() + 2, times.end());
    states[0] = y;
    times[0]  = t;
    n_held    = std::min(n_held + 1, 3u);
    work      = y;
    max_scale = std::max(max_scale, rms(work));
  }



  double
  ExtrapolationErrorEstimator::estimate(
    const dealii::TrilinosWrappers::MPI::Vector &y,
    const double                                 t) const
  {
    if (n_held < 3)
      return -1.0;
    const double dt = t - times[0];
    const double h0 = times[0] - times[1];
    const double h1 = times[1] - times[2];
    Assert(dt > 0 && h0 > 0 && h1 > 0, dealii::ExcInternalError());
    // Lagrange weights of the quadratic through the three states at t
    const double l0    = (dt + h0) * (dt + h0 + h1) / (h0 * (h0 + h1));
    const double l1    = -dt * (dt + h0 + h1) / (h0 * h1);
    const double l2    = dt * (dt + h0) / ((h0 + h1) * h1);
    work               = y;
    const double scale = std::max({rms(work), max_scale, floor});
    work.sadd(1.0, -l0, states[0]);
    work.add(-l1, states[1], -l2, states[2]);
    const double difference = rms(work);
    const double to_dt3     = 6 * dt * dt / ((dt + h0) * (dt + h0 + h1));
    return scale > 0 ? to_dt3 * difference / scale : 0.0;
  }
} // namespace valvefsi
