#ifndef valvefsi_app_simulation_h
#define valvefsi_app_simulation_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>

#include <valvefsi/core/command_line.h>
#include <valvefsi/core/component.h>
#include <valvefsi/core/expression.h>
#include <valvefsi/core/generalized_alpha.h>
#include <valvefsi/core/input_file.h>
#include <valvefsi/core/json_writer.h>
#include <valvefsi/core/boundary_names.h>
#include <valvefsi/geometry/mesh_factory.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace valvefsi
{
  /// Exit codes of the executable (documented in doc/design.md).
  enum ExitCode : int
  {
    exit_completed   = 0,
    exit_input_error = 1,
    exit_diverged    = 2,
    exit_error       = 3
  };

  /**
   * Subsections "Scene" and "Output": which components run, named
   * constants, where and how results are written.
   */
  struct SceneParameters
  {
    unsigned int             dimension = 2;
    std::vector<std::string> components;
    std::string              constants;
    std::string              output_directory    = "output";
    unsigned int             verbosity           = 1;
    std::string              output_format       = "vtu";
    unsigned int             output_interval     = 1;
    unsigned int             mapping_degree      = 0;
    unsigned int             coupling_iterations = 1;
    double                   coupling_tolerance  = 0;

    static void
    declare_parameters(dealii::ParameterHandler &prm,
                       const std::string        &component_names,
                       const std::string        &component_documentation);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Writes functionals.csv (on rank 0): a header line "step,time,<names>"
   * written with the first row, then one row per call, flushed at once so
   * that nothing is lost if a run stops.
   */
  class FunctionalsWriter
  {
  public:
    FunctionalsWriter(const std::string &filename, MPI_Comm comm);

    void
    write(const unsigned int step, const double time, const FunctionalValues &);

    const FunctionalValues &
    last() const;

  private:
    std::ofstream    out;
    bool             header_written = false;
    FunctionalValues last_values;
    bool             is_root;
  };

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

    /// Run the scene; returns an ExitCode and writes run.json.
    int
    run();

  private:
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

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    dealii::TimerOutput                               timer;
    std::unique_ptr<SceneContext<dim>>                context;
    std::vector<std::unique_ptr<Component<dim>>>      components;
    std::unique_ptr<FunctionalsWriter>                functionals_writer;

    dealii::Timer      wall_timer;
    unsigned int       steps_done           = 0;
    double             current_time         = 0;
    unsigned long      nonlinear_iterations = 0;
    unsigned long long coupling_passes      = 0;
    /// components in the order of their solve_step() calls
    std::vector<Component<dim> *> solve_sequence;
    unsigned long                 linear_iterations = 0;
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
