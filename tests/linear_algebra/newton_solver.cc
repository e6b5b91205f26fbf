// NewtonSolver on small nonlinear systems with known roots:
//  - x^2 + y^2 = 2, x = y from (2, 0.5): converges to (1, 1) to 1e-12 in
//    the same number of iterations as a plain Newton loop written out
//    here, quadratically (|R_{k+1}| <= |R_k|^2 near the root), with one
//    Jacobian per iteration and exact solves (linear tolerance 0);
//  - 'every step' assembles one Jacobian and still converges (linearly,
//    in more iterations); 'adaptive' assembles at most as many as 'every
//    iteration';
//  - 'lagged' over a sequence of solves x^2 + y^2 = c, x = y (c growing by
//    1 % per solve, like time steps): a solve starts with the previous
//    solve's Jacobian when the problem says it can be reused, reaches each
//    root sqrt(c/2) to 1e-12, and assembles fewer Jacobians than
//    'adaptive'; when the problem says no, it assembles one at the start
//    as 'adaptive' does;
//  - atan(x) = 0 from x = 2, where Newton's method overshoots and diverges:
//    the backtracking line search (step < 1) brings it to the root; without
//    line search it is reported as not converged;
//  - log(x) = 0 from x = 3 without line search: the first update leaves
//    the domain, the NaN residual is reported as diverged;
//  - a Jacobian too small by 1e13: the residual growth by 1e12 is reported
//    as diverged;
//  - a singular Jacobian: the failure of the solve is reported as diverged
//    with the problem's message;
//  - Maximum iterations: not converged ("did not converge", "Newton"), not
//    accepted, unless Accept unconverged steps;
//  - the reference norm and the extra convergence condition of the
//    problem are respected;
//  - ForcingTerm: the Eisenstat-Walker values against hand-computed ones.

#include <valvefsi/linear_algebra/forcing_term.h>
#include <valvefsi/linear_algebra/newton_solver.h>

#include <array>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using valvefsi::ForcingTerm;
using valvefsi::NewtonParameters;
using valvefsi::NewtonProblem;
using valvefsi::NewtonSolver;
using valvefsi::SolveReport;

using Vec = std::array<double, 2>;
using Mat = std::array<Vec, 2>;

static double
norm(const Vec &v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1]);
}

// R(x) = 0 in two unknowns with the Jacobian given; records what the
// Newton solver asked for.
class AnalyticProblem : public NewtonProblem
{
public:
  AnalyticProblem(std::function<Vec(const Vec &)> f,
                  std::function<Mat(const Vec &)> jacobian,
                  const Vec                      &x0)
    : f(f)
    , jacobian(jacobian)
    , x(x0)
  {}

  std::string
  name() const override
  {
    return "test";
  }

  double
  residual(const bool with_jacobian) override
  {
    r = f(x);
    calls.push_back(with_jacobian);
    if (with_jacobian)
      {
        J = jacobian(x);
        ++jacobian_evaluations;
      }
    return norm(r);
  }

  bool
  jacobian_reusable() const override
  {
    return reusable;
  }

  double
  reference_norm(const double initial_residual) const override
  {
    return reference > 0 ? reference : initial_residual;
  }

  bool
  constraints_satisfied() const override
  {
    return residual_evaluations_needed == 0 ||
           ++evaluations_checked >= residual_evaluations_needed;
  }

  LinearSolve
  solve_for_update(const double tolerance, const bool) override
  {
    tolerances.push_back(tolerance);
    LinearSolve  result;
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (det == 0)
      {
        result.failure = "the test Jacobian is singular";
        return result;
      }
    dx[0]             = -(J[1][1] * r[0] - J[0][1] * r[1]) / det;
    dx[1]             = -(-J[1][0] * r[0] + J[0][0] * r[1]) / det;
    result.iterations = 1;
    return result;
  }

  void
  save_iterate() override
  {
    saved = x;
  }

  void
  set_iterate(const double alpha) override
  {
    x[0] = saved[0] + alpha * dx[0];
    x[1] = saved[1] + alpha * dx[1];
    if (alpha < 1)
      ++shortened_steps;
  }

  std::function<Vec(const Vec &)> f;
  std::function<Mat(const Vec &)> jacobian;
  Vec                             x, saved{}, dx{}, r{};
  Mat                             J{};
  unsigned int                    jacobian_evaluations = 0;
  bool                            reusable             = false;
  std::vector<bool>               calls; ///< with_jacobian of each residual()
  unsigned int                    shortened_steps = 0;
  std::vector<double>             tolerances;
  double                          reference = 0; ///< 0: the initial residual
  /// > 0: constraints_satisfied() holds from its n-th call on
  unsigned int         residual_evaluations_needed = 0;
  mutable unsigned int evaluations_checked         = 0;
};

