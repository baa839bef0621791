# symbols.cmake: ctest check that the build exports only what it must (issue 11).
#   core.so: exactly one defined dynamic symbol, luaopen_hyd_core.
#   hydlua:  the Lua API, luaopen_hyd_core and the C runtime's own symbols; no
#            core name (hyd_*, the binding's helpers) that could capture a
#            same-named function of a C module hydlua loads.
#   cmake -DCORE=.../core.so -DHYDLUA=.../hydlua [-DNM=nm] -P symbols.cmake
# Prints "SKIP: ..." (ctest's SKIP_REGULAR_EXPRESSION) when nm is not installed.
foreach(v CORE HYDLUA)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "symbols.cmake: -D${v}=... missing")
  endif()
endforeach()
if(NOT NM)
  find_program(NM NAMES nm)
endif()
if(NOT NM)
  message(STATUS "SKIP: nm not found, exported symbols not checked")
  return()
endif()

# The names of the defined dynamic symbols of file, into var (a list).
function(exported file var)
  execute_process(COMMAND ${NM} -D --defined-only ${file}
    OUTPUT_VARIABLE out RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm -D --defined-only ${file} failed: ${err}")
  endif()
  string(REGEX MATCHALL "[^ \n]+\n" lines "${out}")
  set(names)
  foreach(l ${lines})
    string(STRIP "${l}" l)
    list(APPEND names "${l}")
  endforeach()
  set(${var} ${names} PARENT_SCOPE)
endfunction()

exported(${CORE} core)
if(NOT core STREQUAL "luaopen_hyd_core")
  list(LENGTH core n)
  message(FATAL_ERROR "core.so exports ${n} symbols, expected luaopen_hyd_core alone: ${core}")
endif()

exported(${HYDLUA} host)
set(bad)
foreach(s ${host})
  # lua_*/luaL_*/luaopen_*: the Lua API (when liblua is linked statically);
  # _*, main, data_start, std{in,out,err}@GLIBC: the C runtime's and the linker's.
  if(NOT s MATCHES "^(lua_|luaL_|luaopen_|_|main$|data_start$|std(in|out|err)@)")
    list(APPEND bad ${s})
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "hydlua exports names of the core: ${bad}")
endif()
list(LENGTH host n)
message(STATUS "symbols: core.so exports luaopen_hyd_core only; hydlua ${n} symbols, none of the core's")
