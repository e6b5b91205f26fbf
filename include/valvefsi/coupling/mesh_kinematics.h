#ifndef valvefsi_coupling_mesh_kinematics_h
#define valvefsi_coupling_mesh_kinematics_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

namespace valvefsi
{
  /**
   * The narrow interface through which a component that moves the mesh
   * (the mesh-motion component) hands the moving geometry to the
   * components assembled on it (the fluid). The mesh displacement d is a
   * vector field FE_Q(k)^dim on the scene's triangulation (the vertices stay
   * where p4est put them); the geometry is the reference configuration
   * plus d, evaluated through MappingQCache objects.
   *
   * Two configurations matter in a generalized-alpha step n -> n+1:
   * - Level::current: t_{n+1} (d_{n+1}, mesh velocity v_{n+1}); boundary
   *   values, functionals and output use it;
   * - Level::step: the configuration the residual of the step is evaluated
   *   on, d_{n+alpha_f} = d_n + alpha_f (d_{n+1} - d_n), and the mesh
   *   velocity the residual uses, v_{n+alpha_m} (see doc/design.md, section
   *   "ALE").
   * Before the first step and in steady runs both are the initial state.
   */
  template <int dim>
  class MeshKinematics
  {
  public:
    enum class Level
    {
      current,
      step
    };

    virtual ~MeshKinematics() = default;

    /**
     * false: the mesh never moves (no moving boundary, no wall to follow,
     * no prescribed field), and its users treat it as fixed. Known after
     * every component's connect().
     */
    virtual bool
    moves() const = 0;

    /// The DoF handler of the displacement (FESystem(FE_Q(k), dim)).
    virtual const dealii::DoFHandler<dim> &
    displacement_dof_handler() const = 0;

    /// The mapping of the configuration at @p level.
    virtual const dealii::Mapping<dim> &
    mapping(const Level level) const = 0;

    /// The mapping of the undeformed (reference) configuration.
    virtual const dealii::Mapping<dim> &
    reference_mapping() const = 0;

    /// Mesh displacement at @p level (ghosted).
    virtual const dealii::TrilinosWrappers::MPI::Vector &
    displacement(const Level level) const = 0;

    /// Mesh velocity at @p level (ghosted).
    virtual const dealii::TrilinosWrappers::MPI::Vector &
    velocity(const Level level) const = 0;

    /// Changes whenever the geometry or the mesh velocity changes.
    virtual unsigned long
    version() const = 0;
  };

  /**
   * Offered by a component that is assembled on the moving mesh (the
   * fluid): the polynomial degree it wants the moving geometry to have. A
   * mesh motion with Degree = 0 takes the largest degree of these (1 when
   * there is none). It also states how accurately it needs the mesh
   * positions: a mesh motion with Solver tolerance = auto solves to the
   * tightest of these.
   */
  class MovingMeshUser
  {
  public:
    virtual ~MovingMeshUser() = default;
    /// Known after parse_parameters().
    virtual unsigned int
    geometry_degree() const = 0;

    /**
     * The relative accuracy this component needs of the mesh displacement
     * (known after parse_parameters()): an error of this relative size in
     * the positions perturbs its residual well below its own tolerance.
     */
    virtual double
    geometry_tolerance() const = 0;
  };
} // namespace valvefsi

#endif
