# bench/: benchmark programs (they measure and print; they are not tests).
add_executable(bench_rhs ${CMAKE_CURRENT_SOURCE_DIR}/rhs.c)
target_link_libraries(bench_rhs PRIVATE hyd_static)
set_target_properties(bench_rhs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
target_include_directories(bench_rhs PRIVATE ${PROJECT_SOURCE_DIR}/tests/c)   # fixtures.h
add_executable(bench_handrk4 ${CMAKE_CURRENT_SOURCE_DIR}/handrk4.c)
target_link_libraries(bench_handrk4 PRIVATE hyd_static)
set_target_properties(bench_handrk4 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
target_include_directories(bench_handrk4 PRIVATE ${PROJECT_SOURCE_DIR}/tests/c)   # fixtures.h
add_executable(bench_linsol ${CMAKE_CURRENT_SOURCE_DIR}/linsol.c)
target_link_libraries(bench_linsol PRIVATE hyd_static)
set_target_properties(bench_linsol PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
target_include_directories(bench_linsol PRIVATE ${PROJECT_SOURCE_DIR}/tests/c)   # fixtures.h
add_executable(bench_axes ${CMAKE_CURRENT_SOURCE_DIR}/axes.c)
target_link_libraries(bench_axes PRIVATE hyd_static)
set_target_properties(bench_axes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
target_include_directories(bench_axes PRIVATE ${PROJECT_SOURCE_DIR}/tests/c)   # fixtures.h
