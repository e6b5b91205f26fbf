#include <valvefsi/shell/nurbs_patch.h>

#include <stdexcept>

namespace valvefsi
{
  namespace shell
  {
    NurbsPatch::NurbsPatch(const std::array<KnotVector, 2>     &knots,
                           const std::vector<dealii::Point<3>> &control_points,
                           const std::vector<double>           &weights,
                           const std::string                   &name)
      : kv(knots)
      , points(control_points)
      , w(weights)
      , patch_name(name)
    {
      const unsigned int n = kv[0].n_functions() * kv[1].n_functions();
      if (points.size() != n)
        throw std::invalid_argument(
          "The patch has " + std::to_string(points.size()) +
          " control points, but its knot vectors need " +
          std::to_string(kv[0].n_functions()) + " x " +
          std::to_string(kv[1].n_functions()) + " = " + std::to_string(n) +
          ".");
      if (w.empty())
        w.assign(n, 1.0);
      if (w.size() != n)
        throw std::invalid_argument("The patch has " +
                                    std::to_string(w.size()) + " weights for " +
                                    std::to_string(n) + " control points.");
      for (const double wi : w)
        if (!(wi > 0))
          throw std::invalid_argument("Every weight must be positive.");
    }



    bool
    NurbsPatch::is_rational() const
    {
      for (const double wi : w)
        if (wi != w[0])
          return true;
      return false;
    }



    std::vector<NurbsPatch::Element>
    NurbsPatch::elements() const
    {
      std::vector<Element> e;
      for (const unsigned int sv : kv[1].element_spans())
        for (const unsigned int su : kv[0].element_spans())
          e.push_back(
            Element{{{su, sv}},
                    {{kv[0].knots()[su], kv[1].knots()[sv]}},
                    {{kv[0].knots()[su + 1], kv[1].knots()[sv + 1]}}});
      return e;
    }



    void
    NurbsPatch::shape_values(const double u,
                             const double v,
                             ShapeValues &values) const
    {
      shape_values({{kv[0].find_span(u), kv[1].find_span(v)}}, u, v, values);
    }



    void
    NurbsPatch::shape_values(const std::array<unsigned int, 2> &span,
                             const double                       u,
                             const double                       v,
                             ShapeValues                       &values) const
    {
      const unsigned int p = kv[0].degree(), q = kv[1].degree();
      thread_local std::vector<std::vector<double>> Nu, Nv;
      kv[0].evaluate(span[0], u, 2, Nu);
      kv[1].evaluate(span[1], v, 2, Nv);
      const unsigned int n = (p + 1) * (q + 1);
      values.indices.resize(n);
      values.d.resize(n);
      // weighted products and their sums W, W_u, ...
      std::array<double, 6> W = {{0, 0, 0, 0, 0, 0}};
      unsigned int          a = 0;
      for (unsigned int j = 0; j <= q; ++j)
        for (unsigned int i = 0; i <= p; ++i, ++a)
          {
            const unsigned int idx = index(span[0] - p + i, span[1] - q + j);
            const double       wi  = w[idx];
            values.indices[a]      = idx;
            auto &d                = values.d[a];
            d[0]                   = wi * Nu[0][i] * Nv[0][j];
            d[1]                   = wi * Nu[1][i] * Nv[0][j];
            d[2]                   = wi * Nu[0][i] * Nv[1][j];
            d[3]                   = wi * Nu[2][i] * Nv[0][j];
            d[4]                   = wi * Nu[0][i] * Nv[2][j];
            d[5]                   = wi * Nu[1][i] * Nv[1][j];
            for (unsigned int k = 0; k < 6; ++k)
              W[k] += d[k];
          }
      // quotient rule for R = wN / W up to second derivatives
      const double iW = 1.0 / W[0];
      for (auto &d : values.d)
        {
          const double R   = d[0] * iW;
          const double Ru  = (d[1] - R * W[1]) * iW;
          const double Rv  = (d[2] - R * W[2]) * iW;
          const double Ruu = (d[3] - 2 * Ru * W[1] - R * W[3]) * iW;
          const double Rvv = (d[4] - 2 * Rv * W[2] - R * W[4]) * iW;
          const double Ruv = (d[5] - Ru * W[2] - Rv * W[1] - R * W[5]) * iW;
          d                = {{R, Ru, Rv, Ruu, Rvv, Ruv}};
        }
    }



