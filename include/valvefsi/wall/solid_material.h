#ifndef valvefsi_wall_solid_material_h
#define valvefsi_wall_solid_material_h

#include <deal.II/base/symmetric_tensor.h>

#include <valvefsi/core/registry.h>

#include <memory>
#include <string>

namespace valvefsi
{
  /**
   * Elastic constants of an isotropic material, converted once from what
   * the .prm gives (E and nu, or mu and kappa).
   */
  struct ElasticConstants
  {
    double mu     = 1; ///< shear modulus
    double kappa  = 1; ///< bulk modulus
    double lambda = 1; ///< first Lame parameter, kappa - 2 mu / 3

    static ElasticConstants
    from_young_poisson(const double E, const double nu);

    static ElasticConstants
    from_shear_bulk(const double mu, const double kappa);
  };

  /**
   * A hyperelastic material law in the reference configuration: the second
   * Piola-Kirchhoff stress S(C) = 2 dW/dC, its tangent dS/dE = 2 dS/dC and
   * the stored energy W(C) per unit reference volume, for the right
   * Cauchy-Green tensor C = F^T F.
   *
   * In 2D the state is plane strain: C is the in-plane block of the 3x3
   * tensor diag(C, 1) (the out-of-plane stretch is 1), and S and the
   * tangent are the in-plane blocks of the 3D law.
   */
  template <int dim>
  class SolidMaterial
  {
  public:
    virtual ~SolidMaterial() = default;

    virtual void
    stress(const dealii::SymmetricTensor<2, dim> &C,
           dealii::SymmetricTensor<2, dim>       &S,
           dealii::SymmetricTensor<4, dim>       &tangent) const = 0;

    virtual double
    energy(const dealii::SymmetricTensor<2, dim> &C) const = 0;
  };

  /// The material laws, selected by name (Wall/Material).
  template <int dim>
  using SolidMaterialRegistry =
    Registry<SolidMaterial<dim>, const ElasticConstants &>;

  /// Fill the registry (idempotent; called before any lookup).
  template <int dim>
  void
  register_solid_materials();

  /**
   * Neo-Hookean with dilatational penalty (Simo & Hughes; Hsu et al. 2015,
   * Eq. (24)):
   *   W = mu/2 (J^{-2/3} I_1 - 3) + kappa/4 (J^2 - 1 - 2 ln J),
   *   S = mu J^{-2/3} (I - 1/3 I_1 C^{-1}) + kappa/2 (J^2 - 1) C^{-1}.
   */
  template <int dim>
  class NeoHookeanPenalty : public SolidMaterial<dim>
  {
  public:
    explicit NeoHookeanPenalty(const ElasticConstants &c);

    void
    stress(const dealii::SymmetricTensor<2, dim> &C,
           dealii::SymmetricTensor<2, dim>       &S,
           dealii::SymmetricTensor<4, dim>       &tangent) const override;

    double
    energy(const dealii::SymmetricTensor<2, dim> &C) const override;

  private:
    const ElasticConstants constants;
  };

  /**
   * St. Venant-Kirchhoff: S = lambda tr(E) I + 2 mu E, E = (C - I)/2,
   * W = lambda/2 tr(E)^2 + mu E:E.
   */
  template <int dim>
  class StVenantKirchhoff : public SolidMaterial<dim>
  {
  public:
    explicit StVenantKirchhoff(const ElasticConstants &c);

    void
    stress(const dealii::SymmetricTensor<2, dim> &C,
           dealii::SymmetricTensor<2, dim>       &S,
           dealii::SymmetricTensor<4, dim>       &tangent) const override;

    double
    energy(const dealii::SymmetricTensor<2, dim> &C) const override;

  private:
    const ElasticConstants constants;
  };
} // namespace valvefsi

#endif
