#ifndef valvefsi_core_component_h
#define valvefsi_core_component_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/mapping.h>

#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/input_file.h>
#include <valvefsi/core/output_format.h>
#include <valvefsi/core/registry.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * How a component's solve of one step (or one coupling iteration) went.
   */
  struct SolveReport
  {
    bool converged = true;
    bool diverged  = false; ///< NaN or hopeless failure
    /// The step may be accepted (converged, or unconverged but allowed).
    bool         accepted             = true;
    unsigned int nonlinear_iterations = 0;
    unsigned int linear_iterations    = 0;
    double       initial_residual     = 0.0;
    double       final_residual       = 0.0;
    std::string  message;
  };

  /**
   * One named value per column of functionals.csv.
   */
  using FunctionalValues = std::vector<std::pair<std::string, double>>;

  /**
   * Everything a component may use from the scene, resolved once at setup.
   * Components see each other only through the narrow interfaces they are
   * handed explicitly, never through this object.
   */
  template <int dim>
  struct SceneContext
  {
    MPI_Comm                                             mpi_communicator;
    dealii::parallel::DistributedTriangulationBase<dim> &triangulation;
    const BoundaryNames                                 &boundary_names;
    const ExpressionConstants                           &constants;
    const TimeParameters                                &time;
    std::string          input_directory; ///< of the .prm
    std::string          output_directory;
    OutputFormat         output_format;
    unsigned int         mapping_degree; ///< 0: component's choice
    dealii::TimerOutput &timer;
    unsigned int         verbosity;
  };

  /**
   * The blocks of the block iteration of a time step (Hsu et al. 2015,
   * Sec. 2.5), in the order in which the scene drives its components
   * through setup, output and functionals:
   * - mesh_motion: moves the fluid's mesh; moved by data, it is at t_{n+1}
   *   after its predictor, before the others predict on it; following a
   *   conforming wall, it solves after the flow block in every pass;
   * - flow: the fluid with a conforming wall (one velocity field), or a
   *   wall alone;
   * - structure: the shells;
   * - coupling: components that solve nothing themselves but pass data
   *   between the blocks (the immersed coupling of shells and fluid); they
   *   act in exchange(), follow_geometry() and finish_passes().
   */
  enum class Block
  {
    mesh_motion,
    flow,
    structure,
    coupling
  };

  /**
   * A physics component of a scene (fluid, wall, mesh motion, shell, ...),
   * selected by name in Scene/Components. The time loop drives every
   * selected component through the same sequence of calls.
   */
  template <int dim>
  class Component
  {
  public:
    virtual ~Component() = default;

    /// Name as registered (and written in Scene/Components).
    virtual std::string
    name() const = 0;

    /**
     * The block of the step's block iteration this component belongs to
     * (app/block_iteration.h names the blocks in its list of actions).
     */
    virtual Block
    block() const
    {
      return Block::flow;
    }

    /**
     * Block iteration: after a pass, take up the geometry and the other
     * blocks' iterates of that pass (the fluid moves to the mesh the mesh
     * motion has just computed and re-imposes its boundary values there).
     * The default has nothing to follow.
     */
    virtual void
    follow_geometry(const TimeStepInfo &step)
    {
      (void)step;
    }

    /**
     * Block iteration: hand the latest iterates of the other blocks to
     * block @p next, which solves next in the pass (the immersed coupling
     * gives the fluid the shell's points before the flow block and the
     * shell the fluid's velocity before the structure block). The default
     * passes nothing.
     */
    virtual void
    exchange(const Block next, const TimeStepInfo &step)
    {
      (void)next;
      (void)step;
    }

    /**
     * Block iteration: after the last pass of a step that succeeded, before
     * the step is accepted (the immersed coupling's multiplier update; the
     * result takes effect in accept_step()). The default does nothing.
     */
    virtual void
    finish_passes(const TimeStepInfo &step)
    {
      (void)step;
    }

    /**
     * Block iteration: the norm of this component's residual for the
     * current iterates of all components, after follow_geometry();
     * negative: the component has no coupled residual. It changes no state
     * (only caches derived from the iterates). The block iteration divides
     * it by this component's initial residual of the step (the predictor's,
     * SolveReport::initial_residual of the first pass).
     */
    virtual double
    coupling_residual(const TimeStepInfo &step)
    {
      (void)step;
      return -1;
    }

    /// Read this component's parameters (declared by its registry entry).
    virtual void
    parse_parameters(dealii::ParameterHandler &prm) = 0;

    /**
     * Called once after all components of the scene exist and before
     * setup(): a component looks up the interfaces it needs from the others
     * (e.g. the fluid takes the mesh motion's MeshKinematics). The default
     * needs nothing.
     */
    virtual void
    connect(const std::vector<Component<dim> *> &components)
    {
      (void)components;
    }

    /// Allocate DoFs, matrices and vectors on the scene's mesh.
    virtual void
    setup() = 0;

    /// Set the initial state at time @p t0.
    virtual void
    initialize(const double t0) = 0;

    /// Solve the steady problem.
    virtual SolveReport
    solve_steady() = 0;

    /// Prepare step n -> n+1 (predictor). A report that is not accepted
    /// stops the run (e.g. the mesh motion would invert a cell).
    virtual SolveReport
    predict(const TimeStepInfo &step) = 0;

    /// One block of the coupling iteration: solve this component's
    /// equations for step n+1 with the others' current iterates.
    virtual SolveReport
    solve_step(const TimeStepInfo &step) = 0;

    /// The step is accepted: the new state becomes the old one.
    virtual void
    accept_step(const TimeStepInfo &step) = 0;

    /**
     * Adaptive time stepping: a relative estimate of the local time error
     * of the step just solved, before accept_step() (see
     * TimeStepController); negative: this component gives none (the
     * default). Called on every rank.
     */
    virtual double
    time_error_estimate(const TimeStepInfo &step) const
    {
      (void)step;
      return -1.0;
    }

    /// Whether time_error_estimate() gives estimates (after connect()).
    virtual bool
    estimates_time_error() const
    {
      return false;
    }

    /// The step failed or its time error is too large: return to the last
    /// accepted state (before a retry, or before the last good state is
    /// written). The default keeps everything.
    virtual void
    reject_step()
    {}

    /// Functionals of the current state (the state at t_{n+1}).
    virtual FunctionalValues
    functionals(const TimeStepInfo &step) = 0;

    /// Write field output of the current state.
    virtual void
    write_output(const unsigned int output_index,
                 const double       time,
                 const std::string &suffix) = 0;

    /// A short text appended to the progress line of each step (e.g. the
    /// minimum Jacobian ratio of the moving mesh); empty: nothing.
    virtual std::string
    step_summary() const
    {
      return "";
    }

    /**
     * What this component builds and how it runs, as decided in connect()
     * and setup(): one line for `--validate` and run.json "components"
     * (doc/scenes.md). Not collective; empty: nothing to say.
     */
    virtual std::string
    description() const
    {
      return "";
    }

    /// Degrees of freedom per field, for run.json.
    virtual std::map<std::string, unsigned long long>
    n_dofs() const = 0;

    /// Wall time per phase (seconds), for run.json.
    virtual std::map<std::string, double>
    phase_times() const
    {
      return {};
    }

    /// Work counts of the run (e.g. iterations of a solver that the step's
    /// Newton and linear counts do not include), for run.json.
    virtual std::map<std::string, unsigned long long>
    counters() const
    {
      return {};
    }
  };

  /**
   * The registry of components. The declaration function declares the
   * component's subsection; it is given the input so that entries that
   * depend on the scene (boundary names) can be declared.
   */
  template <int dim>
  struct ComponentEntry
  {
    std::string description;
    /// false: the component works without the scene's mesh (a scene of
    /// such components only builds no mesh at all)
    bool needs_mesh = true;
    /// true: the component lives on a solid region of the mesh, which the
    /// generators that have one (artery, turek-hron) then mesh as cells of
    /// material id 1 (without such a component they leave it out)
    bool needs_solid_region = false;
    std::function<void(dealii::ParameterHandler &, const InputFile &)> declare;
    std::function<std::unique_ptr<Component<dim>>(const SceneContext<dim> &)>
      create;
  };

  template <int dim>
  class ComponentRegistry
  {
  public:
    static ComponentRegistry &
    instance();

    void
    add(const std::string &name, const ComponentEntry<dim> &entry);

    const std::map<std::string, ComponentEntry<dim>> &
    all() const;

    /// "a|b|c" for Patterns::MultipleSelection.
    std::string
    names_pattern() const;

    std::string
    documentation() const;

  private:
    std::map<std::string, ComponentEntry<dim>> entries;
  };

  /**
   * Register a component class for dim = 2 and 3 from its .cc file:
   *   VALVEFSI_REGISTER_COMPONENT(FluidComponent, "fluid", "description")
   * The class needs a constructor from SceneContext<dim> and a static
   * declare_parameters(ParameterHandler &, const InputFile &).
   */
#define VALVEFSI_REGISTER_COMPONENT(classname, plugin_name, plugin_doc)        \
  namespace                                                                    \
  {                                                                            \
    template <int dim>                                                         \
    struct Register##classname                                                 \
    {                                                                          \
      Register##classname()                                                    \
      {                                                                        \
        ::valvefsi::ComponentEntry<dim> entry;                                 \
        entry.description = plugin_doc;                                        \
        entry.declare     = &classname<dim>::declare_parameters;               \
        entry.create      = [](const ::valvefsi::SceneContext<dim> &context) { \
          return std::unique_ptr<::valvefsi::Component<dim>>(             \
            new classname<dim>(context));                                 \
        };                                                                     \
        ::valvefsi::ComponentRegistry<dim>::instance().add(plugin_name,        \
                                                           entry);             \
      }                                                                        \
    };                                                                         \
    Register##classname<2> register_##classname##_2d;                          \
    Register##classname<3> register_##classname##_3d;                          \
  }
} // namespace valvefsi

#endif
