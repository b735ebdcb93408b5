lfb_require(GTest libgtest-dev)
include(GoogleTest)

# One executable per folder of src/lfb, plus the whole-physics validation cases.
# `lfb_test(name [THREADED] [LONG gtest-filter] sources...)`: THREADED labels its tests `threads`
# (the ThreadSanitizer presets run those); the tests LONG matches are labelled `long` (minutes
# under the sanitizers, whose presets leave them out; the release build runs them).
function(lfb_test name)
  cmake_parse_arguments(arg "THREADED" "LONG" "" ${ARGN})
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE lfb GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  set(labels "")
  if(arg_THREADED)
    set(labels threads)
  endif()
  if(arg_LONG)
    gtest_discover_tests(${name} TEST_FILTER ${arg_LONG} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 900 LABELS long)
    gtest_discover_tests(${name} TEST_FILTER -${arg_LONG} DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 LABELS "${labels}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
  endif()
endfunction()

lfb_test(test_core core/test_random.cpp core/test_particles.cpp core/test_archive.cpp)
lfb_test(test_correlations correlations/test_drag_coefficient.cpp
         correlations/test_terminal_velocity.cpp correlations/test_minimum_fluidization.cpp
         correlations/test_richardson_zaki.cpp correlations/test_liquid_fluctuation.cpp
         correlations/test_granular_pressure_models.cpp correlations/test_wall_factors.cpp
         correlations/test_khan_richardson.cpp correlations/test_expansion_band.cpp
         correlations/test_packed_bed_pressure_drop.cpp)
lfb_test(test_geometry geometry/test_insertion.cpp geometry/test_axial_cells.cpp
         geometry/test_overlaps.cpp)
lfb_test(test_contact contact/test_linear_spring_dashpot.cpp contact/test_hertz_mindlin.cpp
         contact/test_wet_restitution.cpp
         contact/test_neighbor_list.cpp)
lfb_test(test_fluid THREADED fluid/test_liquid_model.cpp fluid/test_drag.cpp
         fluid/test_elastic_force.cpp fluid/test_liquid_momentum.cpp fluid/test_ring_flux_split.cpp)
lfb_test(test_measure measure/test_wall_impulse_meter.cpp measure/test_block_average.cpp measure/test_steady_state.cpp measure/test_bed_profile.cpp measure/test_voidage_waves.cpp measure/test_grid_artefact.cpp)
lfb_test(test_sim THREADED sim/test_determinism.cpp sim/test_pair_forces.cpp sim/test_bed_outlook.cpp
         sim/test_run_length.cpp sim/test_liquid_warnings.cpp sim/test_escape.cpp)
lfb_test(test_io io/test_case_reader.cpp io/test_particle_file.cpp io/test_plots.cpp io/test_html_report.cpp
         io/test_vtk_writer.cpp)
target_link_libraries(test_io PRIVATE tomlplusplus::tomlplusplus)
lfb_test(test_validation
         LONG "GranularGasPressure.*:*BedExpansion*:TerminalVelocity.EveryClosure*:SettledBed.*:LiquidMomentumRun.*:KinematicShock.*:RingFlux.*:GridShift.*"
         validation/test_restitution.cpp validation/test_lubrication.cpp
         validation/test_energy_conservation.cpp
         validation/test_settled_bed.cpp validation/test_rolling.cpp
         validation/test_terminal_velocity.cpp validation/test_bed_expansion.cpp
         validation/test_wall_pressure.cpp validation/test_liquid_momentum.cpp
         validation/test_kinematic_shock.cpp validation/test_ring_flux.cpp
         validation/test_grid_shift.cpp)

# The whole paper case (1e6 steps), labelled `long`: the sanitizer presets leave it out (it takes
# minutes there; its code paths are covered by the shorter runs app.cli, app.resume, app.sweep).
add_executable(test_paper_case validation/test_paper_case_statistics.cpp)
target_link_libraries(test_paper_case PRIVATE lfb GTest::gtest_main)
target_include_directories(test_paper_case PRIVATE ${CMAKE_SOURCE_DIR}/tests)
gtest_discover_tests(test_paper_case DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS long)

# The program itself: exit statuses and outputs.
add_test(NAME app.cli COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/app_work -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_cli.cmake)

# lfb --version and summary.json name the commit the build came from (and whether it was dirty).
add_test(NAME app.provenance COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/provenance_work -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_provenance.cmake)
add_test(NAME build.git_provenance COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/git_provenance_work
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_git_provenance.cmake)

add_test(NAME app.bad_input COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad_input_work
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_bad_input.cmake)
add_test(NAME app.sweep COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_work -DMPIEXEC=${LFB_MPIEXEC}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_sweep.cmake)
set_tests_properties(app.sweep PROPERTIES LABELS threads)  # its -j 2 pool of jobs
add_test(NAME app.sweep_keys COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep_keys_work
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_sweep_keys.cmake)
set_tests_properties(app.sweep_keys PROPERTIES LABELS threads)  # its -j 2 pool of jobs

# Under the sanitizers (about ten times slower) the resume test takes five times the time step (the
# longest its wet-restitution run allows): its kills fall as in the release build, and it ends in
# a few times its time there.
if(LFB_SANITIZE)
  set(resume_time_step_s 5e-5)
else()
  set(resume_time_step_s 1e-5)
endif()
add_test(NAME app.resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/test_resume.sh
         $<TARGET_FILE:lfb_app> ${CMAKE_CURRENT_BINARY_DIR}/resume_work ${resume_time_step_s})
# COST: started first by ctest -j, so that the longest test does not run alone at the end.
set_tests_properties(app.resume PROPERTIES TIMEOUT 900 COST 300)
# `lfb report`'s page in headless Chromium (scripts/install-deps.sh installs it; the test fails
# without it): the figures, the table and the runs not valid in the DOM the browser builds, the
# page's script run to its end, a screenshot. Labelled browser (`ctest -LE browser` leaves it out);
# it passes with the clang ASan/UBSan lfb too (the browser is not instrumented), so every preset
# but TSan's (the threads label only) runs it.
find_program(LFB_CHROMIUM NAMES chromium chromium-browser)
if(NOT LFB_CHROMIUM)
  set(LFB_CHROMIUM chromium)
endif()
add_test(NAME app.report_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/test_report_browser.sh
         $<TARGET_FILE:lfb_app> ${CMAKE_CURRENT_BINARY_DIR}/report_browser_work ${LFB_CHROMIUM})
set_tests_properties(app.report_browser PROPERTIES LABELS browser TIMEOUT 600)
add_test(NAME app.disk COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/test_disk.sh
         $<TARGET_FILE:lfb_app> ${CMAKE_CURRENT_BINARY_DIR}/disk_work)
set_tests_properties(app.disk PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
add_test(NAME app.edges COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/edges_work -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_edges.cmake)
set_tests_properties(app.edges PROPERTIES LABELS long TIMEOUT 900)
add_test(NAME app.grid_layering COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/grid_layering_work
         -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/app/grid_layering.toml
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_grid_layering.cmake)
set_tests_properties(app.grid_layering PROPERTIES LABELS long TIMEOUT 600)  # 10 s of bed: ~15 s
# A short version of the paper's sweep: the trends the paper reports, and the deviation from
# Richardson-Zaki no worse than docs/validation.md reports for the full sweep (issue 6).
add_test(NAME app.paper_trends COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/test_paper_trends.sh
         $<TARGET_FILE:lfb_app> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paper_trends_work)
set_tests_properties(app.paper_trends PROPERTIES LABELS long TIMEOUT 900)
# Minutes under the sanitizers: labelled long.
add_test(NAME app.million COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/million_work -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_million.cmake)
set_tests_properties(app.million PROPERTIES LABELS long TIMEOUT 900)

# The layering of ARCHITECTURE.md: a folder may include only the folders listed before it.
add_test(NAME architecture.layering COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# GCC on x86-64 with glibc: the drag lanes use the vector math library (optimized builds only).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME build.drag_lanes_vectorized COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
           -DLIB=$<TARGET_FILE:lfb> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_vector_math.cmake)
endif()

# docs/input.md documents every input key, under its section, with the parser's default.
add_test(NAME docs.input_keys COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/docs_work -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_input_doc.cmake)

# Nothing tracked names the shared folder beside the checkout: the repository stands alone.
add_test(NAME docs.self_contained COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_self_contained.cmake)
set_tests_properties(docs.self_contained PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")

# cases/examples/: every example runs, and the numbers their comments promise.
add_test(NAME app.examples COMMAND ${CMAKE_COMMAND} -DLFB=$<TARGET_FILE:lfb_app>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/examples_work -DSRC=${CMAKE_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/app/test_examples.cmake)
set_tests_properties(app.examples PROPERTIES LABELS long TIMEOUT 900)

# The Python reader (python/lfb, docs/python.md) against a real run and sweep of this lfb, and its
# matplotlib figures against the .dat files of `lfb plot`: with Debian's python3, the one
# python3-pandas, python3-matplotlib and python3-pytest install into (scripts/install-deps.sh);
# a pyenv or virtualenv python3 first on PATH may have neither. Labelled long: its sweep runs 4 s
# of bed, seconds in the release build and minutes under the sanitizers.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
lfb_require(Python3 "python3-pandas python3-matplotlib python3-pytest" COMPONENTS Interpreter)
add_test(NAME python.reader
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python_work
                 --ignore=${CMAKE_SOURCE_DIR}/python/tests/test_binding.py
                 ${CMAKE_SOURCE_DIR}/python/tests)
set_tests_properties(python.reader PROPERTIES LABELS long TIMEOUT 600
                     ENVIRONMENT "LFB_EXECUTABLE=$<TARGET_FILE:lfb_app>;PYTHONDONTWRITEBYTECODE=1")

# The compiled module lfb._core (python/, LFB_PYTHON: the release and ci presets, not the
# sanitizers') against the lfb program and a C++ stepping of the same case, bit for bit; this
# build's module first on the path. About 10 s in the release build.
if(TARGET lfb_core)
  add_executable(set_velocities_reference python/set_velocities_reference.cpp)
  target_link_libraries(set_velocities_reference PRIVATE lfb)
  add_test(NAME python.binding
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/python_binding_work
                   ${CMAKE_SOURCE_DIR}/python/tests/test_binding.py)
  set_tests_properties(python.binding PROPERTIES TIMEOUT 600 ENVIRONMENT
    "LFB_EXECUTABLE=$<TARGET_FILE:lfb_app>;LFB_SET_VELOCITIES_REFERENCE=$<TARGET_FILE:set_velocities_reference>;PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# profile_series.csv against a sphere in free fall; its resume is in app.resume.
add_test(NAME app.profile_series
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/test_profile_series.py
                 $<TARGET_FILE:lfb_app> ${CMAKE_CURRENT_BINARY_DIR}/profile_series_work)

# Packaging (packaging/): the man page and bash completion against the program's help; the Debian
# package's files; a project built against an install. The last two install this build's library,
# which a sanitizer or fuzzer build links only with its runtime: they run in the other builds.
add_test(NAME packaging.cli_docs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_cli_docs.py
                 $<TARGET_FILE:lfb_app> ${CMAKE_SOURCE_DIR}/packaging/lfb.1.in
                 ${CMAKE_SOURCE_DIR}/packaging/lfb.bash)
find_program(LFB_DPKG_DEB dpkg-deb)
if(NOT LFB_SANITIZE AND NOT LFB_FUZZ)
  add_test(NAME packaging.consumer COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
           -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
           -DCXX=${CMAKE_CXX_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_consumer.cmake)
  if(LFB_DPKG_DEB)
    add_test(NAME packaging.deb COMMAND ${CMAKE_COMMAND} -DCPACK=${CMAKE_CPACK_COMMAND}
             -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/deb_work
             -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_deb.cmake)
  endif()
endif()
