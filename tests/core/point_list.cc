// parse_point and parse_point_list: the coordinates and names of good input
// (named points, default names, pairs separated by '|', empty items), and
// every kind of bad input raising an InputError whose message names the
// section and the entry ("[section] entry: ...") and quotes the culprit.

#include <valvefsi/core/input_error.h>
#include <valvefsi/core/point_list.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace
{
  bool ok = true;

  void
  check(const std::string &what, const bool pass)
  {
    ok = ok && pass;
    std::cout << (pass ? "PASS " : "FAIL ") << what << std::endl;
  }

  bool
  close(const double a, const double b)
  {
    return std::abs(a - b) < 1e-14;
  }

  /// @p f must throw an InputError with "[S] E:" and every one of @p words.
  void
  expect_error(const std::string              &what,
               const std::function<void()>    &f,
               const std::vector<std::string> &words)
  {
    try
      {
        f();
        check(what + " (accepted)", false);
      }
    catch (const valvefsi::InputError &e)
      {
        const std::string message = e.what();
        bool              pass    = message.find("[S] E: ") == 0;
        for (const auto &w : words)
          pass = pass && message.find(w) != std::string::npos;
        check(what + ": " + message, pass);
      }
  }
} // namespace

int
main()
{
  using valvefsi::parse_point;
  using valvefsi::parse_point_list;

  // good input
  {
    const auto p = parse_point<2>(" 0.5, -2e-3 ", "S", "E");
    check("point", close(p[0], 0.5) && close(p[1], -2e-3));
    const auto q = parse_point<3>("1, 2, 3", "S", "E");
    check("3D point", close(q[0], 1) && close(q[1], 2) && close(q[2], 3));
  }
  {
    const auto list =
      parse_point_list<2>("A: 0.6, 0.2; B : 0.15,0.2;", "S", "E");
    check("two named points", list.size() == 2);
    check("names", list[0].name == "A" && list[1].name == "B");
    check("coordinates",
          list[0].points.size() == 1 && close(list[0].points[0][0], 0.6) &&
            close(list[0].points[0][1], 0.2) &&
            close(list[1].points[0][0], 0.15));
  }
  {
    const auto list =
      parse_point_list<2>("0, 1; mid: 1, 0.5; 2, 3", "S", "E", 1, "p_");
    check("default names count unnamed items only",
          list.size() == 3 && list[0].name == "p_1" && list[1].name == "mid" &&
            list[2].name == "p_2");
    check("default-named coordinates", close(list[2].points[0][1], 3));
  }
  {
    const auto list = parse_point_list<2>(
      "dp: 0.15, 0.2 | 0.25, 0.2; 0, 0 | 1, 1", "S", "E", 2, "dp_");
    check("pairs",
          list.size() == 2 && list[0].points.size() == 2 &&
            close(list[0].points[1][0], 0.25) && list[1].name == "dp_1" &&
            close(list[1].points[1][1], 1));
  }
  {
    const auto list =
      parse_point_list<3>("inner: 1, 0, 0.25; outer: 1.3, 0, 0.25", "S", "E");
    check("3D list",
          list.size() == 2 && close(list[1].points[0][0], 1.3) &&
            close(list[1].points[0][2], 0.25));
    check("empty list", parse_point_list<3>("", "S", "E").empty());
  }

  // bad input
  expect_error("point: too few coordinates",
               [] { parse_point<3>("1, 2", "S", "E"); },
               {"3 coordinates", "'1, 2'"});
  expect_error("point: not a number",
               [] { parse_point<2>("1, y", "S", "E"); },
               {"'y'", "not a number"});
  expect_error("point: trailing characters",
               [] { parse_point<2>("1, 2.5abc", "S", "E"); },
               {"'2.5abc'", "not a number"});
  expect_error("point: not finite",
               [] { parse_point<2>("inf, 0", "S", "E"); },
               {"'inf'", "not a number"});
  expect_error("list: point without coordinates",
               [] { parse_point_list<2>("A: 0.6", "S", "E"); },
               {"'A'", "2 coordinates", "has 1"});
  expect_error("list: missing name",
               [] { parse_point_list<2>("0.6, 0.2", "S", "E"); },
               {"name: x, y", "'0.6, 0.2'"});
  expect_error("list: empty name",
               [] { parse_point_list<2>("A: 1, 2; : 0.6, 0.2", "S", "E"); },
               {"name before ':'"});
  expect_error("list: name used twice",
               [] { parse_point_list<2>("A: 1, 2; A: 0.6, 0.2", "S", "E"); },
               {"'A'", "two points"});
  expect_error("list: one point expected",
               [] { parse_point_list<2>("A: 1, 2 | 3, 4", "S", "E", 1, "p_"); },
               {"one point", "'A: 1, 2 | 3, 4'"});
  expect_error("list: two points expected",
               [] { parse_point_list<2>("dp: 1, 2", "S", "E", 2, "dp_"); },
               {"2 points separated by '|'", "'dp: 1, 2'"});
  expect_error("list: coordinate not a number",
               [] { parse_point_list<2>("A: 1, 2; B: 1, z", "S", "E"); },
               {"'z'", "not a number"});

  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
