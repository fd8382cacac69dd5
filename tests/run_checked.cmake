# run_checked(WHAT <what it does> [SHOW] COMMAND <command...>) for the ctest scripts run
# with cmake -P: runs the command and stops the test, naming <what> with the exit status
# and both streams, when it does not exit with 0. Sets out and err for the caller; with
# SHOW, prints the command's standard output first (pass or fail).
function(run_checked)
  cmake_parse_arguments(PARSE_ARGV 0 arg "SHOW" "WHAT" "COMMAND")
  execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(arg_SHOW)
    message(STATUS "${out}")
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${arg_WHAT} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
