#include <deal.II/base/exceptions.h>

#include <valvefsi/shell/knot_vector.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace valvefsi
{
  namespace shell
  {
    KnotVector::KnotVector(const unsigned int         degree,
                           const std::vector<double> &knots)
      : p(degree)
      , t(knots)
    {
      if (p < 1 || p > max_degree)
        throw std::invalid_argument("The degree of a knot vector must be "
                                    "between 1 and " +
                                    std::to_string(max_degree) + ".");
      if (t.size() < 2 * (p + 1))
        throw std::invalid_argument(
          "A knot vector of degree " + std::to_string(p) + " needs at least " +
          std::to_string(2 * (p + 1)) + " knots, but " +
          std::to_string(t.size()) + " were given.");
      for (unsigned int i = 1; i < t.size(); ++i)
        if (!(t[i] >= t[i - 1]))
          throw std::invalid_argument("The knots must be non-decreasing, but "
                                      "knot " +
                                      std::to_string(i) +
                                      " is smaller than "
                                      "the one before.");
      for (unsigned int i = 1; i <= p; ++i)
        if (t[i] != t[0] || t[t.size() - 1 - i] != t.back())
          throw std::invalid_argument(
            "The knot vector must be open: its first and last knots must be "
            "repeated degree + 1 = " +
            std::to_string(p + 1) + " times.");
      if (!(t.back() > t.front()))
        throw std::invalid_argument("The knot vector spans an empty interval.");
      if (!(t[p + 1] > t[0]) || !(t[t.size() - p - 2] < t.back()))
        throw std::invalid_argument(
          "The first and last knots must be repeated exactly degree + 1 = " +
          std::to_string(p + 1) + " times (an open knot vector).");
      // interior multiplicity at most p
      unsigned int i = p + 1;
      while (i < t.size() - p - 1)
        {
          unsigned int m = 1;
          while (i + m < t.size() - p - 1 && t[i + m] == t[i])
            ++m;
          if (m > p)
            throw std::invalid_argument(
              "An interior knot is repeated " + std::to_string(m) +
              " times, more than the degree " + std::to_string(p) +
              " (the basis would be discontinuous).");
          i += m;
        }
    }



    KnotVector
    KnotVector::uniform(const unsigned int degree,
                        const unsigned int n_elements,
                        const double       a,
                        const double       b)
    {
      std::vector<double> knots(degree + 1, a);
      for (unsigned int e = 1; e < n_elements; ++e)
        knots.push_back(a + (b - a) * e / n_elements);
      knots.insert(knots.end(), degree + 1, b);
      return KnotVector(degree, knots);
    }



    unsigned int
    KnotVector::find_span(const double x_in) const
    {
      const unsigned int n = n_functions();
      const double       x = std::min(std::max(x_in, t.front()), t.back());
      if (x >= t[n])
        return n - 1;
      // last i with t_i <= x
      const auto it = std::upper_bound(t.begin() + p, t.begin() + n + 1, x);
      return static_cast<unsigned int>((it - t.begin()) - 1);
    }



    void
    KnotVector::evaluate(const unsigned int                span,
                         const double                      x,
                         const unsigned int                n_derivatives,
                         std::vector<std::vector<double>> &ders) const
    {
      const unsigned int i = span;
      Assert(p <= max_degree, dealii::ExcInternalError());
      // Piegl & Tiller A2.3, on the stack (this is called in the contact
      // search's projections, so it must not allocate)
      double ndu[max_degree + 1][max_degree + 1];
      double left[max_degree + 1], right[max_degree + 1];
      ndu[0][0] = 1.0;
      for (unsigned int j = 1; j <= p; ++j)
        {
          left[j]      = x - t[i + 1 - j];
          right[j]     = t[i + j] - x;
          double saved = 0.0;
          for (unsigned int r = 0; r < j; ++r)
            {
              ndu[j][r]        = right[r + 1] + left[j - r];
              const double tmp = ndu[r][j - 1] / ndu[j][r];
              ndu[r][j]        = saved + right[r + 1] * tmp;
              saved            = left[j - r] * tmp;
            }
          ndu[j][j] = saved;
        }
      const unsigned int nd = std::min(n_derivatives, p);
      if (ders.size() != n_derivatives + 1)
        ders.resize(n_derivatives + 1);
      for (auto &row : ders)
        {
          row.resize(p + 1);
          std::fill(row.begin(), row.end(), 0.0);
        }
      for (unsigned int j = 0; j <= p; ++j)
        ders[0][j] = ndu[j][p];
      double a[2][max_degree + 1];
      for (int r = 0; r <= static_cast<int>(p); ++r)
        {
          int s1 = 0, s2 = 1;
          a[0][0] = 1.0;
          for (int k = 1; k <= static_cast<int>(nd); ++k)
            {
              double    d  = 0.0;
              const int rk = r - k, pk = static_cast<int>(p) - k;
              if (r >= k)
                {
                  a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                  d        = a[s2][0] * ndu[rk][pk];
                }
              const int j1 = rk >= -1 ? 1 : -rk;
              const int j2 = (r - 1 <= pk) ? k - 1 : static_cast<int>(p) - r;
              for (int j = j1; j <= j2; ++j)
                {
                  a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                  d += a[s2][j] * ndu[rk + j][pk];
                }
              if (r <= pk)
                {
                  a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                  d += a[s2][k] * ndu[r][pk];
                }
              ders[k][r] = d;
              std::swap(s1, s2);
            }
        }
      double factor = p;
      for (unsigned int k = 1; k <= nd; ++k)
        {
          for (unsigned int j = 0; j <= p; ++j)
            ders[k][j] *= factor;
          factor *= (p - k);
        }
    }



    std::vector<unsigned int>
    KnotVector::element_spans() const
    {
      std::vector<unsigned int> spans;
      for (unsigned int i = p; i < n_functions(); ++i)
        if (t[i + 1] > t[i])
          spans.push_back(i);
      return spans;
    }



    std::vector<double>
    KnotVector::greville() const
    {
      std::vector<double> g(n_functions());
      for (unsigned int i = 0; i < g.size(); ++i)
        {
          double s = 0;
          for (unsigned int k = 1; k <= p; ++k)
            s += t[i + k];
          g[i] = s / p;
        }
      return g;
    }



    KnotVector
    KnotVector::subdivided(const unsigned int n) const
    {
      if (n <= 1)
        return *this;
      std::vector<double> knots;
      for (unsigned int i = 0; i + 1 < t.size(); ++i)
        {
          knots.push_back(t[i]);
          if (t[i + 1] > t[i])
            for (unsigned int k = 1; k < n; ++k)
              knots.push_back(t[i] + (t[i + 1] - t[i]) * k / n);
        }
      knots.push_back(t.back());
      return KnotVector(p, knots);
    }



    KnotVector
    KnotVector::elevated(const unsigned int r) const
    {
      if (r == 0)
        return *this;
      std::vector<double> knots;
      for (unsigned int i = 0; i < t.size(); ++i)
        {
          knots.push_back(t[i]);
          if (i + 1 == t.size() || t[i + 1] != t[i])
            knots.insert(knots.end(), r, t[i]);
        }
      return KnotVector(p + r, knots);
    }



    dealii::FullMatrix<double>
    KnotVector::transfer_to(const KnotVector &fine) const
    {
      const unsigned int         nf = fine.n_functions(), nc = n_functions();
      const auto                 g = fine.greville();
      dealii::FullMatrix<double> A(nf, nf), B(nf, nc), T(nf, nc);
      std::vector<std::vector<double>> d;
      for (unsigned int k = 0; k < nf; ++k)
        {
          const unsigned int sf = fine.find_span(g[k]);
          fine.evaluate(sf, g[k], 0, d);
          for (unsigned int j = 0; j <= fine.p; ++j)
            A(k, sf - fine.p + j) = d[0][j];
          const unsigned int sc = find_span(g[k]);
          evaluate(sc, g[k], 0, d);
          for (unsigned int j = 0; j <= p; ++j)
            B(k, sc - p + j) = d[0][j];
        }
      A.gauss_jordan();
      A.mmult(T, B);
      return T;
    }
  } // namespace shell
} // namespace valvefsi
