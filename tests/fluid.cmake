# Tests of the foundation issue: the VMS Navier-Stokes solver.

# --- Manufactured / exact solutions: spatial convergence -------------------
# Kovasznay flow, Re = 40 (exact steady NS solution, Kovasznay 1948).
# Required: L2(u) >= k + 1 - 0.2, H1(u) >= k - 0.2, L2(p) >= k - 0.2.
valvefsi_test(NAME mms/kovasznay-2d-q1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-2d.prm --set Fluid/Degree=1
  --output-dir ${OUT}/kovasznay-2d-q1
  --vary "Geometry/Global refinement" --values 4 5 6
  --order L2_u_error:1.8 --order H1_u_error:0.8 --order L2_p_error:0.8)
valvefsi_test(NAME mms/kovasznay-2d-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-2d.prm --set Fluid/Degree=2
  --output-dir ${OUT}/kovasznay-2d-q2
  --vary "Geometry/Global refinement" --values 3 4 5
  --order L2_u_error:2.8 --order H1_u_error:1.8 --order L2_p_error:1.8)
# The continuity stabilization is consistent for any factor C_c of tau_C:
# with tau_C eight times weaker the Q2 orders are the same.
valvefsi_test(NAME mms/kovasznay-2d-q2-tau-c LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/kovasznay-2d.prm --set Fluid/Degree=2
  --set Fluid/Stabilization/C_c=8
  --output-dir ${OUT}/kovasznay-2d-q2-tau-c
  --vary "Geometry/Global refinement" --values 3 4 5
  --order L2_u_error:2.8 --order H1_u_error:1.8 --order L2_p_error:1.8)
# Ethier-Steinman Beltrami flow at t = 0 with body force nu d^2 u.
valvefsi_test(NAME mms/beltrami-3d-q1 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${TPRM}/beltrami-3d.prm --set Fluid/Degree=1
  --output-dir ${OUT}/beltrami-3d-q1
  --vary "Geometry/Global refinement" --values 3 4 5
  --order L2_u_error:1.8 --order H1_u_error:0.8 --order L2_p_error:0.8)
valvefsi_test(NAME mms/beltrami-3d-q2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${TPRM}/beltrami-3d.prm --set Fluid/Degree=2
  --output-dir ${OUT}/beltrami-3d-q2
  --vary "Geometry/Global refinement" --values 1 2 3
  --order L2_u_error:2.8 --order H1_u_error:1.8 --order L2_p_error:1.8)

# --- Temporal convergence of generalized-alpha (required order >= 1.8) -----
# Polynomial-in-space manufactured solution: no spatial error at all.
valvefsi_test(NAME temporal/rotation-2d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/rotation-2d.prm --output-dir ${OUT}/rotation-2d
  --vary "Time/Time step" --values 0.1 0.05 0.025 0.0125
  --order L2_u_error:1.8 --order L2_p_error:1.8)
# Taylor-Green vortex against the exact solution.
valvefsi_test(NAME temporal/taylor-green-2d LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/taylor-green-2d.prm --output-dir ${OUT}/taylor-green-2d
  --vary "Time/Time step" --values 0.2 0.1 0.05
  --order L2_u_error:1.8 --order L2_p_error:1.8)

# --- DFG benchmarks (Schaefer & Turek 1996, FEATFLOW reference values) -----
# 2D-1: c_D = 5.57953523384 (0.5 %), c_L = 0.010618948146 (5 %),
#       dp = 0.11752016697 (1 %).
valvefsi_test(NAME dfg/2d-1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1
  --check "c_D(cylinder):5.57953523384:0.005"
  --check "c_L(cylinder):0.010618948146:0.05"
  --check "dp(dp):0.11752016697:0.01"
  --expect-file fluid.pvd --expect-file fluid_00000.pvtu
  --expect-file fluid_00000.0.vtu --expect-file run.json)
