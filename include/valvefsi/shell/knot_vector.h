#ifndef valvefsi_shell_knot_vector_h
#define valvefsi_shell_knot_vector_h

#include <deal.II/lac/full_matrix.h>

#include <array>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * An open (clamped) knot vector of a univariate B-spline basis of degree
     * p: the first and last knots are repeated p + 1 times, interior knots
     * at most p times (the basis is at least C^0). The functions are
     * evaluated with the Cox-de Boor recursion and its derivatives (Piegl &
     * Tiller, The NURBS Book, algorithms A2.1 and A2.3).
     */
    class KnotVector
    {
    public:
      /// The highest degree supported.
      static constexpr unsigned int max_degree = 10;

      KnotVector() = default;

      /// Throws std::invalid_argument (with a full sentence) for knots that
      /// are not open, not non-decreasing or repeat an interior knot more
      /// than p times.
      KnotVector(const unsigned int degree, const std::vector<double> &knots);

      /// An open uniform knot vector on [a, b] with @p n_elements spans.
      static KnotVector
      uniform(const unsigned int degree,
              const unsigned int n_elements,
              const double       a = 0.0,
              const double       b = 1.0);

      unsigned int
      degree() const
      {
        return p;
      }

      /// Number of basis functions, knots().size() - p - 1.
      unsigned int
      n_functions() const
      {
        return static_cast<unsigned int>(t.size()) - p - 1;
      }

      const std::vector<double> &
      knots() const
      {
        return t;
      }

      double
      front() const
      {
        return t.front();
      }

      double
      back() const
      {
        return t.back();
      }

      /// The span index i with t_i <= x < t_{i+1} (the last non-empty span
      /// for x = back()); x is clamped into [front(), back()].
      unsigned int
      find_span(const double x) const;

      /**
       * The p + 1 functions N_{i-p..i} that are non-zero on span @p span and
       * their first @p n_derivatives derivatives at @p x:
       * ders[k][j] = d^k N_{span-p+j} / dx^k.
       */
      void
      evaluate(const unsigned int                span,
               const double                      x,
               const unsigned int                n_derivatives,
               std::vector<std::vector<double>> &ders) const;

      /// The non-empty spans (indices i with t_i < t_{i+1}).
      std::vector<unsigned int>
      element_spans() const;

      /// Greville abscissae (t_{i+1} + ... + t_{i+p}) / p.
      std::vector<double>
      greville() const;

      /// Each non-empty span divided into @p n equal spans.
      KnotVector
      subdivided(const unsigned int n) const;

      /// Degree raised by @p t, each distinct knot repeated t more times
      /// (the same continuity, a space containing this one).
      KnotVector
      elevated(const unsigned int t) const;

      /**
       * The matrix T with sum_j (T c)_j N^fine_j = sum_i c_i N_i for every
       * coefficient vector c, for a space @p fine that contains this one
       * (same end knots). Computed by collocation at the Greville abscissae
       * of @p fine (Schoenberg-Whitney: the collocation matrix is regular),
       * so it is exact to round-off for knot insertion and degree elevation
       * alike.
       */
      dealii::FullMatrix<double>
      transfer_to(const KnotVector &fine) const;

    private:
      unsigned int        p = 0;
      std::vector<double> t;
    };
  } // namespace shell
} // namespace valvefsi

#endif
