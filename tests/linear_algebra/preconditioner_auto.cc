// Linear solver/Preconditioner = auto means the same for every component
// (doc/parameters.md): 'ilu' for a steady and 'amg' for a transient problem,
// resolved when the subsection is parsed, so no component can fall through
// to another choice (the wall's 'auto' used to become LU). Explicit choices
// are kept, and the other enums are translated from their .prm strings.

#include <deal.II/base/parameter_handler.h>

#include <valvefsi/linear_algebra/linear_solver.h>

#include <iostream>
#include <string>

namespace
{
  using P = valvefsi::LinearSolverParameters;

  P
  parse(const std::string &default_solver,
        const std::string &entries,
        const bool         steady)
  {
    dealii::ParameterHandler prm;
    prm.enter_subsection("Wall");
    P::declare_parameters(prm, default_solver);
    prm.leave_subsection();
    prm.parse_input_from_string("subsection Wall\n subsection Linear solver\n" +
                                entries + " end\nend\n");
    P p;
    prm.enter_subsection("Wall");
    p.parse_parameters(prm, steady);
    prm.leave_subsection();
    return p;
  }
} // namespace

int
main()
{
  bool ok    = true;
  auto check = [&](const std::string &what, const bool pass) {
    ok = ok && pass;
    std::cout << (pass ? "PASS " : "FAIL ") << what << std::endl;
  };

  // the wall's subsection defaults to the direct solver; with GMRES and the
  // default preconditioner 'auto':
  const P transient = parse("direct", "set Solver = gmres\n", false);
  check("auto, transient -> amg",
        transient.preconditioner == P::Preconditioner::amg);
  check("Solver = gmres", transient.solver == P::Solver::gmres);
  const P steady = parse("direct", "set Solver = gmres\n", true);
  check("auto, steady -> ilu", steady.preconditioner == P::Preconditioner::ilu);
  check("the default of the wall's Solver is direct",
        parse("direct", "", false).solver == P::Solver::direct);

  // explicit choices are kept
  for (const std::string name : {"ilu", "amg", "lu"})
    {
      const P p =
        parse("gmres", "set Preconditioner = " + name + "\n", /*steady*/ true);
      check("explicit '" + name + "' kept", P::name(p.preconditioner) == name);
    }
  check("resolve() never returns auto",
        P::resolve(P::Preconditioner::automatic, true) !=
            P::Preconditioner::automatic &&
          P::resolve(P::Preconditioner::automatic, false) !=
            P::Preconditioner::automatic);

  // Rebuild preconditioner
  check("Rebuild = every step",
        parse("gmres", "set Rebuild preconditioner = every step\n", false)
            .rebuild == P::Rebuild::every_step);
  check("Rebuild default adaptive",
        parse("gmres", "", false).rebuild == P::Rebuild::adaptive);

  std::cout << (ok ? "all checks passed" : "SOME CHECKS FAILED") << std::endl;
  return ok ? 0 : 1;
}