# Target 2 of the 3D speed work on the steady DFG 2D-1 at refinement 3
# (84k DoFs): the p-multigrid with the coarse GMRES and Chebyshev 8 needs at
# most 30 GMRES iterations per Newton step (23.7 measured; the default
# Chebyshev 3 needs 45.5 and fails this bound), and gives the DFG reference
# values (Schaefer and Turek 1996) as the scene's solver does. At
# refinement 4 the same solver needs 108.8 (its coarse GMRES stops at 10
# iterations; doc/benchmarks/iterations-dfg.md): a bound for these meshes,
# not a scalable solver yet.
valvefsi_test(NAME dfg/2d-1-p-multigrid-iterations LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-p-multigrid
  --set "Geometry/Global refinement=3" --set Output/Format=none
  --set "Fluid/Jacobian operator=matrix-free"
  --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Fluid/Linear solver/Preconditioner=p-multigrid"
  --set "Fluid/Linear solver/Coarse GMRES iterations=10"
  --set "Fluid/Linear solver/Chebyshev degree=8"
  --check "c_D(cylinder):5.57953523384:0.001"
  --check "c_L(cylinder):0.010618948146:0.01"
  --check "dp(dp):0.11752016697:0.005"
  --max-gmres-per-newton 30)
# Local refinement whose edge crosses the cylinder (hanging nodes next to
# the force boundary): the reaction force must still be consistent.
valvefsi_test(NAME dfg/2d-1-hanging-nodes LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-hanging
  --set "Geometry/Local refinement/Region=0.2-x"
  --set "Geometry/Local refinement/Region steps=1"
  --set Output/Format=none
  --check "c_D(cylinder):5.57953523384:0.005"
  --check "c_L(cylinder):0.010618948146:0.05"
  --check "dp(dp):0.11752016697:0.01")
# Same with the field output written as HDF5/XDMF.
valvefsi_test(NAME dfg/2d-1-xdmf LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-xdmf
  --set Output/Format=xdmf --set Geometry/Global\ refinement=1
  --check "c_D(cylinder):5.57953523384:0.005"
  --expect-file fluid.xdmf --expect-file fluid_00000.h5)
# Weak (Nitsche) no-slip on the cylinder against strong no-slip: 1 %.
valvefsi_test(NAME dfg/2d-1-nitsche LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-nitsche
  --b-set "Fluid/Boundary conditions/cylinder/Type=weak dirichlet"
  --column "c_D(cylinder):0.01" --column "c_L(cylinder):0.01"
  --column "dp(dp):0.01")
valvefsi_test(NAME dfg/2d-1-nitsche-reference LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-nitsche-ref
  --set "Fluid/Boundary conditions/cylinder/Type=weak dirichlet"
  --set "Fluid/Boundary conditions/walls/Type=weak dirichlet"
  --check "c_D(cylinder):5.57953523384:0.005"
  --check "c_L(cylinder):0.010618948146:0.05"
  --check "dp(dp):0.11752016697:0.01")
# np = 2 reproduces np = 1 to solver tolerance (Newton relative 1e-10).
valvefsi_test(NAME mpi/dfg-2d-1-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/dfg-2d-1.prm
  --output-dir ${OUT}/dfg-2d-1-np2 --b-np 2 --all 1e-7)
valvefsi_test(NAME mpi/dfg-2d-3-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/dfg-2d-3.prm
  --set Geometry/Global\ refinement=1 --set Time/Time\ step=0.02
  --set Time/End\ time=2 --set Output/Format=none
  --output-dir ${OUT}/dfg-2d-3-np2 --b-np 2 --all 1e-6 --floor 1e-6)
