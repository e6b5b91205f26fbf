#ifndef valvefsi_app_scene_parameters_h
#define valvefsi_app_scene_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <valvefsi/core/output_format.h>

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
    OutputFormat             output_format       = OutputFormat::vtu;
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
} // namespace valvefsi

#endif
