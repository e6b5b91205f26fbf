#ifndef valvefsi_core_command_line_h
#define valvefsi_core_command_line_h

#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * The command-line contract (doc/design.md):
   *   valvefsi [--set "Section/Entry=value"]... [--output-dir DIR] FILE.prm
   *   valvefsi --print-parameters [FILE.prm]
   *   valvefsi --validate FILE.prm
   *   valvefsi --write-mesh MESH.msh FILE.prm
   */
  struct CommandLine
  {
    std::string              parameter_file;
    std::vector<std::string> overrides;
    std::string              output_dir;
    std::string              write_mesh; ///< --write-mesh: the .msh file
    bool                     print_parameters = false;
    bool                     validate_only    = false;
    bool                     help             = false;

    /// Throws InputError for unknown options or missing arguments.
    static CommandLine
    parse(int argc, char **argv);

    static std::string
    usage();
  };
} // namespace valvefsi

#endif
