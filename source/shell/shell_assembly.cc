#include <valvefsi/shell/shell_ad.h>
#include <valvefsi/shell/shell_assembly.h>

#include <cmath>

namespace valvefsi
{
  namespace shell
  {
    namespace
    {
      void
      add_local(dealii::SparseMatrix<double>                       &K,
                const std::vector<dealii::types::global_dof_index> &dofs,
                const std::vector<double>                          &local)
      {
        const unsigned int n = dofs.size();
        for (unsigned int i = 0; i < n; ++i)
          K.add(dofs[i], n, dofs.data(), &local[i * n], false, false);
      }
      // the 3 DoFs of every node of an element, node by node
      void
      element_dofs(const std::vector<unsigned int>              &nodes,
                   std::vector<dealii::types::global_dof_index> &dofs)
      {
        dofs.resize(3 * nodes.size());
        for (unsigned int a = 0; a < nodes.size(); ++a)
          for (unsigned int c = 0; c < 3; ++c)
            dofs[3 * a + c] = 3 * nodes[a] + c;
      }
    } // namespace



    double
    assemble_internal(const ShellModel             &model,
                      const ShellMaterial          &material,
                      const dealii::Vector<double> &u,
                      dealii::Vector<double>       &f_int,
                      dealii::SparseMatrix<double> *K,
                      const double                  factor)
    {
      double                                       energy = 0;
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double>                          r, k;
      std::array<ADSecond, 15>                     qs;
      std::array<ADFirst, 15>                      qf;
      double                                       g[15], H[15][15];
      for (const auto &e : model.elements())
        {
          const unsigned int n = e.nodes.size();
          element_dofs(e.nodes, dofs);
          r.assign(3 * n, 0.0);
          if (K)
            k.assign(9 * n * n, 0.0);
          for (const auto &p : e.points)
            {
              const auto   q = model.current_q(e, p, u);
              const double w = p.weight * p.reference.area;
              if (material.model == ShellMaterial::Model::st_venant_kirchhoff)
                {
                  double psi;
                  st_venant_kirchhoff_derivatives(
                    material, p.reference, q, psi, g, H, K != nullptr);
                  energy += w * psi;
                }
              else if (K)
                {
                  for (unsigned int i = 0; i < 15; ++i)
                    qs[i] = ADSecond(15, i, ADFirst(15, i, q[i]));
                  const ADSecond psi =
                    strain_energy_density(material, p.reference, qs);
                  energy += w * psi.val().val();
                  for (unsigned int i = 0; i < 15; ++i)
                    {
                      g[i] = psi.dx(i).val();
                      for (unsigned int j = 0; j < 15; ++j)
                        H[i][j] = psi.dx(i).dx(j);
                    }
                }
              else
                {
                  for (unsigned int i = 0; i < 15; ++i)
                    qf[i] = ADFirst(15, i, q[i]);
                  const ADFirst psi =
                    strain_energy_density(material, p.reference, qf);
                  energy += w * psi.val();
                  for (unsigned int i = 0; i < 15; ++i)
                    g[i] = psi.dx(i);
                }
              for (unsigned int a = 0; a < n; ++a)
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    double s = 0;
                    for (unsigned int b = 0; b < 5; ++b)
                      s += g[3 * b + c] * p.d[a][b + 1];
                    r[3 * a + c] += w * s;
                  }
              if (K)
                {
                  double T[3][15];
                  for (unsigned int a = 0; a < n; ++a)
                    {
                      for (unsigned int c = 0; c < 3; ++c)
                        for (unsigned int j = 0; j < 15; ++j)
                          {
                            double s = 0;
                            for (unsigned int b = 0; b < 5; ++b)
                              s += p.d[a][b + 1] * H[3 * b + c][j];
                            T[c][j] = w * factor * s;
                          }
                      for (unsigned int bb = 0; bb < n; ++bb)
                        for (unsigned int c = 0; c < 3; ++c)
                          for (unsigned int c2 = 0; c2 < 3; ++c2)
                            {
                              double s = 0;
                              for (unsigned int l = 0; l < 5; ++l)
                                s += T[c][3 * l + c2] * p.d[bb][l + 1];
                              k[(3 * a + c) * 3 * n + 3 * bb + c2] += s;
                            }
                    }
                }
            }
          for (unsigned int i = 0; i < 3 * n; ++i)
            f_int[dofs[i]] += r[i];
          if (K)
            add_local(*K, dofs, k);
        }
      return energy;
    }



    double
    strain_energy(const ShellModel             &model,
                  const ShellMaterial          &material,
                  const dealii::Vector<double> &u)
    {
      double energy = 0;
      for (const auto &e : model.elements())
        for (const auto &p : e.points)
          energy += p.weight * p.reference.area *
                    strain_energy_density(material,
                                          p.reference,
                                          model.current_q(e, p, u));
      return energy;
    }



