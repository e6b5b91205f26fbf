#ifndef valvefsi_app_simulation_h
#define valvefsi_app_simulation_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <valvefsi/app/block_iteration.h>
#include <valvefsi/app/functionals_writer.h>
#include <valvefsi/app/scene_parameters.h>
#include <valvefsi/core/boundary_names.h>
#include <valvefsi/core/command_line.h>
#include <valvefsi/core/component.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/input_file.h>
#include <valvefsi/core/json_writer.h>
#include <valvefsi/geometry/mesh_factory.h>

#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * A scene: the mesh, the components it names, and the time loop that
   * drives them (doc/design.md section 1). It holds the scene-level objects
   * only; the physics lives in the components.
   */
  template <int dim>
  class Simulation
  {
  public:
    Simulation(const CommandLine &cl, const InputFile &input, MPI_Comm comm);

    /// Declare every parameter of every registered component.
    static void
    declare_parameters(dealii::ParameterHandler &prm, const InputFile &input);

    /// Parse, build the mesh, create and set up the components.
    void
    setup();

    /// (component name, what it builds and how it runs) in scene order,
    /// after setup(); not collective
    std::vector<std::pair<std::string, std::string>>
    component_descriptions() const;

    /**
     * Write the scene's mesh (after its refinement) to the Gmsh file
     * @p file with its material ids, and the boundary ids of its faces, as
     * Source = file reads them back; curved manifolds are not written. One
     * MPI rank only.
     */
    void
    write_mesh(const std::string &file) const;

    /// Run the scene; returns an ExitCode and writes run.json.
    int
    run();

  private:
    /// How the run ends: status of run.json and exit code.
    struct RunStatus
    {
      std::string status  = "completed";
      std::string message = "";
      int         code    = exit_completed;

      void
      diverged(const std::string &why)
      {
        status  = "diverged";
        message = why;
        code    = exit_diverged;
      }
    };

    /// Create the output directory and functionals.csv (collective).
    void
    open_outputs();

    /// One solve of every component (Time/Mode = steady).
    void
    run_steady(RunStatus &status);

    /// The time loop: per step the block iteration (BlockIteration), then
    /// accept or reject, functionals, progress line, field output.
    void
    run_transient(RunStatus &status);

    /// The step after the last accepted one, of size @p dt (adaptive) or
    /// ending at t0 + n dt (fixed).
    TimeStepInfo
    next_step(const unsigned int      n,
              const double            dt,
              const unsigned int      n_steps,
              const GeneralizedAlpha &scheme) const;

    /**
     * Adaptive time stepping, after a step's solve (@p solved, else the
     * reason @p failure): decide from the components' error estimates;
     * true if the step was rejected (the components reset) and is to be
     * retried with the new @p dt. Otherwise @p dt becomes the next step's
     * size.
     */
    bool
    retry_smaller(const TimeStepInfo &step,
                  const bool          solved,
                  const std::string  &failure,
                  double             &dt);

    /// The progress line of an accepted step.
    void
    print_progress(const TimeStepInfo                          &step,
                   const typename BlockIteration<dim>::Outcome &outcome,
                   const unsigned int                           n_steps,
                   const unsigned int                           last_step,
                   const double                                 step_time,
                   const double                                 elapsed);

    /// Field output of every component (nothing for Output/Format = none).
    void
    write_fields(const unsigned int index, const std::string &suffix);

    /// Collective: gathers DoFs, timings, memory over all ranks.
    void
    write_run_json(const std::string &status, const std::string &message);

    /// The part of run.json every rank knows without communication.
    JsonObject
    run_summary(const std::string &status, const std::string &message) const;

    JsonObject
    final_functionals_json() const;

    /// Not collective (after an exception that may be local to a rank).
    void
    write_run_json_local(const std::string &status, const std::string &message);

    void
    record(const TimeStepInfo &step);

    /// coupling passes and relative coupled residual of the last step
    /// (columns of functionals.csv when Scene/Coupling/Iterations > 1)
    unsigned int last_passes           = 0;
    double       last_coupled_residual = 0;

    const CommandLine &cl;
    const InputFile   &input;
    MPI_Comm           comm;
    bool               is_root;

    dealii::ParameterHandler       prm;
    SceneParameters                scene;
    MeshParameters                 mesh_params;
    TimeParameters                 time_params;
    ExpressionConstants            constants;
    std::unique_ptr<BoundaryNames> boundary_names;

    std::unique_ptr<dealii::parallel::DistributedTriangulationBase<dim>>
                                                 triangulation;
    dealii::TimerOutput                          timer;
    std::unique_ptr<SceneContext<dim>>           context;
    std::vector<std::unique_ptr<Component<dim>>> components;
    std::unique_ptr<FunctionalsWriter>           functionals_writer;

    dealii::Timer      wall_timer;
    unsigned int       steps_done           = 0;
    double             current_time         = 0;
    unsigned long      nonlinear_iterations = 0;
    unsigned long long coupling_passes      = 0;
    unsigned long      linear_iterations    = 0;
    /// adaptive time stepping: counts, the last estimate, the step range
    unsigned int rejected_steps       = 0;
    unsigned int steps_over_tolerance = 0;
    double       last_error           = -1;
    double       min_dt_taken         = std::numeric_limits<double>::max();
    double       max_dt_taken         = 0;
  };

  /// Print every parameter (with the values of @p input) to stdout.
  template <int dim>
  void
  print_parameters(const InputFile &input);

  /// Run (or validate) the scene of @p input; returns an ExitCode.
  template <int dim>
  int
  run_scene(const CommandLine &cl, const InputFile &input, MPI_Comm comm);
} // namespace valvefsi

#endif
