# Inputs at the edges of the physics behave: each runs cleanly (or stops with the message that
# says why) and reports what the physics says.
#  - u_sf below u_mf (0.04 < 0.065 m/s): the bed stays packed (solid fraction >= 0.57);
#  - u_sf above the terminal velocity (0.6 > 0.54 m/s): `lfb check` warns that the bed is carried
#    to the lid and estimates the lid load; with the paper's soft contacts the run stops at the
#    lid with a message that names it, with contacts stiff enough it runs cleanly and its summary
#    says the bed reached the lid;
#  - one particle; restitution 1 and 0.05; the fluctuations off.
# Inputs: LFB (the program), WORK (a scratch folder), SRC (the source tree).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/helpers.cmake)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# Runs into WORK/name with the --set options of ARGN, expects exit 0 and a summary.json, and
# leaves it in `summary` (JSON text).
function(run_edge name)
  set(sets "")
  foreach(s ${ARGN})
    list(APPEND sets --set ${s})
  endforeach()
  expect_status(0 ${LFB} run --out ${WORK}/${name} ${sets} --quiet)
  expect_files("lfb run (${name})" ${WORK}/${name} summary.json timeseries.csv particles.csv)
  file(READ ${WORK}/${name}/summary.json text)
  set(summary "${text}" PARENT_SCOPE)
endfunction()

# Below minimum fluidization: packed.
run_edge(packed liquid.superficial_velocity_m_s=0.04 time.duration_s=2)
string(JSON eps GET "${summary}" bed solid_fraction mean)
if(eps LESS 0.57)
  message(FATAL_ERROR "u_sf = 0.04 m/s < u_mf: solid fraction ${eps}, a packed bed holds >= 0.57")
endif()
message(STATUS "u_sf below u_mf: solid fraction ${eps} (packed)")

# Above the terminal velocity.
execute_process(COMMAND ${LFB} check --set liquid.superficial_velocity_m_s=0.6
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "above the terminal velocity: the bed will be carried to the lid"
   OR NOT out MATCHES "lid load, bed packed" OR NOT out MATCHES "would overlap it by about")
  message(FATAL_ERROR "lfb check at u_sf = 0.6 m/s (exit ${rc}) does not warn of the lid:\n${out}")
endif()
execute_process(COMMAND ${LFB} run --out ${WORK}/lid_soft --set liquid.superficial_velocity_m_s=0.6
                --set time.duration_s=2 --quiet RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "overlaps the lid by .*lfb check")
  message(FATAL_ERROR "u_sf = 0.6 m/s with k = 100 N/m: exit ${rc}, message: ${err}")
endif()
run_edge(lid_stiff liquid.superficial_velocity_m_s=0.6 contact.stiffness_n_m=1e4 time.duration_s=1)
string(JSON warnings GET "${summary}" warnings)
string(JSON valid GET "${summary}" valid)
if(valid OR NOT warnings MATCHES "the bed reached the lid")
  message(FATAL_ERROR "u_sf = 0.6 m/s, stiff contacts: the summary does not say the bed reached "
                      "the lid (valid ${valid}): ${warnings}")
endif()

# One particle; restitution at both ends; no fluctuations.
run_edge(one_particle particles.count=1 time.duration_s=1)
string(JSON n GET "${summary}" particles)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "one particle: the summary counts ${n}")
endif()
run_edge(elastic contact.restitution=1.0 contact.wall_restitution=1.0 time.duration_s=1)
run_edge(sticky contact.restitution=0.05 contact.wall_restitution=0.05 time.duration_s=1)
run_edge(sticky_exact contact.restitution=0.05 contact.wall_restitution=0.05
         contact.restitution_calibration=\"exact\" time.duration_s=1)
run_edge(no_fluctuations liquid.fluctuations=\"off\" time.duration_s=1)
foreach(name elastic sticky sticky_exact no_fluctuations)
  file(READ ${WORK}/${name}/summary.json text)
  string(JSON theta GET "${text}" granular_temperature_m2_s2 mean)
  if(NOT theta GREATER 0)
    message(FATAL_ERROR "${name}: granular temperature ${theta}, expected a positive number")
  endif()
endforeach()