    void
    assemble_mass(const ShellModel             &model,
                  const double                  rho_h,
                  dealii::SparseMatrix<double> &M)
    {
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double>                          m;
      for (const auto &e : model.elements())
        {
          const unsigned int n = e.nodes.size();
          element_dofs(e.nodes, dofs);
          m.assign(9 * n * n, 0.0);
          for (const auto &p : e.points)
            {
              const double w = rho_h * p.weight * p.reference.area;
              for (unsigned int a = 0; a < n; ++a)
                for (unsigned int b = 0; b < n; ++b)
                  {
                    const double v = w * p.d[a][0] * p.d[b][0];
                    for (unsigned int c = 0; c < 3; ++c)
                      m[(3 * a + c) * 3 * n + 3 * b + c] += v;
                  }
            }
          add_local(M, dofs, m);
        }
    }



    void
    add_surface_load(
      const ShellModel &model,
      const std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)> &f,
      const std::vector<bool>                                             &mask,
      dealii::Vector<double> &f_ext)
    {
      const dealii::Vector<double> zero(model.n_dofs());
      for (const auto &e : model.elements())
        {
          if (!mask[e.patch])
            continue;
          for (const auto &p : e.points)
            {
              const auto   x = model.current_point(e, p, zero);
              const auto   t = f(x);
              const double w = p.weight * p.reference.area;
              for (unsigned int a = 0; a < e.nodes.size(); ++a)
                for (unsigned int c = 0; c < 3; ++c)
                  f_ext[3 * e.nodes[a] + c] += w * p.d[a][0] * t[c];
            }
        }
    }



    void
    add_pressure(const ShellModel             &model,
                 const double                  pressure,
                 const bool                    follower,
                 const std::vector<bool>      &mask,
                 const dealii::Vector<double> &u,
                 dealii::Vector<double>       &f_ext,
                 dealii::SparseMatrix<double> *K,
                 const double                  factor)
    {
      if (pressure == 0)
        return;
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double>                          k;
      for (const auto &e : model.elements())
        {
          if (!mask[e.patch])
            continue;
          const unsigned int n = e.nodes.size();
          element_dofs(e.nodes, dofs);
          const bool tangent = follower && K;
          if (tangent)
            k.assign(9 * n * n, 0.0);
          for (const auto &p : e.points)
            {
              if (!follower)
                {
                  const double w = pressure * p.weight * p.reference.area;
                  for (unsigned int a = 0; a < n; ++a)
                    for (unsigned int c = 0; c < 3; ++c)
                      f_ext[dofs[3 * a + c]] +=
                        w * p.d[a][0] * p.reference.normal[c];
                  continue;
                }
              const auto    q  = model.current_q(e, p, u);
              const double *a1 = &q[0], *a2 = &q[3];
              const double  nn[3] = {a1[1] * a2[2] - a1[2] * a2[1],
                                     a1[2] * a2[0] - a1[0] * a2[2],
                                     a1[0] * a2[1] - a1[1] * a2[0]};
              const double  w     = pressure * p.weight;
              for (unsigned int a = 0; a < n; ++a)
                for (unsigned int c = 0; c < 3; ++c)
                  f_ext[dofs[3 * a + c]] += w * p.d[a][0] * nn[c];
              if (!tangent)
                continue;
              // d(a1 x a2)/d x_{b,j} = R_u(b) e_j x a2 + R_v(b) a1 x e_j
              for (unsigned int b = 0; b < n; ++b)
                for (unsigned int j = 0; j < 3; ++j)
                  {
                    double ej[3]    = {0, 0, 0};
                    ej[j]           = 1;
                    const double Ru = p.d[b][1], Rv = p.d[b][2];
                    double       dn[3];
                    for (unsigned int c = 0; c < 3; ++c)
                      {
                        const unsigned int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
                        dn[c] = Ru * (ej[c1] * a2[c2] - ej[c2] * a2[c1]) +
                                Rv * (a1[c1] * ej[c2] - a1[c2] * ej[c1]);
                      }
                    for (unsigned int a = 0; a < n; ++a)
                      for (unsigned int c = 0; c < 3; ++c)
                        k[(3 * a + c) * 3 * n + 3 * b + j] -=
                          factor * w * p.d[a][0] * dn[c];
                  }
            }
          if (tangent)
            add_local(*K, dofs, k);
        }
    }



    void
    add_edge_load(
      const std::vector<ShellModel::EdgePoint> &points,
      const std::function<dealii::Tensor<1, 3>(const dealii::Point<3> &)> &f,
      dealii::Vector<double> &f_ext)
    {
      for (const auto &p : points)
        {
          const auto t =
            f(dealii::Point<3>(p.position[0], p.position[1], p.position[2]));
          for (unsigned int a = 0; a < p.nodes.size(); ++a)
            for (unsigned int c = 0; c < 3; ++c)
              f_ext[3 * p.nodes[a] + c] += p.weight * p.d[a][0] * t[c];
        }
    }



    namespace
    {
      // signed angle from t_old to t about the axis, added to phi_old:
      // both vectors projected onto the plane normal to the axis, so that
      // an axial component (a skewed net, shear, twist) does not enter
      template <typename Number>
      Number
      accumulated_angle(const std::array<double, 3> &axis,
                        const std::array<double, 3> &t_old_in,
                        const double                 phi_old,
                        const Number                 t_in[3])
      {
        const double a_old =
          axis[0] * t_old_in[0] + axis[1] * t_old_in[1] + axis[2] * t_old_in[2];
        const Number a_new =
          axis[0] * t_in[0] + axis[1] * t_in[1] + axis[2] * t_in[2];
        double t_old[3];
        Number t[3];
        for (unsigned int c = 0; c < 3; ++c)
          {
            t_old[c] = t_old_in[c] - a_old * axis[c];
            t[c]     = t_in[c] - a_new * axis[c];
          }
        Number cr[3];
        cr[0]          = t_old[1] * t[2] - t_old[2] * t[1];
        cr[1]          = t_old[2] * t[0] - t_old[0] * t[2];
        cr[2]          = t_old[0] * t[1] - t_old[1] * t[0];
        const Number s = axis[0] * cr[0] + axis[1] * cr[1] + axis[2] * cr[2];
        const Number c = t_old[0] * t[0] + t_old[1] * t[1] + t_old[2] * t[2];
        using std::atan2;
        return phi_old + atan2(s, c);
      }

      // the current vector x_n across the edge at an edge point
      void
      across_vector(const ShellModel::EdgePoint  &p,
                    const dealii::Vector<double> &u,
                    double                        t[3])
      {
        for (unsigned int c = 0; c < 3; ++c)
          t[c] = p.across_vector[c];
        for (unsigned int a = 0; a < p.nodes.size(); ++a)
          for (unsigned int c = 0; c < 3; ++c)
            t[c] += p.d[a][1 + p.across] * u[3 * p.nodes[a] + c];
      }
    } // namespace



    void
    edge_rotation(const std::vector<ShellModel::EdgePoint> &points,
                  const std::vector<std::array<double, 3>> &t_old,
                  const std::vector<double>                &phi_old,
                  const dealii::Vector<double>             &u,
                  std::vector<std::array<double, 3>>       &t_new,
                  std::vector<double>                      &phi_new)
    {
      t_new.resize(points.size());
      phi_new.resize(points.size());
      for (unsigned int k = 0; k < points.size(); ++k)
        {
          double t[3];
          across_vector(points[k], u, t);
          phi_new[k] =
            accumulated_angle(points[k].tangent, t_old[k], phi_old[k], t);
          for (unsigned int c = 0; c < 3; ++c)
            t_new[k][c] = t[c];
        }
    }



    void
    add_edge_moment(const std::vector<ShellModel::EdgePoint> &points,
                    const std::vector<std::array<double, 3>> &t_old,
                    const std::vector<double>                &phi_old,
                    const double                              m,
                    const dealii::Vector<double>             &u,
                    dealii::Vector<double>                   &f_ext,
                    dealii::SparseMatrix<double>             *K,
                    const double                              factor)
    {
      if (m == 0)
        return;
      using AD1 = Sacado::Fad::SFad<double, 3>;
      using AD2 = Sacado::Fad::SFad<AD1, 3>;
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double>                          k;
      for (unsigned int e = 0; e < points.size(); ++e)
        {
          const auto &p = points[e];
          double      t[3];
          across_vector(p, u, t);
          AD2 ta[3];
          for (unsigned int c = 0; c < 3; ++c)
            ta[c] = AD2(3, c, AD1(3, c, t[c]));
          const AD2 phi =
            accumulated_angle(p.tangent, t_old[e], phi_old[e], ta);
          // f_ext = m dphi/du (work m phi), tangent -= m d2phi/du2
          const unsigned int n = p.nodes.size();
          element_dofs(p.nodes, dofs);
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int c = 0; c < 3; ++c)
              f_ext[dofs[3 * a + c]] +=
                p.weight * m * phi.dx(c).val() * p.d[a][1 + p.across];
          if (!K)
            continue;
          k.assign(9 * n * n, 0.0);
          for (unsigned int a = 0; a < n; ++a)
            for (unsigned int b = 0; b < n; ++b)
              for (unsigned int c = 0; c < 3; ++c)
                for (unsigned int c2 = 0; c2 < 3; ++c2)
                  k[(3 * a + c) * 3 * n + 3 * b + c2] =
                    -factor * p.weight * m * phi.dx(c).dx(c2) *
                    p.d[a][1 + p.across] * p.d[b][1 + p.across];
          add_local(*K, dofs, k);
        }
    }
  } // namespace shell
} // namespace valvefsi
