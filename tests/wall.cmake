# Tests of the wall issue, part 1: the hyperelastic solid alone.
# (The element and material tangents are checked by unit/wall/tangent.)

# --- Manufactured displacement with body force (contrib/mms/solid_mms.py) --
# Required: L2(d) >= k + 1 - 0.2, H1(d) >= k - 0.2.
valvefsi_test(NAME mms/solid-neo-hookean-2d-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-nh-2d.prm --set Wall/Degree=2
  --output-dir ${OUT}/solid-mms-nh-q2
  --vary "Geometry/Global refinement" --values 2 3 4 5
  --order L2_d_error:2.8 --order H1_d_error:1.8)
valvefsi_test(NAME mms/solid-neo-hookean-2d-q1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-nh-2d.prm --set Wall/Degree=1
  --output-dir ${OUT}/solid-mms-nh-q1
  --vary "Geometry/Global refinement" --values 3 4 5 6
  --order L2_d_error:1.8 --order H1_d_error:0.8)
valvefsi_test(NAME mms/solid-stvk-2d-q2 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/convergence.py --exe ${EXE}
  --prm ${TPRM}/solid-mms-svk-2d.prm --set Wall/Degree=2
  --output-dir ${OUT}/solid-mms-svk-q2
  --vary "Geometry/Global refinement" --values 2 3 4 5
  --order L2_d_error:2.8 --order H1_d_error:1.8)

# --- Turek & Hron (2006) CSM benchmarks (values in ../shared/REFERENCES.md) -
# CSM1 (static): u_x(A) = -7.187e-3, u_y(A) = -66.10e-3, within 1 %.
valvefsi_test(NAME csm/turek-hron-csm1 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm1.prm --output-dir ${OUT}/csm1
  --check "ux(A):-7.187e-3:0.01" --check "uy(A):-66.10e-3:0.01"
  --expect-file wall.pvd)
valvefsi_test(NAME csm/turek-hron-csm1-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm1.prm --output-dir ${OUT}/csm1-fine
  --set "Geometry/Global refinement=3" --set Output/Format=none
  --check "ux(A):-7.187e-3:0.005" --check "uy(A):-66.10e-3:0.005")
# CSM3 (dynamic): u_x(A) = -14.305e-3 +- 14.305e-3, u_y(A) = -63.607e-3
# +- 65.160e-3, frequency 1.0995; mean and amplitude within 3 % of the
# amplitude, frequency within 3 %. Quick: the coarse mesh over 4 s (3
# periods); long: refinement 2, dt = 0.002 over 10 s.
valvefsi_test(NAME csm/turek-hron-csm3 LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm3.prm --output-dir ${OUT}/csm3
  --set "Geometry/Global refinement=0" --set "Time/End time=4"
  --set Output/Format=none
  --oscillation "ux(A)|0|-14.305e-3|14.305e-3|1.0995|0.03"
  --oscillation "uy(A)|0|-63.607e-3|65.160e-3|1.0995|0.03")
valvefsi_test(NAME csm/turek-hron-csm3-fine LABEL long COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${PRM}/turek-hron-csm3.prm --output-dir ${OUT}/csm3-fine
  --set "Geometry/Global refinement=2" --set "Time/Time step=0.002"
  --set Output/Format=none
  --oscillation "ux(A)|0|-14.305e-3|14.305e-3|1.0995|0.02"
  --oscillation "uy(A)|0|-63.607e-3|65.160e-3|1.0995|0.02")

# --- Energy and parallel consistency ---------------------------------------
# Undamped free vibration with rho_inf = 1: the energy must not grow
# (trapezoidal rule; exact conservation for the linear part).
valvefsi_test(NAME wall/free-vibration-energy LABEL quick COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/scene_test.py --exe ${EXE}
  --prm ${TPRM}/flag-free-vibration.prm --output-dir ${OUT}/free-vibration
  --no-growth "energy|1e-6")
valvefsi_test(NAME wall/free-vibration-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${TPRM}/flag-free-vibration.prm
  --output-dir ${OUT}/free-vibration-np2 --b-np 2 --all 1e-8 --floor 1e-6)
valvefsi_test(NAME csm/turek-hron-csm1-np2 LABEL quick NP 2 COMMAND
  ${Python3_EXECUTABLE} ${TOOLS}/compare_runs.py --exe ${EXE}
  --mpiexec ${VALVEFSI_MPIEXEC} --prm ${PRM}/turek-hron-csm1.prm
  --set Output/Format=none
  --output-dir ${OUT}/csm1-np2 --b-np 2 --all 1e-8 --floor 1e-6)