    dealii::Point<3>
    NurbsPatch::point(
      const double                             u,
      const double                             v,
      const std::vector<dealii::Tensor<1, 3>> &displacement) const
    {
      ShapeValues sv;
      shape_values(u, v, sv);
      dealii::Point<3> x;
      for (unsigned int a = 0; a < sv.indices.size(); ++a)
        {
          x += sv.d[a][0] * points[sv.indices[a]];
          if (!displacement.empty())
            x += sv.d[a][0] * displacement[sv.indices[a]];
        }
      return x;
    }



    void
    NurbsPatch::refine(const std::array<unsigned int, 2> &elevate,
                       const std::array<unsigned int, 2> &subdivide)
    {
      std::array<KnotVector, 2>                 fine;
      std::array<dealii::FullMatrix<double>, 2> T;
      for (unsigned int d = 0; d < 2; ++d)
        {
          fine[d] = kv[d].elevated(elevate[d]).subdivided(subdivide[d]);
          T[d]    = kv[d].transfer_to(fine[d]);
        }
      const unsigned int nu = kv[0].n_functions(), nv = kv[1].n_functions();
      const unsigned int mu = fine[0].n_functions(), mv = fine[1].n_functions();
      // homogeneous coordinates (w P, w), transferred direction by direction
      std::vector<std::array<double, 4>> h(nu * nv), tmp(mu * nv),
        out(mu * mv, {{0, 0, 0, 0}});
      for (unsigned int k = 0; k < nu * nv; ++k)
        h[k] = {{w[k] * points[k][0],
                 w[k] * points[k][1],
                 w[k] * points[k][2],
                 w[k]}};
      for (auto &x : tmp)
        x = {{0, 0, 0, 0}};
      for (unsigned int j = 0; j < nv; ++j)
        for (unsigned int i = 0; i < mu; ++i)
          for (unsigned int k = 0; k < nu; ++k)
            if (T[0](i, k) != 0)
              for (unsigned int c = 0; c < 4; ++c)
                tmp[i + j * mu][c] += T[0](i, k) * h[k + j * nu][c];
      for (unsigned int j = 0; j < mv; ++j)
        for (unsigned int k = 0; k < nv; ++k)
          if (T[1](j, k) != 0)
            for (unsigned int i = 0; i < mu; ++i)
              for (unsigned int c = 0; c < 4; ++c)
                out[i + j * mu][c] += T[1](j, k) * tmp[i + k * mu][c];
      kv = fine;
      points.resize(mu * mv);
      w.resize(mu * mv);
      for (unsigned int k = 0; k < mu * mv; ++k)
        {
          w[k] = out[k][3];
          for (unsigned int c = 0; c < 3; ++c)
            points[k][c] = out[k][c] / w[k];
        }
    }



    std::vector<unsigned int>
    NurbsPatch::edge_indices(const Edge e, const unsigned int row) const
    {
      const unsigned int nu = kv[0].n_functions(), nv = kv[1].n_functions();
      std::vector<unsigned int> idx;
      switch (e)
        {
          case Edge::u0:
            case Edge::u1: {
              const unsigned int i = e == Edge::u0 ? row : nu - 1 - row;
              for (unsigned int j = 0; j < nv; ++j)
                idx.push_back(index(i, j));
              break;
            }
          case Edge::v0:
            case Edge::v1: {
              const unsigned int j = e == Edge::v0 ? row : nv - 1 - row;
              for (unsigned int i = 0; i < nu; ++i)
                idx.push_back(index(i, j));
              break;
            }
        }
      return idx;
    }



    void
    NurbsPatch::edge_parametrization(const Edge    e,
                                     unsigned int &along,
                                     unsigned int &across,
                                     double       &value) const
    {
      across = (e == Edge::u0 || e == Edge::u1) ? 0 : 1;
      along  = 1 - across;
      value  = (e == Edge::u0 || e == Edge::v0) ? kv[across].front() :
                                                  kv[across].back();
    }



    Edge
    edge_from_string(const std::string &name)
    {
      if (name == "u0")
        return Edge::u0;
      if (name == "u1")
        return Edge::u1;
      if (name == "v0")
        return Edge::v0;
      if (name == "v1")
        return Edge::v1;
      throw std::invalid_argument("'" + name +
                                  "' is not an edge name (u0, u1, v0, v1).");
    }



    std::string
    to_string(const Edge e)
    {
      static const char *names[] = {"u0", "u1", "v0", "v1"};
      return names[static_cast<unsigned int>(e)];
    }
  } // namespace shell
} // namespace valvefsi
