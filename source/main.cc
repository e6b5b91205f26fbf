// ValveFSI: the executable. Everything happens in the library; main only
// reads the command line, pre-parses the dimension and reports errors.

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <valvefsi/app/simulation.h>
#include <valvefsi/core/command_line.h>
#include <valvefsi/core/input_error.h>
#include <valvefsi/core/input_file.h>

#include <cstdlib>
#include <iostream>

namespace
{
  /**
   * A process started without mpirun is an Open MPI singleton. Its default
   * start (a private runtime daemon and the UCX point-to-point layer) costs
   * 0.38 s, ten times the rest of MPI_Init; a singleton talks to nobody, so
   * it starts isolated with the ob1 layer (0.04 s). Runs under mpirun and
   * values the user set are left alone.
   */
  void
  prepare_singleton_start()
  {
    for (const char *launched :
         {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
      if (std::getenv(launched) != nullptr)
        return;
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    setenv("OMPI_MCA_pml", "ob1", 0);
  }
} // namespace

int
main(int argc, char **argv)
{
  prepare_singleton_start();
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::deal_II_exceptions::disable_abort_on_exception();
  const bool root =
    dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  std::string prefix = "valvefsi: error: ";
  try
    {
      const auto cl = valvefsi::CommandLine::parse(argc, argv);
      if (cl.help)
        {
          if (root)
            std::cout << valvefsi::CommandLine::usage();
          return valvefsi::exit_completed;
        }
      const valvefsi::InputFile input(cl.parameter_file, cl.overrides);
      if (!cl.parameter_file.empty())
        prefix += cl.parameter_file + ": ";
      const std::string dim_text = input.lookup("Scene/Dimension", "2");
      if (dim_text != "2" && dim_text != "3")
        throw valvefsi::InputError("Scene",
                                   "Dimension",
                                   "expected 2 or 3, not '" + dim_text + "'.");
      const int dim = dim_text == "2" ? 2 : 3;

      if (cl.print_parameters)
        {
          if (root)
            {
              if (dim == 2)
                valvefsi::print_parameters<2>(input);
              else
                valvefsi::print_parameters<3>(input);
            }
          return valvefsi::exit_completed;
        }
      return dim == 2 ? valvefsi::run_scene<2>(cl, input, MPI_COMM_WORLD) :
                        valvefsi::run_scene<3>(cl, input, MPI_COMM_WORLD);
    }
  catch (const valvefsi::InputError &e)
    {
      // Messages about a line of a file already start with "file:line:".
      const std::string what = e.what();
      if (root)
        std::cerr << (what.find(".prm:") != std::string::npos &&
                          what.find(".prm:") < what.find(' ') ?
                        std::string("valvefsi: error: ") :
                        prefix)
                  << what << std::endl;
      return valvefsi::exit_input_error;
    }
  catch (const std::exception &e)
    {
      // A run-time error may have happened on some ranks only: report it
      // from this rank and stop all of them (the others may be waiting in a
      // collective call).
      const unsigned int n =
        dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
      std::cerr << prefix
                << (n > 1 ?
                      "(rank " +
                        std::to_string(dealii::Utilities::MPI::this_mpi_process(
                          MPI_COMM_WORLD)) +
                        ") " :
                      std::string())
                << valvefsi::one_line_message(e) << std::endl;
      if (n > 1)
        MPI_Abort(MPI_COMM_WORLD, valvefsi::exit_error);
      return valvefsi::exit_error;
    }
  catch (...)
    {
      std::cerr << prefix << "unknown exception." << std::endl;
      if (dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) > 1)
        MPI_Abort(MPI_COMM_WORLD, valvefsi::exit_error);
      return valvefsi::exit_error;
    }
}
