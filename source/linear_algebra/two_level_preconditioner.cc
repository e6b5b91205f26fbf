#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>

#include <valvefsi/linear_algebra/two_level_preconditioner.h>

#include <cmath>

namespace valvefsi
{
  void
  TwoLevelPreconditioner::initialize(
    const Operator                                   &fine,
    const Levels                                     &levels_,
    const dealii::TrilinosWrappers::PreconditionBase &coarse_,
    const dealii::TrilinosWrappers::SparseMatrix     &coarse_matrix_,
    const AdditionalData                             &data_)
  {
    Assert(data_.degree >= 1 && data_.smoothing_range > 1 &&
             data_.coarse_tolerance > 0,
           dealii::ExcInternalError());
    op            = &fine;
    levels        = &levels_;
    coarse        = &coarse_;
    coarse_matrix = &coarse_matrix_;
    data          = data_;
    coarse_steps  = 0;
    for (Vector *v : {&inverse_diagonal, &r, &d, &t})
      v->reinit(levels->fine_owned, levels->comm);
    for (Vector *v : {&rc, &ec})
      v->reinit(levels->coarse_owned, levels->comm);

    levels->diagonal(inverse_diagonal);
    for (auto &x : inverse_diagonal)
      {
        Assert(std::isfinite(x), dealii::ExcInternalError());
        x = x != 0 ? 1.0 / x : 1.0;
      }

    // Power iteration for the largest |eigenvalue| of D^{-1} A, from a
    // start vector given by the global index (no random state).
    {
      double *v = d.begin();
      for (const auto i : levels->fine_owned)
        *v++ = 1.0 + 0.5 * std::sin(0.7 * static_cast<double>(i));
      double lambda = 1;
      d /= d.l2_norm();
      for (unsigned int it = 0; it < data.power_iterations; ++it)
        {
          smoothing_operator()(t, d);
          t.scale(inverse_diagonal);
          lambda = t.l2_norm();
          AssertThrow(std::isfinite(lambda) && lambda > 0,
                      dealii::ExcMessage(
                        "The two-level preconditioner's eigenvalue estimate "
                        "failed (the operator's diagonal or product is not "
                        "finite)."));
          d.equ(1.0 / lambda, t);
        }
      lambda_max = lambda;
    }
  }



  const TwoLevelPreconditioner::Operator &
  TwoLevelPreconditioner::smoothing_operator() const
  {
    return data.exact_smoothing || !levels->smoothing_operator ?
             *op :
             levels->smoothing_operator;
  }



  void
  TwoLevelPreconditioner::set_operator(const Operator &fine)
  {
    op = &fine;
  }



  void
  TwoLevelPreconditioner::smooth(Vector            &x,
                                 const Vector      &b,
                                 const unsigned int degree,
                                 const bool         zero_start) const
  {
    // Chebyshev iteration for A x = b with the preconditioner D^{-1} on
    // [lambda_max / range, 1.2 lambda_max] (Saad, Iterative Methods for
    // Sparse Linear Systems, Algorithm 12.1).
    const double upper = 1.2 * lambda_max;
    const double lower = lambda_max / data.smoothing_range;
    const double theta = 0.5 * (upper + lower);
    const double delta = 0.5 * (upper - lower);
    const double sigma = theta / delta;
    double       rho   = 1.0 / sigma;

    const Operator &A = smoothing_operator();
    if (zero_start)
      r = b;
    else
      {
        A(r, x);
        r.sadd(-1.0, 1.0, b);
      }
    d = r;
    d.scale(inverse_diagonal);
    d /= theta;
    if (zero_start)
      x = d;
    else
      x += d;
    for (unsigned int k = 1; k < degree; ++k)
      {
        A(r, x);
        r.sadd(-1.0, 1.0, b);
        const double rho_new = 1.0 / (2.0 * sigma - rho);
        r.scale(inverse_diagonal);
        d.sadd(rho_new * rho, 2.0 * rho_new / delta, r);
        x += d;
        rho = rho_new;
      }
  }



  void
  TwoLevelPreconditioner::coarse_solve() const
  {
    if (data.coarse_iterations == 0)
      {
        coarse->vmult(ec, rc);
        return;
      }
    // (the control's tolerance is absolute: relative to |rc| here)
    dealii::SolverControl                       control(data.coarse_iterations,
                                  data.coarse_tolerance * rc.l2_norm(),
                                  false,
                                  false);
    dealii::SolverGMRES<Vector>::AdditionalData gmres_data(
      data.coarse_iterations + 2, true);
    dealii::SolverGMRES<Vector> gmres(control, gmres_data);
    ec = 0;
    try
      {
        gmres.solve(*coarse_matrix, ec, rc, *coarse);
      }
    catch (const dealii::SolverControl::NoConvergence &)
      {
        // the iterate after the last iteration is the coarse correction
      }
    coarse_steps += control.last_step();
  }



  void
  TwoLevelPreconditioner::vmult(Vector &dst, const Vector &src) const
  {
    Assert(op != nullptr && levels != nullptr && coarse != nullptr,
           dealii::ExcInternalError());
    const bool pre = data.pre_degree > 0;
    if (pre)
      {
        smooth(dst, src, data.pre_degree, true);
        (*op)(t, dst);
        t.sadd(-1.0, 1.0, src);
      }
    levels->restrict_to_coarse(rc, pre ? t : src);
    coarse_solve();
    if (pre)
      {
        levels->prolongate(t, ec);
        dst += t;
      }
    else
      levels->prolongate(dst, ec);
    smooth(dst, src, data.degree, false);
  }
} // namespace valvefsi
