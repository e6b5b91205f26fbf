#include <deal.II/base/conditional_ostream.h>

#include <valvefsi/app/block_iteration.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace valvefsi
{
  template <int dim>
  BlockIteration<dim>::BlockIteration(
    const std::vector<Component<dim> *> &components,
    const Settings                      &settings)
    : all(components)
    , settings(settings)
  {
    for (auto *c : components)
      blocks[static_cast<unsigned int>(c->block())].push_back(c);
  }



  template <int dim>
  typename BlockIteration<dim>::Outcome
  BlockIteration<dim>::advance(const TimeStepInfo &step)
  {
    Outcome outcome;
    reference.clear();

    // Predict. The mesh goes first: a mesh moved by data is at t_{n+1}
    // before the fluid predicts its step on it.
    predict(Block::mesh_motion, step, outcome);
    predict(Block::flow, step, outcome);
    predict(Block::structure, step, outcome);

    dealii::ConditionalOStream pout(std::cout,
                                    settings.is_root &&
                                      settings.verbosity >= 2);
    for (unsigned int pass = 1; outcome.ok && pass <= settings.max_passes;
         ++pass)
      {
        ++outcome.passes;
        // One pass: each block solves with the others' latest iterates.
        exchange(Block::flow, step);
        if (!solve(Block::flow, step, pass, outcome) ||
            !solve(Block::mesh_motion, step, pass, outcome))
          break;
        exchange(Block::structure, step);
        if (!solve(Block::structure, step, pass, outcome))
          break;
        if (settings.max_passes == 1)
          break;

        // Every component takes up the geometry of this pass, then the
        // coupled residuals are evaluated on it.
        follow_geometry(step);
        outcome.coupled_residual = coupled_residual(step);
        pout << "    coupling pass " << pass
             << ": max |R_c| / |R_c(predictor)| = " << std::scientific
             << std::setprecision(3) << outcome.coupled_residual
             << std::defaultfloat;
        // the couplings' own measures of the pass (the immersed
        // coupling's kinematic constraint violation)
        for (auto *c : blocks[static_cast<unsigned int>(Block::coupling)])
          pout << "  " << c->step_summary();
        pout << std::endl;
        if (!std::isfinite(outcome.coupled_residual))
          {
            outcome.ok             = false;
            outcome.failed.message = "the coupled residual is not a number";
            break;
          }
        if (settings.tolerance > 0 &&
            outcome.coupled_residual <= settings.tolerance)
          break;
      }
    if (outcome.ok)
      for (auto *c : all)
        c->finish_passes(step);
    return outcome;
  }



  template <int dim>
  void
  BlockIteration<dim>::exchange(const Block next, const TimeStepInfo &step)
  {
    for (auto *c : all)
      c->exchange(next, step);
  }



  template <int dim>
  void
  BlockIteration<dim>::predict(const Block         block,
                               const TimeStepInfo &step,
                               Outcome            &outcome)
  {
    for (auto *c : blocks[static_cast<unsigned int>(block)])
      {
        const auto r = c->predict(step);
        if (!r.accepted && outcome.ok)
          {
            outcome.ok     = false;
            outcome.failed = r;
          }
      }
  }



  template <int dim>
  bool
  BlockIteration<dim>::solve(const Block         block,
                             const TimeStepInfo &step,
                             const unsigned int  pass,
                             Outcome            &outcome)
  {
    for (auto *c : blocks[static_cast<unsigned int>(block)])
      {
        const auto r = c->solve_step(step);
        outcome.nonlinear_iterations += r.nonlinear_iterations;
        outcome.linear_iterations += r.linear_iterations;
        if (r.nonlinear_iterations > 0)
          outcome.last_residual = r.final_residual;
        if (pass == 1)
          reference[c] = r.initial_residual;
        // Unconverged steps may be accepted by the component
        // (Nonlinear solver/Accept unconverged steps).
        if (!r.accepted)
          {
            outcome.ok     = false;
            outcome.failed = r;
            return false;
          }
      }
    return true;
  }



  template <int dim>
  void
  BlockIteration<dim>::follow_geometry(const TimeStepInfo &step)
  {
    for (auto *c : all)
      c->follow_geometry(step);
  }



  template <int dim>
  double
  BlockIteration<dim>::coupled_residual(const TimeStepInfo &step)
  {
    // Each component's residual is measured against its own predictor
    // residual, so that components with different units (a velocity
    // residual, a shell's force residual) are never mixed; a component
    // without an initial residual is measured absolutely.
    double largest = 0;
    for (auto *c : all)
      {
        const double r = c->coupling_residual(step);
        if (r < 0)
          continue;
        const auto   it = reference.find(c);
        const double ref =
          it != reference.end() && it->second > 0 ? it->second : 1.0;
        largest = std::isfinite(r) ? std::max(largest, r / ref) : r;
        if (!std::isfinite(r))
          break;
      }
    return largest;
  }



  template class BlockIteration<2>;
  template class BlockIteration<3>;
} // namespace valvefsi
