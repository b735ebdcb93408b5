# A million particles: `lfb check` accepts the case and `lfb run` takes 20 steps of it (random
# insertion into a column 0.5 m across and 5 m tall, the liquid model on).
# Inputs: LFB (the program), WORK (a scratch folder).
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/helpers.cmake)
file(REMOVE_RECURSE ${WORK})
set(big --set particles.count=1000000 --set column.diameter_m=0.5 --set column.height_m=5.0)
expect_status(0 ${LFB} check ${big})
expect_status(0 ${LFB} run --out ${WORK}/million ${big} --set time.duration_s=0.0002
              --set output.interval_s=0.0001 --set measure.sample_interval_s=0.0001
              --set liquid.update_interval_s=0.0001 --quiet)
file(READ ${WORK}/million/summary.json text)
string(JSON n GET "${text}" particles)
string(JSON steps GET "${text}" steps)
if(NOT n EQUAL 1000000 OR NOT steps EQUAL 20)
  message(FATAL_ERROR "a million particles: the summary counts ${n} particles, ${steps} steps")
endif()
expect_lines(${WORK}/million/particles.csv 1000001 "a header and a million rows")
file(REMOVE_RECURSE ${WORK})  # a hundred megabytes of particles.csv