# Adaptive steps do not depend on the number of ranks: the estimate is a
# global norm, so np = 2 takes as many steps as np = 1 (45 to t = 3) and ends
# with the same functionals (c_D and dp to 1e-6; c_L, -0.017 at t = 3 where
# shedding has not begun, to 1e-5: measured 8e-7). The last step's size and
# estimate agree
# to 1e-4 and 1e-3 (measured 1.1e-5, 2.8e-5): the estimate is a difference
# of nearly equal states, so it carries the Newton tolerance (1e-6) of each.
valvefsi_test(NAME mpi/dfg-2d-3-adaptive-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/dfg-2d-3.prm
  --set Geometry/Global\ refinement=1 --set Time/Time\ step=0.02
  --set "Time/Adaptive time step=true" --set "Time/Error tolerance=3e-3"
  --set Time/End\ time=3 --set Output/Format=none
  --output-dir ${OUT}/dfg-2d-3-adaptive-np2 --b-np 2 --floor 1e-6
  --column "c_D(cylinder):1e-6" --column "c_L(cylinder):1e-5"
  --column "dp(dp):1e-6" --column dt:1e-4 --column time_error:1e-3)
# 2D-3: c_D,max = 2.950921575, c_L,max = 0.47795, dp(8) = -0.1116.
# Coarse quick variant (5.4k DoFs, dt = 0.02): looser tolerances
# c_D,max 1 %, c_L,max 15 %, dp(8) 5 %.
valvefsi_test(NAME dfg/2d-3-coarse LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/dfg-2d-3-coarse
  --set Geometry/Global\ refinement=1 --set Time/Time\ step=0.02
  --set Output/Format=none
  --check "c_D(cylinder):2.950921575:0.01::max"
  --check "c_L(cylinder):0.47795:0.15::max"
  --check "dp(dp):-0.1116:0.05::at=8")
# Adaptive time stepping on the coarse variant (Error tolerance 3e-3, first
# step 0.02): c_D,max within 1 % and dp(8) within 5 % of the references, as
# the fixed-step test above, in at most 250 steps (fixed: 400; measured 220).
# c_L,max is not checked: the large steps of the calm phase (up to 0.12)
# damp the onset of shedding (doc/time.md).
valvefsi_test(NAME dfg/2d-3-adaptive-coarse LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/dfg-2d-3-adaptive-coarse
  --set Geometry/Global\ refinement=1 --set Time/Time\ step=0.02
  --set "Time/Adaptive time step=true" --set "Time/Error tolerance=3e-3"
  --set Output/Format=none
  --check "c_D(cylinder):2.950921575:0.01::max"
  --check "dp(dp):-0.1116:0.05::at=8"
  --expect-run "steps<=250")
# Long: c_D,max 1 %, c_L,max 3 %, dp(8) 3 %.
valvefsi_test(NAME dfg/2d-3 LABEL long NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/dfg-2d-3
  --set Output/Format=none
  --check "c_D(cylinder):2.950921575:0.01::max"
  --check "c_L(cylinder):0.47795:0.03::max"
  --check "dp(dp):-0.1116:0.03::at=8")

# --- Bad input --------------------------------------------------------------
valvefsi_test(NAME input/bad-input LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/bad_input.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/dfg-2d-1.prm
  --wall-prm ${PRM}/turek-hron-csm1.prm --fsi-prm ${TPRM}/lame-tube.prm)