// x^2 + y^2 = 2, x = y: root (1, 1)
static AnalyticProblem
circle(const Vec &x0)
{
  return AnalyticProblem(
    [](const Vec &v) {
      return Vec{{v[0] * v[0] + v[1] * v[1] - 2, v[0] - v[1]}};
    },
    [](const Vec &v) {
      return Mat{{Vec{{2 * v[0], 2 * v[1]}}, Vec{{1, -1}}}};
    },
    x0);
}

// a scalar equation g(x) = 0 as the first unknown, y = 0 as the second
static AnalyticProblem
scalar(const std::function<double(double)> &g,
       const std::function<double(double)> &dg,
       const double                         x0)
{
  return AnalyticProblem(
    [g](const Vec &v) {
      return Vec{{g(v[0]), v[1]}};
    },
    [dg](const Vec &v) {
      return Mat{{Vec{{dg(v[0]), 0}}, Vec{{0, 1}}}};
    },
    Vec{{x0, 0}});
}

static bool ok = true;

static void
check(const bool condition, const std::string &what)
{
  if (!condition)
    {
      std::cout << "FAIL " << what << std::endl;
      ok = false;
    }
}

static NewtonParameters
tight()
{
  NewtonParameters p;
  p.max_iterations     = 30;
  p.absolute_tolerance = 1e-13;
  p.relative_tolerance = 0;
  p.jacobian_update    = NewtonParameters::JacobianUpdate::every_iteration;
  return p;
}

// Newton's method on the circle problem written out: the iteration count
// and the residual history the solver must reproduce.
static std::vector<double>
plain_newton_residuals(Vec x, const double tolerance)
{
  auto                problem = circle(x);
  std::vector<double> history;
  for (unsigned int it = 0; it < 30; ++it)
    {
      const double r = problem.residual(true);
      history.push_back(r);
      if (r <= tolerance)
        break;
      problem.solve_for_update(0, it == 0);
      problem.save_iterate();
      problem.set_iterate(1.0);
    }
  return history;
}

static void
test_quadratic_convergence()
{
  auto              problem = circle(Vec{{2, 0.5}});
  const SolveReport report  = NewtonSolver(tight()).solve(problem);
  const auto        history = plain_newton_residuals(Vec{{2, 0.5}}, 1e-13);
  check(report.converged && report.accepted && !report.diverged,
        "circle: converged");
  check(std::abs(problem.x[0] - 1) < 1e-12 &&
          std::abs(problem.x[1] - 1) < 1e-12,
        "circle: root (1, 1) to 1e-12");
  check(report.nonlinear_iterations == history.size() - 1,
        "circle: " + std::to_string(report.nonlinear_iterations) +
          " iterations, plain Newton needs " +
          std::to_string(history.size() - 1));
  check(report.nonlinear_iterations >= 4 && report.nonlinear_iterations <= 7,
        "circle: a handful of iterations");
  check(report.linear_iterations == report.nonlinear_iterations,
        "circle: one solve per iteration");
  check(problem.jacobian_evaluations == report.nonlinear_iterations,
        "circle: one Jacobian per iteration");
  check(problem.shortened_steps == 0, "circle: full steps near the root");
  check(std::abs(report.initial_residual - history.front()) < 1e-15 &&
          report.final_residual <= 1e-13,
        "circle: initial and final residual");
  // quadratic convergence: |R_{k+1}| <= |R_k|^2 once |R_k| < 0.1
  for (unsigned int k = 0; k + 1 < history.size(); ++k)
    if (history[k] < 0.1)
      check(history[k + 1] <= history[k] * history[k],
            "circle: quadratic convergence at iteration " + std::to_string(k));
  for (const double t : problem.tolerances)
    check(t == 0, "circle: exact solves without a forcing term");
}

static void
test_jacobian_reuse()
{
  auto newton = circle(Vec{{2, 0.5}});
  NewtonSolver(tight()).solve(newton);

  NewtonParameters p = tight();
  p.jacobian_update  = NewtonParameters::JacobianUpdate::every_step;
  auto       frozen  = circle(Vec{{1.2, 0.9}});
  const auto chord   = NewtonSolver(p).solve(frozen);
  check(chord.converged, "every step: converged");
  check(frozen.jacobian_evaluations == 1, "every step: one Jacobian");
  check(std::abs(frozen.x[0] - 1) < 1e-12, "every step: root");

  p.jacobian_update = NewtonParameters::JacobianUpdate::adaptive;
  auto       reuse  = circle(Vec{{2, 0.5}});
  const auto adapt  = NewtonSolver(p).solve(reuse);
  check(adapt.converged, "adaptive: converged");
  check(reuse.jacobian_evaluations <= newton.jacobian_evaluations,
        "adaptive: no more Jacobians than every iteration");
  check(reuse.jacobian_evaluations < adapt.nonlinear_iterations,
        "adaptive: reuses a Jacobian after a quadratic reduction");
}

