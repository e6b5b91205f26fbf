#ifndef valvefsi_core_output_format_h
#define valvefsi_core_output_format_h

#include <string>

namespace valvefsi
{
  /**
   * Output/Format: the field output of every component. Translated from the
   * .prm once (parse_output_format()); the writers and components compare
   * this enum, never the string.
   */
  enum class OutputFormat
  {
    none, ///< no field output
    vtu,  ///< VTU pieces + PVTU + PVD
    xdmf  ///< HDF5 + XDMF
  };

  /// "vtu", "xdmf" or "none" (the pattern of Output/Format) to the enum.
  OutputFormat
  parse_output_format(const std::string &name);
} // namespace valvefsi

#endif
