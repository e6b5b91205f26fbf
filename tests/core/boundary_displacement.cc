// BoundaryDisplacementParameters and BoundaryDisplacementData: the
// per-boundary subsections are declared with the offered types (a type that
// is not offered is rejected by the pattern), parsed into the enum, and
// resolved to boundary ids (fixed and displacement: data, displacement:
// moving, slide, traction); a bad expression is an InputError naming the
// boundary's subsection and the entry.

#include <deal.II/base/parameter_handler.h>

#include <valvefsi/core/boundary_displacement.h>
#include <valvefsi/core/input_error.h>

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
} // namespace

int
main()
{
  using valvefsi::BoundaryDisplacementParameters;
  using Type = BoundaryDisplacementParameters::Type;
  const BoundaryDisplacementParameters::Choices with_traction = {
    {Type::free, Type::fixed, Type::slide, Type::displacement, Type::traction},
    Type::free,
    "type",
    "displacement",
    "traction"};
  const BoundaryDisplacementParameters::Choices without_traction = {
    {Type::fixed, Type::displacement, Type::slide, Type::free},
    Type::fixed,
    "type",
    "displacement",
    ""};
  const valvefsi::BoundaryNames names("a:0, b:1 2, c:3, d:4, e:5", "G", "N");
  const valvefsi::ExpressionConstants constants;

  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Wall");
    BoundaryDisplacementParameters::declare_boundary_subsections(prm,
                                                                 names.names(),
                                                                 with_traction,
                                                                 2);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Wall\n"
                                " subsection Boundary conditions\n"
                                "  subsection b\n"
                                "   set Type = displacement\n"
                                "   set Displacement = 0.1*t; 0\n"
                                "  end\n"
                                "  subsection c\n"
                                "   set Type = slide\n"
                                "  end\n"
                                "  subsection d\n"
                                "   set Type = traction\n"
                                "   set Traction = 0; -1\n"
                                "  end\n"
                                "  subsection e\n"
                                "   set Type = fixed\n"
                                "  end\n"
                                " end\n"
                                "end\n");
    prm.enter_subsection("Wall");
    const auto boundaries =
      BoundaryDisplacementParameters::parse_boundary_subsections(prm,
                                                                 names,
                                                                 with_traction);
    prm.leave_subsection();
    check("one entry per name", boundaries.size() == 5);
    check("default type", boundaries.at("a").type == Type::free);
    check("types",
          boundaries.at("b").type == Type::displacement &&
            boundaries.at("c").type == Type::slide &&
            boundaries.at("d").type == Type::traction &&
            boundaries.at("e").type == Type::fixed);
    check("expression texts",
          boundaries.at("b").displacement == "0.1*t; 0" &&
            boundaries.at("d").traction == "0; -1");

    valvefsi::BoundaryDisplacementData<2> data;
    data.resolve(boundaries, "Wall", names, constants);
    check("displacement data: b (ids 1, 2) and e (id 5)",
          data.displacement.size() == 3 && data.displacement.count(1) == 1 &&
            data.displacement.count(2) == 1 && data.displacement.count(5) == 1);
    check("moving: b",
          data.moving == std::set<dealii::types::boundary_id>{1, 2});
    check("slide: c", data.slide == std::set<dealii::types::boundary_id>{3});
    check("traction: d",
          data.traction.size() == 1 && data.traction.count(4) == 1);
    data.displacement.at(1)->function().set_time(2.0);
    check("displacement value",
          std::abs(
            data.displacement.at(1)->function().value(dealii::Point<2>(), 0) -
            0.2) < 1e-14);
    check("fixed is zero", data.displacement.at(5)->is_zero());

    // a bad expression names the boundary's subsection and the entry
    auto bad                                   = boundaries;
    bad.at("b").displacement                   = "0.1*(t; 0";
    bool                                  pass = false;
    valvefsi::BoundaryDisplacementData<2> other;
    try
      {
        other.resolve(bad, "Wall", names, constants);
      }
    catch (const valvefsi::InputError &e)
      {
        const std::string m = e.what();
        pass = m.find("Wall/Boundary conditions/b") != std::string::npos &&
               m.find("Displacement") != std::string::npos;
        std::cout << "  " << m << std::endl;
      }
    check("bad expression names section and entry", pass);
  }

  {
    // without tractions: no Traction entry, and 'traction' is not a type
    dealii::ParameterHandler prm;
    prm.enter_subsection("Mesh motion");
    BoundaryDisplacementParameters::declare_boundary_subsections(
      prm, names.names(), without_traction, 3);
    prm.leave_subsection();
    bool rejected = false;
    try
      {
        prm.parse_input_from_string("subsection Mesh motion\n"
                                    " subsection Boundary conditions\n"
                                    "  subsection a\n"
                                    "   set Type = traction\n"
                                    "  end\n"
                                    " end\n"
                                    "end\n");
      }
    catch (const std::exception &)
      {
        rejected = true;
      }
    check("a type that is not offered is rejected", rejected);
    prm.enter_subsection("Mesh motion");
    const auto boundaries =
      BoundaryDisplacementParameters::parse_boundary_subsections(
        prm, names, without_traction);
    prm.leave_subsection();
    check("default type fixed", boundaries.at("a").type == Type::fixed);
    valvefsi::BoundaryDisplacementData<3> data;
    data.resolve(boundaries, "Mesh motion", names, constants);
    check("every boundary fixed",
          data.displacement.size() == 6 && data.moving.empty() &&
            data.slide.empty() && data.traction.empty());
  }

  check("type names",
        BoundaryDisplacementParameters::type_name(Type::slide) == "slide" &&
          BoundaryDisplacementParameters::type_name(Type::traction) ==
            "traction");
  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
