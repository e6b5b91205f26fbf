#ifndef valvefsi_app_functionals_writer_h
#define valvefsi_app_functionals_writer_h

#include <deal.II/base/mpi.h>

#include <valvefsi/core/component.h>

#include <fstream>
#include <string>

namespace valvefsi
{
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
} // namespace valvefsi

#endif
