#ifndef valvefsi_fluid_vms_kernel_h
#define valvefsi_fluid_vms_kernel_h

#include <deal.II/base/config.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/tensor.h>

#include <valvefsi/fluid/stabilization.h>

#include <array>
#include <cmath>

namespace valvefsi
{
  /**
   * The constants of the ALE-VMS point kernel for one assembly call: the
   * material, the chain-rule factors of the time integrator and the
   * stabilization switches (Hsu et al. 2015, Eqs. (11)-(18); Bazilevs et al.
   * 2007).
   */
  struct VmsCoefficients
  {
    double rho = 1; ///< density
    double mu  = 1; ///< dynamic viscosity
    double nu  = 1; ///< kinematic viscosity mu / rho
    double cf  = 1; ///< d u_{n+alpha_f} / d u_{n+1}
    double cm  = 0; ///< d udot_{n+alpha_m} / d u_{n+1}
    /// C_t / dt^2 in tau_M (0: steady)
    double Ct_over_dt2 = 0;
    double C_I         = 6;
    double C_c         = 1;
    bool   cross       = true; ///< cross term (w, rho grad u u')
    bool   reynolds    = true; ///< Reynolds stress -(grad w, rho u' x u')
    bool   tau_bar_on  = true; ///< taubar term (Bazilevs et al. 2007)
  };

  /**
   * The fields at one quadrature point from which the kernel computes the
   * residual: the velocity at the residual's time level, its rate, the mesh
   * velocity, the pressure unknown and their derivatives, the body force,
   * the scaling s of tau_M and the element metric G.
   */
  template <int dim>
  struct VmsPointValues
  {
    dealii::Tensor<1, dim> u;
    dealii::Tensor<1, dim> udot;
    dealii::Tensor<1, dim> uhat; ///< mesh velocity
    dealii::Tensor<1, dim> grad_p;
    /// div(grad u + grad u^T) = lap u + grad div u (from the hessians)
    dealii::Tensor<1, dim> visc;
    dealii::Tensor<1, dim> f; ///< body force per unit mass
    /// (grad u)_{ik} = du_i / dx_k
    dealii::Tensor<2, dim> grad_u;
    /// G = (dxi/dx)^T (dxi/dx) of the map from [-1,1]^dim
    dealii::Tensor<2, dim> G;
    double                 p = 0;
    double                 s = 1; ///< scaling of tau_M
  };

  /**
   * What the kernel derives at one point: the fine scales u', p' with their
   * stabilization parameters, and the residual as fluxes against the test
   * functions,
   *
   *   R_{i,a} = N_a A_i + dN_a . B_i   (momentum, component i)
   *   R_{p,a} = N_a div u - dN_a . u'  (continuity)
   *
   * plus a few products the tangent reuses. In a matrix-free evaluation A
   * and B are what one submits as value and gradient at the point.
   */
  template <int dim>
  struct VmsPointFluxes
  {
    dealii::Tensor<1, dim> adv;       ///< advective velocity a = u - uhat
    dealii::Tensor<1, dim> vp;        ///< u' = -tau_M r_M / rho
    dealii::Tensor<1, dim> grad_u_vp; ///< grad u u'
    dealii::Tensor<1, dim> A;
    dealii::Tensor<2, dim> B;
    double                 tau_m   = 0;
    double                 tau_c   = 0;
    double                 tau_bar = 0;
    double                 div_u   = 0;
    double                 pp      = 0; ///< p' = -rho tau_C div u
  };

  /**
   * The shape functions of one quadrature point as the kernel sees them:
   * the trial functions (values, gradients, hessians of the scalar basis)
   * and the test functions premultiplied by JxW in structure-of-arrays
   * form, so that the innermost loops over the test functions are
   * unit-stride.
   */
  template <int dim>
  struct VmsShapes
  {
    unsigned int                    n_s = 0;
    const double                   *N   = nullptr;
    const dealii::Tensor<1, dim>   *dN  = nullptr;
    const dealii::Tensor<2, dim>   *HN  = nullptr;
    const double                   *Nw  = nullptr; ///< N_a JxW
    std::array<const double *, dim> dNw{};         ///< dN_a[k] JxW
  };

