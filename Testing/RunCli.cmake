# ctest -P script: CLI with ARGS must exit with status EXIT (0 when not
# given), its output (stdout and stderr) must match PASS and must not match
# FAIL. ctest's PASS_REGULAR_EXPRESSION alone would ignore the exit status.
if(NOT DEFINED EXIT)
  set(EXIT 0)
endif()
execute_process(COMMAND "${CLI}" ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT rc STREQUAL "${EXIT}")
  message(FATAL_ERROR "expected exit status ${EXIT}, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT PASS STREQUAL "" AND NOT all MATCHES "${PASS}")
  message(FATAL_ERROR "the output does not match '${PASS}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT FAIL STREQUAL "" AND all MATCHES "${FAIL}")
  message(FATAL_ERROR "the output matches '${FAIL}'\nstdout: ${out}\nstderr: ${err}")
endif()
message(STATUS "exit status ${rc}, output as expected:\n${out}${err}")
