#include <deal.II/base/mpi.h>

#include <valvefsi/app/functionals_writer.h>
#include <valvefsi/core/input_error.h>

#include <iomanip>

namespace valvefsi
{
  // ----------------------------------------------------------------------
  // FunctionalsWriter
  // ----------------------------------------------------------------------
  FunctionalsWriter::FunctionalsWriter(const std::string &filename,
                                       MPI_Comm           comm)
    : is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
    bool ok = true;
    if (is_root)
      {
        out.open(filename);
        ok = static_cast<bool>(out);
        out << std::setprecision(12);
      }
    ok = dealii::Utilities::MPI::broadcast(comm, ok, 0);
    if (!ok)
      throw InputError("Scene",
                       "Output directory",
                       "cannot write the file '" + filename + "'.");
  }



  void
  FunctionalsWriter::write(const unsigned int      step,
                           const double            time,
                           const FunctionalValues &values)
  {
    last_values = values;
    if (!is_root)
      return;
    if (!header_written)
      {
        out << "step,time";
        for (const auto &v : values)
          out << "," << v.first;
        out << "\n";
        header_written = true;
      }
    out << step << "," << time;
    for (const auto &v : values)
      out << "," << v.second;
    out << std::endl;
  }



  const FunctionalValues &
  FunctionalsWriter::last() const
  {
    return last_values;
  }
} // namespace valvefsi
