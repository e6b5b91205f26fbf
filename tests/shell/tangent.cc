// Consistency of the shell's tangent matrices with their residuals:
// K du against central finite differences (R(u + e du) - R(u - e du)) / 2e
// at a random large displacement of a doubly curved cubic patch, for the
// St. Venant-Kirchhoff and Lee-Sacks energies, the follower pressure and the
// edge moment. Also: the internal force is the gradient of the strain
// energy (finite differences of the energy), tolerance 1e-6 relative; and
// the hand-coded St. Venant-Kirchhoff gradient and Hessian equal the nested
// automatic differentiation of the energy density to 1e-10 at every Gauss
// point of the deformed patch.

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <valvefsi/shell/patch_generators.h>
#include <valvefsi/shell/shell_ad.h>
#include <valvefsi/shell/shell_assembly.h>
#include <valvefsi/shell/shell_model.h>

#include <iostream>
#include <random>

using namespace valvefsi::shell;

int
main()
{
  bool       ok    = true;
  NurbsPatch patch = generators::hemisphere(1.0, 30, 60);
  patch.refine({{1, 1}}, {{3, 2}});
  ShellModel model;
  model.add_patch(patch);
  model.distribute_dofs(0);
  model.setup_quadrature();
  const unsigned int             n = model.n_dofs();
  dealii::DynamicSparsityPattern dsp(n, n);
  model.add_sparsity(dsp);
  dealii::SparsityPattern sp;
  sp.copy_from(dsp);

  std::mt19937                           gen(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  dealii::Vector<double>                 u(n), du(n);
  for (unsigned int i = 0; i < n; ++i)
    {
      u[i]  = 0.03 * uni(gen);
      du[i] = uni(gen);
    }
  const auto                         edge = model.edge_points(0, Edge::u1);
  std::vector<std::array<double, 3>> t_old;
  std::vector<double>                phi_old(edge.size(), 0.3);
  for (const auto &p : edge)
    t_old.push_back(p.across_vector);

  for (unsigned int kind = 0; kind < 4; ++kind)
    {
      ShellMaterial m;
      m.young     = 1e3;
      m.poisson   = 0.3;
      m.thickness = 0.02;
      if (kind == 1)
        {
          m.model = ShellMaterial::Model::lee_sacks;
          m.c0    = 10;
          m.c1    = 2;
          m.c2    = 2;
        }
      const std::vector<bool> mask(1, true);
      // R(u) for this kind
      auto residual = [&](const dealii::Vector<double> &x,
                          dealii::Vector<double>       &r,
                          dealii::SparseMatrix<double> *K) {
        r = 0;
        if (K)
          *K = 0;
        if (kind <= 1)
          assemble_internal(model, m, x, r, K, 1.0);
        else if (kind == 2)
          {
            dealii::Vector<double> f(n);
            add_pressure(model, 2.5, true, mask, x, f, K, 1.0);
            r -= f;
          }
        else
          {
            dealii::Vector<double> f(n);
            add_edge_moment(edge, t_old, phi_old, 1.7, x, f, K, 1.0);
            r -= f;
          }
      };
      dealii::SparseMatrix<double> K(sp);
      dealii::Vector<double>       r(n), rp(n), rm(n), Kdu(n);
      residual(u, r, &K);
      K.vmult(Kdu, du);
      const double           eps = 1e-6;
      dealii::Vector<double> up(u), um(u);
      up.add(eps, du);
      um.add(-eps, du);
      residual(up, rp, nullptr);
      residual(um, rm, nullptr);
      dealii::Vector<double> fd(rp);
      fd -= rm;
      fd /= 2 * eps;
      fd -= Kdu;
      const double err     = fd.l2_norm() / Kdu.l2_norm();
      const char  *names[] = {"St. Venant-Kirchhoff",
                              "Lee-Sacks",
                              "follower pressure",
                              "edge moment"};
      std::cout << names[kind] << ": |K du - FD| / |K du| = " << err
                << std::endl;
      if (!(err <= 1e-6))
        {
          std::cout << "FAIL tangent of " << names[kind] << std::endl;
          ok = false;
        }
      if (kind <= 1)
        {
          // the internal force is the gradient of the energy
          const double dE =
            (strain_energy(model, m, up) - strain_energy(model, m, um)) /
            (2 * eps);
          const double rd = r * du;
          std::cout << "  dE/du . du " << dE << ", f_int . du " << rd
                    << std::endl;
          if (!(std::abs(dE - rd) <= 1e-6 * std::abs(rd)))
            {
              std::cout << "FAIL energy gradient of " << names[kind]
                        << std::endl;
              ok = false;
            }
        }
    }
  {
    ShellMaterial m;
    m.young      = 1e3;
    m.poisson    = 0.3;
    m.thickness  = 0.02;
    double max_g = 0, max_h = 0;
    for (const auto &e : model.elements())
      for (const auto &p : e.points)
        {
          const auto               q = model.current_q(e, p, u);
          std::array<ADSecond, 15> qs;
          for (unsigned int i = 0; i < 15; ++i)
            qs[i] = ADSecond(15, i, ADFirst(15, i, q[i]));
          const ADSecond psi = strain_energy_density(m, p.reference, qs);
          double         val, g[15], H[15][15];
          st_venant_kirchhoff_derivatives(m, p.reference, q, val, g, H, true);
          double gs = 0, hs = 0;
          for (unsigned int i = 0; i < 15; ++i)
            {
              gs = std::max(gs, std::abs(psi.dx(i).val()));
              for (unsigned int j = 0; j < 15; ++j)
                hs = std::max(hs, std::abs(psi.dx(i).dx(j)));
            }
          for (unsigned int i = 0; i < 15; ++i)
            {
              max_g = std::max(max_g, std::abs(g[i] - psi.dx(i).val()) / gs);
              for (unsigned int j = 0; j < 15; ++j)
                max_h =
                  std::max(max_h, std::abs(H[i][j] - psi.dx(i).dx(j)) / hs);
            }
          max_g = std::max(max_g,
                           std::abs(val - psi.val().val()) /
                             std::abs(psi.val().val()));
        }
    std::cout << "hand-coded St. Venant-Kirchhoff against AD: gradient "
              << max_g << ", Hessian " << max_h << std::endl;
    if (!(max_g <= 1e-10 && max_h <= 1e-10))
      {
        std::cout << "FAIL hand-coded St. Venant-Kirchhoff derivatives"
                  << std::endl;
        ok = false;
      }
  }
  std::cout << (ok ? "PASSED" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
