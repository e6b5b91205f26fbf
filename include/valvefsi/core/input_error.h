#ifndef valvefsi_core_input_error_h
#define valvefsi_core_input_error_h

#include <stdexcept>
#include <string>

namespace valvefsi
{
  /**
   * An error in the user's input: a parameter file, a command-line option,
   * or a file a parameter points to. The message is one line, names the
   * parameter (section path and entry) and says what was expected. The
   * executable prints it and exits with a non-zero code; it never aborts.
   */
  class InputError : public std::runtime_error
  {
  public:
    /// A message that already contains all context.
    explicit InputError(const std::string &message);

    /**
     * A message about the entry @p entry in subsection @p section (a path
     * like "Fluid/Boundary conditions/inflow").
     */
    InputError(const std::string &section,
               const std::string &entry,
               const std::string &message);
  };

  /**
   * Throw an InputError about @p section / @p entry unless @p condition holds.
   */
  void
  check_input(const bool         condition,
              const std::string &section,
              const std::string &entry,
              const std::string &message);

  /**
   * The value of an entry that takes 'auto' or a positive number:
   * @p automatic for 'auto', else the number; anything else is an
   * InputError about @p section / @p entry.
   */
  double
  parse_auto_or_positive(const std::string &text,
                         const double       automatic,
                         const std::string &section,
                         const std::string &entry);

  /**
   * Reduce a deal.II exception text (which spans many lines, with the
   * location in deal.II's sources and a stack trace) to the one-line
   * "Additional information" it carries.
   */
  std::string
  one_line_message(const std::exception &exc);
} // namespace valvefsi

#endif