  /**
   * What the directional derivative of the residual at one point
   * (VmsKernel::linearized_fluxes()) needs of the point's values and
   * fluxes, with the products that do not depend on the direction
   * precomputed (VmsKernel::point_tangent()): 31 numbers in 3D instead of
   * the 64 of VmsPointValues and VmsPointFluxes. A matrix-free Jacobian
   * stores one per quadrature point.
   */
  template <int dim>
  struct VmsPointTangent
  {
    dealii::Tensor<2, dim> grad_u;
    dealii::Tensor<1, dim> adv;       ///< a = u - uhat
    dealii::Tensor<1, dim> vp;        ///< u'
    dealii::Tensor<1, dim> grad_u_vp; ///< grad u u'
    /// d tau_M / d a = -tau_M^3 / s^2 G a
    dealii::Tensor<1, dim> dtau_m;
    /// u' / tau_M
    dealii::Tensor<1, dim> vp_over_tau_m;
    /// d taubar / d u' = -taubar^3 G u'
    dealii::Tensor<1, dim> dtau_bar;
    double                 tau_m_over_rho = 0;
    /// d p' / d tau_M = rho tau_C div u / tau_M
    double dpp_dtau_m = 0;
    double rho_tau_c  = 0; ///< -d p' / d div u
    double tau_bar    = 0;
  };

  /**
   * A variation of the unknowns at one quadrature point, for the
   * directional derivative of the residual (VmsKernel::linearized_fluxes):
   * the velocity variation at t_{n+1} (value, gradient and
   * div(grad du + grad du^T)) and the pressure variation with its gradient.
   */
  template <int dim>
  struct VmsPointVariation
  {
    dealii::Tensor<1, dim> du;
    dealii::Tensor<1, dim> visc; ///< div(grad du + grad du^T)
    dealii::Tensor<2, dim> grad_du;
    dealii::Tensor<1, dim> grad_dp;
    double                 dp = 0;
  };

  /**
   * The directional derivative of the residual fluxes at one point:
   *
   *   dR_{i,a} = N_a dA_i + dN_a . dB_i,   dR_{p,a} = N_a dC - dN_a . dvp
   *
   * (the matrix-free counterpart of add_tangent's columns).
   */
  template <int dim>
  struct VmsFluxVariation
  {
    dealii::Tensor<1, dim> dA;
    dealii::Tensor<2, dim> dB;
    dealii::Tensor<1, dim> dvp; ///< variation of u'
    double                 dC = 0;
  };

  /**
   * The residual-based variational multiscale (VMS) formulation of the
   * ALE Navier-Stokes equations at one quadrature point (Bazilevs et al.
   * 2007; Hsu et al. 2015, Eqs. (11)-(18)). It works on point values only
   * (no FEValues), so the same code serves the cell-based assembler and a
   * future matrix-free evaluation. With r_M = rho (du/dt + grad u a - f) -
   * div sigma and r_C = div u:
   *
   *   (w, rho (du/dt + grad u a - f)) + (grad w, 2 mu eps(u)) - (div w, p)
   *   + (q, div u)                                    Galerkin
   *   - (rho a.grad w + grad q, u')                   SUPG / PSPG
   *   - (div w, p')                                   LSIC
   *   + (w, rho grad u u')                            cross term
   *   - (grad w, rho u' x u')                         Reynolds stress
   *   + (rho taubar u'.grad w, u'.grad u)             taubar term
   *
   * Results go into block storage R[c n_s + a] and
   * K[((c n_c + d) n_s + b) n_s + a] (test component c and function a, trial
   * component d and function b, n_c = dim + 1, the pressure last).
   *
   * The member functions are forced inline: they run per quadrature point
   * and trial function, where a call (and the copies of its tensor
   * arguments) costs a measurable part of the assembly.
   */
  template <int dim>
  class VmsKernel
  {
  public:
    static constexpr unsigned int n_c = dim + 1;

    explicit VmsKernel(const VmsCoefficients &coefficients)
      : c(coefficients)
    {}

