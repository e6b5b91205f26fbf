#ifndef valvefsi_core_input_file_h
#define valvefsi_core_input_file_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace valvefsi
{
  /**
   * One "set Entry = value" line of a parameter file (or one --set override
   * from the command line), with where it came from.
   */
  struct Assignment
  {
    std::vector<std::string> section; ///< subsection path, outermost first
    std::string              entry;
    std::string              value;
    std::string              origin; ///< "file.prm:12" or "--set"
  };

  /**
   * A parameter file in deal.II's PRM syntax plus the command-line overrides.
   *
   * The file is read once into a list of assignments. That list serves two
   * purposes: (i) a pre-scan for the few entries that decide which
   * parameters exist at all (the dimension, the boundary names, the
   * components), and (ii) applying the values to a ParameterHandler in
   * which every entry has been declared. Every problem (unknown subsection,
   * unknown entry, value not matching the pattern, unbalanced
   * subsection/end) is reported as an InputError naming the file, line,
   * section and entry.
   */
  class InputFile
  {
  public:
    /// An empty input: all parameters keep their defaults.
    InputFile() = default;

    /**
     * Read @p filename (an empty name means no file). @p overrides are
     * strings "Section/Subsection/Entry=value" from --set.
     */
    InputFile(const std::string              &filename,
              const std::vector<std::string> &overrides);

    /// The file name given to the constructor (may be empty).
    const std::string &
    filename() const;

    /// The directory of the parameter file ("." without a file).
    std::string
    directory() const;

    /**
     * The value the input gives to @p path ("Section/Subsection/Entry"), the
     * last assignment winning, or @p default_value if the input does not
     * set it.
     */
    std::string
    lookup(const std::string &path, const std::string &default_value) const;

    /**
     * Set every assigned value in @p prm. Throws InputError for anything
     * @p prm does not declare or does not accept.
     */
    void
    apply_to(dealii::ParameterHandler &prm) const;

    /// All assignments, file first, then overrides.
    const std::vector<Assignment> &
    assignments() const;

  private:
    void
    read_file(const std::string &filename);

    void
    add_override(const std::string &text);

    std::string             file_name;
    std::vector<Assignment> entries;
  };

  /**
   * Resolve a file name given in a parameter file: absolute names are kept;
   * a relative name is taken relative to @p base_directory (the directory
   * of the parameter file) if such a file exists there, otherwise relative
   * to the working directory.
   */
  std::string
  resolve_path(const std::string &name, const std::string &base_directory);

  /// Whether the file name @p name ends in @p suffix (e.g. ".msh").
  bool
  ends_with(const std::string &name, const std::string &suffix);

  /// Split "a/b/c" at '/' (no empty parts).
  std::vector<std::string>
  split_path(const std::string &path);

  /// Join a section path with '/'.
  std::string
  join_path(const std::vector<std::string> &path);
} // namespace valvefsi

#endif
