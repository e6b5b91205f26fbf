#ifndef valvefsi_linear_algebra_extrapolation_error_h
#define valvefsi_linear_algebra_extrapolation_error_h

#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <vector>

namespace valvefsi
{
  /**
   * A local time-error estimate for a second-order time integrator from the
   * accepted states alone (a Milne-type predictor-corrector difference):
   * the new state y_{n+1} is compared with the quadratic extrapolation P of
   * the last three accepted states y_n, y_{n-1}, y_{n-2} to t_{n+1}. For a
   * smooth y,
   *   y_{n+1} - P(t_{n+1}) = y''' dt (dt + h_0) (dt + h_0 + h_1) / 6 + ...,
   * with h_0 = t_n - t_{n-1}, h_1 = t_{n-1} - t_{n-2}; scaled by
   * 6 dt^2 / ((dt + h_0)(dt + h_0 + h_1)) it is dt^3 y''', the size of the
   * local error of a second-order step (up to the scheme's constant, 1/12
   * for the trapezoidal rule), independent of the earlier steps' sizes.
   * The estimate is the RMS of that difference over the unknowns not
   * excluded, relative to the largest of: the RMS of y_{n+1}, the largest
   * RMS of the states added so far, and a given floor. The rates of the
   * scheme are not used: after a start from rest generalized-alpha's rates
   * carry an error that decays by steps, not with dt.
   */
  class ExtrapolationErrorEstimator
  {
  public:
    /**
     * Start without history. Unknowns at the local positions @p excluded
     * (e.g. pressures) do not enter; @p scale_floor is the smallest scale
     * the error is relative to.
     */
    void
    reinit(const std::vector<unsigned int> &excluded, const double scale_floor);

    /// Append the accepted state @p y at time @p t.
    void
    add(const dealii::TrilinosWrappers::MPI::Vector &y, const double t);

    /**
     * The relative estimate for the state @p y at time @p t (not yet
     * accepted); negative while fewer than three states are held. A
     * collective operation.
     */
    double
    estimate(const dealii::TrilinosWrappers::MPI::Vector &y,
             const double                                 t) const;

  private:
    /// RMS over the unknowns that enter, of @p v (modified: excluded zeroed)
    double
    rms(dealii::TrilinosWrappers::MPI::Vector &v) const;

    std::vector<unsigned int> excluded;
    double                    floor     = 0;
    double                    max_scale = 0;
    unsigned int              n_held    = 0;
    /// the last three states, newest first, and their times
    std::array<dealii::TrilinosWrappers::MPI::Vector, 3> states;
    std::array<double, 3>                                times{};
    mutable dealii::TrilinosWrappers::MPI::Vector        work;
  };
} // namespace valvefsi

#endif
