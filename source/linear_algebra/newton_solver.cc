#include <valvefsi/linear_algebra/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace valvefsi
{
  NewtonSolver::NewtonSolver(const NewtonParameters &params,
                             const ForcingTerm      &forcing,
                             std::ostream           *log)
    : params(params)
    , forcing(forcing)
    , log(log)
  {}



  SolveReport
  NewtonSolver::solve(NewtonProblem &problem) const
  {
    const std::string name = problem.name();
    ForcingTerm       eta_k(forcing); // fresh for this iteration sequence
    SolveReport       report;

    const bool reuse =
      params.jacobian_update == NewtonParameters::JacobianUpdate::lagged &&
      problem.jacobian_reusable();
    double       r                = problem.residual(!reuse);
    bool         jacobian_current = !reuse;
    double       r_previous       = 0;
    const double r0               = r;
    report.initial_residual       = r0;
    if (log != nullptr)
      *log << "    " << name << " Newton: |R_0| = " << std::scientific
           << std::setprecision(3) << r0
           << (reuse ? " (Jacobian of the last assembly)" : "") << std::endl;

    for (unsigned int it = 0;; ++it)
      {
        if (!std::isfinite(r))
          {
            report.converged = false;
            report.diverged  = true;
            report.message   = "the " + name + " residual is not a number";
            break;
          }
        const double tol =
          std::max(params.absolute_tolerance,
                   params.relative_tolerance * problem.reference_norm(r0));
        if (r <= tol && problem.constraints_satisfied())
          {
            report.converged = true;
            break;
          }
        if (it == params.max_iterations)
          {
            report.converged = false;
            std::ostringstream m;
            m << name << " Newton did not converge in " << it
              << " iterations (|R| = " << std::scientific << r << ", tolerance "
              << tol << ")";
            report.message = m.str();
            break;
          }
        const bool new_jacobian =
          it > 0 && !jacobian_current && jacobian_due(r, r_previous);
        if (new_jacobian)
          problem.residual(true);

        const double eta = eta_k.value(it, r, r_previous, tol);
        const auto   lin = problem.solve_for_update(eta, it == 0);
        if (!lin.failure.empty())
          {
            report.converged = false;
            report.diverged  = true;
            report.message   = lin.failure;
            break;
          }
        report.linear_iterations += lin.iterations;

        double       alpha = 1.0;
        const double r_new = line_search(problem, r, alpha);
        jacobian_current   = problem.jacobian_with_every_residual();
        ++report.nonlinear_iterations;
        if (log != nullptr)
          {
            *log << "    it " << it + 1 << ": |R| = " << std::scientific
                 << std::setprecision(3) << r_new << "  linear "
                 << lin.iterations;
            if (eta > 0)
              *log << " (tol " << std::setprecision(1) << eta << ")";
            *log << (new_jacobian ? " (new Jacobian)" : "") << lin.note
                 << (lin.converged ? "" : " (not converged)")
                 << (alpha < 1 ? "  step " + std::to_string(alpha) : "")
                 << std::endl;
          }
        if (std::isfinite(r_new) &&
            r_new >
              divergence_growth * std::max(problem.reference_norm(r0), 1e-300))
          {
            report.converged = false;
            report.diverged  = true;
            report.message = "the " + name + " residual grew by more than 1e12";
            r              = r_new;
            break;
          }
        r_previous = r;
        r          = r_new;
      }
    report.final_residual = r;
    report.accepted =
      report.converged || (!report.diverged && params.accept_unconverged);
    return report;
  }



  bool
  NewtonSolver::jacobian_due(const double residual,
                             const double previous_residual) const
  {
    switch (params.jacobian_update)
      {
        case NewtonParameters::JacobianUpdate::every_iteration:
          return true;
        case NewtonParameters::JacobianUpdate::every_step:
          return false;
        case NewtonParameters::JacobianUpdate::adaptive:
        case NewtonParameters::JacobianUpdate::lagged:
          return residual > params.reuse_factor * previous_residual;
      }
    Assert(false, dealii::ExcInternalError());
    return true;
  }



  double
  NewtonSolver::line_search(NewtonProblem &problem,
                            const double   residual,
                            double        &alpha) const
  {
    const bool with_jacobian = problem.jacobian_with_every_residual();
    problem.save_iterate();
    alpha = 1.0;
    for (unsigned int ls = 0;; ++ls)
      {
        problem.set_iterate(alpha);
        const double r_new = problem.residual(with_jacobian);
        if (!params.line_search || r_new < (1.0 - 1e-4 * alpha) * residual ||
            ls >= params.max_line_search)
          return r_new;
        alpha *= 0.5;
      }
  }
} // namespace valvefsi
