// Checks the element Jacobian of the total-Lagrangian solid
// (SolidCellAssembler) against central finite differences of its residual,
// for both materials, Q1 and Q2, 2D (plane strain) and 3D, on a randomly
// distorted cell with a random large displacement (|Grad d| ~ 0.3), static
// and with the dynamic chain factors (d, v, a all depending on the
// unknown), with damping and a body force. The material tangents are also
// checked on their own: dS/dE against differences of S(C).
// Reference: the derivative of the residual itself; relative discrepancy
// ||K p - (R(x+e p) - R(x-e p))/(2e)|| / ||K p|| < 1e-6 (about 1e-9 is
// typical for an exact tangent; dropping the geometric stiffness gives
// 1e-1).

#include <deal.II/base/function_parser.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <valvefsi/wall/solid_cell_assembler.h>
#include <valvefsi/wall/solid_material.h>

#include <iostream>
#include <random>

using namespace dealii;
using namespace valvefsi;

template <int dim>
double
material_error(const SolidMaterial<dim> &m, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Tensor<2, dim>                         F;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      F[i][j] = (i == j ? 1.0 : 0.0) + u(rng);
  const SymmetricTensor<2, dim> C = symmetrize(transpose(F) * F);
  SymmetricTensor<2, dim>       S, Sp, Sm;
  SymmetricTensor<4, dim>       T, dummy;
  m.stress(C, S, T);
  double max_err = 0, scale = T.norm();
  for (unsigned int k = 0; k < dim; ++k)
    for (unsigned int l = k; l < dim; ++l)
      {
        // dE_kl = e (symmetric): C changes by 2 e
        SymmetricTensor<2, dim> dE;
        dE[k][l]       = 1;
        const double e = 1e-6;
        m.stress(C + 2 * e * dE, Sp, dummy);
        m.stress(C - 2 * e * dE, Sm, dummy);
        const SymmetricTensor<2, dim> fd = (Sp - Sm) / (2 * e);
        max_err = std::max(max_err, (fd - T * dE).norm() / scale);
      }
  // and S = dW/dE
  double w_err = 0;
  for (unsigned int k = 0; k < dim; ++k)
    for (unsigned int l = k; l < dim; ++l)
      {
        SymmetricTensor<2, dim> dE;
        dE[k][l]       = 1;
        const double e = 1e-6;
        const double fd =
          (m.energy(C + 2 * e * dE) - m.energy(C - 2 * e * dE)) / (2 * e);
        w_err = std::max(w_err, std::abs(fd - S * dE) / S.norm());
      }
  return std::max(max_err, w_err);
}



template <int dim>
double
element_error(const SolidMaterial<dim> &m,
              const unsigned int        degree,
              const bool                dynamic,
              std::mt19937             &rng)
{
  Triangulation<dim> tria;
  GridGenerator::hyper_cube(tria, 0, 1);
  tria.refine_global(1);
  GridTools::distort_random(0.2, tria, true, 7);
  FE_Q<dim>      fe(degree);
  QGauss<dim>    quadrature(degree + 1);
  MappingQ1<dim> mapping;
  FEValues<dim>  fv(mapping,
                   fe,
                   quadrature,
                   update_values | update_gradients | update_JxW_values |
                     update_quadrature_points);
  fv.reinit(tria.begin_active());
  FunctionParser<dim> force(dim);
  force.initialize(dim == 2 ? "x,y" : "x,y,z",
                   dim == 2 ? "1+x*y; -2" : "1+x*y; -2; z",
                   {});
  SolidCellAssembler<dim> assembler(m, 1.7, dynamic ? 3.0 : 0.0, &force);
  typename SolidCellAssembler<dim>::Factors f;
  if (dynamic)
    f = {0.6, 20.0, 300.0};
  const unsigned int                       n_s = fe.n_dofs_per_cell();
  std::uniform_real_distribution<double>   u(-0.15, 0.15);
  std::vector<std::array<double, dim + 1>> x(n_s), p(n_s), d0(n_s), v0(n_s),
    a0(n_s);
  for (unsigned int a = 0; a < n_s; ++a)
    for (unsigned int i = 0; i < dim; ++i)
      {
        x[a][i]  = u(rng);
        p[a][i]  = u(rng);
        d0[a][i] = u(rng);
        v0[a][i] = u(rng);
        a0[a][i] = u(rng);
      }
  const auto residual = [&](const double         e,
                            std::vector<double> &R,
                            std::vector<double> &K,
                            const bool           with_matrix) {
    std::vector<std::array<double, dim + 1>> d(n_s), v(n_s), acc(n_s);
    for (unsigned int a = 0; a < n_s; ++a)
      for (unsigned int i = 0; i < dim; ++i)
        {
          const double xi = x[a][i] + e * p[a][i];
          d[a][i]         = d0[a][i] + f.cd * xi;
          v[a][i]         = v0[a][i] + f.cv * xi;
          acc[a][i]       = a0[a][i] + f.ca * xi;
        }
    typename SolidCellAssembler<dim>::CellFields fields;
    fields.displacement = &d;
    fields.velocity     = &v;
    fields.acceleration = &acc;
    std::fill(R.begin(), R.end(), 0.0);
    std::fill(K.begin(), K.end(), 0.0);
    // component stride dim + 1 as in the fluid's layout
    assembler.add_cell(fv, fields, f, dim + 1, with_matrix, R, K);
  };
  std::vector<double> R(dim * n_s), K((dim + 1) * (dim + 1) * n_s * n_s),
    Rp(dim * n_s), Rm(dim * n_s), dummy(K.size());
  residual(0, R, K, true);
  const double e = 1e-6;
  residual(e, Rp, dummy, false);
  residual(-e, Rm, dummy, false);
  double num = 0, den = 0;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int a = 0; a < n_s; ++a)
      {
        double kp = 0;
        for (unsigned int j = 0; j < dim; ++j)
          for (unsigned int b = 0; b < n_s; ++b)
            kp += K[((i * (dim + 1) + j) * n_s + b) * n_s + a] * p[b][j];
        const double fd = (Rp[i * n_s + a] - Rm[i * n_s + a]) / (2 * e);
        num += (kp - fd) * (kp - fd);
        den += kp * kp;
      }
  return std::sqrt(num / den);
}



template <int dim>
bool
run(std::mt19937 &rng)
{
  bool       ok = true;
  const auto c  = ElasticConstants::from_young_poisson(2.5, 0.35);
  register_solid_materials<dim>();
  for (const std::string name : {"neo-Hookean", "St. Venant-Kirchhoff"})
    {
      const auto   m = SolidMaterialRegistry<dim>::instance().create(name, c);
      const double emat = material_error(*m, rng);
      std::cout << dim << "D " << name << ": material tangent " << emat
                << std::endl;
      ok = ok && emat < 1e-6;
      for (unsigned int degree = 1; degree <= 2; ++degree)
        for (const bool dynamic : {false, true})
          {
            const double err = element_error(*m, degree, dynamic, rng);
            std::cout << dim << "D " << name << " Q" << degree
                      << (dynamic ? " dynamic" : " static")
                      << ": element tangent " << err << std::endl;
            ok = ok && err < 1e-6;
          }
    }
  return ok;
}



int
main()
{
  std::mt19937 rng(3);
  const bool   ok = run<2>(rng) && run<3>(rng);
  std::cout << (ok ? "PASSED" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
