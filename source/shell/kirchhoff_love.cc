#include <valvefsi/shell/kirchhoff_love.h>
#include <valvefsi/shell/shell_ad.h>

#include <cmath>
#include <stdexcept>

#include <Sacado.hpp>

namespace valvefsi
{
  namespace shell
  {
    namespace
    {
      template <typename T>
      inline T
      dot3(const T *a, const T *b)
      {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      }

      template <typename T>
      inline void
      cross3(const T *a, const T *b, T *c)
      {
        c[0] = a[1] * b[2] - a[2] * b[1];
        c[1] = a[2] * b[0] - a[0] * b[2];
        c[2] = a[0] * b[1] - a[1] * b[0];
      }

      // Current metric a_ab and curvature b_ab (11, 22, 12).
      template <typename Number>
      void
      current_forms(const std::array<Number, 15> &q, Number a[3], Number b[3])
      {
        const Number *a1 = &q[0], *a2 = &q[3];
        Number        n[3];
        cross3(a1, a2, n);
        using std::sqrt;
        const Number len = sqrt(dot3(n, n));
        for (unsigned int c = 0; c < 3; ++c)
          n[c] /= len;
        a[0] = dot3(a1, a1);
        a[1] = dot3(a2, a2);
        a[2] = dot3(a1, a2);
        b[0] = dot3(&q[6], n);
        b[1] = dot3(&q[9], n);
        b[2] = dot3(&q[12], n);
      }

      // s:C:s of the plane-stress isotropic tensor for covariant s, with
      // the reference inverse metric Ai: lambda_bar tr^2 + 2 mu s:s.
      template <typename Number>
      Number
      contract(const double Ai[3],
               const Number s[3],
               const double lambda_bar,
               const double mu)
      {
        // mixed e^a_b = A^ac s_cb
        const Number e11 = Ai[0] * s[0] + Ai[2] * s[2];
        const Number e12 = Ai[0] * s[2] + Ai[2] * s[1];
        const Number e21 = Ai[2] * s[0] + Ai[1] * s[2];
        const Number e22 = Ai[2] * s[2] + Ai[1] * s[1];
        const Number tr  = e11 + e22;
        const Number ss  = e11 * e11 + 2.0 * e12 * e21 + e22 * e22;
        return lambda_bar * tr * tr + 2.0 * mu * ss;
      }
    } // namespace



    void
    ReferencePoint::reinit(const std::array<double, 15> &q_reference)
    {
      q = q_reference;
      double n[3];
      cross3(&q[0], &q[3], n);
      area = std::sqrt(dot3(n, n));
      for (unsigned int c = 0; c < 3; ++c)
        normal[c] = n[c] / area;
      A[0]             = dot3(&q[0], &q[0]);
      A[1]             = dot3(&q[3], &q[3]);
      A[2]             = dot3(&q[0], &q[3]);
      const double det = A[0] * A[1] - A[2] * A[2];
      Ai[0]            = A[1] / det;
      Ai[1]            = A[0] / det;
      Ai[2]            = -A[2] / det;
      B[0]             = dot3(&q[6], normal.data());
      B[1]             = dot3(&q[9], normal.data());
      B[2]             = dot3(&q[12], normal.data());
    }



    template <typename Number>
    Number
    strain_energy_density(const ShellMaterial          &m,
                          const ReferencePoint         &ref,
                          const std::array<Number, 15> &q)
    {
      Number a[3], b[3];
      current_forms(q, a, b);
      if (m.model == ShellMaterial::Model::st_venant_kirchhoff)
        {
          const double mu = m.young / (2 * (1 + m.poisson));
          const double lb = m.young * m.poisson / (1 - m.poisson * m.poisson);
          Number       eps[3], kap[3];
          for (unsigned int k = 0; k < 3; ++k)
            {
              eps[k] = 0.5 * (a[k] - ref.A[k]);
              kap[k] = ref.B[k] - b[k];
            }
          const double h = m.thickness;
          return 0.5 * h * contract(ref.Ai, eps, lb, mu) +
                 h * h * h / 24.0 * contract(ref.Ai, kap, lb, mu);
        }
      // Lee-Sacks: Gauss-Legendre through the thickness
      static const double gp[5][5] = {
        {0, 0, 0, 0, 0},
        {0, 0, 0, 0, 0},
        {-0.5773502691896257, 0.5773502691896257, 0, 0, 0},
        {-0.7745966692414834, 0, 0.7745966692414834, 0, 0},
        {-0.8611363115940526,
         -0.3399810435848563,
         0.3399810435848563,
         0.8611363115940526,
         0}};
      static const double gw[5][5] = {
        {0, 0, 0, 0, 0},
        {2, 0, 0, 0, 0},
        {1, 1, 0, 0, 0},
        {0.5555555555555556, 0.8888888888888888, 0.5555555555555556, 0, 0},
        {0.3478548451374538,
         0.6521451548625461,
         0.6521451548625461,
         0.3478548451374538,
         0}};
      const unsigned int n   = m.thickness_points;
      Number             psi = 0.0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const double xi3 = 0.5 * m.thickness * (n == 1 ? 0.0 : gp[n][k]);
          const double wk  = 0.5 * m.thickness * gw[n][k];
          double       G[3];
          Number       g[3];
          for (unsigned int c = 0; c < 3; ++c)
            {
              G[c] = ref.A[c] - 2 * xi3 * ref.B[c];
              g[c] = a[c] - 2 * xi3 * b[c];
            }
          const double detG = G[0] * G[1] - G[2] * G[2];
          const Number detg = g[0] * g[1] - g[2] * g[2];
          // I1 = G^ab g_ab + C33, C33 = det G / det g
          const Number I1 =
            (G[1] * g[0] + G[0] * g[1] - 2 * G[2] * g[2]) / detG + detG / detg;
          const Number d = I1 - 3.0;
          using std::exp;
          psi += wk * (0.5 * m.c0 * d + 0.5 * m.c1 * (exp(m.c2 * d * d) - 1.0));
        }
      return psi;
    }