    /// tau_M, tau_C, taubar, the fine scales and the residual fluxes.
    DEAL_II_ALWAYS_INLINE inline void
    point_fluxes(const VmsPointValues<dim> &v, VmsPointFluxes<dim> &out) const;

    /// R += the residual of the point (fluxes against the test functions).
    DEAL_II_ALWAYS_INLINE inline void
    add_residual(const VmsPointFluxes<dim> &fl,
                 const VmsShapes<dim>      &shapes,
                 double                    *R) const;

    /**
     * K += the exact linearization of the point's residual with respect to
     * u_{n+1} and the pressure, including the dependence of tau_M, tau_C
     * (through the advective velocity) and of taubar (through u').
     */
    DEAL_II_ALWAYS_INLINE inline void
    add_tangent(const VmsPointValues<dim> &v,
                const VmsPointFluxes<dim> &fl,
                const VmsShapes<dim>      &shapes,
                double                    *K) const;

    /// What linearized_fluxes() needs of the point (values and fluxes).
    DEAL_II_ALWAYS_INLINE inline void
    point_tangent(const VmsPointValues<dim> &v,
                  const VmsPointFluxes<dim> &fl,
                  VmsPointTangent<dim>      &out) const;

    /**
     * The exact directional derivative of the point's residual fluxes
     * along the variation @p d (the same linearization as add_tangent(),
     * contracted with d instead of expanded over the trial functions).
     */
    DEAL_II_ALWAYS_INLINE inline void
    linearized_fluxes(const VmsPointTangent<dim>   &t,
                      const VmsPointVariation<dim> &d,
                      VmsFluxVariation<dim>        &out) const;

  private:
    /// The products of the point that every trial function reuses.
    struct TangentFactors
    {
      double                 tm_rho      = 0; ///< tau_M / rho
      double                 dtau_factor = 0; ///< -tau_M^3 / s^2
      double                 tau_bar3    = 0;
      dealii::Tensor<1, dim> Ga;  ///< G a
      dealii::Tensor<1, dim> Gvp; ///< G u'
    };

    /// Columns of the trial function (component j < dim, function b).
    DEAL_II_ALWAYS_INLINE inline void
    add_velocity_trial(const unsigned int         j,
                       const unsigned int         b,
                       const VmsPointValues<dim> &v,
                       const VmsPointFluxes<dim> &fl,
                       const TangentFactors      &tf,
                       const VmsShapes<dim>      &shapes,
                       double                    *K) const;

    /**
     * Contributions of one trial function (component j, function b) given
     * the variations of u' (dvp), grad u u' (dg), taubar (dtb) and the direct
     * parts dA, dB of the momentum fluxes and dC of the continuity value.
     */
    DEAL_II_ALWAYS_INLINE inline void
    add_trial(const unsigned int            j,
              const unsigned int            b,
              const VmsPointFluxes<dim>    &fl,
              const VmsShapes<dim>         &shapes,
              const dealii::Tensor<1, dim> &dvp,
              const dealii::Tensor<1, dim> &dg,
              const double                  dtb,
              dealii::Tensor<1, dim>        dA,
              dealii::Tensor<2, dim>        dB,
              const double                  dC,
              double                       *K) const;