// 20 solves of x^2 + y^2 = c, x = y with c = 2 (1.01)^k, each from the
// previous root; returns the Jacobians assembled, checks every root and
// whether each solve after the first started without a new Jacobian.
static unsigned int
lagged_sequence(const NewtonParameters::JacobianUpdate update,
                const bool                             reusable,
                const std::string                     &what)
{
  double c       = 2;
  auto   problem = AnalyticProblem(
    [&c](const Vec &v) {
      return Vec{{v[0] * v[0] + v[1] * v[1] - c, v[0] - v[1]}};
    },
    [](const Vec &v) {
      return Mat{{Vec{{2 * v[0], 2 * v[1]}}, Vec{{1, -1}}}};
    },
    Vec{{1.2, 0.9}});
  NewtonParameters p = tight();
  p.jacobian_update  = update;
  bool all_kept = true, all_roots = true, all_converged = true;
  for (unsigned int k = 0; k < 20; ++k)
    {
      problem.reusable         = reusable && k > 0;
      const std::size_t call   = problem.calls.size();
      const auto        report = NewtonSolver(p).solve(problem);
      all_converged            = all_converged && report.converged;
      const double root        = std::sqrt(c / 2);
      all_roots = all_roots && std::abs(problem.x[0] - root) < 1e-12 &&
                  std::abs(problem.x[1] - root) < 1e-12;
      // the first residual of the solve came without a new Jacobian
      if (k > 0)
        all_kept = all_kept && !problem.calls[call];
      c *= 1.01;
    }
  check(all_converged, what + ": every solve converged");
  check(all_roots, what + ": every root to 1e-12");
  if (update == NewtonParameters::JacobianUpdate::lagged && reusable)
    check(all_kept, what + ": every solve after the first kept a Jacobian");
  return problem.jacobian_evaluations;
}

static void
test_lagged_jacobian()
{
  using U                 = NewtonParameters::JacobianUpdate;
  const unsigned int adap = lagged_sequence(U::adaptive, true, "adaptive");
  const unsigned int lag  = lagged_sequence(U::lagged, true, "lagged");
  const unsigned int no   = lagged_sequence(U::lagged, false, "lagged, no");
  check(lag < adap,
        "lagged: " + std::to_string(lag) + " Jacobians, fewer than the " +
          std::to_string(adap) + " of adaptive");
  check(no == adap,
        "lagged, not reusable: " + std::to_string(no) +
          " Jacobians, as many as adaptive (" + std::to_string(adap) + ")");
  check(adap >= 20, "adaptive: a Jacobian at the start of every solve");
}

static void
test_line_search()
{
  const auto g  = [](const double x) { return std::atan(x); };
  const auto dg = [](const double x) { return 1 / (1 + x * x); };

  auto              damped = scalar(g, dg, 2.0);
  const SolveReport report = NewtonSolver(tight()).solve(damped);
  check(report.converged, "atan: converged with line search");
  check(std::abs(damped.x[0]) < 1e-12, "atan: root 0");
  check(damped.shortened_steps > 0, "atan: line search engaged");

  NewtonParameters p = tight();
  p.line_search      = false;
  p.max_iterations   = 5;
  auto       plain   = scalar(g, dg, 2.0);
  const auto failed  = NewtonSolver(p).solve(plain);
  check(!failed.converged && !failed.accepted,
        "atan: Newton without line search does not converge");
  check(plain.shortened_steps == 0, "atan: no line search when switched off");
}

