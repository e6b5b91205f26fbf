#include <valvefsi/core/command_line.h>
#include <valvefsi/core/input_error.h>

namespace valvefsi
{
  std::string
  CommandLine::usage()
  {
    return "usage:\n"
           "  valvefsi [--set \"Section/Subsection/Entry=value\"]... "
           "[--output-dir DIR] FILE.prm\n"
           "  valvefsi --print-parameters [FILE.prm]   every entry with "
           "default, pattern and documentation\n"
           "  valvefsi --validate FILE.prm             parse and check the "
           "scene, solve nothing\n"
           "  valvefsi --write-mesh MESH.msh FILE.prm  build the scene's "
           "mesh, write it\n"
           "                                           (Gmsh, with material "
           "and boundary ids), solve nothing\n"
           "  mpirun -np N valvefsi FILE.prm\n";
  }



  CommandLine
  CommandLine::parse(int argc, char **argv)
  {
    CommandLine cl;
    for (int i = 1; i < argc; ++i)
      {
        const std::string arg      = argv[i];
        auto              value_of = [&](const std::string &option) {
          if (i + 1 >= argc)
            throw InputError("the option " + option + " needs a value.\n" +
                             usage());
          return std::string(argv[++i]);
        };
        if (arg == "--set")
          cl.overrides.push_back(value_of(arg));
        else if (arg.rfind("--set=", 0) == 0)
          cl.overrides.push_back(arg.substr(6));
        else if (arg == "--output-dir")
          cl.output_dir = value_of(arg);
        else if (arg.rfind("--output-dir=", 0) == 0)
          cl.output_dir = arg.substr(13);
        else if (arg == "--print-parameters")
          cl.print_parameters = true;
        else if (arg == "--write-mesh")
          cl.write_mesh = value_of(arg);
        else if (arg.rfind("--write-mesh=", 0) == 0)
          cl.write_mesh = arg.substr(13);
        else if (arg == "--validate")
          cl.validate_only = true;
        else if (arg == "--help" || arg == "-h")
          cl.help = true;
        else if (!arg.empty() && arg[0] == '-')
          throw InputError("unknown option '" + arg + "'.\n" + usage());
        else
          {
            if (!cl.parameter_file.empty())
              throw InputError("more than one parameter file given ('" +
                               cl.parameter_file + "' and '" + arg + "').");
            cl.parameter_file = arg;
          }
      }
    if (!cl.help && !cl.print_parameters && cl.parameter_file.empty())
      throw InputError("no parameter file given.\n" + usage());
    return cl;
  }
} // namespace valvefsi
