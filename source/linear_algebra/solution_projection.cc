#include <valvefsi/linear_algebra/solution_projection.h>

#include <cmath>

namespace valvefsi
{
  SolutionProjection::SolutionProjection(const unsigned int max_vectors)
    : max_vectors(max_vectors)
  {}



  unsigned int
  SolutionProjection::size() const
  {
    return q.size();
  }



  void
  SolutionProjection::clear()
  {
    q.clear();
    kq.clear();
  }



  void
  SolutionProjection::guess(const dealii::TrilinosWrappers::MPI::Vector &b,
                            dealii::TrilinosWrappers::MPI::Vector &x) const
  {
    x = 0;
    for (const auto &v : q)
      x.add(v * b, v);
  }



  void
  SolutionProjection::add(const dealii::TrilinosWrappers::SparseMatrix &K,
                          const dealii::TrilinosWrappers::MPI::Vector  &x)
  {
    if (max_vectors == 0)
      return;
    dealii::TrilinosWrappers::MPI::Vector v(x), kv(x);
    K.vmult(kv, v);
    const double energy = v * kv;
    if (!(energy > 0))
      return;
    if (q.size() == max_vectors)
      clear();
    // Gram-Schmidt in the K inner product, twice (the second pass restores
    // the orthogonality lost to round-off when x is nearly in the span)
    for (unsigned int pass = 0; pass < 2; ++pass)
      for (unsigned int k = 0; k < q.size(); ++k)
        {
          const double c = kq[k] * v;
          v.add(-c, q[k]);
          kv.add(-c, kq[k]);
        }
    const double remaining = v * kv;
    // nothing new (relative to the solution's energy): keep the basis
    if (!(remaining > 1e-20 * energy))
      return;
    const double scale = 1.0 / std::sqrt(remaining);
    v *= scale;
    kv *= scale;
    q.push_back(std::move(v));
    kq.push_back(std::move(kv));
  }
} // namespace valvefsi