static void
test_failures()
{
  NewtonParameters p = tight();
  p.line_search      = false;

  auto       log = scalar([](const double x) { return std::log(x); },
                    [](const double x) { return 1 / x; },
                    3.0);
  const auto nan = NewtonSolver(p).solve(log);
  check(nan.diverged && !nan.converged && !nan.accepted, "log: diverged");
  check(nan.message.find("is not a number") != std::string::npos,
        "log: message '" + nan.message + "'");
  check(nan.nonlinear_iterations == 1, "log: NaN after the first update");

  auto       wrong = scalar([](const double x) { return x; },
                      [](const double) { return 1e-13; },
                      1.0);
  const auto grown = NewtonSolver(p).solve(wrong);
  check(grown.diverged && !grown.accepted, "growth: diverged");
  check(grown.message.find("grew by more than 1e12") != std::string::npos,
        "growth: message '" + grown.message + "'");

  auto       singular  = scalar([](const double x) { return x * x + 1; },
                         [](const double x) { return 2 * x; },
                         0.0);
  const auto mechanism = NewtonSolver(p).solve(singular);
  check(mechanism.diverged && !mechanism.accepted &&
          mechanism.message == "the test Jacobian is singular",
        "singular: diverged with the problem's message");
  check(mechanism.nonlinear_iterations == 0 && mechanism.linear_iterations == 0,
        "singular: no update counted");

  p.max_iterations     = 2;
  auto       short_run = circle(Vec{{2, 0.5}});
  const auto stopped   = NewtonSolver(p).solve(short_run);
  check(!stopped.converged && !stopped.diverged && !stopped.accepted,
        "maximum iterations: not converged, not accepted");
  check(stopped.nonlinear_iterations == 2, "maximum iterations: 2 updates");
  check(stopped.message.find("did not converge") != std::string::npos &&
          stopped.message.find("Newton") != std::string::npos &&
          stopped.message.find("test") != std::string::npos,
        "maximum iterations: message '" + stopped.message + "'");

  p.accept_unconverged    = true;
  auto       accepted_run = circle(Vec{{2, 0.5}});
  const auto accepted     = NewtonSolver(p).solve(accepted_run);
  check(!accepted.converged && accepted.accepted,
        "Accept unconverged steps: accepted");
}

static void
test_reference_and_condition()
{
  NewtonParameters p   = tight();
  p.absolute_tolerance = 0;
  p.relative_tolerance = 1e-3;

  // relative to a reference of 1e4 instead of |R_0| = 1.13: stops at
  // |R| <= 10, already at the initial iterate
  auto large        = circle(Vec{{1.5, 0.8}});
  large.reference   = 1e4;
  const auto coarse = NewtonSolver(p).solve(large);
  check(coarse.converged && coarse.nonlinear_iterations == 0,
        "reference norm: converged at the initial iterate");

  // the extra condition holds only from its third check on
  auto held                        = circle(Vec{{1.5, 0.8}});
  held.reference                   = 1e4;
  held.residual_evaluations_needed = 3;
  const auto waited                = NewtonSolver(p).solve(held);
  check(waited.converged && waited.nonlinear_iterations == 2,
        "extra condition: two more iterations (" +
          std::to_string(waited.nonlinear_iterations) + ")");
}

static void
test_forcing_term()
{
  ForcingTerm fixed(1e-4, false, 1e-2);
  check(fixed.value(0, 1, 0, 1e-8) == 1e-4 &&
          fixed.value(3, 1e-3, 1, 1e-8) == 1e-4,
        "forcing term: fixed");

  ForcingTerm ew(1e-4, true, 1e-2);
  check(ew.value(0, 1, 0, 1e-8) == 1e-2, "forcing term: initial");
  // 0.9 (0.1 / 1)^2 = 9e-3
  check(std::abs(ew.value(1, 0.1, 1, 1e-8) - 9e-3) < 1e-15,
        "forcing term: Eisenstat-Walker choice 2");
  // 0.9 (1e-3)^2 below the minimum: 1e-4
  check(ew.value(2, 1e-4, 0.1, 1e-12) == 1e-4, "forcing term: minimum");
  // 0.9 (1e-3)^2 -> 1e-4, but no oversolving: 0.5 1e-6 / 1e-4 = 5e-3
  check(std::abs(ew.value(3, 1e-4, 1e-1, 1e-6) - 5e-3) < 1e-15,
        "forcing term: no oversolving");
  // stagnation: 0.9 (0.9)^2 = 0.729 clipped to 0.1
  check(ew.value(4, 0.9, 1, 1e-12) == 0.1, "forcing term: maximum 0.1");
  // the safeguard 0.9 eta_{k-1}^2 <= 0.9 * 0.1^2 never exceeds 0.1: not
  // applied after eta_{k-1} = 0.1
  check(std::abs(ew.value(5, 1e-2, 1, 1e-12) - 1e-4) < 1e-15,
        "forcing term: safeguard only above 0.1");
}

int
main()
{
  test_quadratic_convergence();
  test_jacobian_reuse();
  test_lagged_jacobian();
  test_line_search();
  test_failures();
  test_reference_and_condition();
  test_forcing_term();
  if (ok)
    std::cout << "OK" << std::endl;
  return ok ? 0 : 1;
}