    void
    strains(const ReferencePoint         &ref,
            const std::array<double, 15> &q,
            double                        eps[3],
            double                        kappa[3])
    {
      double a[3], b[3];
      current_forms(q, a, b);
      for (unsigned int k = 0; k < 3; ++k)
        {
          eps[k]   = 0.5 * (a[k] - ref.A[k]);
          kappa[k] = ref.B[k] - b[k];
        }
    }



    double
    max_principal_strain(const ReferencePoint         &ref,
                         const std::array<double, 15> &q,
                         const double                  xi3)
    {
      double eps[3], kap[3], E[3], G[3];
      strains(ref, q, eps, kap);
      for (unsigned int k = 0; k < 3; ++k)
        {
          E[k] = eps[k] + xi3 * kap[k];
          G[k] = ref.A[k] - 2 * xi3 * ref.B[k];
        }
      // det(E - l G) = 0: (G11 G22 - G12^2) l^2
      //   - (E11 G22 + E22 G11 - 2 E12 G12) l + (E11 E22 - E12^2) = 0
      const double a    = G[0] * G[1] - G[2] * G[2];
      const double bq   = -(E[0] * G[1] + E[1] * G[0] - 2 * E[2] * G[2]);
      const double c    = E[0] * E[1] - E[2] * E[2];
      const double disc = std::max(0.0, bq * bq - 4 * a * c);
      return (-bq + std::sqrt(disc)) / (2 * a);
    }



    ShellMaterial::Model
    material_model_from_string(const std::string &name)
    {
      if (name == "St. Venant-Kirchhoff")
        return ShellMaterial::Model::st_venant_kirchhoff;
      if (name == "Lee-Sacks")
        return ShellMaterial::Model::lee_sacks;
      throw std::invalid_argument("unknown shell material '" + name + "'.");
    }



    template double
    strain_energy_density(const ShellMaterial &,
                          const ReferencePoint &,
                          const std::array<double, 15> &);
    template ADFirst
    strain_energy_density(const ShellMaterial &,
                          const ReferencePoint &,
                          const std::array<ADFirst, 15> &);
    template ADSecond
    strain_energy_density(const ShellMaterial &,
                          const ReferencePoint &,
                          const std::array<ADSecond, 15> &);
  } // namespace shell
} // namespace valvefsi



