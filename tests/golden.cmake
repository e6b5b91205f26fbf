# Golden-output regression tests (second line of defence, after the tests
# against independent references): each scene's functionals.csv and its
# iteration totals (run.json) are compared with the files recorded in
# tests/golden/ before the 'one house' refactoring, by numdiff at 1e-10
# relative (or 1e-10 of the column's largest value, for values that cross
# zero); Newton iterations and coupling passes exactly, GMRES iterations
# within 2 %. Any looser tolerance is stated with its reason next to the
# case. tests/tools/golden.py --record rewrites a golden file; do that only
# when a change of the numbers is intended, and say why in the commit.

set(GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden)

# valvefsi_golden(<name> <prm> [NP <n>] [SET <entry=value>...] [ARGS ...])
function(valvefsi_golden name prm)
  cmake_parse_arguments(G "" "NP" "SET;ARGS" ${ARGN})
  if(NOT G_NP)
    set(G_NP 1)
  endif()
  set(sets)
  foreach(s ${G_SET})
    list(APPEND sets --set ${s})
  endforeach()
  valvefsi_test(NAME golden/${name} LABEL quick NP ${G_NP} COMMAND
    ${Python3_EXECUTABLE} ${TOOLS}/golden.py --exe ${EXE}
    --mpiexec ${VALVEFSI_MPIEXEC} --np ${G_NP}
    --prm ${prm} --golden ${GOLDEN}/${name}
    --output-dir ${OUT}/golden/${name} ${sets} ${G_ARGS})
endfunction()

# --- fluid, 2D and 3D ------------------------------------------------------
# steady 2D (DFG 2D-1), strong no-slip
valvefsi_golden(dfg-2d-1 ${PRM}/dfg-2d-1.prm)
# steady 2D, Nitsche (weak) no-slip on cylinder and walls
valvefsi_golden(dfg-2d-1-nitsche ${PRM}/dfg-2d-1.prm SET
  "Fluid/Boundary conditions/cylinder/Type=weak dirichlet"
  "Fluid/Boundary conditions/walls/Type=weak dirichlet")
# transient 2D (DFG 2D-3 coarse, the first 20 steps)
valvefsi_golden(dfg-2d-3-coarse ${PRM}/dfg-2d-3.prm SET
  "Geometry/Global refinement=1" "Time/Time step=0.02" "Time/End time=0.4")
# steady 3D, Q1 (Beltrami flow), np = 2
valvefsi_golden(beltrami-3d-q1-np2 ${TPRM}/beltrami-3d.prm NP 2 SET
  "Fluid/Degree=1" "Geometry/Global refinement=3")
# 3D pipe, Womersley flow (Q2, traction inflow/outflow), 10 steps
# (u and v at the centre are zero up to round-off, about 1e-11 of w: compared
# at 1e-12 absolute, since a reordering of the viscous term's arithmetic
# moves them by 1e-16)
valvefsi_golden(womersley ${PRM}/womersley.prm SET "Time/End time=0.25"
  ARGS --column-abs "u(centre):1e-12" --column-abs "v(centre):1e-12")
# RCR outflow, coupled implicitly (3D pipe)
valvefsi_golden(pipe-rcr ${TPRM}/pipe-outflow.prm SET "Time/End time=0.1")
# resistance outflow
valvefsi_golden(pipe-resistance ${TPRM}/pipe-outflow.prm SET
  "Time/End time=0.1" "Fluid/Boundary conditions/outflow/Type=resistance")
# backflow stabilization at an outlet with flow reversal
valvefsi_golden(backflow-2d ${TPRM}/backflow-2d.prm SET "Time/End time=1")

# --- moving meshes ---------------------------------------------------------
# elastic mesh motion with current-cell stiffening (GCL: the errors are
# round-off by design, compared at 1e-13 absolute)
valvefsi_golden(gcl-elastic-2d ${TPRM}/gcl-elastic-2d.prm SET
  "Scene/Constants=A=0.6" "Time/End time=2"
  "Mesh motion/Stiffening Jacobian=current"
  ARGS --column-abs L2_u_error:1e-13 --column-abs L2_p_error:1e-13)
# prescribed wall displacement of a 3D pipe (moving boundary, slide rings)
valvefsi_golden(pipe-wall-motion ${TPRM}/pipe-wall-motion.prm SET
  "Time/End time=0.25")

# --- wall alone, conforming FSI ---------------------------------------------
# static, neo-Hookean (Turek-Hron CSM1)
valvefsi_golden(csm1 ${PRM}/turek-hron-csm1.prm)
# dynamic, free vibration of the flag (energy columns)
valvefsi_golden(flag-free-vibration ${TPRM}/flag-free-vibration.prm SET
  "Time/End time=0.5")
# conforming fluid-wall FSI, 2D Lame tube
valvefsi_golden(lame-tube ${TPRM}/lame-tube.prm SET "Time/End time=0.05")
# FSI1 coarse (refinement 1), the first 20 steps
valvefsi_golden(fsi1-coarse ${PRM}/turek-hron-fsi1.prm SET "Time/End time=1")
# FSI2 without the band, the first 25 steps
valvefsi_golden(fsi2-first-steps ${PRM}/turek-hron-fsi2.prm SET
  "Geometry/Local refinement/Region steps=0" "Time/End time=0.05")
# strong added mass, 3D artery, block iteration to a tolerance
valvefsi_golden(artery-added-mass ${TPRM}/artery-added-mass.prm SET
  "Time/End time=0.002")

# --- shell alone -----------------------------------------------------------
# linear statics (Scordelis-Lo roof)
valvefsi_golden(shell-scordelis-lo ${PRM}/shell-scordelis-lo.prm)
# linear dynamics (plate vibration, 100 steps)
valvefsi_golden(shell-plate-vibration ${PRM}/shell-plate-vibration.prm SET
  "Time/End time=0.01824")
# nonlinear statics with contact
valvefsi_golden(shell-contact-plates ${PRM}/shell-contact-plates.prm)
# nonlinear statics, large rotations (hemisphere)
valvefsi_golden(shell-hemisphere-nonlinear ${PRM}/shell-hemisphere-nonlinear.prm)
