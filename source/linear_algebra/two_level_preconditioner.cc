#include <valvefsi/linear_algebra/two_level_preconditioner.h>

#include <cmath>

namespace valvefsi
{
  void
  TwoLevelPreconditioner::initialize(
    const Operator                                   &fine,
    const Levels                                     &levels_,
    const dealii::TrilinosWrappers::PreconditionBase &coarse_,
    const AdditionalData                             &data_)
  {
    Assert(data_.degree >= 1 && data_.smoothing_range > 1,
           dealii::ExcInternalError());
    op     = &fine;
    levels = &levels_;
    coarse = &coarse_;
    data   = data_;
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
          (*op)(t, d);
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



  void
  TwoLevelPreconditioner::set_operator(const Operator &fine)
  {
    op = &fine;
  }



  void
  TwoLevelPreconditioner::smooth(Vector       &x,
                                 const Vector &b,
                                 const bool    zero_start) const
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

    if (zero_start)
      r = b;
    else
      {
        (*op)(r, x);
        r.sadd(-1.0, 1.0, b);
      }
    d = r;
    d.scale(inverse_diagonal);
    d /= theta;
    if (zero_start)
      x = d;
    else
      x += d;
    for (unsigned int k = 1; k < data.degree; ++k)
      {
        (*op)(r, x);
        r.sadd(-1.0, 1.0, b);
        const double rho_new = 1.0 / (2.0 * sigma - rho);
        r.scale(inverse_diagonal);
        d.sadd(rho_new * rho, 2.0 * rho_new / delta, r);
        x += d;
        rho = rho_new;
      }
  }



  void
  TwoLevelPreconditioner::vmult(Vector &dst, const Vector &src) const
  {
    Assert(op != nullptr && levels != nullptr && coarse != nullptr,
           dealii::ExcInternalError());
    smooth(dst, src, true);
    (*op)(t, dst);
    t.sadd(-1.0, 1.0, src);
    levels->restrict_to_coarse(rc, t);
    coarse->vmult(ec, rc);
    levels->prolongate(t, ec);
    dst += t;
    smooth(dst, src, false);
  }
} // namespace valvefsi
