// Adaptive time stepping (ExtrapolationErrorEstimator + TimeStepController)
// with the fluid's generalized-alpha update (rho_inf = 0.5) on scalar ODEs
// with exact solutions:
//  - on y' = i omega y the estimate is dt^3 |y'''| / |y| = (omega dt)^3 to
//    3 % at omega dt = 0.02, and falls by 8 (third order: 7.6 to 8.4) when
//    dt is halved; after a change of step size it settles on the new size's
//    value within five steps (the earlier sizes do not enter);
//  - on y' = -(y - g) + g' with y = g = e^{it} (1 + exp(-((t-5)/0.1)^2)) on
//    [0, 10] (a slow oscillation with a short burst): the adaptive run
//    (tolerance 1e-6) has at most the largest error of a fixed-step run with
//    twice as many steps, with steps in the burst below a third of those in
//    1 < t < 4;
//  - the controller: a failed solve halves the step, an estimate above
//    2 tol rejects it, none keeps its size, and the bounds hold; a step at
//    the minimum (also one a little above it from rounding) is final.

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/time_step_controller.h>
#include <valvefsi/linear_algebra/extrapolation_error.h>

#include <cmath>
#include <complex>
#include <functional>
#include <iostream>

using valvefsi::GeneralizedAlpha;
using C        = std::complex<double>;
using Vec      = dealii::TrilinosWrappers::MPI::Vector;
using Rhs      = std::function<C(double)>; ///< f(t) of y' = a y + f(t)
static bool ok = true;

static void
check(const bool condition, const std::string &what)
{
  std::cout << (condition ? "ok    " : "FAIL  ") << what << std::endl;
  ok = ok && condition;
}

// One generalized-alpha step of y' = a y + f(t), evaluated as the fluid
// does: ydot at t_{n+alpha_m}, the right-hand side at t_{n+alpha_f}.
static void
step(const GeneralizedAlpha &s,
     const C                 a,
     const Rhs              &f,
     const double            t,
     const double            dt,
     C                      &y,
     C                      &yd)
{
  const double am = s.alpha_m, af = s.alpha_f, g = s.gamma;
  // ydot_{n+1} = (y_{n+1} - y_n)/(g dt) - (1-g)/g ydot_n
  // (1-am) yd + am ydot_{n+1} = a ((1-af) y + af y_{n+1}) + f(t + af dt)
  const C rhs = -(1 - am) * yd + am * (y / (g * dt) + (1 - g) / g * yd) +
                a * (1 - af) * y + f(t + af * dt);
  const C y_new = rhs / (am / (g * dt) - a * af);
  yd            = (y_new - y) / (g * dt) - (1 - g) / g * yd;
  y             = y_new;
}

static Vec
as_vector(const C y)
{
  dealii::IndexSet all(2);
  all.add_range(0, 2);
  Vec v(all, MPI_COMM_WORLD);
  v[0] = y.real();
  v[1] = y.imag();
  v.compress(dealii::VectorOperation::insert);
  return v;
}

// The estimate at the step @p after_change of size dt after 20 steps of
// dt_before, on y' = i omega y.
static double
oscillator_estimate(const double       omega,
                    const double       dt_before,
                    const double       dt,
                    const unsigned int after_change = 1)
{
  const GeneralizedAlpha                s(0.5);
  const C                               a(0, omega);
  const Rhs                             zero = [](double) { return C(0); };
  valvefsi::ExtrapolationErrorEstimator e;
  e.reinit({}, 0.0);
  // start on the exact solution, with enough steps for generalized-alpha's
  // spurious root (-0.2 per step) to decay
  C      y = 1, yd = a;
  double t = 0;
  e.add(as_vector(y), t);
  for (unsigned int k = 0; k < 20; ++k)
    {
      step(s, a, zero, t, dt_before, y, yd);
      t += dt_before;
      e.add(as_vector(y), t);
    }
  for (unsigned int k = 1; k < after_change; ++k)
    {
      step(s, a, zero, t, dt, y, yd);
      t += dt;
      e.add(as_vector(y), t);
    }
  step(s, a, zero, t, dt, y, yd);
  return e.estimate(as_vector(y), t + dt);
}

struct Run
{
  unsigned int steps = 0, rejected = 0;
  double       max_error = 0, dt_calm = 0, dt_burst = 1e300;
};