namespace valvefsi
{
  namespace shell
  {
    void
    st_venant_kirchhoff_derivatives(const ShellMaterial          &m,
                                    const ReferencePoint         &ref,
                                    const std::array<double, 15> &q,
                                    double                       &psi,
                                    double                        g[15],
                                    double                        H[15][15],
                                    const bool                    with_hessian)
    {
      // the normal n(a1, a2) and its first and second derivatives by a
      // 6-variable nested forward AD (cheap); everything else by hand
      using N1 = Sacado::Fad::SFad<double, 6>;
      using N2 = Sacado::Fad::SFad<N1, 6>;
      N2 a1[3], a2[3], nn[3];
      for (unsigned int c = 0; c < 3; ++c)
        {
          a1[c] = N2(6, c, N1(6, c, q[c]));
          a2[c] = N2(6, 3 + c, N1(6, 3 + c, q[3 + c]));
        }
      cross3(a1, a2, nn);
      const N2 len = sqrt(dot3(nn, nn));
      for (unsigned int c = 0; c < 3; ++c)
        nn[c] /= len;
      double n[3], dn[3][6], ddn[3][6][6];
      for (unsigned int c = 0; c < 3; ++c)
        {
          n[c] = nn[c].val().val();
          for (unsigned int i = 0; i < 6; ++i)
            {
              dn[c][i] = nn[c].dx(i).val();
              for (unsigned int j = 0; j < 6; ++j)
                ddn[c][i][j] = nn[c].dx(i).dx(j);
            }
        }
      // strains e = (eps_11, eps_22, eps_12, kappa_11, kappa_22, kappa_12)
      // and their gradients J (6 x 15)
      double e[6], J[6][15];
      for (auto &row : J)
        for (double &x : row)
          x = 0;
      const double *x1 = &q[0], *x2 = &q[3];
      e[0] = 0.5 * (dot3(x1, x1) - ref.A[0]);
      e[1] = 0.5 * (dot3(x2, x2) - ref.A[1]);
      e[2] = 0.5 * (dot3(x1, x2) - ref.A[2]);
      for (unsigned int c = 0; c < 3; ++c)
        {
          J[0][c]     = x1[c];
          J[1][3 + c] = x2[c];
          J[2][c]     = 0.5 * x2[c];
          J[2][3 + c] = 0.5 * x1[c];
        }
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double *xk = &q[6 + 3 * k];
          e[3 + k]         = ref.B[k] - dot3(xk, n);
          for (unsigned int c = 0; c < 3; ++c)
            J[3 + k][6 + 3 * k + c] = -n[c];
          for (unsigned int i = 0; i < 6; ++i)
            {
              double s = 0;
              for (unsigned int c = 0; c < 3; ++c)
                s += xk[c] * dn[c][i];
              J[3 + k][i] = -s;
            }
        }
      // the quadratic form s:C:s = s^T Q s of covariant components
      const double mu = m.young / (2 * (1 + m.poisson));
      const double lb = m.young * m.poisson / (1 - m.poisson * m.poisson);
      // Q = 1/2 the Hessian of the quadratic form (exact: nested AD in
      // three variables)
      double Q[3][3];
      {
        using C1 = Sacado::Fad::SFad<double, 3>;
        using C2 = Sacado::Fad::SFad<C1, 3>;
        C2 u[3];
        for (unsigned int k = 0; k < 3; ++k)
          u[k] = C2(3, k, C1(3, k, 0.0));
        const C2 c = contract(ref.Ai, u, lb, mu);
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            Q[a][b] = 0.5 * c.dx(a).dx(b);
      }
      const double h = m.thickness;
      // psi = 1/2 h eps^T Q eps + h^3/24 kappa^T Q kappa: weights of the
      // membrane and bending parts, s = dpsi/de
      const double wm = h, wb = h * h * h / 12.0;
      double       s[6];
      for (unsigned int i = 0; i < 3; ++i)
        {
          s[i]     = 0;
          s[3 + i] = 0;
          for (unsigned int j = 0; j < 3; ++j)
            {
              s[i] += wm * Q[i][j] * e[j];
              s[3 + i] += wb * Q[i][j] * e[3 + j];
            }
        }
      psi = 0;
      for (unsigned int i = 0; i < 6; ++i)
        psi += 0.5 * s[i] * e[i];
      for (unsigned int a = 0; a < 15; ++a)
        {
          g[a] = 0;
          for (unsigned int i = 0; i < 6; ++i)
            g[a] += s[i] * J[i][a];
        }
      if (!with_hessian)
        return;
      // H = J^T D J + sum_i s_i d2e_i
      double DJ[6][15];
      for (unsigned int i = 0; i < 6; ++i)
        for (unsigned int a = 0; a < 15; ++a)
          {
            double             t = 0;
            const double       w = i < 3 ? wm : wb;
            const unsigned int o = i < 3 ? 0 : 3;
            for (unsigned int j = 0; j < 3; ++j)
              t += w * Q[i - o][j] * J[o + j][a];
            DJ[i][a] = t;
          }
      for (unsigned int a = 0; a < 15; ++a)
        for (unsigned int b = 0; b < 15; ++b)
          {
            double t = 0;
            for (unsigned int i = 0; i < 6; ++i)
              t += J[i][a] * DJ[i][b];
            H[a][b] = t;
          }
      // second derivatives of the membrane strains (constant)
      for (unsigned int c = 0; c < 3; ++c)
        {
          H[c][c] += s[0];
          H[3 + c][3 + c] += s[1];
          H[c][3 + c] += 0.5 * s[2];
          H[3 + c][c] += 0.5 * s[2];
        }
      // of kappa_k = B_k - x_k . n(a1, a2)
      for (unsigned int k = 0; k < 3; ++k)
        {
          const double  sk = s[3 + k];
          const double *xk = &q[6 + 3 * k];
          for (unsigned int i = 0; i < 6; ++i)
            {
              for (unsigned int j = 0; j < 6; ++j)
                {
                  double t = 0;
                  for (unsigned int c = 0; c < 3; ++c)
                    t += xk[c] * ddn[c][i][j];
                  H[i][j] -= sk * t;
                }
              for (unsigned int c = 0; c < 3; ++c)
                {
                  H[6 + 3 * k + c][i] -= sk * dn[c][i];
                  H[i][6 + 3 * k + c] -= sk * dn[c][i];
                }
            }
        }
    }
  } // namespace shell
} // namespace valvefsi
