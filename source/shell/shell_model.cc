#include <deal.II/base/quadrature_lib.h>

#include <valvefsi/shell/shell_model.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace valvefsi
{
  namespace shell
  {
    void
    ShellModel::add_patch(const NurbsPatch &patch)
    {
      patches.push_back(patch);
    }



    void
    ShellModel::distribute_dofs(const double tol)
    {
      node_of.assign(patches.size(), {});
      reference_positions.clear();
      // a coarse hash grid of the nodes made so far, for merging
      std::map<std::array<long, 3>, std::vector<unsigned int>> grid;
      auto key = [&](const dealii::Point<3> &x) {
        std::array<long, 3> k;
        for (unsigned int c = 0; c < 3; ++c)
          k[c] = static_cast<long>(std::floor(x[c] / (4 * tol)));
        return k;
      };
      for (unsigned int k = 0; k < patches.size(); ++k)
        {
          const auto &P = patches[k].control_points();
          node_of[k].resize(P.size());
          std::vector<unsigned int> own_begin_end;
          const unsigned int        first_own = reference_positions.size();
          for (unsigned int i = 0; i < P.size(); ++i)
            {
              int found = -1;
              if (tol > 0)
                {
                  const auto kk = key(P[i]);
                  for (long dx = -1; dx <= 1 && found < 0; ++dx)
                    for (long dy = -1; dy <= 1 && found < 0; ++dy)
                      for (long dz = -1; dz <= 1 && found < 0; ++dz)
                        {
                          const auto it =
                            grid.find({{kk[0] + dx, kk[1] + dy, kk[2] + dz}});
                          if (it != grid.end())
                            for (const unsigned int n : it->second)
                              if (n < first_own &&
                                  reference_positions[n].distance(P[i]) < tol)
                                {
                                  found = n;
                                  break;
                                }
                        }
                }
              if (found >= 0)
                node_of[k][i] = found;
              else
                {
                  node_of[k][i] = reference_positions.size();
                  reference_positions.push_back(P[i]);
                  if (tol > 0)
                    grid[key(P[i])].push_back(node_of[k][i]);
                }
            }
        }
    }



    void
    ShellModel::setup_quadrature(const unsigned int extra)
    {
      element_data.clear();
      for (unsigned int k = 0; k < patches.size(); ++k)
        {
          const auto             &patch = patches[k];
          const dealii::QGauss<1> qu(patch.knots(0).degree() + 1 + extra);
          const dealii::QGauss<1> qv(patch.knots(1).degree() + 1 + extra);
          ShapeValues             sv;
          for (const auto &e : patch.elements())
            {
              ElementData data;
              data.patch   = k;
              data.element = e;
              patch.shape_values(e.span, e.lower[0], e.lower[1], sv);
              for (const unsigned int i : sv.indices)
                data.nodes.push_back(node_of[k][i]);
              const double du = e.upper[0] - e.lower[0],
                           dv = e.upper[1] - e.lower[1];
              for (unsigned int j = 0; j < qv.size(); ++j)
                for (unsigned int i = 0; i < qu.size(); ++i)
                  {
                    QuadraturePoint p;
                    p.uv     = {{e.lower[0] + du * qu.point(i)[0],
                                 e.lower[1] + dv * qv.point(j)[0]}};
                    p.weight = qu.weight(i) * qv.weight(j) * du * dv;
                    patch.shape_values(e.span, p.uv[0], p.uv[1], sv);
                    p.d = sv.d;
                    std::array<double, 15> q;
                    q.fill(0);
                    for (unsigned int a = 0; a < sv.indices.size(); ++a)
                      {
                        const auto &X = patch.control_points()[sv.indices[a]];
                        for (unsigned int b = 0; b < 5; ++b)
                          for (unsigned int c = 0; c < 3; ++c)
                            q[3 * b + c] += sv.d[a][b + 1] * X[c];
                      }
                    p.reference.reinit(q);
                    data.points.push_back(p);
                  }
              element_data.push_back(std::move(data));
            }
        }
    }



    unsigned int
    ShellModel::n_quadrature_points() const
    {
      unsigned int n = 0;
      for (const auto &e : element_data)
        n += e.points.size();
      return n;
    }



    std::vector<ShellModel::EdgePoint>
    ShellModel::edge_points(const unsigned int k, const Edge edge) const
    {
      const auto  &patch = patches[k];
      unsigned int along, across;
      double       value;
      patch.edge_parametrization(edge, along, across, value);
      const dealii::QGauss<1> q(patch.knots(along).degree() + 1);
      std::vector<EdgePoint>  points;
      ShapeValues             sv;
      const auto             &kv = patch.knots(along);
      for (const unsigned int s : kv.element_spans())
        {
          const double a = kv.knots()[s], b = kv.knots()[s + 1];
          for (unsigned int i = 0; i < q.size(); ++i)
            {
              const double t = a + (b - a) * q.point(i)[0];
              const double u = along == 0 ? t : value;
              const double v = along == 0 ? value : t;
              patch.shape_values(u, v, sv);
              EdgePoint p;
              p.patch  = k;
              p.across = across;
              p.d      = sv.d;
              dealii::Tensor<1, 3> X_t, X_n;
              dealii::Point<3>     X;
              for (unsigned int n = 0; n < sv.indices.size(); ++n)
                {
                  p.nodes.push_back(node_of[k][sv.indices[n]]);
                  const auto &P = patch.control_points()[sv.indices[n]];
                  X_t += sv.d[n][1 + along] * P;
                  X_n += sv.d[n][1 + across] * P;
                  X += sv.d[n][0] * P;
                }
              p.weight = q.weight(i) * (b - a) * X_t.norm();
              for (unsigned int c = 0; c < 3; ++c)
                {
                  p.tangent[c]       = X_t[c] / X_t.norm();
                  p.position[c]      = X[c];
                  p.across_vector[c] = X_n[c];
                }
              points.push_back(p);
            }
        }
      return points;
    }



    std::vector<unsigned int>
    ShellModel::edge_nodes(const unsigned int k,
                           const Edge         e,
                           const unsigned int row) const
    {
      std::vector<unsigned int> nodes;
      for (const unsigned int i : patches[k].edge_indices(e, row))
        nodes.push_back(node_of[k][i]);
      return nodes;
    }



    std::array<double, 15>
    ShellModel::current_q(const ElementData            &e,
                          const QuadraturePoint        &p,
                          const dealii::Vector<double> &u) const
    {
      std::array<double, 15> q = p.reference.q;
      for (unsigned int a = 0; a < e.nodes.size(); ++a)
        for (unsigned int b = 0; b < 5; ++b)
          for (unsigned int c = 0; c < 3; ++c)
            q[3 * b + c] += p.d[a][b + 1] * u[3 * e.nodes[a] + c];
      return q;
    }



    dealii::Point<3>
    ShellModel::current_point(const ElementData            &e,
                              const QuadraturePoint        &p,
                              const dealii::Vector<double> &u) const
    {
      dealii::Point<3> x;
      for (unsigned int a = 0; a < e.nodes.size(); ++a)
        for (unsigned int c = 0; c < 3; ++c)
          x[c] += p.d[a][0] *
                  (reference_positions[e.nodes[a]][c] + u[3 * e.nodes[a] + c]);
      return x;
    }



    dealii::Tensor<1, 3>
    ShellModel::displacement(const unsigned int            k,
                             const double                  u,
                             const double                  v,
                             const dealii::Vector<double> &U) const
    {
      ShapeValues sv;
      patches[k].shape_values(u, v, sv);
      dealii::Tensor<1, 3> d;
      for (unsigned int a = 0; a < sv.indices.size(); ++a)
        for (unsigned int c = 0; c < 3; ++c)
          d[c] += sv.d[a][0] * U[3 * node_of[k][sv.indices[a]] + c];
      return d;
    }



    void
    ShellModel::add_sparsity(dealii::DynamicSparsityPattern &dsp) const
    {
      std::vector<dealii::types::global_dof_index> dofs;
      for (const auto &e : element_data)
        {
          dofs.clear();
          for (const unsigned int n : e.nodes)
            for (unsigned int c = 0; c < 3; ++c)
              dofs.push_back(3 * n + c);
          std::sort(dofs.begin(), dofs.end());
          dofs.erase(std::unique(dofs.begin(), dofs.end()), dofs.end());
          for (const auto i : dofs)
            dsp.add_entries(i, dofs.begin(), dofs.end(), true);
        }
    }



    double
    ShellModel::area() const
    {
      double a = 0;
      for (const auto &e : element_data)
        for (const auto &p : e.points)
          a += p.weight * p.reference.area;
      return a;
    }
  } // namespace shell
} // namespace valvefsi
