#ifndef valvefsi_shell_kirchhoff_love_h
#define valvefsi_shell_kirchhoff_love_h

#include <array>
#include <string>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Material of a Kirchhoff-Love shell (subsection Shell/Material).
     *  - St. Venant-Kirchhoff with analytic thickness integration:
     *    psi = h/2 eps:C:eps + h^3/24 kappa:C:kappa, C the plane-stress
     *    isotropic tensor in the reference metric (Kiendl et al., CMAME
     *    198, 2009, Eqs. 9-13; Hsu et al. 2015, Eqs. 29-35).
     *  - Lee-Sacks (incompressible, isotropic Fung-type; Lee et al. 2014,
     *    Kamensky's ShNAPr): psi = c0/2 (I1 - 3) + c1/2 (exp(c2 (I1-3)^2)
     *    - 1) with C33 = det G / det g (plane stress and incompressibility)
     *    integrated through the thickness by Gauss points.
     */
    struct ShellMaterial
    {
      enum class Model
      {
        st_venant_kirchhoff,
        lee_sacks
      };
      Model        model            = Model::st_venant_kirchhoff;
      double       young            = 1.0;
      double       poisson          = 0.0;
      double       thickness        = 0.01;
      double       density          = 1.0;
      double       c0               = 0.0;
      double       c1               = 0.0;
      double       c2               = 0.0;
      unsigned int thickness_points = 4;
    };

    /**
     * The local geometry of the midsurface at one point: the derivative
     * vectors q = {x_u, x_v, x_uu, x_vv, x_uv} (15 numbers) and, for the
     * reference configuration, the quantities every strain measure needs.
     */
    struct ReferencePoint
    {
      std::array<double, 15> q;
      std::array<double, 3>  normal;
      double                 area;  ///< |X_u x X_v|
      double                 A[3];  ///< metric A_11, A_22, A_12
      double                 Ai[3]; ///< inverse metric A^11, A^22, A^12
      double                 B[3];  ///< curvature B_11, B_22, B_12

      void
      reinit(const std::array<double, 15> &q_reference);
    };

    /**
     * Strain energy per unit reference area at a point whose current
     * derivative vectors are @p q (Number: double or an automatic
     * differentiation type; explicit instantiations in the .cc file).
     */
    template <typename Number>
    Number
    strain_energy_density(const ShellMaterial          &material,
                          const ReferencePoint         &reference,
                          const std::array<Number, 15> &q);

    /**
     * The St. Venant-Kirchhoff density with its gradient and (optionally)
     * Hessian with respect to q, by the chain rule through the six strains
     * (the same values as strain_energy_density differentiated by AD, about
     * ten times cheaper).
     */
    void
    st_venant_kirchhoff_derivatives(const ShellMaterial          &material,
                                    const ReferencePoint         &reference,
                                    const std::array<double, 15> &q,
                                    double                       &psi,
                                    double                        g[15],
                                    double                        H[15][15],
                                    const bool                    with_hessian);

    /**
     * Membrane strain eps_ab and curvature change kappa_ab (covariant,
     * components 11, 22, 12) of the current state @p q; the Green-Lagrange
     * strain at xi3 through the thickness is eps + xi3 kappa.
     */
    void
    strains(const ReferencePoint         &reference,
            const std::array<double, 15> &q,
            double                        eps[3],
            double                        kappa[3]);

    /**
     * The maximum in-plane principal Green-Lagrange strain at xi3 (the
     * larger eigenvalue of E v = lambda G v with E = eps + xi3 kappa and
     * G = A - 2 xi3 B).
     */
    double
    max_principal_strain(const ReferencePoint         &reference,
                         const std::array<double, 15> &q,
                         const double                  xi3);

    /// "St. Venant-Kirchhoff" or "Lee-Sacks"; throws std::invalid_argument.
    ShellMaterial::Model
    material_model_from_string(const std::string &name);
  } // namespace shell
} // namespace valvefsi

#endif
