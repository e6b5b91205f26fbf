#ifndef valvefsi_shell_shell_model_h
#define valvefsi_shell_shell_model_h

#include <deal.II/base/point.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/shell/kirchhoff_love.h>
#include <valvefsi/shell/nurbs_patch.h>

#include <array>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /**
     * The discrete shell: its patches, the global numbering of their
     * control points (nodes; coincident control points of different patches
     * may be merged into one node, which joins the patches with C0
     * continuity), the displacement DoFs (3 per node, dof = 3 node + c) and
     * the Gauss points of every Bezier element with the reference geometry
     * the element loops need. It owns no solution vector.
     */
    class ShellModel
    {
    public:
      struct QuadraturePoint
      {
        std::array<double, 2>              uv;
        double                             weight; ///< Gauss weight x d(u,v)
        ReferencePoint                     reference;
        std::vector<std::array<double, 6>> d; ///< per element node
      };

      struct ElementData
      {
        unsigned int                 patch;
        NurbsPatch::Element          element;
        std::vector<unsigned int>    nodes; ///< global node numbers
        std::vector<QuadraturePoint> points;
      };

      /// Gauss points along a patch edge (for line loads and moments).
      struct EdgePoint
      {
        unsigned int                       patch;
        std::vector<unsigned int>          nodes;
        std::vector<std::array<double, 6>> d;
        double                             weight;  ///< x reference length
        unsigned int                       across;  ///< 0: u, 1: v
        std::array<double, 3>              tangent; ///< reference, unit
        std::array<double, 3>              position;
        std::array<double, 3>              across_vector; ///< reference x_n
      };

      void
      add_patch(const NurbsPatch &patch);

      /**
       * Number the control points (call after the last add_patch()).
       * With @p merge_tolerance > 0, control points of different patches
       * closer than that become one node.
       */
      void
      distribute_dofs(const double merge_tolerance);

      /// Gauss points: degree + 1 + @p extra per direction and element.
      void
      setup_quadrature(const unsigned int extra = 0);

      unsigned int
      n_patches() const
      {
        return patches.size();
      }

      const NurbsPatch &
      patch(const unsigned int k) const
      {
        return patches[k];
      }

      unsigned int
      n_nodes() const
      {
        return reference_positions.size();
      }

      unsigned int
      n_dofs() const
      {
        return 3 * n_nodes();
      }

      /// Global node of control point @p local of patch @p k.
      unsigned int
      node(const unsigned int k, const unsigned int local) const
      {
        return node_of[k][local];
      }

      const dealii::Point<3> &
      reference_position(const unsigned int node) const
      {
        return reference_positions[node];
      }

      const std::vector<ElementData> &
      elements() const
      {
        return element_data;
      }

      unsigned int
      n_quadrature_points() const;

      /// The Gauss points of edge @p e of patch @p k.
      std::vector<EdgePoint>
      edge_points(const unsigned int k, const Edge e) const;

      /// The global nodes on edge @p e of patch @p k (row 0 or 1).
      std::vector<unsigned int>
      edge_nodes(const unsigned int k,
                 const Edge         e,
                 const unsigned int row) const;

      /// The derivative vectors q = {x_u, x_v, x_uu, x_vv, x_uv} of the
      /// current configuration (reference + @p u) at an element's point.
      std::array<double, 15>
      current_q(const ElementData            &e,
                const QuadraturePoint        &p,
                const dealii::Vector<double> &u) const;

      /// The current position at an element's point.
      dealii::Point<3>
      current_point(const ElementData            &e,
                    const QuadraturePoint        &p,
                    const dealii::Vector<double> &u) const;

      /// The displacement at parametric point (u, v) of patch @p k.
      dealii::Tensor<1, 3>
      displacement(const unsigned int            k,
                   const double                  u,
                   const double                  v,
                   const dealii::Vector<double> &U) const;

      /// Couplings of the element DoFs.
      void
      add_sparsity(dealii::DynamicSparsityPattern &dsp) const;

      /// Total reference area.
      double
      area() const;

    private:
      std::vector<NurbsPatch>                patches;
      std::vector<std::vector<unsigned int>> node_of;
      std::vector<dealii::Point<3>>          reference_positions;
      std::vector<ElementData>               element_data;
    };
  } // namespace shell
} // namespace valvefsi

#endif
