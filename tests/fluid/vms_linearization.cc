// VmsKernel::linearized_fluxes (the directional derivative that a
// matrix-free Jacobian applies) against VmsKernel::add_tangent (the exact
// tangent of the assembled Jacobian, itself checked against finite
// differences in unit/fluid/tangent): for random point values, a random
// metric and random shape functions, the variation along each trial
// function N_b e_j (velocity) and N_b (pressure), contracted with the test
// functions, must equal the tangent's column to 1e-12 relative, in 2D and
// 3D, transient and steady, with each optional term (cross, Reynolds
// stress, taubar) on and off. Fails if a term of the derivative is missing
// or wrong (leaving out the variation of tau_M, the smallest term, gives
// 1e-10 to 4e-9 in the transient cases).

#include <valvefsi/fluid/vms_kernel.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace valvefsi;
using dealii::Tensor;

static std::mt19937                           rng(7);
static std::uniform_real_distribution<double> uniform(-1, 1);

template <int dim>
Tensor<1, dim>
random_vector()
{
  Tensor<1, dim> t;
  for (unsigned int i = 0; i < dim; ++i)
    t[i] = uniform(rng);
  return t;
}

template <int dim>
Tensor<2, dim>
random_matrix()
{
  Tensor<2, dim> t;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      t[i][j] = uniform(rng);
  return t;
}

template <int dim>
double
discrepancy(const VmsCoefficients &c)
{
  constexpr unsigned int n_c = dim + 1;
  const unsigned int     n_s = 5;
  VmsPointValues<dim>    v;
  v.u                    = random_vector<dim>();
  v.udot                 = random_vector<dim>();
  v.uhat                 = 0.3 * random_vector<dim>();
  v.grad_p               = random_vector<dim>();
  v.visc                 = random_vector<dim>();
  v.f                    = random_vector<dim>();
  v.grad_u               = random_matrix<dim>();
  const Tensor<2, dim> J = random_matrix<dim>();
  v.G                    = 4.0 * dealii::transpose(J) * J;
  for (unsigned int i = 0; i < dim; ++i)
    v.G[i][i] += 1.0;
  v.p = uniform(rng);
  v.s = 1.5;

  std::vector<double>              N(n_s), Nw(n_s);
  std::vector<Tensor<1, dim>>      dN(n_s);
  std::vector<Tensor<2, dim>>      HN(n_s);
  std::vector<std::vector<double>> dNw(dim, std::vector<double>(n_s));
  for (unsigned int a = 0; a < n_s; ++a)
    {
      N[a]                   = uniform(rng);
      dN[a]                  = random_vector<dim>();
      const Tensor<2, dim> h = random_matrix<dim>();
      HN[a]                  = h + dealii::transpose(h);
      Nw[a]                  = 0.7 * N[a];
      for (unsigned int k = 0; k < dim; ++k)
        dNw[k][a] = 0.7 * dN[a][k];
    }
  VmsShapes<dim> shapes;
  shapes.n_s = n_s;
  shapes.N   = N.data();
  shapes.dN  = dN.data();
  shapes.HN  = HN.data();
  shapes.Nw  = Nw.data();
  for (unsigned int k = 0; k < dim; ++k)
    shapes.dNw[k] = dNw[k].data();

  const VmsKernel<dim> kernel(c);
  VmsPointFluxes<dim>  fl;
  kernel.point_fluxes(v, fl);
  VmsPointTangent<dim> t;
  kernel.point_tangent(v, fl, t);
  std::vector<double> K(n_c * n_c * n_s * n_s, 0.0);
  kernel.add_tangent(v, fl, shapes, K.data());

  double diff = 0, size = 0;
  for (unsigned int j = 0; j < n_c; ++j)
    for (unsigned int b = 0; b < n_s; ++b)
      {
        VmsPointVariation<dim> d;
        if (j < dim)
          {
            d.du[j] = N[b];
            for (unsigned int k = 0; k < dim; ++k)
              d.grad_du[j][k] = dN[b][k];
            for (unsigned int i = 0; i < dim; ++i)
              d.visc[i] = HN[b][i][j];
            d.visc[j] += dealii::trace(HN[b]);
          }
        else
          {
            d.dp      = N[b];
            d.grad_dp = dN[b];
          }
        VmsFluxVariation<dim> out;
        kernel.linearized_fluxes(t, d, out);
        for (unsigned int i = 0; i < n_c; ++i)
          for (unsigned int a = 0; a < n_s; ++a)
            {
              double r = 0;
              if (i < dim)
                {
                  r = Nw[a] * out.dA[i];
                  for (unsigned int k = 0; k < dim; ++k)
                    r += dNw[k][a] * out.dB[i][k];
                }
              else
                {
                  r = Nw[a] * out.dC;
                  for (unsigned int k = 0; k < dim; ++k)
                    r -= dNw[k][a] * out.dvp[k];
                }
              const double k_ij = K[((i * n_c + j) * n_s + b) * n_s + a];
              diff              = std::max(diff, std::abs(r - k_ij));
              size              = std::max(size, std::abs(k_ij));
            }
      }
  return diff / size;
}

int
main()
{
  bool ok = true;
  for (const bool steady : {false, true})
    for (unsigned int variant = 0; variant < 4; ++variant)
      {
        VmsCoefficients c;
        c.rho         = 1.3;
        c.mu          = 0.05;
        c.nu          = c.mu / c.rho;
        c.cf          = steady ? 1.0 : 0.6;
        c.cm          = steady ? 0.0 : 0.7 / (0.5 * 0.01);
        c.Ct_over_dt2 = steady ? 0.0 : 4.0 / (0.01 * 0.01);
        c.C_I         = 36;
        c.cross       = variant != 1;
        c.reynolds    = variant != 2;
        c.tau_bar_on  = variant != 3;
        for (const double e : {discrepancy<2>(c), discrepancy<3>(c)})
          {
            const bool good = e < 1e-12;
            ok              = ok && good;
            std::cout << (good ? "PASS" : "FAIL") << " "
                      << (steady ? "steady" : "transient") << " variant "
                      << variant << ": max |dR - K column| / max |K| = " << e
                      << std::endl;
          }
      }
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
