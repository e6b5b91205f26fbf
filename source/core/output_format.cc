#include <deal.II/base/exceptions.h>

#include <valvefsi/core/output_format.h>

namespace valvefsi
{
  OutputFormat
  parse_output_format(const std::string &name)
  {
    if (name == "none")
      return OutputFormat::none;
    if (name == "xdmf")
      return OutputFormat::xdmf;
    Assert(name == "vtu",
           dealii::ExcMessage("The pattern of Output/Format admits only vtu, "
                              "xdmf and none, not <" +
                              name + ">."));
    return OutputFormat::vtu;
  }
} // namespace valvefsi
