#ifndef valvefsi_shell_shell_loads_h
#define valvefsi_shell_shell_loads_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/core/expression.h>
#include <valvefsi/shell/shell_model.h>
#include <valvefsi/shell/shell_parameters.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  namespace shell
  {
    /// A place on the shell named in the .prm (see ShellParameters).
    struct Location
    {
      enum class Kind
      {
        edge,
        corner,
        point
      };
      unsigned int patch = 0;
      Kind         kind  = Kind::edge;
      Edge         edge = Edge::u0, edge2 = Edge::v0;
      double       u = 0, v = 0; ///< corner or point
    };

    /// Parse "k:e", "k:u0v1" or "k@u,v"; throws InputError naming the entry.
    Location
    parse_location(const std::string &text,
                   const ShellModel  &model,
                   const std::string &section,
                   const std::string &entry,
                   const bool         allow_point);

    /// The global nodes of an edge (row 0 or 1) or the corner node.
    std::vector<unsigned int>
    location_nodes(const ShellModel  &model,
                   const Location    &location,
                   const unsigned int row = 0);

    /// Split "where = what" into its trimmed sides; throws InputError naming
    /// the entry if there is no '='.
    std::pair<std::string, std::string>
    split_assignment(const std::string &item,
                     const std::string &section,
                     const std::string &entry);

    /// Split "a | b | c" into trimmed non-empty items.
    std::vector<std::string>
    split_items(const std::string &text, const bool also_commas);

    /**
     * The displacement constraints: pinned, clamped, fixed and prescribed
     * components of control points (values), and symmetry edges: the
     * component normal to the plane of symmetry is zero on the edge row, and
     * the other two components of the next row equal those of the edge row
     * (no rotation about the edge, no strain across it). They are applied
     * to each Newton increment as deal.II AffineConstraints.
     */
    class ShellConstraints
    {
    public:
      ShellConstraints(const ShellParameters     &params,
                       const ShellModel          &model,
                       const ExpressionConstants &constants);

      /**
       * The constraints of the increment du of the iterate @p u towards the
       * values at time t (times @p factor): du_i = target_i - u_i for fixed
       * DoFs, du_s = du_m + (u_m - u_s) for tied ones. With @p homogeneous,
       * the same without inhomogeneities (the structure only).
       */
      void
      make_increment_constraints(const double                       t,
                                 const double                       factor,
                                 const dealii::Vector<double>      &u,
                                 const bool                         homogeneous,
                                 dealii::AffineConstraints<double> &cm) const;

      /// The exact values of the fixed DoFs at time t.
      std::map<dealii::types::global_dof_index, double>
      values(const double t, const double factor) const;

      bool
      is_constrained(const dealii::types::global_dof_index dof) const
      {
        return constrained[dof];
      }

      unsigned int
      n_constrained() const;

    private:
      void
      add(const unsigned int dof, const int expression);

      std::vector<bool>                              constrained;
      std::map<dealii::types::global_dof_index, int> dof_expression;
      /// u_slave = sum c u_master (symmetry rows, smooth patch joints)
      struct Tie
      {
        unsigned int                                 slave;
        std::vector<std::pair<unsigned int, double>> masters;
      };
      std::vector<Tie>                            ties;
      std::vector<std::unique_ptr<Expression<3>>> expressions;
    };

    /**
     * The external loads: surface load and gravity (dead), pressure
     * (follower or dead), point loads, edge loads and edge moments.
     */
    class ShellLoads
    {
    public:
      ShellLoads(const ShellParameters     &params,
                 const ShellModel          &model,
                 const ExpressionConstants &constants);

      /**
       * Add f_ext at time t (times @p factor) for the state @p u; with a
       * tangent, subtract the load stiffness times @p k_factor. In a linear
       * analysis the loads act on the reference configuration.
       */
      void
      assemble(const double                  t,
               const double                  factor,
               const dealii::Vector<double> &u,
               const bool                    linear,
               dealii::Vector<double>       &f_ext,
               dealii::SparseMatrix<double> *tangent,
               const double                  k_factor);

      /// The state @p u is accepted (edge rotations are measured from it).
      void
      accept(const dealii::Vector<double> &u);

    private:
      const ShellModel              &model;
      double                         rho_h;
      std::vector<bool>              pressure_mask;
      bool                           follower;
      std::unique_ptr<Expression<3>> surface, gravity, pressure;
      struct PointLoad
      {
        unsigned int                   patch;
        double                         u, v;
        std::unique_ptr<Expression<3>> f;
      };
      std::vector<PointLoad> point_loads;
      struct EdgeLoad
      {
        std::vector<ShellModel::EdgePoint> points;
        std::unique_ptr<Expression<3>>     f;
      };
      std::vector<EdgeLoad> edge_loads;
      struct EdgeMoment
      {
        std::vector<ShellModel::EdgePoint> points;
        std::unique_ptr<Expression<3>>     m;
        std::vector<std::array<double, 3>> t_old, t_reference;
        std::vector<double>                phi_old, phi_zero;
      };
      std::vector<EdgeMoment> edge_moments;
    };
  } // namespace shell
} // namespace valvefsi

#endif
