#ifndef valvefsi_mesh_motion_elastic_mesh_solver_h
#define valvefsi_mesh_motion_elastic_mesh_solver_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/linear_algebra/solution_projection.h>
#include <valvefsi/mesh_motion/boundary_distance.h>

#include <memory>
#include <vector>

namespace valvefsi
{
  /// Parameters of ElasticMeshSolver (subsection Mesh motion).
  struct ElasticMeshParameters
  {
    double stiffening_exponent = 1.0;
    /// With current_stiffening: exponent of the size part (J0/J_ref)
    /// of the stiffening, the compression part (J_ref/J) keeping
    /// stiffening_exponent; negative: equal to stiffening_exponent.
    double size_exponent = -1.0;
    double poisson_ratio = 0.3;
    /// false: total (posed on the undeformed mesh); true: each step's
    /// increment on the configuration at the start of the step, J of the
    /// stiffening taken there (compressed cells stiffen).
    bool incremental = false;
    /// Total formulation: J of the stiffening of the cells at the start of
    /// each step (reassembled every step) instead of the undeformed ones.
    bool current_stiffening = false;
    /// Weight of the newest configuration in the J of the stiffening
    /// (current_stiffening): J_s <- (1 - w) J_s + w J, once per step.
    double relaxation = 1.0;
    /// Distance-based stiffening (d_s / (d + d_s))^q, d the distance of
    /// the undeformed point to the moving boundary: this q (0: none).
    double distance_exponent = 0.0;
    /// d_s of the distance stiffening; 0: the size of the smallest face of
    /// the moving boundary.
    double distance_scale = 0.0;
    /// CG tolerance relative to the right-hand side (0 before the
    /// component resolved 'auto')
    double       tolerance      = 1e-10;
    unsigned int max_iterations = 1000;
    /// Previous solutions kept for the initial guess (SolutionProjection;
    /// 0: zero initial guess)
    unsigned int projection_vectors = 8;
  };

  /**
   * The fictitious linear-elastic problem that moves the fluid mesh
   * (Tezduyar et al. 1992; Johnson & Tezduyar 1994; Hsu et al. 2015,
   * Sec. 2.2): find the mesh displacement d with the boundary data such that
   *
   *   int s(x) [2 mu eps(w):eps(d) + lambda div w div d] dx = 0,
   *   s(x) = (J0 / J(x))^chi (d_s / (d(x) + d_s))^q,
   *
   * where J is the Jacobian determinant of the map from the unit cell to
   * the undeformed cell (small cells are stiffer and deform less), J0 the
   * mean of J, and chi the stiffening exponent (0: no stiffening); d(x) is
   * the distance of the undeformed point to the moving boundary (the
   * faces of set_boundary_distance(); q = 0: no distance stiffening), so
   * that the cells near a moving interface move nearly rigidly with it
   * whatever their size (Stein, Tezduyar & Benney 2003). The
   * problem is posed on the undeformed mesh (a total, linear formulation),
   * so its matrix is assembled and its AMG preconditioner built once; each
   * step is one CG solve with new boundary data, started from the
   * projection of the solution onto the previous solutions
   * (SolutionProjection: a boundary motion that is a combination of
   * earlier ones costs no CG iteration).
   *
   * In the incremental formulation (Stein, Tezduyar & Benney 2003) the
   * component calls assemble() with the
   * configuration at the start of each step and solves for the increment of
   * the displacement from there (solve() with a base): J is then the
   * current cell's, so a cell that is being compressed stiffens and the
   * deformation moves to cells that can take it. The motion is then
   * path-dependent (not a function of the boundary position).
   */
  template <int dim>
  class ElasticMeshSolver
  {
  public:
    using Parameters = ElasticMeshParameters;

    ElasticMeshSolver(const dealii::DoFHandler<dim> &dof_handler,
                      const dealii::Mapping<dim>    &reference_mapping,
                      const Parameters              &params,
                      MPI_Comm                       comm);

    /**
     * The moving boundary of the distance stiffening (before setup(); kept
     * by reference until then). Needed when distance_exponent > 0.
     */
    void
    set_boundary_distance(const BoundaryDistance<dim> &distance);

    /// d_s of the distance stiffening in use (after setup()).
    double
    distance_scale() const;

    /**
     * Assemble the matrices: one with the hanging-node constraints
     * @p hanging only (to apply to boundary data), one with the homogeneous
     * form of all constraints @p homogeneous (to solve with).
     */
    void
    setup(const dealii::IndexSet                  &owned,
          const dealii::IndexSet                  &relevant,
          const dealii::AffineConstraints<double> &hanging,
          const dealii::AffineConstraints<double> &homogeneous);

    /**
     * Assemble the matrices and rebuild the preconditioner on the
     * configuration @p configuration, with the J of the stiffening taken on
     * @p stiffening (setup() calls it with the undeformed mapping for both).
     */
    void
    assemble(const dealii::Mapping<dim> &configuration,
             const dealii::Mapping<dim> &stiffening);

    /**
     * Solve with the constraints @p constraints (same lines as the
     * homogeneous ones, with the boundary data as inhomogeneities) into the
     * owned vector @p displacement. With @p base, the matrix is that of the
     * configuration @p base (assemble()), the constraints hold the total
     * displacement and the increment from @p base is solved for. Returns the
     * CG iteration count.
     */
    unsigned int
    solve(const dealii::AffineConstraints<double>     &constraints,
          const dealii::AffineConstraints<double>     &homogeneous,
          dealii::TrilinosWrappers::MPI::Vector       &displacement,
          const dealii::TrilinosWrappers::MPI::Vector *base = nullptr);

    double setup_time = 0;
    double solve_time = 0;

  private:
    const dealii::DoFHandler<dim> &dof_handler;
    const dealii::Mapping<dim>    &mapping;
    const Parameters               params;
    MPI_Comm                       comm;
    double                         j0 = 1.0;
    std::vector<double>            filtered_j; ///< per active cell and point
    const BoundaryDistance<dim>   *boundary_distance = nullptr;
    /// (d_s / (d + d_s))^q per active cell and point; empty: none
    std::vector<double>                      distance_factor;
    double                                   used_distance_scale     = 0;
    const dealii::AffineConstraints<double> *hanging_constraints     = nullptr;
    const dealii::AffineConstraints<double> *homogeneous_constraints = nullptr;

    dealii::TrilinosWrappers::SparseMatrix    full_matrix;
    dealii::TrilinosWrappers::SparseMatrix    matrix;
    dealii::TrilinosWrappers::PreconditionAMG amg;
    SolutionProjection                        projection;
    dealii::TrilinosWrappers::MPI::Vector     rhs;
    dealii::TrilinosWrappers::MPI::Vector     increment;
  };
} // namespace valvefsi

#endif
