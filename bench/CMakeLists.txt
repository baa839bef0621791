# bench/: benchmark programs (they measure and print; they are not tests):
# build/bench/bench_<name> from bench/<name>.c, each with the C tests' fixtures.h.
foreach(name rhs handrk4 linsol axes)
  add_executable(bench_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
  target_link_libraries(bench_${name} PRIVATE hyd_static)
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/c)   # fixtures.h
endforeach()