// y' = -(y - g) + g': exact y = g, a slow oscillation with a burst at t = 5
static Run
burst(const bool adaptive, const double dt0, const double tol)
{
  const auto b = [](double t) { return std::exp(-std::pow((t - 5) / 0.1, 2)); };
  const auto bp = [&](double t) { return -2 * (t - 5) / 0.01 * b(t); };
  const auto g  = [&](double t) { return std::exp(C(0, t)) * (1 + b(t)); };
  const auto gp = [&](double t) {
    return std::exp(C(0, t)) * (C(0, 1) * (1 + b(t)) + bp(t));
  };
  const Rhs                f = [&](double t) { return g(t) + gp(t); };
  const C                  a = -1;
  valvefsi::TimeParameters p;
  p.adaptive        = adaptive;
  p.time_step       = dt0;
  p.error_tolerance = tol;
  p.min_time_step   = 1e-6;
  p.max_time_step   = 0.5;
  p.max_growth      = 2;
  const valvefsi::TimeStepController    controller(p);
  const GeneralizedAlpha                s(0.5);
  valvefsi::ExtrapolationErrorEstimator e;
  e.reinit({}, 1.0); // relative to the amplitude, 1
  C      y = g(0), yd = gp(0);
  double t = 0, dt = dt0;
  e.add(as_vector(y), t);
  Run r;
  while (t < 10 - 1e-12)
    {
      const double h  = std::min(dt, 10 - t);
      C            y1 = y, yd1 = yd;
      step(s, a, f, t, h, y1, yd1);
      if (adaptive)
        {
          const auto d =
            controller.decide(h, e.estimate(as_vector(y1), t + h), true);
          dt = d.next_dt;
          if (!d.accept)
            {
              ++r.rejected;
              continue;
            }
        }
      y  = y1;
      yd = yd1;
      t += h;
      e.add(as_vector(y), t);
      ++r.steps;
      r.max_error = std::max(r.max_error, std::abs(y - g(t)));
      if (t > 1 && t < 4)
        r.dt_calm = std::max(r.dt_calm, h);
      if (std::abs(t - 5) < 0.1)
        r.dt_burst = std::min(r.dt_burst, h);
    }
  return r;
}

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  const double omega = 2 * M_PI, dt = 0.02 / omega;
  const double e1 = oscillator_estimate(omega, dt, dt);
  const double e2 = oscillator_estimate(omega, dt / 2, dt / 2);
  const double e3 = oscillator_estimate(omega, dt / 3, dt / 2);
  const double e5 = oscillator_estimate(omega, dt / 3, dt / 2, 5);
  std::cout << "oscillator: estimate " << e1 << " against (omega dt)^3 "
            << std::pow(omega * dt, 3) << "; halved " << e1 / e2
            << "; after steps of dt/3: first " << e3 / e2 << ", fifth "
            << e5 / e2 << std::endl;
  check(std::abs(e1 / std::pow(omega * dt, 3) - 1) < 0.03,
        "estimate = (omega dt)^3 to 3 %");
  check(e1 / e2 > 7.6 && e1 / e2 < 8.4, "third order in dt");
  // (a change of size moves generalized-alpha's O(dt^2) offset of y_n,
  // which the first steps after it see: 2x here)
  check(e3 / e2 > 1 && e3 / e2 < 4, "first step after a change: 1 to 4x");
  check(std::abs(e5 / e2 - 1) < 0.03,
        "fifth step after a change: the new size's estimate to 3 %");

  const Run a = burst(true, 1e-3, 1e-6);
  const Run f = burst(false, 10.0 / (2 * a.steps), 0);
  std::cout << "burst adaptive: " << a.steps << " steps (" << a.rejected
            << " rejected), max error " << a.max_error << ", dt " << a.dt_calm
            << " in 1 < t < 4, " << a.dt_burst << " in the burst; fixed "
            << f.steps << " steps: max error " << f.max_error << std::endl;
  check(a.max_error <= f.max_error,
        "adaptive error at most that of twice as many fixed steps");
  check(a.dt_burst < a.dt_calm / 3, "smaller steps in the burst");

  valvefsi::TimeParameters p;
  p.error_tolerance = 1e-3;
  p.min_time_step   = 1e-3;
  p.max_time_step   = 1.0;
  p.max_growth      = 2;
  const valvefsi::TimeStepController c(p);
  auto                               d = c.decide(0.1, -1, false);
  check(!d.accept && std::abs(d.next_dt - 0.05) < 1e-15, "failure halves");
  d = c.decide(0.1, 3e-3, true);
  check(!d.accept && d.next_dt < 0.1 * 0.9 * std::cbrt(1.0 / 3) + 1e-12,
        "estimate above 2 tol rejects with the cube-root factor");
  d = c.decide(0.1, -1, true);
  check(d.accept && d.next_dt == 0.1, "no estimate keeps the size");
  d = c.decide(0.1, 1e-9, true);
  check(d.accept && std::abs(d.next_dt - 0.2) < 1e-15, "growth bounded");
  d = c.decide(0.9, 1e-9, true);
  check(d.accept && d.next_dt == 1.0, "maximum step");
  d = c.decide(1e-3, 1.0, true);
  check(d.accept && d.at_minimum && d.next_dt == 1e-3,
        "at the minimum: accepted and flagged");
  d = c.decide(1e-3, -1, false);
  check(!d.accept && d.at_minimum, "failure at the minimum is final");
  // t_{n+1} - t_n rounds: a step at the minimum may come out a little above
  d = c.decide(1e-3 * (1 + 1e-9), 1.0, true);
  check(d.accept && d.at_minimum, "minimum up to rounding: accepted");
  d = c.decide(1e-3 * (1 + 1e-9), -1, false);
  check(!d.accept && d.at_minimum, "minimum up to rounding: failure final");

  std::cout << (ok ? "PASSED" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
