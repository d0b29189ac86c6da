# expect_error(WHAT NEEDLE ARGS...): runs ${CLI} ARGS... and fails unless it exits non-zero with
# exactly one stderr line matching NEEDLE (the CLI's contract for bad input).
function(expect_error what needle)
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  string(STRIP "${err}" err)
  string(FIND "${err}" "\n" nl)
  if(rc EQUAL 0 OR NOT nl EQUAL -1 OR NOT err MATCHES "${needle}")
    message(FATAL_ERROR "${what}: expected one error line matching '${needle}', got (${rc}): ${err}")
  endif()
endfunction()
