#ifndef valvefsi_shell_nurbs_patch_h
#define valvefsi_shell_nurbs_patch_h

#include <deal.II/base/point.h>

#include <valvefsi/shell/knot_vector.h>

#include <array>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * The rational basis functions of a patch that are non-zero at one
     * parametric point, with their derivatives:
     * d[a] = {R, R_u, R_v, R_uu, R_vv, R_uv} of the local function a, whose
     * control point is indices[a] (patch numbering, u fastest).
     */
    struct ShapeValues
    {
      std::vector<unsigned int>          indices;
      std::vector<std::array<double, 6>> d;
    };

    /// The four edges of a patch, and the rows of control points on them.
    enum class Edge : unsigned int
    {
      u0 = 0, ///< u = u_min
      u1 = 1, ///< u = u_max
      v0 = 2, ///< v = v_min
      v1 = 3  ///< v = v_max
    };

    /**
     * A tensor-product NURBS surface patch in 3D of degrees (p, q): knot
     * vectors in u and v, control points P_ij with weights w_ij (index
     * i + j n_u, u fastest), x(u, v) = sum R_ij(u, v) P_ij with
     * R_ij = w_ij N_i(u) M_j(v) / W. All weights 1 is a B-spline patch.
     * Elements are the non-empty knot spans (Bezier elements).
     */
    class NurbsPatch
    {
    public:
      struct Element
      {
        std::array<unsigned int, 2> span;
        std::array<double, 2>       lower, upper;
      };

      NurbsPatch() = default;

      /// Throws std::invalid_argument if the counts do not match.
      NurbsPatch(const std::array<KnotVector, 2>     &knots,
                 const std::vector<dealii::Point<3>> &control_points,
                 const std::vector<double>           &weights,
                 const std::string                   &name = "");

      const std::string &
      name() const
      {
        return patch_name;
      }

      void
      set_name(const std::string &n)
      {
        patch_name = n;
      }

      const KnotVector &
      knots(const unsigned int direction) const
      {
        return kv[direction];
      }

      unsigned int
      n_control_points(const unsigned int direction) const
      {
        return kv[direction].n_functions();
      }

      unsigned int
      n_control_points() const
      {
        return kv[0].n_functions() * kv[1].n_functions();
      }

      unsigned int
      index(const unsigned int i, const unsigned int j) const
      {
        return i + j * kv[0].n_functions();
      }

      const std::vector<dealii::Point<3>> &
      control_points() const
      {
        return points;
      }

      const std::vector<double> &
      weights() const
      {
        return w;
      }

      bool
      is_rational() const;

      /// The Bezier elements of the patch.
      std::vector<Element>
      elements() const;

      /// Rational basis functions and derivatives at (u, v).
      void
      shape_values(const double u, const double v, ShapeValues &values) const;

      /// The same on a known element (the spans are not searched).
      void
      shape_values(const std::array<unsigned int, 2> &span,
                   const double                       u,
                   const double                       v,
                   ShapeValues                       &values) const;

      /// x(u, v) of the geometry (with @p displacement of the control
      /// points added, if not empty).
      dealii::Point<3>
      point(const double                             u,
            const double                             v,
            const std::vector<dealii::Tensor<1, 3>> &displacement = {}) const;

      /**
       * h- and p-refinement: raise the degrees by @p elevate (first), then
       * divide every element into @p subdivide spans per direction. The
       * geometry is unchanged (the transfer is exact in homogeneous
       * coordinates).
       */
      void
      refine(const std::array<unsigned int, 2> &elevate,
             const std::array<unsigned int, 2> &subdivide);

      /**
       * The control points on edge @p e (row 0) or on the row next to it
       * (row 1), in the order of the edge's parameter.
       */
      std::vector<unsigned int>
      edge_indices(const Edge e, const unsigned int row) const;

      /// The parametric end values of an edge: (direction along the edge,
      /// fixed direction, fixed value).
      void
      edge_parametrization(const Edge    e,
                           unsigned int &along,
                           unsigned int &across,
                           double       &value) const;

    private:
      std::array<KnotVector, 2>     kv;
      std::vector<dealii::Point<3>> points;
      std::vector<double>           w;
      std::string                   patch_name;
    };

    /// "u0" -> Edge::u0 etc.; throws std::invalid_argument otherwise.
    Edge
    edge_from_string(const std::string &name);

    std::string
    to_string(const Edge e);
  } // namespace shell
} // namespace valvefsi

#endif
