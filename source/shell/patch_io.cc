#include <valvefsi/shell/patch_io.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace valvefsi
{
  namespace shell
  {
    namespace
    {
      // Lines without comments and blank lines, with their line numbers.
      std::vector<std::pair<unsigned int, std::string>>
      read_lines(const std::string &filename)
      {
        std::ifstream in(filename);
        if (!in)
          throw std::invalid_argument("cannot open the patch file '" +
                                      filename + "'.");
        std::vector<std::pair<unsigned int, std::string>> lines;
        std::string                                       line;
        unsigned int                                      n = 0;
        while (std::getline(in, line))
          {
            ++n;
            const auto c = line.find('#');
            if (c != std::string::npos)
              line = line.substr(0, c);
            if (line.find_first_not_of(" \t\r") != std::string::npos)
              lines.emplace_back(n, line);
          }
        return lines;
      }

      std::vector<double>
      numbers(const std::string &text,
              const std::string &filename,
              const unsigned int line)
      {
        std::istringstream  in(text);
        std::vector<double> v;
        std::string         s;
        while (in >> s)
          {
            try
              {
                std::size_t pos = 0;
                v.push_back(std::stod(s, &pos));
                if (pos != s.size())
                  throw std::invalid_argument("");
              }
            catch (...)
              {
                throw std::invalid_argument(filename + ":" +
                                            std::to_string(line) + ": '" + s +
                                            "' is not a number.");
              }
          }
        return v;
      }

      std::string
      where(const std::string &filename, const unsigned int line)
      {
        return filename + ":" + std::to_string(line) + ": ";
      }
    } // namespace



    std::vector<NurbsPatch>
    read_patch_file(const std::string &filename)
    {
      const auto              lines = read_lines(filename);
      std::vector<NurbsPatch> patches;
      std::size_t             k      = 0;
      auto                    expect = [&](const std::string &keyword) {
        if (k >= lines.size())
          throw std::invalid_argument(filename + ": the file ends where '" +
                                      keyword + "' was expected.");
        std::istringstream in(lines[k].second);
        std::string        word;
        in >> word;
        if (word != keyword)
          throw std::invalid_argument(where(filename, lines[k].first) +
                                      "expected '" + keyword + "', found '" +
                                      word + "'.");
        std::string rest;
        std::getline(in, rest);
        return rest;
      };
      // the line number of item k (or of the last line, past the end)
      auto line_of = [&](const std::size_t i) {
        return i < lines.size() ? lines[i].first :
                                  (lines.empty() ? 0 : lines.back().first);
      };
      while (k < lines.size())
        {
          std::string name = expect("patch");
          name.erase(0, name.find_first_not_of(" \t"));
          ++k;
          const std::string deg_text = expect("degrees");
          const auto        deg      = numbers(deg_text, filename, line_of(k));
          if (deg.size() != 2 || deg[0] != std::floor(deg[0]) ||
              deg[1] != std::floor(deg[1]) || deg[0] < 1 || deg[1] < 1)
            throw std::invalid_argument(where(filename, line_of(k)) +
                                        "'degrees' needs two integers of at "
                                        "least 1.");
          ++k;
          std::array<KnotVector, 2> kv;
          for (unsigned int d = 0; d < 2; ++d)
            {
              const std::string  text  = expect(d == 0 ? "knots_u" : "knots_v");
              const unsigned int line  = line_of(k);
              const auto         knots = numbers(text, filename, line);
              try
                {
                  kv[d] = KnotVector(static_cast<unsigned int>(deg[d]), knots);
                }
              catch (const std::invalid_argument &e)
                {
                  throw std::invalid_argument(where(filename, line) + e.what());
                }
              ++k;
            }
          const std::string  ctext = expect("control_points");
          const unsigned int cline = line_of(k);
          const auto         n     = numbers(ctext, filename, cline);
          ++k;
          if (n.size() != 2 || n[0] != kv[0].n_functions() ||
              n[1] != kv[1].n_functions())
            throw std::invalid_argument(
              where(filename, cline) + "the knot vectors need " +
              std::to_string(kv[0].n_functions()) + " x " +
              std::to_string(kv[1].n_functions()) + " control points.");
          std::vector<dealii::Point<3>> P;
          std::vector<double>           W;
          for (unsigned int i = 0; i < n[0] * n[1]; ++i, ++k)
            {
              if (k >= lines.size())
                throw std::invalid_argument(filename +
                                            ": the file ends inside the "
                                            "control points of patch '" +
                                            name + "'.");
              const auto x = numbers(lines[k].second, filename, lines[k].first);
              if (x.size() != 4)
                throw std::invalid_argument(where(filename, lines[k].first) +
                                            "a control point needs 4 numbers "
                                            "(x y z w).");
              P.emplace_back(x[0], x[1], x[2]);
              W.push_back(x[3]);
            }
          expect("end");
          ++k;
          try
            {
              patches.emplace_back(kv, P, W, name);
            }
          catch (const std::invalid_argument &e)
            {
              throw std::invalid_argument(filename + ": patch '" + name +
                                          "': " + e.what());
            }
        }
      if (patches.empty())
        throw std::invalid_argument("the patch file '" + filename +
                                    "' contains no patch.");
      return patches;
    }



    NurbsPatch
    read_smesh_file(const std::string &filename)
    {
      const auto lines = read_lines(filename);
      if (lines.size() < 5)
        throw std::invalid_argument("'" + filename +
                                    "' is too short for an smesh file.");
      const auto nsd = numbers(lines[0].second, filename, lines[0].first);
      if (nsd.size() != 1 || nsd[0] != 3)
        throw std::invalid_argument(where(filename, lines[0].first) +
                                    "the space dimension must be 3.");
      const auto deg = numbers(lines[1].second, filename, lines[1].first);
      const auto n   = numbers(lines[2].second, filename, lines[2].first);
      if (deg.size() != 2 || n.size() != 2 || deg[0] < 1 || deg[1] < 1 ||
          deg[0] != std::floor(deg[0]) || deg[1] != std::floor(deg[1]))
        throw std::invalid_argument(where(filename, lines[1].first) +
                                    "a surface patch needs two integer degrees "
                                    "of at least 1 and two control-point "
                                    "counts.");
      std::array<KnotVector, 2> kv;
      for (unsigned int d = 0; d < 2; ++d)
        {
          const auto &l     = lines[3 + d];
          auto        knots = numbers(l.second, filename, l.first);
          // tIGAr normalizes nothing; we keep the knots as given
          try
            {
              kv[d] = KnotVector(static_cast<unsigned int>(deg[d]), knots);
            }
          catch (const std::invalid_argument &e)
            {
              throw std::invalid_argument(where(filename, l.first) + e.what());
            }
          if (kv[d].n_functions() != n[d])
            throw std::invalid_argument(
              where(filename, l.first) + "the knot vector gives " +
              std::to_string(kv[d].n_functions()) + " functions, line 3 says " +
              std::to_string(static_cast<int>(n[d])) + ".");
        }
      const unsigned int ncp = kv[0].n_functions() * kv[1].n_functions();
      if (lines.size() < 5 + ncp)
        throw std::invalid_argument("'" + filename + "' has fewer than the " +
                                    std::to_string(ncp) +
                                    " control-point rows it needs.");
      std::vector<dealii::Point<3>> P;
      std::vector<double>           W;
      for (unsigned int i = 0; i < ncp; ++i)
        {
          const auto &l = lines[5 + i];
          const auto  x = numbers(l.second, filename, l.first);
          if (x.size() != 4)
            throw std::invalid_argument(where(filename, l.first) +
                                        "a control point needs 4 numbers "
                                        "(x y z w).");
          P.emplace_back(x[0], x[1], x[2]);
          W.push_back(x[3]);
        }
      return NurbsPatch(kv, P, W, filename);
    }



    void
    write_patches(std::ostream &out, const std::vector<NurbsPatch> &patches)
    {
      out << std::setprecision(17);
      for (const auto &p : patches)
        {
          out << "patch " << p.name() << "\n";
          out << "degrees " << p.knots(0).degree() << " " << p.knots(1).degree()
              << "\n";
          for (unsigned int d = 0; d < 2; ++d)
            {
              out << (d == 0 ? "knots_u" : "knots_v");
              for (const double t : p.knots(d).knots())
                out << " " << t;
              out << "\n";
            }
          out << "control_points " << p.n_control_points(0) << " "
              << p.n_control_points(1) << "\n";
          for (unsigned int k = 0; k < p.n_control_points(); ++k)
            out << p.control_points()[k] << " " << p.weights()[k] << "\n";
          out << "end\n";
        }
    }
  } // namespace shell
} // namespace valvefsi
