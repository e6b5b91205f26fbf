#ifndef valvefsi_fluid_stabilization_h
#define valvefsi_fluid_stabilization_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <cmath>
#include <string>

namespace valvefsi
{
  /**
   * Parameters of the residual-based variational multiscale (VMS)
   * stabilization (Bazilevs et al., CMAME 197, 2007; Hsu et al., Comput.
   * Mech. 55, 2015, Eqs. (11)-(18)):
   *
   *   tau_M = s (C_t / dt^2 + (u - uhat) . G (u - uhat) + C_I nu^2 G:G)^{-1/2}
   *   tau_C = (C_c tau_M tr G)^{-1}
   *   taubar = (u' . G u')^{-1/2}
   *
   * with the element metric G = (dxi/dx)^T (dxi/dx) of the map from the
   * parent element [-1,1]^dim, so that G = (2/h)^2 I on a cube of side h.
   * C_I is the constant of the inverse estimate; by default it is
   * C_I = 6 k^4 for polynomial degree k (6 for Q1, 96 for Q2), the value the
   * peer code VarMINT uses for its Taylor-Green studies. s >= 1 scales tau_M
   * locally (the immersed-shell coupling raises it near leaflets).
   */
  struct StabilizationParameters
  {
    double      C_t             = 4.0;
    double      C_I             = 6.0;
    double      C_c             = 1.0;
    bool        cross_terms     = true;
    bool        reynolds_stress = true;
    bool        tau_bar_term    = true;
    std::string scaling         = "1";

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads the subsection; "auto" C_I becomes 6 k^4.
    void
    parse_parameters(dealii::ParameterHandler &prm, const unsigned int degree);
  };

  /**
   * tau_M at one point. @p Ct_over_dt2 is C_t / dt^2 (0 for steady
   * problems).
   */
  template <int dim>
  inline double
  compute_tau_m(const dealii::Tensor<1, dim> &a,
                const dealii::Tensor<2, dim> &G,
                const double                  nu,
                const double                  Ct_over_dt2,
                const double                  C_I,
                const double                  scaling)
  {
    const double denominator =
      Ct_over_dt2 + a * (G * a) + C_I * nu * nu * scalar_product(G, G);
    return scaling / std::sqrt(denominator + 1e-300);
  }
} // namespace valvefsi

#endif
