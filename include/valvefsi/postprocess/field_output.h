#ifndef valvefsi_postprocess_field_output_h
#define valvefsi_postprocess_field_output_h

#include <deal.II/base/data_out_base.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_vector.h>

#include <valvefsi/core/output_format.h>

#include <string>
#include <utility>
#include <vector>

namespace valvefsi
{
  /**
   * Field output of one component: VTU pieces with a PVTU record per output
   * and a PVD time series ("vtu"), or one HDF5 file per output with an XDMF
   * time series ("xdmf"); curved cells of high-order mappings are
   * subdivided. Both open in ParaView.
   */
  template <int dim>
  class FieldOutput
  {
  public:
    FieldOutput(const std::string &directory,
                const std::string &basename,
                const OutputFormat format,
                MPI_Comm           comm);

    /**
     * Write the fields of @p vector (names per component, a name repeated
     * dim times is a vector field) at @p time.
     */
    void
    write(const dealii::Mapping<dim>                  &mapping,
          const dealii::DoFHandler<dim>               &dof_handler,
          const dealii::TrilinosWrappers::MPI::Vector &vector,
          const std::vector<std::string>              &names,
          const unsigned int                           index,
          const double                                 time,
          const std::string                           &suffix = "");

  private:
    std::string                                 directory;
    std::string                                 basename;
    OutputFormat                                format;
    MPI_Comm                                    comm;
    std::vector<std::pair<double, std::string>> pvd_records;
    std::vector<dealii::XDMFEntry>              xdmf_entries;
  };
} // namespace valvefsi

#endif
