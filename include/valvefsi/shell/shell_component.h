#ifndef valvefsi_shell_shell_component_h
#define valvefsi_shell_shell_component_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <valvefsi/core/component.h>
#include <valvefsi/coupling/immersed_surface.h>
#include <valvefsi/shell/shell_contact.h>
#include <valvefsi/shell/shell_loads.h>
#include <valvefsi/shell/shell_model.h>
#include <valvefsi/shell/shell_output.h>
#include <valvefsi/shell/shell_parameters.h>

#include <memory>

namespace valvefsi
{
  namespace shell
  {
    /**
     * The Kirchhoff-Love shell as a scene component ("shell"): statics
     * (Newton, load stepping by the time loop or by Load steps) and
     * dynamics (generalized-alpha). The shell is small and lives whole on
     * every MPI rank (the same computation everywhere; rank 0 writes).
     * It needs no fluid mesh. As an ImmersedSurface it offers its Gauss
     * points to an immersed coupling and takes the coupling's load.
     */
    template <int dim>
    class ShellComponent : public Component<dim>, public ImmersedSurface
    {
    public:
      explicit ShellComponent(const SceneContext<dim> &context);

      static void
      declare_parameters(dealii::ParameterHandler &prm, const InputFile &);

      std::string
      name() const override
      {
        return "shell";
      }

      Block
      block() const override
      {
        return Block::structure;
      }

      void
      parse_parameters(dealii::ParameterHandler &prm) override;
      void
      setup() override;
      void
      initialize(const double t0) override;
      SolveReport
      solve_steady() override;
      SolveReport
      predict(const TimeStepInfo &step) override;
      SolveReport
      solve_step(const TimeStepInfo &step) override;
      void
      accept_step(const TimeStepInfo &step) override;
      void
      reject_step() override;
      FunctionalValues
      functionals(const TimeStepInfo &step) override;
      void
      write_output(const unsigned int output_index,
                   const double       time,
                   const std::string &suffix) override;
      std::string
      step_summary() const override;
      std::map<std::string, unsigned long long>
      n_dofs() const override;

      std::string
      description() const override;
      std::map<std::string, double>
      phase_times() const override;

      double
      coupling_residual(const TimeStepInfo &step) override;

      // ImmersedSurface
      unsigned int
      n_immersed_points() const override;
      void
      immersed_points(Points &points) const override;
      unsigned long
      immersed_version() const override
      {
        return version;
      }
      void
      set_immersed_load(const Load &load) override;
      dealii::Tensor<1, 3>
      immersed_force() const override;

      const ShellModel &
      model() const
      {
        return shell_model;
      }

    private:
      /// What the residual is assembled for.
      struct Target
      {
        double              time;        ///< of the loads
        double              load_factor; ///< 1, or the steady load step's
        const TimeStepInfo *step;        ///< dynamic steps; nullptr: static
      };

      /// The Newton iteration (NewtonSolver) on the shell problem of
      /// @p target from the current iterate u.
      SolveReport
      newton(const Target &target);

      /// The shell problem as NewtonSolver sees it.
      class NewtonAdapter;

      /// R = f_int - f_ext (+ inertia) at the iterate u; the tangent if
      /// @p with_tangent. Returns max(|f_ext|, |f_int|) for the tolerance.
      double
      assemble(const Target &target, const bool with_tangent);

      void
      rebuild_sparsity();

      /// The nodal displacement at the residual's time level, the velocity
      /// there and at t_{n+1}, of the iterate u (dynamics: generalized-alpha
      /// Newmark; statics: (u - u_n)/dt of the last predicted step), and
      /// d v(residual's level) / d u.
      double
      immersed_kinematics(dealii::Vector<double> &u_eval,
                          dealii::Vector<double> &v_eval,
                          dealii::Vector<double> &v_new) const;

      /// Add the immersed load at the iterate to f_ext (and its stiffness
      /// to @p K); returns the norm of its force part (the scale of its
      /// round-off).
      double
      assemble_immersed_load(dealii::SparseMatrix<double> *K);

      const SceneContext<dim>          &context;
      ShellParameters                   params;
      ShellModel                        shell_model;
      std::unique_ptr<ShellLoads>       loads;
      std::unique_ptr<ShellConstraints> constraints;
      std::unique_ptr<ShellContact>     contact;
      std::unique_ptr<ShellOutput>      output;
      bool                              is_root;

      dealii::SparsityPattern      sparsity, contact_sparsity;
      dealii::SparseMatrix<double> tangent, mass, linear_stiffness;
      dealii::SparseDirectUMFPACK  direct;
      /// constraint structure (homogeneous) and the current increment's
      dealii::AffineConstraints<double> structure, increment;

      dealii::Vector<double> u, v, a;             ///< at t_{n+1} (iterate)
      dealii::Vector<double> u_old, v_old, a_old; ///< at t_n
      dealii::Vector<double> residual, f_int, f_ext;

      /// Output/Points and Output/Reactions, parsed once at setup
      struct OutputPoint
      {
        std::string  name;
        unsigned int patch;
        double       u, v;
      };
      struct OutputReaction
      {
        std::string               name;
        std::vector<unsigned int> nodes;
      };
      std::vector<OutputPoint>    output_points;
      std::vector<OutputReaction> output_reactions;

      /// the immersed coupling's load (empty: none) and the step of the
      /// coupling (the last predicted)
      Load          immersed_load;
      TimeStepInfo  coupling_step;
      bool          has_coupling_step = false;
      unsigned long version           = 0;

      unsigned int last_iterations = 0;
      double       max_mipe_top = 0, max_mipe_bottom = 0;
      double       assembly_time = 0, solve_time = 0, contact_time = 0;
      double       immersed_time = 0; ///< (part of assembly_time)
    };
  } // namespace shell
} // namespace valvefsi

#endif
