# The assertion of the CLI test scripts (cli_*.cmake), included by each:
# check(<description> <condition...>) tests the condition as if() does, prints
# "ok" or "FAIL" with the description, and counts the failures in `failures`
# (each script ends with an error when it is not 0).
set(failures 0)
function(check what)
  if(${ARGN})
    message(STATUS "ok   ${what}")
  else()
    message(STATUS "FAIL ${what}")
    math(EXPR failures "${failures}+1")
    set(failures ${failures} PARENT_SCOPE)
  endif()
endfunction()