    const VmsCoefficients c;
  };



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::point_fluxes(const VmsPointValues<dim> &v,
                               VmsPointFluxes<dim>       &out) const
  {
    const double rho = c.rho;
    out.adv          = v.u - v.uhat;
    const auto &adv  = out.adv;
    out.tau_m = compute_tau_m<dim>(adv, v.G, c.nu, c.Ct_over_dt2, c.C_I, v.s);
    out.tau_c = 1.0 / (c.C_c * out.tau_m * dealii::trace(v.G));

    const dealii::Tensor<1, dim> r_m =
      rho * (v.udot + v.grad_u * adv - v.f) + v.grad_p - c.mu * v.visc;
    out.div_u        = dealii::trace(v.grad_u);
    out.vp           = -out.tau_m / rho * r_m;       // u'
    out.pp           = -rho * out.tau_c * out.div_u; // p'
    const double vGv = out.vp * (v.G * out.vp);
    // (taubar vanishes with u'; below 1e-200 it is left out to avoid
    // overflow in its derivative)
    out.tau_bar   = (c.tau_bar_on && vGv > 1e-200) ? 1.0 / std::sqrt(vGv) : 0.0;
    out.grad_u_vp = v.grad_u * out.vp;
    const auto &vp = out.vp;

    // A: the momentum residual's value part (Galerkin and cross term);
    // B: its gradient part (viscous stress, pressure with LSIC, SUPG,
    // Reynolds stress and taubar term).
    out.A = rho * (v.udot + v.grad_u * adv - v.f);
    if (c.cross)
      out.A += rho * out.grad_u_vp;
    auto &B = out.B;
    B       = c.mu * (v.grad_u + dealii::transpose(v.grad_u));
    for (unsigned int i = 0; i < dim; ++i)
      {
        B[i][i] -= v.p + out.pp;
        for (unsigned int k = 0; k < dim; ++k)
          {
            B[i][k] -= rho * adv[k] * vp[i];
            if (c.reynolds)
              B[i][k] -= rho * vp[k] * vp[i];
            if (out.tau_bar > 0)
              B[i][k] += rho * out.tau_bar * vp[k] * out.grad_u_vp[i];
          }
      }
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::add_residual(const VmsPointFluxes<dim> &fl,
                               const VmsShapes<dim>      &shapes,
                               double                    *R) const
  {
    // (local copies: the compiler then knows that R does not alias them)
    const dealii::Tensor<1, dim> A     = fl.A;
    const dealii::Tensor<2, dim> B     = fl.B;
    const dealii::Tensor<1, dim> vp    = fl.vp;
    const double                 div_u = fl.div_u;
    const unsigned int           n_s   = shapes.n_s;
    const double                *Nw    = shapes.Nw;
    const auto                   dNw   = shapes.dNw;
    for (unsigned int i = 0; i < dim; ++i)
      {
        double *r = &R[i * n_s];
        for (unsigned int a = 0; a < n_s; ++a)
          {
            double v = Nw[a] * A[i];
            for (unsigned int k = 0; k < dim; ++k)
              v += dNw[k][a] * B[i][k];
            r[a] += v;
          }
      }
    double *r = &R[dim * n_s];
    for (unsigned int a = 0; a < n_s; ++a)
      {
        double v = Nw[a] * div_u;
        for (unsigned int k = 0; k < dim; ++k)
          v -= dNw[k][a] * vp[k];
        r[a] += v;
      }
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::add_tangent(const VmsPointValues<dim> &v,
                              const VmsPointFluxes<dim> &fl,
                              const VmsShapes<dim>      &shapes,
                              double                    *K) const
  {
    TangentFactors tf;
    tf.tm_rho = fl.tau_m / c.rho;
    tf.Ga     = v.G * fl.adv;
    tf.Gvp    = v.G * fl.vp;
    // d tau_M = -tau_M^3 / s^2 (G a) . d a
    tf.dtau_factor = -fl.tau_m * fl.tau_m * fl.tau_m / (v.s * v.s);
    tf.tau_bar3    = fl.tau_bar * fl.tau_bar * fl.tau_bar;

    for (unsigned int b = 0; b < shapes.n_s; ++b)
      {
        for (unsigned int j = 0; j < dim; ++j)
          add_velocity_trial(j, b, v, fl, tf, shapes, K);

        // pressure trial function
        const dealii::Tensor<1, dim> dvp = -tf.tm_rho * shapes.dN[b];
        const dealii::Tensor<1, dim> dg  = v.grad_u * dvp;
        const double                 dtb = -tf.tau_bar3 * (tf.Gvp * dvp);
        dealii::Tensor<2, dim>       dB;
        for (unsigned int i = 0; i < dim; ++i)
          dB[i][i] -= shapes.N[b];
        add_trial(dim,
                  b,
                  fl,
                  shapes,
                  dvp,
                  dg,
                  dtb,
                  dealii::Tensor<1, dim>(),
                  dB,
                  0.0,
                  K);
      }
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::point_tangent(const VmsPointValues<dim> &v,
                                const VmsPointFluxes<dim> &fl,
                                VmsPointTangent<dim>      &out) const
  {
    out.grad_u    = v.grad_u;
    out.adv       = fl.adv;
    out.vp        = fl.vp;
    out.grad_u_vp = fl.grad_u_vp;
    out.dtau_m =
      (-fl.tau_m * fl.tau_m * fl.tau_m / (v.s * v.s)) * (v.G * fl.adv);
    out.vp_over_tau_m = fl.vp / fl.tau_m;
    out.dtau_bar      = (-fl.tau_bar * fl.tau_bar * fl.tau_bar) * (v.G * fl.vp);
    out.tau_m_over_rho = fl.tau_m / c.rho;
    out.dpp_dtau_m     = c.rho * fl.tau_c * fl.div_u / fl.tau_m;
    out.rho_tau_c      = c.rho * fl.tau_c;
    out.tau_bar        = fl.tau_bar;
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::linearized_fluxes(const VmsPointTangent<dim>   &t,
                                    const VmsPointVariation<dim> &d,
                                    VmsFluxVariation<dim>        &out) const
  {
    const double rho = c.rho;
    const double cf  = c.cf;
    const auto  &adv = t.adv;
    const auto  &vp  = t.vp;
    // d a = cf du; d (du/dt + grad u a) = cm du + cf (grad du a + grad u du)
    const dealii::Tensor<1, dim> dadv = cf * d.du;
    const dealii::Tensor<1, dim> dconv =
      c.cm * d.du + cf * (d.grad_du * adv) + t.grad_u * dadv;
    const dealii::Tensor<1, dim> drm =
      rho * dconv + d.grad_dp - (cf * c.mu) * d.visc;
    // d tau_M = -tau_M^3 / s^2 (G a) . d a; d tau_C = -tau_C d tau_M / tau_M
    const double dtau_m = t.dtau_m * dadv;
    out.dvp             = dtau_m * t.vp_over_tau_m - t.tau_m_over_rho * drm;
    const double ddiv   = cf * dealii::trace(d.grad_du);
    const double dpp    = t.dpp_dtau_m * dtau_m - t.rho_tau_c * ddiv;
    const dealii::Tensor<1, dim> dg =
      t.grad_u * out.dvp + cf * (d.grad_du * vp);

    out.dA = rho * dconv;
    if (c.cross)
      out.dA += rho * dg;
    auto &dB = out.dB;
    dB       = (cf * c.mu) * (d.grad_du + dealii::transpose(d.grad_du));
    for (unsigned int i = 0; i < dim; ++i)
      {
        dB[i][i] -= d.dp + dpp;
        for (unsigned int k = 0; k < dim; ++k)
          dB[i][k] -= rho * (dadv[k] * vp[i] + adv[k] * out.dvp[i]);
      }
    if (c.reynolds)
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int k = 0; k < dim; ++k)
          dB[i][k] -= rho * (out.dvp[k] * vp[i] + vp[k] * out.dvp[i]);
    // (taubar vanishes where it was left out, and so does its derivative)
    if (c.tau_bar_on)
      {
        const double dtb = t.dtau_bar * out.dvp;
        for (unsigned int i = 0; i < dim; ++i)
          for (unsigned int k = 0; k < dim; ++k)
            dB[i][k] +=
              rho * (dtb * vp[k] * t.grad_u_vp[i] +
                     t.tau_bar * (out.dvp[k] * t.grad_u_vp[i] + vp[k] * dg[i]));
      }
    out.dC = ddiv;
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::add_velocity_trial(const unsigned int         j,
                                     const unsigned int         b,
                                     const VmsPointValues<dim> &v,
                                     const VmsPointFluxes<dim> &fl,
                                     const TangentFactors      &tf,
                                     const VmsShapes<dim>      &shapes,
                                     double                    *K) const
  {
    const double rho     = c.rho;
    const double mu      = c.mu;
    const double cf      = c.cf;
    const double cm      = c.cm;
    const auto  &grad_u  = v.grad_u;
    const double Nb      = shapes.N[b];
    const auto  &dNb     = shapes.dN[b];
    const auto  &HNb     = shapes.HN[b];
    const double lap_b   = dealii::trace(HNb);
    const double a_dNb   = fl.adv * dNb;
    const double vp_dNb  = fl.vp * dNb;
    const double diag_rm = rho * cm * Nb + rho * cf * a_dNb - cf * mu * lap_b;

    // variation of r_M, then of tau_M, u', tau_C, p', grad u u', taubar
    dealii::Tensor<1, dim> drm;
    for (unsigned int i = 0; i < dim; ++i)
      drm[i] = cf * (rho * Nb * grad_u[i][j] - mu * HNb[i][j]);
    drm[j] += diag_rm;
    const double                 dtau_m = tf.dtau_factor * cf * Nb * tf.Ga[j];
    const dealii::Tensor<1, dim> dvp =
      (dtau_m / fl.tau_m) * fl.vp - tf.tm_rho * drm;
    const double dtau_c = -fl.tau_c * dtau_m / fl.tau_m;
    const double dpp    = -rho * (dtau_c * fl.div_u + fl.tau_c * cf * dNb[j]);
    dealii::Tensor<1, dim> dg = grad_u * dvp;
    dg[j] += cf * vp_dNb;
    const double dtb = -tf.tau_bar3 * (tf.Gvp * dvp);

    dealii::Tensor<1, dim> dA;
    for (unsigned int i = 0; i < dim; ++i)
      dA[i] = rho * cf * Nb * grad_u[i][j];
    dA[j] += rho * cm * Nb + rho * cf * a_dNb;

    dealii::Tensor<2, dim> dB;
    for (unsigned int k = 0; k < dim; ++k)
      {
        dB[j][k] += cf * mu * dNb[k];
        dB[k][j] += cf * mu * dNb[k];
        dB[k][k] -= dpp;
      }
    for (unsigned int i = 0; i < dim; ++i)
      dB[i][j] -= rho * cf * Nb * fl.vp[i]; // d a in SUPG
    add_trial(j, b, fl, shapes, dvp, dg, dtb, dA, dB, cf * dNb[j], K);
  }



  template <int dim>
  DEAL_II_ALWAYS_INLINE inline void
  VmsKernel<dim>::add_trial(const unsigned int            j,
                            const unsigned int            b,
                            const VmsPointFluxes<dim>    &fl,
                            const VmsShapes<dim>         &shapes,
                            const dealii::Tensor<1, dim> &dvp,
                            const dealii::Tensor<1, dim> &dg,
                            const double                  dtb,
                            dealii::Tensor<1, dim>        dA,
                            dealii::Tensor<2, dim>        dB,
                            const double                  dC,
                            double                       *K) const
  {
    const double rho = c.rho;
    const auto  &adv = fl.adv;
    const auto  &vp  = fl.vp;
    if (c.cross)
      dA += rho * dg;
    for (unsigned int i = 0; i < dim; ++i)
      for (unsigned int k = 0; k < dim; ++k)
        {
          dB[i][k] -= rho * adv[k] * dvp[i];
          if (c.reynolds)
            dB[i][k] -= rho * (dvp[k] * vp[i] + vp[k] * dvp[i]);
          if (fl.tau_bar > 0)
            dB[i][k] +=
              rho * (dtb * vp[k] * fl.grad_u_vp[i] +
                     fl.tau_bar * (dvp[k] * fl.grad_u_vp[i] + vp[k] * dg[i]));
        }
    const unsigned int n_s = shapes.n_s;
    const double      *Nw  = shapes.Nw;
    const auto         dNw = shapes.dNw;
    for (unsigned int i = 0; i < dim; ++i)
      {
        double *k_ij = &K[((i * n_c + j) * n_s + b) * n_s];
        for (unsigned int a = 0; a < n_s; ++a)
          {
            double v = Nw[a] * dA[i];
            for (unsigned int k = 0; k < dim; ++k)
              v += dNw[k][a] * dB[i][k];
            k_ij[a] += v;
          }
      }
    double *k_pj = &K[((dim * n_c + j) * n_s + b) * n_s];
    for (unsigned int a = 0; a < n_s; ++a)
      {
        double v = Nw[a] * dC;
        for (unsigned int k = 0; k < dim; ++k)
          v -= dNw[k][a] * dvp[k];
        k_pj[a] += v;
      }
  }
} // namespace valvefsi

#endif