# Every shipped scene parses and validates.
file(GLOB SHIPPED_PRM ${PRM}/*.prm)
foreach(prm ${SHIPPED_PRM})
  get_filename_component(name ${prm} NAME_WE)
  valvefsi_test(NAME input/validate-${name} LABEL quick COMMAND
    ${EXE} --validate --output-dir ${OUT}/validate-${name} ${prm})
endforeach()

# --- Exact Poiseuille flow: Gmsh mesh file, local refinement (hanging
# nodes), traction from a CSV table with unit scaling, flow rates, mean and
# point pressures, reaction force with hanging nodes on the force boundary.
# Exact: Q = G/(12 mu) = 0.8332625, p_mean(inflow) = 199.983,
# p(1, 0.5) = 99.9915, wall force F_x = p_in H = 199.983, F_y = 0; Q2
# represents the solution, so the tolerances are at solver level (1e-8).
# (Leaving out the hanging-node contributions to the reaction gives
# F_x = 197.90: the force check detects it.)
valvefsi_test(NAME fluid/poiseuille-file LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/poiseuille-file.prm --output-dir ${OUT}/poiseuille-file
  --check "F_x(walls):199.983:1e-8"
  --check "F_y(walls):0:1e-6:abs"
  --check "Q(outflow):0.8332625:1e-8"
  --check "Q(inflow):-0.8332625:1e-8"
  --check "p_mean(inflow):199.983:1e-8"
  --check "p(mid):99.9915:1e-8"
  --check "L2_u_error:0:1e-9:abs"
  --check "L2_p_error:0:1e-7:abs")
valvefsi_test(NAME mpi/poiseuille-file-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --np 2
  --prm ${TPRM}/poiseuille-file.prm --output-dir ${OUT}/poiseuille-file-np2
  --check "F_x(walls):199.983:1e-8"
  --check "Q(outflow):0.8332625:1e-8"
  --check "p_mean(inflow):199.983:1e-8"
  --check "p(mid):99.9915:1e-8")
# Geometry/Triangulation = fully distributed: rank 0 alone reads, refines
# (here with hanging nodes on the walls) and partitions the mesh (METIS);
# np = 2 reproduces the p4est path on one rank, which fluid/poiseuille-file
# checks against the exact solution (values of order 1 to 200 to 1e-8
# relative, the near-zero ones to 1e-8 absolute).
valvefsi_test(NAME mpi/poiseuille-file-fully-distributed-np2 LABEL quick NP 2
  COMMAND ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/poiseuille-file.prm
  --output-dir ${OUT}/poiseuille-file-fd-np2 --b-np 2
  --b-set "Geometry/Triangulation=fully distributed"
  --b-set "Geometry/Partitioner=metis" --all 1e-8 --floor 1)

# --- Stability -------------------------------------------------------------
# Large time step: DFG 2D-3 with dt = 0.1 (convective CFL about 15 at the
# cylinder) stays stable; the peak drag is still within 3 % of the reference.
valvefsi_test(NAME stability/large-time-step LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/large-time-step
  --set Geometry/Global\ refinement=1 --set Time/Time\ step=0.1
  --set Output/Format=none
  --check "c_D(cylinder):2.950921575:0.03::max")
# A Newton failure is detected and reported: status 'diverged', exit code
# 2, the last good state written.
valvefsi_test(NAME stability/divergence-reported LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/divergence-reported
  --set Geometry/Global\ refinement=0 --set Time/End\ time=1
  --set "Fluid/Nonlinear solver/Maximum iterations=1"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-14"
  --set "Fluid/Nonlinear solver/Absolute tolerance=1e-30"
  --expect-status diverged --expect-file fluid_last_good.pvd)
# With adaptive steps a failed step is retried at half the size down to the
# minimum step (dt/4 here: two retries of step 1), then reported as above.
valvefsi_test(NAME stability/adaptive-divergence-reported LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-3.prm --output-dir ${OUT}/adaptive-divergence-reported
  --set Geometry/Global\ refinement=0 --set Time/End\ time=1
  --set "Time/Adaptive time step=true" --set "Time/Minimum time step=0.0025"
  --set "Fluid/Nonlinear solver/Maximum iterations=1"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-14"
  --set "Fluid/Nonlinear solver/Absolute tolerance=1e-30"
  --expect-status diverged --expect-file fluid_last_good.pvd
  --expect-run "adaptive_time_step.rejected_steps==2"
  --expect-message "t = 0.0025")
# High Reynolds number: lid-driven cavity at Re = 1000, transient from rest
# with dt = 0.5 to t = 40 (Q2, 32 x 32): centreline extrema within 2 % of
# Botella & Peyret (1998): u_min = -0.3885698, v_max = 0.3769447,
# v_min = -0.5270771.
valvefsi_test(NAME stability/cavity-re1000 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/cavity-re1000.prm --output-dir ${OUT}/cavity-re1000
  --check "u(umin):-0.3885698:0.02"
  --check "v(vmax):0.3769447:0.02"
  --check "v(vmin):-0.5270771:0.02")
