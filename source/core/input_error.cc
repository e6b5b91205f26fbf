#include <deal.II/base/exceptions.h>

#include <valvefsi/core/input_error.h>

#include <sstream>

namespace valvefsi
{
  InputError::InputError(const std::string &message)
    : std::runtime_error(message)
  {}



  InputError::InputError(const std::string &section,
                         const std::string &entry,
                         const std::string &message)
    : std::runtime_error("[" + section + "] " + entry + ": " + message)
  {}



  void
  check_input(const bool         condition,
              const std::string &section,
              const std::string &entry,
              const std::string &message)
  {
    if (!condition)
      throw InputError(section, entry, message);
  }



  double
  parse_auto_or_positive(const std::string &text,
                         const double       automatic,
                         const std::string &section,
                         const std::string &entry)
  {
    if (text == "auto")
      return automatic;
    const std::string expected =
      "expected 'auto' or a positive number, not '" + text + "'.";
    double value = 0;
    try
      {
        std::size_t pos = 0;
        value           = std::stod(text, &pos);
        check_input(pos == text.size(), section, entry, expected);
      }
    catch (const std::invalid_argument &)
      {
        throw InputError(section, entry, expected);
      }
    catch (const std::out_of_range &)
      {
        throw InputError(section, entry, expected);
      }
    check_input(value > 0, section, entry, expected);
    return value;
  }



  std::string
  one_line_message(const std::exception &exc)
  {
    const std::string text = exc.what();
    std::string       body = text;

    // deal.II exceptions: keep what follows "Additional information:" up to
    // the stack trace.
    const std::string marker = "Additional information:";
    const auto        begin  = text.find(marker);
    if (begin != std::string::npos)
      {
        body           = text.substr(begin + marker.size());
        const auto end = body.find("Stacktrace:");
        if (end != std::string::npos)
          body = body.substr(0, end);
        const auto dashes = body.find("-----");
        if (dashes != std::string::npos)
          body = body.substr(0, dashes);
      }
    else if (text.find("An error occurred in line") != std::string::npos)
      {
        // An exception without additional information: use the violated
        // condition.
        const std::string cond = "The violated condition was:";
        const auto        c    = text.find(cond);
        if (c != std::string::npos)
          body = "internal check failed: " + text.substr(c + cond.size());
      }

    // Collapse all white space to single blanks.
    std::ostringstream out;
    bool               blank = false;
    for (const char ch : body)
      {
        if (ch == '\n' || ch == '\t' || ch == ' ' || ch == '\r')
          blank = true;
        else
          {
            if (blank && out.tellp() > 0)
              out << ' ';
            blank = false;
            out << ch;
          }
      }
    return out.str();
  }
} // namespace valvefsi
