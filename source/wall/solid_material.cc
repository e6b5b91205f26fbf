#include <valvefsi/wall/solid_material.h>

#include <cmath>

namespace valvefsi
{
  using dealii::SymmetricTensor;

  ElasticConstants
  ElasticConstants::from_young_poisson(const double E, const double nu)
  {
    ElasticConstants c;
    c.mu     = E / (2.0 * (1.0 + nu));
    c.kappa  = E / (3.0 * (1.0 - 2.0 * nu));
    c.lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    return c;
  }



  ElasticConstants
  ElasticConstants::from_shear_bulk(const double mu, const double kappa)
  {
    ElasticConstants c;
    c.mu     = mu;
    c.kappa  = kappa;
    c.lambda = kappa - 2.0 * mu / 3.0;
    return c;
  }



  namespace
  {
    /// (A (.) A)_{IJKL} = (A_IK A_JL + A_IL A_JK) / 2
    template <int dim>
    SymmetricTensor<4, dim>
    symmetric_product(const SymmetricTensor<2, dim> &A)
    {
      SymmetricTensor<4, dim> r;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = i; j < dim; ++j)
          for (unsigned int k = 0; k < dim; ++k)
            for (unsigned int l = k; l < dim; ++l)
              r[i][j][k][l] = 0.5 * (A[i][k] * A[j][l] + A[i][l] * A[j][k]);
      return r;
    }
  } // namespace



  template <int dim>
  NeoHookeanPenalty<dim>::NeoHookeanPenalty(const ElasticConstants &c)
    : constants(c)
  {}



  template <int dim>
  void
  NeoHookeanPenalty<dim>::stress(const SymmetricTensor<2, dim> &C,
                                 SymmetricTensor<2, dim>       &S,
                                 SymmetricTensor<4, dim>       &tangent) const
  {
    const double mu = constants.mu, kappa = constants.kappa;
    const double J2 = dealii::determinant(C);   // plane strain: C_33 = 1
    const double a  = std::pow(J2, -1.0 / 3.0); // J^{-2/3}
    const double I1 = dealii::trace(C) + (3 - dim);
    const SymmetricTensor<2, dim> Ci  = dealii::invert(C);
    const SymmetricTensor<2, dim> I   = dealii::unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> dev = I - (I1 / 3.0) * Ci;
    S = mu * a * dev + 0.5 * kappa * (J2 - 1.0) * Ci;
    const SymmetricTensor<4, dim> CiCi = symmetric_product(Ci);
    tangent =
      mu * a *
        (-2.0 / 3.0 *
           (dealii::outer_product(dev, Ci) + dealii::outer_product(Ci, I)) +
         2.0 / 3.0 * I1 * CiCi) +
      kappa * J2 * dealii::outer_product(Ci, Ci) - kappa * (J2 - 1.0) * CiCi;
  }



  template <int dim>
  double
  NeoHookeanPenalty<dim>::energy(const SymmetricTensor<2, dim> &C) const
  {
    const double J2 = dealii::determinant(C);
    const double I1 = dealii::trace(C) + (3 - dim);
    return 0.5 * constants.mu * (std::pow(J2, -1.0 / 3.0) * I1 - 3.0) +
           0.25 * constants.kappa * (J2 - 1.0 - std::log(J2));
  }



  template <int dim>
  StVenantKirchhoff<dim>::StVenantKirchhoff(const ElasticConstants &c)
    : constants(c)
  {}



  template <int dim>
  void
  StVenantKirchhoff<dim>::stress(const SymmetricTensor<2, dim> &C,
                                 SymmetricTensor<2, dim>       &S,
                                 SymmetricTensor<4, dim>       &tangent) const
  {
    const SymmetricTensor<2, dim> I = dealii::unit_symmetric_tensor<dim>();
    const SymmetricTensor<2, dim> E = 0.5 * (C - I);
    S       = constants.lambda * dealii::trace(E) * I + 2.0 * constants.mu * E;
    tangent = constants.lambda * dealii::outer_product(I, I) +
              2.0 * constants.mu * dealii::identity_tensor<dim>();
  }



  template <int dim>
  double
  StVenantKirchhoff<dim>::energy(const SymmetricTensor<2, dim> &C) const
  {
    const SymmetricTensor<2, dim> E =
      0.5 * (C - dealii::unit_symmetric_tensor<dim>());
    const double trE = dealii::trace(E);
    return 0.5 * constants.lambda * trE * trE + constants.mu * (E * E);
  }



  template <int dim>
  void
  register_solid_materials()
  {
    auto &r = SolidMaterialRegistry<dim>::instance();
    if (!r.has("neo-Hookean"))
      r.add("neo-Hookean",
            "neo-Hookean with dilatational penalty (Hsu et al. 2015, Eq. "
            "(24)): S = mu J^(-2/3) (I - tr(C)/3 C^-1) + kappa/2 (J^2 - 1) "
            "C^-1.",
            [](const ElasticConstants &c) {
              return std::unique_ptr<SolidMaterial<dim>>(
                new NeoHookeanPenalty<dim>(c));
            });
    if (!r.has("St. Venant-Kirchhoff"))
      r.add("St. Venant-Kirchhoff",
            "S = lambda tr(E) I + 2 mu E with the Green-Lagrange strain E "
            "(Turek & Hron 2006).",
            [](const ElasticConstants &c) {
              return std::unique_ptr<SolidMaterial<dim>>(
                new StVenantKirchhoff<dim>(c));
            });
  }



  template class NeoHookeanPenalty<2>;
  template class NeoHookeanPenalty<3>;
  template class StVenantKirchhoff<2>;
  template class StVenantKirchhoff<3>;
  template void
  register_solid_materials<2>();
  template void
  register_solid_materials<3>();
} // namespace valvefsi
