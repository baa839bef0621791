# run_case.cmake: ctest driver for one scenario. Runs HYDLUA SCRIPT in a fresh
# WORKDIR and fails unless it exits 0 and leaves out/NAME.csv there.
#   cmake -DHYDLUA=... -DSCRIPT=... -DNAME=... -DWORKDIR=... -P run_case.cmake
foreach(v HYDLUA SCRIPT NAME WORKDIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_case.cmake: -D${v}=... missing")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${HYDLUA} ${SCRIPT}
  WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME}: hydlua ${SCRIPT} exited with ${rc}")
endif()
if(NOT EXISTS ${WORKDIR}/out/${NAME}.csv)
  message(FATAL_ERROR "${NAME}: ${WORKDIR}/out/${NAME}.csv was not written")
endif()
message(STATUS "${NAME}: ok, wrote out/${NAME}.csv")
