# --- Linear solvers ---------------------------------------------------------
# The block upper-triangular preconditioner (velocity ILU, SIMPLE Schur
# complement with AMG): the steady DFG 2D-1 reaches the FEATFLOW values
# (c_D 0.5 %, c_L 5 %, dp 1 %) and the monolithic-ILU solution to the Newton
# tolerance (relative 1e-10: functionals within 1e-7).
valvefsi_test(NAME solvers/dfg-2d-1-block LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-block
  --set "Fluid/Linear solver/Preconditioner=block" --set Output/Format=none
  --check "c_D(cylinder):5.57953523384:0.005"
  --check "c_L(cylinder):0.010618948146:0.05"
  --check "dp(dp):0.11752016697:0.01")
valvefsi_test(NAME solvers/dfg-2d-1-block-vs-ilu LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/dfg-2d-1.prm --output-dir ${OUT}/dfg-2d-1-block-vs-ilu
  --set Output/Format=none --set Geometry/Global\ refinement=1
  --b-set "Fluid/Linear solver/Preconditioner=block"
  --b-set "Fluid/Linear solver/Schur complement=SIMPLE"
  --all 1e-7)
# np = 2 against np = 1 with the block preconditioner (its blocks are copied
# out of the distributed matrix through the column map of each rank).
valvefsi_test(NAME mpi/dfg-2d-1-block-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/dfg-2d-1.prm
  --set "Fluid/Linear solver/Preconditioner=block" --set Output/Format=none
  --output-dir ${OUT}/dfg-2d-1-block-np2 --b-np 2 --all 1e-7)
# 3D, transient, Q2 (Womersley, reversing flow): the same functionals as the
# default (monolithic AMG) to the solver tolerance, and with the velocity AMG
# (both built from the Q2 Jacobian: the block preconditioner does not work
# with the scene's Q1 iso Q2 matrix, doc/design.md). Newton to 1e-10 of the
# predictor's residual in both runs (measured: 6e-12 on the near-zero
# transverse velocities, 8e-11 on w; with the default 1e-8 the two stop
# 3e-9 apart, at the bound).
valvefsi_test(NAME solvers/womersley-block LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --output-dir ${OUT}/womersley-block
  --set "Time/End time=0.25" --set "Fluid/Preconditioner matrix=Jacobian"
  --set "Fluid/Nonlinear solver/Relative tolerance=1e-10"
  --b-set "Fluid/Linear solver/Preconditioner=block"
  --b-set "Fluid/Linear solver/Block velocity preconditioner=amg"
  --all 1e-6 --floor 1e-3)
# The AMG's levels below the finest smoothed by symmetric Gauss-Seidel (the
# default AMG coarse-level smoother): Womersley Q2 at refinement 2 (89k
# DoFs, three AMG levels), two steps from the exact periodic state, against
# the analytic flow rate and centreline velocity (measured 4.2e-5; bound
# 1e-3).
valvefsi_test(NAME solvers/womersley-coarse-smoother LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/womersley.py --exe ${EXE}
  --prm ${PRM}/womersley.prm --set "Time/End time=0.025"
  --refinements 2 --time-steps 0.0125 --tolerance 1e-3
  --output-dir ${OUT}/womersley-coarse-smoother)
