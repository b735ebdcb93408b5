# The Di Felice drag's lanes (src/lfb/fluid/drag_lanes.cpp) call glibc's vector exp and log10.
# GCC falls back to scalar calls without a word when it cannot vectorize the loop (a select it
# turns into a branch is enough, as of 2026-12-17), and the paper's case then runs 30% slower.
# Usage: cmake -DNM=nm -DLIB=liblfb.a -P check_vector_math.cmake
execute_process(COMMAND ${NM} -u ${LIB} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} -u ${LIB} failed (${rc})")
endif()
foreach(f exp log10)
  if(NOT undefined MATCHES "_ZGV[a-z]N[0-9]+v_${f}")
    message(FATAL_ERROR "${LIB} calls no vector ${f} (_ZGV?N?v_${f}): the drag lanes' loop in "
                        "drag_lanes.cpp was not vectorized (g++ -fopt-info-vec-missed says why)")
  endif()
endforeach()
message(STATUS "the drag lanes call the vector exp and log10")
