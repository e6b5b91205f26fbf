#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/input_file.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace valvefsi
{
  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto b = s.find_first_not_of(" \t\r\n");
      if (b == std::string::npos)
        return "";
      const auto e = s.find_last_not_of(" \t\r\n");
      return s.substr(b, e - b + 1);
    }

    // Remove a comment: '#' starts one unless escaped as "\#" (deal.II's
    // rule).
    std::string
    strip_comment(const std::string &line)
    {
      std::string out;
      for (std::size_t i = 0; i < line.size(); ++i)
        {
          if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '#')
            {
              out += '#';
              ++i;
            }
          else if (line[i] == '#')
            break;
          else
            out += line[i];
        }
      return out;
    }

    bool
    starts_with_word(const std::string &line, const std::string &word)
    {
      return line.size() >= word.size() &&
             line.compare(0, word.size(), word) == 0 &&
             (line.size() == word.size() || line[word.size()] == ' ' ||
              line[word.size()] == '\t');
    }
  } // namespace



  bool
  ends_with(const std::string &name, const std::string &suffix)
  {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) ==
             0;
  }



  std::vector<std::string>
  split_path(const std::string &path)
  {
    std::vector<std::string> parts;
    std::string              current;
    for (const char c : path)
      {
        if (c == '/')
          {
            if (!trim(current).empty())
              parts.push_back(trim(current));
            current.clear();
          }
        else
          current += c;
      }
    if (!trim(current).empty())
      parts.push_back(trim(current));
    return parts;
  }



  std::string
  join_path(const std::vector<std::string> &path)
  {
    std::string out;
    for (const auto &p : path)
      out += (out.empty() ? "" : "/") + p;
    return out;
  }



  InputFile::InputFile(const std::string              &filename,
                       const std::vector<std::string> &overrides)
    : file_name(filename)
  {
    if (!filename.empty())
      read_file(filename);
    for (const auto &o : overrides)
      add_override(o);
  }



  const std::string &
  InputFile::filename() const
  {
    return file_name;
  }



  std::string
  InputFile::directory() const
  {
    const auto slash = file_name.find_last_of('/');
    return slash == std::string::npos ? "." : file_name.substr(0, slash);
  }



  std::string
  resolve_path(const std::string &name, const std::string &base_directory)
  {
    if (name.empty() || name[0] == '/')
      return name;
    const std::string candidate = base_directory + "/" + name;
    if (std::ifstream(candidate).good())
      return candidate;
    return name;
  }



  void
  InputFile::read_file(const std::string &filename)
  {
    std::ifstream in(filename);
    if (!in)
      throw InputError("cannot open the parameter file '" + filename + "'.");

    std::vector<std::string> section;
    std::vector<unsigned>    section_lines;
    std::string              raw;
    unsigned int             line_no = 0;
    while (std::getline(in, raw))
      {
        ++line_no;
        const unsigned int first_line = line_no;
        std::string        line       = strip_comment(raw);
        // Continuation lines: a trailing backslash joins the next line.
        while (!trim(line).empty() && trim(line).back() == '\\')
          {
            line = trim(line);
            line.pop_back();
            line = trim(line);
            std::string next;
            if (!std::getline(in, next))
              break;
            ++line_no;
            line += " " + trim(strip_comment(next));
          }
        line = trim(line);
        if (line.empty())
          continue;

        const std::string where = filename + ":" + std::to_string(first_line);
        if (starts_with_word(line, "subsection"))
          {
            const std::string name = trim(line.substr(10));
            if (name.empty())
              throw InputError(where + ": 'subsection' without a name.");
            section.push_back(name);
            section_lines.push_back(first_line);
          }
        else if (line == "end")
          {
            if (section.empty())
              throw InputError(where +
                               ": 'end' without a matching 'subsection'.");
            section.pop_back();
            section_lines.pop_back();
          }
        else if (starts_with_word(line, "set"))
          {
            const std::string rest = line.substr(3);
            const auto        eq   = rest.find('=');
            if (eq == std::string::npos)
              throw InputError(where + ": expected 'set <entry> = <value>'" +
                               " but found '" + line + "'.");
            Assignment a;
            a.section = section;
            a.entry   = trim(rest.substr(0, eq));
            a.value   = trim(rest.substr(eq + 1));
            a.origin  = where;
            if (a.entry.empty())
              throw InputError(where + ": 'set' without an entry name.");
            entries.push_back(a);
          }
        else if (starts_with_word(line, "include"))
          {
            std::string inc = trim(line.substr(7));
            // Relative includes are relative to the including file.
            if (!inc.empty() && inc[0] != '/')
              {
                const auto slash = filename.find_last_of('/');
                if (slash != std::string::npos)
                  inc = filename.substr(0, slash + 1) + inc;
              }
            const auto                       saved = section;
            static thread_local unsigned int depth = 0;
            if (depth >= 16)
              throw InputError(where + ": 'include' nested more than 16 "
                                       "deep (does a file include itself?).");
            ++depth;
            InputFile included;
            try
              {
                included = InputFile(inc, {});
              }
            catch (...)
              {
                --depth;
                throw;
              }
            --depth;
            for (auto a : included.entries)
              {
                a.section.insert(a.section.begin(), saved.begin(), saved.end());
                entries.push_back(a);
              }
          }
        else
          throw InputError(where + ": cannot read the line '" + line +
                           "' (expected 'subsection <name>', 'end', " +
                           "'set <entry> = <value>' or 'include <file>').");
      }
    if (!section.empty())
      throw InputError(filename + ":" + std::to_string(section_lines.back()) +
                       ": subsection '" + join_path(section) +
                       "' is not closed by 'end'.");
  }



  void
  InputFile::add_override(const std::string &text)
  {
    const auto eq = text.find('=');
    if (eq == std::string::npos)
      throw InputError("--set \"" + text +
                       "\": expected \"Section/Subsection/Entry=value\".");
    auto path = split_path(text.substr(0, eq));
    if (path.empty())
      throw InputError("--set \"" + text + "\": the entry name is empty.");
    Assignment a;
    a.entry = path.back();
    path.pop_back();
    a.section = path;
    a.value   = trim(text.substr(eq + 1));
    a.origin  = "--set \"" + text + "\"";
    entries.push_back(a);
  }



  std::string
  InputFile::lookup(const std::string &path,
                    const std::string &default_value) const
  {
    auto parts = split_path(path);
    if (parts.empty())
      return default_value;
    const std::string entry = parts.back();
    parts.pop_back();
    std::string value = default_value;
    for (const auto &a : entries)
      if (a.section == parts && a.entry == entry)
        value = a.value;
    return value;
  }



  void
  InputFile::apply_to(dealii::ParameterHandler &prm) const
  {
    for (const auto &a : entries)
      {
        const std::string section = join_path(a.section);
        if (!a.section.empty() && !prm.subsection_path_exists(a.section))
          {
            // Find the first part of the path that does not exist.
            std::vector<std::string> prefix;
            for (const auto &part : a.section)
              {
                prefix.push_back(part);
                if (!prm.subsection_path_exists(prefix))
                  break;
              }
            const std::string bad = prefix.back();
            prefix.pop_back();
            throw InputError(
              a.origin + ": there is no subsection '" + bad + "'" +
              (prefix.empty() ? std::string(" at the top level") :
                                " in subsection '" + join_path(prefix) + "'") +
              " (valvefsi --print-parameters lists all).");
          }
        for (const auto &s : a.section)
          prm.enter_subsection(s);
        try
          {
            prm.set(a.entry, a.value);
          }
        catch (const std::exception &e)
          {
            for (unsigned int i = 0; i < a.section.size(); ++i)
              prm.leave_subsection();
            const auto *deal_exc =
              dynamic_cast<const dealii::ExceptionBase *>(&e);
            if (deal_exc != nullptr &&
                std::string(deal_exc->get_exc_name())
                    .find("ExcEntryUndeclared") != std::string::npos)
              throw InputError(a.origin + ": [" +
                               (section.empty() ? "top level" : section) +
                               "] there is no entry '" + a.entry +
                               "' (valvefsi --print-parameters lists all).");
            throw InputError(a.origin + ": [" + section + "] " + a.entry +
                             " = '" + a.value +
                             "' is not valid: " + one_line_message(e));
          }
        for (unsigned int i = 0; i < a.section.size(); ++i)
          prm.leave_subsection();
      }
  }



  const std::vector<Assignment> &
  InputFile::assignments() const
  {
    return entries;
  }
} // namespace valvefsi
