#ifndef valvefsi_fluid_boundary_condition_h
#define valvefsi_fluid_boundary_condition_h

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>

#include <valvefsi/core/expression.h>
#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/registry.h>
#include <valvefsi/fluid/local_assembly.h>

#include <memory>
#include <string>

namespace valvefsi
{
  /**
   * What a fluid boundary condition may know when it reads its parameters.
   */
  struct BoundaryConditionContext
  {
    const ExpressionConstants *constants = nullptr;
    std::string  section; ///< e.g. "Fluid/Boundary conditions/inflow"
    std::string  input_directory = "."; ///< for relative file names
    std::string  boundary_name;
    unsigned int degree    = 1;
    double       density   = 1;
    double       viscosity = 1;
  };

  /**
   * A fluid boundary condition on one named boundary. The types are
   * plugins (registry below) selected by "set Type" in the subsection
   * Fluid/Boundary conditions/<boundary name>. A type either constrains the
   * velocity strongly (strong_velocity()) or contributes face terms to the
   * residual and Jacobian (assemble_face_point()), or both.
   */
  template <int dim>
  class FluidBoundaryCondition
  {
  public:
    virtual ~FluidBoundaryCondition() = default;

    /// Read the entries of the boundary's subsection (already entered).
    virtual void
    parse_parameters(dealii::ParameterHandler       &prm,
                     const BoundaryConditionContext &context) = 0;

    /// Set the time of the data (t_{n+alpha_f} for face terms).
    virtual void
    set_time(const double time);

    /**
     * The velocity imposed strongly, as a function with dim + 1 components
     * (the last one unused), or nullptr.
     */
    virtual const dealii::Function<dim> *
    strong_velocity() const;

    /// Whether the strongly imposed values change in time.
    virtual bool
    is_time_dependent() const;

    /// Whether the normal velocity u.n = 0 is imposed strongly (slip).
    virtual bool
    no_normal_flux() const;

    /// Whether assemble_face_point() adds anything.
    virtual bool
    has_face_terms() const;

    /**
     * Whether the face terms add to the Jacobian matrix: the backflow
     * stabilization and the Nitsche terms do; a traction given as data does
     * not (the flow-rate coupling's derivative is a separate low-rank
     * term). A matrix-free Jacobian (cell terms only) needs this false.
     */
    virtual bool
    face_terms_in_matrix() const;

    /**
     * Add the face terms at one quadrature point to the local residual and,
     * if @p with_matrix, to the local Jacobian (derivatives with respect to
     * the unknowns u_{n+1}, p, using the chain-rule factor data.cf).
     */
    virtual void
    assemble_face_point(const FacePointData<dim> &data,
                        LocalSystem<dim>         &local,
                        const bool                with_matrix) const;

    /**
     * Whether the velocity equals the mesh velocity on this boundary
     * (no-slip on a moving wall), imposed strongly at the nodes.
     */
    virtual bool
    follows_mesh() const;

    /// Whether the tangential velocity is set to zero strongly.
    virtual bool
    zero_tangential_velocity() const;

    /**
     * Flow-rate coupled conditions (resistance, Windkessel): the traction
     * is -P(Q) n with Q = int (u - uhat).n ds over the boundary at the time
     * level of the residual. The fluid computes Q before every residual
     * evaluation (set_flow_rate()) and adds the tangent
     * alpha_f dP/dQ v v^T, v_i = int N_i n ds, as a low-rank term of the
     * Jacobian (LinearSolver).
     */
    virtual bool
    needs_flow_rate() const;

    virtual void
    set_flow_rate(const double flow_rate);

    /// dP/dQ at the current flow rate.
    virtual double
    flow_rate_stiffness() const;

    /// The pressure P(Q) of the traction -P n at the current flow rate.
    virtual double
    flow_rate_pressure() const;

    /// A new step (nullptr: the steady problem) begins.
    virtual void
    begin_step(const TimeStepInfo *step);

    /// The step is accepted with the current flow rate.
    virtual void
    end_step();

    /// The initial state: the flow rate of the initial condition.
    virtual void
    initialize_state(const double flow_rate);

    /// Functionals of the condition's own state, named with @p name.
    virtual std::vector<std::pair<std::string, double>>
    functionals(const std::string &name) const;

    /**
     * Read the entries every type has (Backflow stabilization); called
     * after parse_parameters().
     */
    void
    parse_common_parameters(dealii::ParameterHandler       &prm,
                            const BoundaryConditionContext &context);

    /// gamma of the backflow stabilization -gamma rho min((u-uhat).n, 0) u
    /// (Esmaily-Moghadam et al. 2011); 0: none.
    double
    backflow_coefficient() const;

  private:
    double backflow = 0;
  };

  /**
   * Add the backflow stabilization -gamma rho min(a.n, 0) (w.u) at one face
   * quadrature point (and its derivative) to @p local.
   */
  template <int dim>
  void
  add_backflow_stabilization(const FacePointData<dim> &data,
                             const double              gamma,
                             LocalSystem<dim>         &local,
                             const bool                with_matrix);

  template <int dim>
  using BoundaryConditionRegistry = Registry<FluidBoundaryCondition<dim>>;

  /**
   * Declare the entries of one boundary subsection (already entered): Type
   * (from the registry) and the data entries the types use.
   */
  template <int dim>
  void
  declare_boundary_condition_parameters(dealii::ParameterHandler &prm);

  /**
   * A Function<dim> with dim + 1 components whose first dim are given by a
   * parsed expression (for VectorTools::interpolate_boundary_values on the
   * velocity of the velocity-pressure system).
   */
  template <int dim>
  class VelocityFunction : public dealii::Function<dim>
  {
  public:
    explicit VelocityFunction(dealii::Function<dim> &velocity);

    double
    value(const dealii::Point<dim> &p,
          const unsigned int        component) const override;

    void
    vector_value(const dealii::Point<dim> &p,
                 dealii::Vector<double>   &values) const override;

    void
    set_time(const double t) override;

  private:
    dealii::Function<dim> &velocity;
  };
} // namespace valvefsi

#endif
