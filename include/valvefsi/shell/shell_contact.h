#ifndef valvefsi_shell_shell_contact_h
#define valvefsi_shell_shell_contact_h

#include <deal.II/base/tensor.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/shell/shell_model.h>

#include <map>
#include <utility>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * Penalty contact between different patches (leaflet-leaflet; after
     * Kamensky et al., CMAME 284, 2015, Sec. 4.3). For every Gauss point
     * x_A of a patch A and every other patch B, the closest point x_B on B
     * is searched among the elements of B whose bounding box (of their
     * current control points, grown by the search distance) contains x_A,
     * by a Newton projection on each. With the signed distance
     * g = s (x_A - x_B) . n_B, s the side of B that x_A was on in the last
     * accepted state, the potential k_c/(3 r_c) (r_c - g)^3 w_A for g < r_c
     * gives opposing forces k_c (r_c - g)^2 / r_c per area at x_A and x_B
     * (smooth at activation, so that Newton converges). Both designations (A on
     * B and B on A) are summed with weight 1/2 each, so that the contact is
     * symmetric. The tangent keeps the closest point and n_B fixed
     * (2 k_c (r_c - g)/r_c n_B n_B^T).
     */
    class ShellContact
    {
    public:
      ShellContact(const ShellModel &model,
                   const double      penalty,
                   const double      distance,
                   const double      search_factor);

      /// Find the contact pairs of the state @p u (call before assemble()).
      void
      search(const dealii::Vector<double> &u);

      /// The couplings of the pairs found by the last search().
      void
      add_sparsity(dealii::DynamicSparsityPattern &dsp) const;

      /// Add the contact forces to the residual (R = f_int - f_ext, so
      /// a repulsive force is subtracted) and k_c n n^T times @p factor to
      /// the tangent.
      void
      assemble(const dealii::Vector<double> &u,
               dealii::Vector<double>       &residual,
               dealii::SparseMatrix<double> *tangent,
               const double                  factor);

      /// The state @p u is accepted: remember which side each point is on.
      void
      accept(const dealii::Vector<double> &u);

      /// Contact force on each patch (from the last assemble()).
      const std::vector<dealii::Tensor<1, 3>> &
      patch_forces() const
      {
        return forces;
      }

      /// Smallest signed distance between a point and another patch among
      /// the pairs of the last search (negative: interpenetration); a large
      /// number if there are none.
      double
      min_distance() const
      {
        return smallest;
      }

      unsigned int
      n_active() const
      {
        return active_count;
      }

      double
      search_time() const
      {
        return time_searching;
      }

    private:
      struct Pair
      {
        unsigned int          element_a, point_a, element_b;
        std::array<double, 2> uv_b;
        std::array<double, 3> normal_b;
        double                distance; ///< signed
        int                   side;
      };

      /// Closest point of x on element e (Newton projection, clamped to the
      /// element); returns the distance.
      double
      project(const dealii::Point<3>       &x,
              const unsigned int            e,
              const dealii::Vector<double> &u,
              std::array<double, 2>        &uv,
              dealii::Point<3>             &xb,
              std::array<double, 3>        &normal) const;

      const ShellModel &model;
      double            k_c, r_c, search_distance;

      std::vector<Pair> pairs; ///< active: g < r_c
      std::vector<Pair> near;  ///< closest points within the search distance
      std::map<std::pair<unsigned int, unsigned int>, int>
                                        sides; ///< (global point, patch)
      std::vector<unsigned int>         point_offset;
      std::vector<dealii::Tensor<1, 3>> forces;
      double                            smallest       = 1e300;
      unsigned int                      active_count   = 0;
      double                            time_searching = 0;
    };
  } // namespace shell
} // namespace valvefsi

#endif
