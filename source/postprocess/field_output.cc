#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>

#include <valvefsi/postprocess/field_output.h>

#include <fstream>
#include <iomanip>
#include <sstream>

namespace valvefsi
{
  template <int dim>
  FieldOutput<dim>::FieldOutput(const std::string &directory,
                                const std::string &basename,
                                const OutputFormat format,
                                MPI_Comm           comm)
    : directory(directory)
    , basename(basename)
    , format(format)
    , comm(comm)
  {}



  template <int dim>
  void
  FieldOutput<dim>::write(const dealii::Mapping<dim>                  &mapping,
                          const dealii::DoFHandler<dim>               &dofs,
                          const dealii::TrilinosWrappers::MPI::Vector &vector,
                          const std::vector<std::string>              &names,
                          const unsigned int                           index,
                          const double                                 time,
                          const std::string                           &suffix)
  {
    if (format == OutputFormat::none)
      return;
    std::vector<
      dealii::DataComponentInterpretation::DataComponentInterpretation>
      interpretation;
    for (unsigned int i = 0; i < names.size(); ++i)
      {
        const bool vector_part =
          (i + dim <= names.size() && names[i + dim - 1] == names[i]) ||
          (i >= 1 && names[i - 1] == names[i]);
        interpretation.push_back(
          vector_part ?
            dealii::DataComponentInterpretation::component_is_part_of_vector :
            dealii::DataComponentInterpretation::component_is_scalar);
      }

    dealii::DataOut<dim> data_out;
    data_out.attach_dof_handler(dofs);
    data_out.add_data_vector(vector,
                             names,
                             dealii::DataOut<dim>::type_dof_data,
                             interpretation);
    dealii::Vector<float> subdomain(dofs.get_triangulation().n_active_cells());
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        subdomain[cell->active_cell_index()] = cell->subdomain_id();
    data_out.add_data_vector(subdomain, "subdomain");
    const unsigned int degree = dofs.get_fe().degree;
    data_out.build_patches(mapping,
                           degree,
                           dealii::DataOut<dim>::curved_inner_cells);

    const std::string name = basename + suffix;
    if (format == OutputFormat::vtu)
      {
        dealii::DataOutBase::VtkFlags flags;
        flags.time = time;
        data_out.set_flags(flags);
        const std::string pvtu = data_out.write_vtu_with_pvtu_record(
          directory + "/", name, index, comm, 5, 0);
        pvd_records.emplace_back(time, pvtu);
        if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
          {
            std::ofstream pvd(directory + "/" + name + ".pvd");
            dealii::DataOutBase::write_pvd_record(pvd, pvd_records);
          }
      }
    else
      {
        dealii::DataOutBase::DataOutFilter filter(
          dealii::DataOutBase::DataOutFilterFlags(true, true));
        data_out.write_filtered_data(filter);
        std::ostringstream h5;
        h5 << name << "_" << std::setw(5) << std::setfill('0') << index
           << ".h5";
        data_out.write_hdf5_parallel(filter, directory + "/" + h5.str(), comm);
        xdmf_entries.push_back(
          data_out.create_xdmf_entry(filter, h5.str(), time, comm));
        data_out.write_xdmf_file(xdmf_entries,
                                 directory + "/" + name + ".xdmf",
                                 comm);
      }
  }



  template class FieldOutput<2>;
  template class FieldOutput<3>;
} // namespace valvefsi
