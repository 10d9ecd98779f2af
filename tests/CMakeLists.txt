# All tests of the suite; `ctest` in the build folder runs them (see ../Alltest).
cmake_minimum_required(VERSION 3.16)
project(cfddem_tests CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
enable_testing()

# --- pure C++ physics (coupling/core), GoogleTest ---------------------------------
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(coreUnitTests unit/vanDerWaalsTest.cpp unit/dragTest.cpp)
target_include_directories(coreUnitTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../coupling/core/include)
target_compile_options(coreUnitTests PRIVATE -Wall -Wextra)
target_link_libraries(coreUnitTests GTest::gtest_main)
gtest_discover_tests(coreUnitTests TEST_PREFIX "core.")

# A Python unittest module (or class) run from its folder under tests/
function(python_unittest name folder target)
  add_test(NAME ${name} COMMAND /usr/bin/python3 -m unittest -v ${target}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
endfunction()

# The documentation cannot drift: every relative link and image of README and docs/ exists;
# every option of Allrun, Allstudy and Allwallmap -help is in docs/user-guide.md's tables
# and every option there is accepted by its script
python_unittest(docs.links_exist docs test_docs.Links)
# docs/validation.md's round-off table regenerates from docs/data/roundoff unchanged
python_unittest(docs.roundoff_table_from_its_logs docs test_docs.RoundoffTable)
python_unittest(docs.options_in_usage_and_guide docs test_docs.Options)
# docs/mainJobFigures writes the main job's figures into README's block from its output
python_unittest(docs.main_job_figures_from_the_job docs test_main_job_figures)
set_tests_properties(docs.links_exist docs.options_in_usage_and_guide docs.main_job_figures_from_the_job
                     docs.roundoff_table_from_its_logs PROPERTIES
                     ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/../postprocessing;PYTHONDONTWRITEBYTECODE=1")

# The validations' readers of the solver's function-object tables, over a resumed run's folders
python_unittest(validation.function_object_tables_over_restarts validation test_validation.ResumedRunTables)
# V6's expected values (tests/validation/references.py, not coupling/core) in the Stokes limit
python_unittest(validation.settling_reference_stokes_limit validation test_validation.SettlingReference)
# ... and a NaN among a check's values fails it (max() would drop it)
python_unittest(validation.nan_fails_a_check validation test_validation.NotANumberFails)
# The round-off guard's comparison of two members (spreadTable.py --guard)
python_unittest(validation.roundoff_guard_compares_members validation test_validation.RoundoffGuard)
# The LIGGGHTS tests' comparison of two runs' dumps: a NaN or inf fails it
python_unittest(liggghts.dump_comparison_fails_on_nan liggghts test_check)
set_tests_properties(validation.function_object_tables_over_restarts validation.settling_reference_stokes_limit
                     validation.nan_fails_a_check validation.roundoff_guard_compares_members
                     liggghts.dump_comparison_fails_on_nan
                     PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
# The validations' scheduler (sideBySide.sh): runs side by side within the cores, each
# group's output printed whole, failures summed, SIGTERM stopping them all
add_test(NAME validation.side_by_side_scheduler
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/validation/sideBySideTest ${CMAKE_CURRENT_BINARY_DIR}/validation/sideBySide)
set_tests_properties(validation.side_by_side_scheduler PROPERTIES TIMEOUT 60)

# --- LIGGGHTS with cohesion vdw, driven by input scripts --------------------------
set(LIGGGHTS_BIN "" CACHE FILEPATH "the liggghts executable built by liggghts-plugins/Allwmake")
set(LIGGGHTS_INCLUDE "" CACHE PATH "the prepared LIGGGHTS source (platforms/include/liggghts)")
set(PYTHON /usr/bin/python3)
set(LIGGGHTS_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/liggghts)

if(NOT LIGGGHTS_BIN)
  message(FATAL_ERROR "set -DLIGGGHTS_BIN=<path to liggghts> (./Allwmake does)")
endif()

function(liggghts_test name input)
  add_test(NAME liggghts.${name}
           COMMAND ${PYTHON} ${LIGGGHTS_TESTS}/check.py --liggghts ${LIGGGHTS_BIN}
                   --input ${LIGGGHTS_TESTS}/${input} ${ARGN})
endfunction()

liggghts_test(pair_forces pair_forces.in)
liggghts_test(wall_forces_primitive wall_forces.in --var walltype primitive)
liggghts_test(wall_forces_mesh wall_forces.in --var walltype mesh)
liggghts_test(ceiling_holds_above_weight ceiling.in --var ratio 1.001)
liggghts_test(ceiling_releases_below_weight ceiling.in --var ratio 0.999)
liggghts_test(implicit_drag_relaxation implicit_drag.in)
liggghts_test(pair_holds_below_fmax separation.in --var ratio 0.999)
liggghts_test(pair_separates_above_fmax separation.in --var ratio 1.001)

# The cases' own material files (SPEC section 2: each wall kind its own atom type and
# Hamaker constant; restitution 0.9 for every pair; gammat = gamman). cases/bubblingBed's is
# the reference; the other cases keep copies of it, tested the same way.
set(CASES ${CMAKE_CURRENT_SOURCE_DIR}/../cases)
foreach(material
    "bubblingBed|${CASES}/bubblingBed/DEM/material.in"
    "minimumFluidization|${CASES}/validation/minimumFluidization/DEM/material.in"
    "cohesiveColumnCollapse|${CASES}/cohesiveColumnCollapse/DEM/material.in")
  string(REPLACE "|" ";" parts "${material}")
  list(GET parts 0 case)
  list(GET parts 1 file)
  liggghts_test(restitution_every_wall_kind_${case} restitution.in --var material ${file})
  liggghts_test(wall_kinds_own_hamaker_${case} wall_kinds.in --var material ${file})
endforeach()
set(BED_MATERIAL ${CASES}/bubblingBed/DEM/material.in)
liggghts_test(oblique_impact_tangential_rebound oblique_impact.in --var material ${BED_MATERIAL})
# SPEC section 2, Contact-scale readings: the Coulomb limit of each reading (-frictionLimit
# contact: mu x the contact force; net: mu x max(contact force - pull, 0)) against its
# analytic sliding threshold, on the floor (net force m g) and under a cohesive ceiling
# (net force -m g: the net reading holds nothing there); the control: the net reading slides
# under the contact reading's hold
foreach(run
    "coulomb_limit_holds_below_mu_contact_force|--var ratio 0.99"
    "coulomb_limit_slides_above_mu_contact_force|--var ratio 1.01"
    "coulomb_limit_holds_below_mu_contact_force_hanging|--var ratio 0.99 --var wall 1"
    "coulomb_limit_slides_above_mu_contact_force_hanging|--var ratio 1.01 --var wall 1"
    "coulomb_limit_holds_below_mu_net_force|--var ratio 0.99 --var net 1"
    "coulomb_limit_slides_above_mu_net_force|--var ratio 1.01 --var net 1"
    "coulomb_limit_net_force_in_tension_holds_nothing|--var ratio 0.5 --var net 1 --var wall 1"
    "coulomb_limit_control_net_force|--var control 1")
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 name)
  list(GET parts 1 vars)
  separate_arguments(vars)
  liggghts_test(${name} coulomb_limit.in --var material ${BED_MATERIAL} ${vars})
endforeach()
# two beads collide head on: they stick below the analytic capture speed and part above it
# (contact_law.capture_speed), with the paper's cohesion (CSB30, CSB45) and with
# stiffness-consistent cohesion (-kReal 1e4: the force x sqrt(1000 / 1e4))
foreach(run "CSB30|3.6e-19|0" "CSB45|9.7e-19|0" "CSB30_kReal1e4|3.6e-19|1e4")
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 name)
  list(GET parts 1 H)
  list(GET parts 2 kReal)
  set(speed "capture_speed(e=0.9,kn=1000,d=580e-6,rho=1556,H=${H},hmin=4e-10,hcut=2e-8,kreal=${kReal})")
  foreach(ratio 0.95 1.05)
    liggghts_test(capture_${name}_ratio_${ratio} capture.in --var material ${BED_MATERIAL}
                  --var H ${H} --var kReal ${kReal} --var speed ${speed} --var ratio ${ratio})
  endforeach()
endforeach()
# a stiffer contact (-kn): restitution 0.9 for every pair at 4 000 N/m, and DEM steps that
# divide the CFD step and resolve a contact as the paper's do
liggghts_test(restitution_every_wall_kind_kn4000 restitution.in --var material ${BED_MATERIAL} --var kn 4000)
foreach(kn 1000 2000 4000 16000)
  liggghts_test(contact_stiffness_steps_kn${kn} contact_stiffness.in --var material ${BED_MATERIAL} --var kn ${kn})
endforeach()

# np = 2 gives the serial forces and trajectories (to round-off), on a grid of 2 subdomains
# (not two serial copies of a LIGGGHTS without MPI, which would agree bit for bit)
liggghts_test(np2_equals_serial packing.in --compare final.dump --np 1 --np-b 2 --tolerance 1e-12
              --expect-output "1 by 1 by 1 MPI processor grid" --expect-output-b "2 by 1 by 1 MPI processor grid")
# ... and so do 2 x 2 unequal subdomains (subdomain_cuts: the coupled runs' columns x bands;
# the z cut in the falling packing, so that atoms cross it). A cut in z reorders the force
# sums of the packed beads across it: any z split, the uniform 1 x 2 grid too, ends 2000
# steps 1e-10 m/s apart in velocity, 3e-14 m in position (the x split: bit for bit); a lost
# ghost or a wrongly owned atom shows at 1e-6 N and 1e-3 m/s. The subdomains printed are
# those the ranks hold (uniform ones, 0 0.0029 0.0058 in x, where the cuts were not applied)
liggghts_test(subdomain_cuts_equal_serial packing.in --compare final.dump --np 1 --np-b 4
              --var-b px 2 --var-b pz 2 --var-b cut 1 --var-b cuts "x 0.002 z 0.003" --tolerance 1e-9
              --expect-output-b "subdomains in x: 0 0.002 0.0058$" --expect-output-b "subdomains in z: 0 0.003 0.012$")
foreach(bad
    "count|x 0.001 0.002 z 0.003|x has 2 cut\\(s\\); the processor grid has 2 subdomain\\(s\\) in x, so it needs 1"
    "outside|x 0.002 z 0.013|the z cuts must increase strictly inside the box"
    "dimension|x 0.002 w 0.003|'w' is neither a cut \\(a number\\) nor x, y or z"
    "twice|x 0.002 z 0.003 x 0.002|x is given twice"
    "number|x 0.002 z 3mm|'3mm' is neither a cut")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 case)
  list(GET parts 1 cuts)
  list(GET parts 2 message)
  liggghts_test(subdomain_cuts_bad_${case} packing.in --np 4 --var px 2 --var pz 2 --var cut 1 --var cuts "${cuts}"
                --expect-error "ERROR.*subdomain_cuts: .*${message}")
endforeach()
# The fused pair loop (liggghts-plugins/src/pair_gran_fused.h, the default) gives LIGGGHTS'
# own loop's forces, torques and trajectories bit for bit: on a settled bed of two bead kinds,
# with each friction limit, on the bed still shaken (collisions), and on 2 ranks (ghost pairs;
# the grid 1 by 1 by 2, not two serial copies of a LIGGGHTS without MPI); each run's path is
# the one it reports after the restart (the settling before it runs stock in both)
foreach(variant "settled|" "settled_net_friction|--var reduce on --var-b reduce on"
                "shaken|--var settle 2000 --var-b settle 2000"
                "np2|--np 2 --expect-output 1.by.1.by.2.MPI.processor.grid --expect-output-b 1.by.1.by.2.MPI.processor.grid")
  string(REPLACE "|" ";" parts "${variant}")
  list(GET parts 0 name)
  list(GET parts 1 vars)
  separate_arguments(vars)
  liggghts_test(contact_path_fused_equals_stock_${name} contact_paths.in --compare contacts.dump
                --var path fused --var-b path stock ${vars} --tolerance 0
                --expect-output "Reading restart file[\\s\\S]*contact path fused"
                --expect-output-b "Reading restart file[\\s\\S]*contact path stock \\(contact_path stock\\)")
endforeach()
# ... while a different bed does differ (the control that the comparison can fail)
liggghts_test(contact_path_comparison_control contact_paths.in --compare contacts.dump --expect-different
              --var path fused --var-b path stock --var-b H 3.5e-19 --tolerance 1e-9)
# The bead pairs' binned neighbour build finds the pairs of LIGGGHTS' all-pairs build (nsq):
# the same neighbour counts, and forces and torques equal to round-off at run 0 and 100
# steps on (the lists built every step, the contact histories carried over); on 2 and 3
# ranks cut in x, the ghosts beyond each face. A guard for any change to the build (a
# half-stencil build failed it when it skipped ghosts or dropped histories:
# docs/performance.md).
foreach(np 1 2 3)
  liggghts_test(neighbor_build_equals_all_pairs_np${np} neighbor_build.in --np ${np} --compare neighbors.dump
                --var build bin --var-b build nsq --tolerance 1e-12
                --expect-same "Total # of neighbors = (\\d+)")
endforeach()
# ... while a different bed does differ (the control that the comparison can fail)
liggghts_test(neighbor_build_comparison_control neighbor_build.in --compare neighbors.dump --expect-different
              --var build bin --var-b build bin --var-b bad 1 --tolerance 1e-12)
# H = 0 costs nothing and changes nothing: bit-identical to no cohesion ...
liggghts_test(zero_hamaker_equals_no_cohesion packing.in --compare final.dump
              --var cohesion vdw --var H 0 --var-b cohesion off --var-b H 0 --tolerance 0)
# ... while H > 0 does change the packing (the control that the comparison can fail)
liggghts_test(cohesion_changes_the_packing packing.in --compare final.dump --expect-different
              --var cohesion vdw --var H 3.6e-19 --var-b cohesion off --var-b H 0 --tolerance 1e-9)

liggghts_test(bad_input_control bad_input.in --var case none)
liggghts_test(max_separation_widens_neighbor_range max_separation.in)
liggghts_test(inserted_beyond_neighbor_range_stops inserted_late.in --allow-steps
              --expect-error "ERROR.*cut-off gap 1e-05 m.*neigh_modify contact_distance_factor")
foreach(bad
    "negative_hamaker|hamakerConstant for atom types 1 and 1 is -1e-19"
    "infinite_hamaker|hamakerConstant for atom types 1 and 1 is inf"
    "missing_hamaker|hamakerConstant"
    "zero_min_separation|minSeparationDistance is 0"
    "max_below_min|maxSeparationDistance is 1e-10"
    "zero_weight_fraction|cutoffWeightFraction is 0"
    "zero_real_stiffness|realNormalStiffness is 0"
    "real_stiffness_without_kn|realNormalStiffness scales the cohesion by sqrt.k_n / k_real. of a linear spring"
    "no_gravity|no 'fix gravity'"
    "bad_contact_path|pair gran: contact_path is 'fast'; it must be fused or stock")
  string(REPLACE "|" ";" parts "${bad}")
  list(GET parts 0 case)
  list(GET parts 1 message)
  liggghts_test(bad_input_${case} bad_input.in --var case ${case} --expect-error "ERROR.*${message}")
endforeach()

# cohesion vdw beside each normal model it is compiled in with (HOOKE, HERTZ and
# HOOKE_STIFFNESS, all with TANGENTIAL_HISTORY): the pull at a gap and, in contact, the
# capped pull on top of the normal model's own force, against the formula
foreach(normal hooke hertz hooke/stiffness)
  string(REPLACE "/" "_" name ${normal})
  liggghts_test(vdw_with_normal_model_${name} normal_models.in --var normal ${normal})
endforeach()
# ... and those combinations are compiled in, not left to the generic fallback (speed)
if(LIGGGHTS_INCLUDE)
  foreach(normal HOOKE HOOKE_STIFFNESS HERTZ)
    add_test(NAME liggghts.compiled_in_${normal}_history_vdw
             COMMAND grep -q "GRAN_MODEL(${normal}, TANGENTIAL_HISTORY, COHESION_VDW, ROLLING_OFF, SURFACE_DEFAULT)"
                     ${LIGGGHTS_INCLUDE}/style_contact_model.h)
  endforeach()
endif()

# --- the run's HDF5 file (coupling/hdf5), with 1 and 2 MPI ranks -------------------------
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HDF5_MPI REQUIRED IMPORTED_TARGET hdf5-openmpi)
add_executable(runFileTest hdf5/runFileTest.cpp ../coupling/hdf5/runFile.cpp)
target_include_directories(runFileTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../coupling/hdf5/include)
target_compile_options(runFileTest PRIVATE -Wall -Wextra)
target_link_libraries(runFileTest GTest::gtest MPI::MPI_CXX PkgConfig::HDF5_MPI)
foreach(np 1 2)
  add_test(NAME hdf5.run_file_np${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe -np ${np} $<TARGET_FILE:runFileTest>)
  set_tests_properties(hdf5.run_file_np${np} PROPERTIES ENVIRONMENT "CFDDEM_EXPECTED_RANKS=${np}")
endforeach()

# --- OpenFOAM side of the coupling: run-time selection from couplingProperties --------
set(OPENFOAM_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/openfoam)
set(DRAG_DICTS ${OPENFOAM_TESTS}/dragModelSelection/dicts)
foreach(law DiFelice Gidaspow)
  add_test(NAME openfoam.drag_model_selects_${law}
           COMMAND ${OPENFOAM_TESTS}/run dragModelSelection ${DRAG_DICTS}/${law})
endforeach()
add_test(NAME openfoam.drag_model_unknown_lists_valid_types
         COMMAND ${OPENFOAM_TESTS}/run --expect-fatal "Unknown dragModel type Stokes"
                 --expect-fatal "Valid dragModel types" --expect-fatal "DiFelice Gidaspow"
                 --expect-fatal "file: .*Stokes from line"
                 dragModelSelection ${DRAG_DICTS}/Stokes)
add_test(NAME openfoam.drag_model_misspelt_key
         COMMAND ${OPENFOAM_TESTS}/run --expect-fatal "FATAL IO ERROR"
                 --expect-fatal "Entry 'dragModel' not found in dictionary .*misspeltKey"
                 dragModelSelection ${DRAG_DICTS}/misspeltKey)
set(VOIDAGE_CASE ${CMAKE_CURRENT_BINARY_DIR}/voidageModelsCase)
add_test(NAME openfoam.voidage_models_against_exact_volumes
         COMMAND bash -c "rm -rf ${VOIDAGE_CASE} && cp -r ${OPENFOAM_TESTS}/voidageModels/case ${VOIDAGE_CASE} && ${OPENFOAM_TESTS}/run blockMesh -case ${VOIDAGE_CASE} > ${VOIDAGE_CASE}/log.blockMesh && ${OPENFOAM_TESTS}/run testVoidageModels -case ${VOIDAGE_CASE}")

# --- cfdDemFoam: bad input stops before time stepping, naming file, key and value ---------
function(bad_input name mutation)
  add_test(NAME openfoam.cfdDemFoam_${name} COMMAND ${OPENFOAM_TESTS}/badInput ${mutation} ${ARGN})
  set_tests_properties(openfoam.cfdDemFoam_${name} PROPERTIES TIMEOUT 150)
endfunction()
bad_input(deltaT_not_multiple_of_dem_timestep deltaT
  --expect-fatal "FATAL IO ERROR" --expect-fatal "deltaT is 0.000123 s. it must be an integer multiple of the DEM timestep 5e-06 s"
  --expect-fatal "file: .*system/controlDict")
bad_input(dem_timestep_above_fifth_of_contact_time demTimestep
  --expect-fatal "in.settling.: timestep is 1e-05 s. it must be at most a fifth of the contact time pi sqrt\\(m_eff/k_n\\) = 2.80079.*e-05 s")
bad_input(particles_outside_mesh outsideMesh
  --expect-fatal "1 of 1 DEM particles have their centre outside the CFD mesh"
  --expect-fatal "their centres span \\(0.03 0.01 1.5\\)")
bad_input(missing_coupling_key missingKey
  --expect-fatal "Entry 'dragModel' not found in dictionary .*constant/couplingProperties")
bad_input(unknown_voidage_model unknownModel
  --expect-fatal "Unknown voidageModel type dividedd" --expect-fatal "centre divided"
  --expect-fatal "file: .*couplingProperties")
bad_input(liggghts_error_surfaces liggghtsError
  --expect-fatal "LIGGGHTS ERROR: Invalid fix style: .no/such/style.")
bad_input(liggghts_error_parallel_no_hang liggghtsErrorParallel
  --expect-fatal "LIGGGHTS ERROR: Invalid fix style: .no/such/style.")
bad_input(output_unknown_patch unknownPatch
  --expect-fatal "inletPatch is bottomm. the mesh has no such patch" --expect-fatal "file: .*couplingProperties")
bad_input(output_probe_outside_mesh probeOutside
  --expect-fatal "probeLocation \\(0.5 0.5 9\\) is outside the mesh")
bad_input(output_particle_interval_not_a_multiple particleInterval
  --expect-fatal "particleSnapshotInterval is 0.015 s. it must be a whole multiple of snapshotInterval 0.01 s"
  --expect-fatal "file: .*couplingProperties")
bad_input(output_deflate_level_out_of_range deflateLevel
  --expect-fatal "deflateLevel is 12. it must be 0 .no compression. to 9")
bad_input(output_unknown_precision precision
  --expect-fatal "snapshotPrecision is half. it must be single or double")
# the face-flux ddt correction is Euler's: another ddt scheme is refused
bad_input(ddt_scheme_not_euler ddtScheme
  --expect-fatal "ddtSchemes: ddt.voidfraction,U. is CrankNicolson. cfdDemFoam's ddt flux correction is the Euler scheme's"
  --expect-fatal "file: .*system/fvSchemes")
# the voidage floor: a single bead (voidage 0.999987 in its 2 cm cube: 1 - pi/6 (0.58 mm)^3
# / 8e-6 m3) under a floor of 0.99999 is clipped, said once, counted in the progress lines
bad_input(voidage_floor_reported voidageFloor
  --expect-output "the voidage of [12] cell.s. fell below minVoidage 0.99999 and was clipped to it: [0-9.]+e-11 m3 of solid"
  --expect-output "Voidage floor: minVoidage 0.99999 clipped [0-9]+ cell.s. at [0-9]+ of the run's voidage updates"
  --expect-output "^End")
bad_input(small_cells_warn smallCells
  --expect-output "21600 cells are smaller than 3 particle diameters"
  --expect-output "^End")
add_subdirectory(analysis)

# --- cases/bubblingBed end to end: prepare, run, HDF5, analyse, plot; a study and its resume
add_test(NAME case.bubblingBed_ci_end_to_end
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/endToEnd ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
add_test(NAME case.study_runs_and_resumes
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/studyResume ${CMAKE_CURRENT_BINARY_DIR}/cases/studyResume)
set_tests_properties(case.bubblingBed_ci_end_to_end case.study_runs_and_resumes PROPERTIES TIMEOUT 900 COST 100)
set_tests_properties(case.bubblingBed_ci_end_to_end PROPERTIES FIXTURES_SETUP ciRun)
# ParaView (Debian's pvpython) reads that run's XDMF, checked against its HDF5 file, and
# cfdDemSnapshot renders it; skipped (exit 77) where ParaView is not installed
add_test(NAME paraview.reads_xdmf_and_renders_snapshot
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
set_tests_properties(paraview.reads_xdmf_and_renders_snapshot PROPERTIES
                     FIXTURES_REQUIRED ciRun SKIP_RETURN_CODE 77 TIMEOUT 300)
# ... and its skip path: without pvpython it exits 77 with the reason
add_test(NAME paraview.skips_without_pvpython
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview/skipsWithoutParaView ${CMAKE_CURRENT_BINARY_DIR}/paraview/skip)
set_tests_properties(paraview.skips_without_pvpython PROPERTIES TIMEOUT 30)
# SPEC V9: a run in two parts (Allrun -resume) against one in one go, serial, on 2 and 4 ranks;
# killed with SIGKILL and resumed; the restarts that must stop
# np 4: Allrun's 2 x 2 split, its band cut inside the bed, so that read_restart's atoms move
# to the cut subdomains (subdomain_cuts) with their contact histories
foreach(np 1 2 4)
  add_test(NAME case.restart_equals_continuous_np${np}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/restart ${CMAKE_CURRENT_BINARY_DIR}/cases/restart_np${np} ${np}
                   ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
  # ranks beyond the cores' count run 6x slower beside another test (746 s against 117 s
  # for np 4 on 2 cores): a test of N ranks takes N cores of ctest -j; COST starts the
  # longest first on a clean clone (no CTestCostData yet); the ci run's settled bed saves
  # settling one
  set(cores ${np})
  if(cores GREATER 2)
    set(cores 2)
  endif()
  set_tests_properties(case.restart_equals_continuous_np${np} PROPERTIES TIMEOUT 900
                       PROCESSORS ${cores} COST 300 FIXTURES_REQUIRED ciRun)
endforeach()
# Allrun -resume on other ranks: a 2-rank run goes on serially, and on 2 ranks split in bands
# instead of columns (the gas joined and split anew, the DEM given the new grid)
add_test(NAME case.resume_on_other_ranks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/resumeOnOtherRanks ${CMAKE_CURRENT_BINARY_DIR}/cases/resumeOnOtherRanks
                 ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
set_tests_properties(case.resume_on_other_ranks PROPERTIES FIXTURES_REQUIRED ciRun TIMEOUT 600
                     PROCESSORS 2 COST 150)
# OpenFOAM's DPMFoam on the same bed (cases/dpmFoamBed), converted and compared: 20 steps
add_test(NAME case.dpmfoam_converts_and_compares
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/dpmFoamComparison ${CMAKE_CURRENT_BINARY_DIR}/cases/dpmFoamComparison
                 ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
set_tests_properties(case.dpmfoam_converts_and_compares PROPERTIES FIXTURES_REQUIRED ciRun TIMEOUT 600)
# etc/launch.sh: a serial start that Open MPI's singleton daemon failed (before MPI_Init) is
# tried once more; other failures are not
add_test(NAME case.serial_start_retried
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/serialStartRetried ${CMAKE_CURRENT_BINARY_DIR}/cases/serialStartRetried)
set_tests_properties(case.serial_start_retried PROPERTIES TIMEOUT 30)
# etc/slurm/jobSolverSignal.sh: the job's stop reaches its cfdDemFoam whatever the size of
# the environment and wherever the job's token lies in it, and no other job's
add_test(NAME case.job_stop_finds_its_solver
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/jobSolverSignal ${CMAKE_CURRENT_BINARY_DIR}/cases/jobSolverSignal)
set_tests_properties(case.job_stop_finds_its_solver PROPERTIES TIMEOUT 60)
# -Hwall and -Hslot: a bad value stops Allrun (both cases) and Allstudy with exit 2 before
# anything runs; good values resolve (J, the paper's names, multiples of H)
add_test(NAME case.wall_hamaker_options
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/wallOptions ${CMAKE_CURRENT_BINARY_DIR}/cases/wallOptions)
set_tests_properties(case.wall_hamaker_options PROPERTIES TIMEOUT 120)
# runs side by side on one -restartDir (two Allstudy streams on one study) settle its bed
# once: one settles, the other waits for it (Allrun's lock) and runs on it
add_test(NAME case.shared_settled_bed_settled_once
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/sharedSettledBed ${CMAKE_CURRENT_BINARY_DIR}/cases/sharedSettledBed)
set_tests_properties(case.shared_settled_bed_settled_once PROPERTIES TIMEOUT 300 PROCESSORS 2 COST 40)
# a case test that runs on the ci run's settled bed (the ciRun fixture: case.bubblingBed_ci_end_to_end)
#   ci_case_test(<name> <script in tests/cases> <cost>): case.<name>, in build/tests/cases/<script>
function(ci_case_test name script cost)
  add_test(NAME case.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cases/${script} ${CMAKE_CURRENT_BINARY_DIR}/cases/${script}
                   ${CMAKE_CURRENT_BINARY_DIR}/cases/endToEnd)
  set_tests_properties(case.${name} PROPERTIES FIXTURES_REQUIRED ciRun TIMEOUT 600 COST ${cost})
endfunction()
# Allrun -start fluidized: cohesion switched on during the run (couplingProperties demCommands)
ci_case_test(fluidized_start_switches_cohesion_on fluidizedStart 100)
# Allrun -ramp: the gas speed rises from 0 to U_g; the HDF5 records it, the packed bed's
# pressure drop follows it, a resumed run goes on up the same ramp
# the ci run's settled bed (the same 25 layers x 6 cells) saves settling one
ci_case_test(gas_ramp gasRamp 60)
# cfdDemFoam's progress lines between writes (controlDict progressInterval), on 2 ranks
ci_case_test(progress_lines progressLines 40)
# Allrun -muSlot, -muWall: each kind of wall's friction reaches the DEM and the HDF5 file;
# frictionless slot faces hold nothing
ci_case_test(wall_friction wallFriction 40)
# the cluster recipe etc/slurm/cfdDemJob with a fake sbatch and squeue: a run stopped before
# its wall-time limit goes on in the job it queues and ends as a continuous run does
ci_case_test(cluster_job_resubmits clusterJob 40)
# Allrun -kn, -frictionLimit, -kReal (SPEC section 2, Contact-scale readings) reach the DEM,
# Allrun's and the DEM's output and the HDF5 parameters; the default run records the paper's
ci_case_test(contact_readings contactReadings 40)
# bad input to Allrun, Allstudy, Allwallmap and etc/slurm/cfdDemJob: every refusal exits 2,
# names the option and leaves the folder (a finished run) as it was; runs end as promised
# (an endTime off the write interval, -endTime and -writeInterval after two resumes, -resume
# with other physics refused)
ci_case_test(input_matrix inputMatrix 60)
