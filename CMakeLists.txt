# hydlua: one build for the C module hyd.core, the hydlua host and the tests.
cmake_minimum_required(VERSION 3.20)   # FindLua knows 5.4 from 3.18; ctest --test-dir from 3.20
project(hydlua VERSION 0.1.0 LANGUAGES C CXX)   # C++: src/model/numtext_digits.cc only

include(GNUInstallDirs)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(HYD_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -pedantic -Wshadow $<$<COMPILE_LANGUAGE:C>:-Wmissing-prototypes>)
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(HYD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- dependencies ---------------------------------------------------------
# Debian's SUNDIALS config exports SUNDIALS::<lib>_shared/_static and makes
# SUNDIALS::<lib> INTERFACE aliases of the _shared ones; we use the aliases.
# SUNDIALS 6.x (the code uses 6.4's API). Debian's is compiled without
# optimisation; -DSUNDIALS_DIR=<prefix>/lib/cmake/sundials (or SUNDIALS_ROOT)
# builds against another installation (README, "Speed").
find_package(SUNDIALS 6.0...<7.0 REQUIRED)
message(STATUS "SUNDIALS ${SUNDIALS_VERSION}: ${SUNDIALS_DIR}")
# An installed hydlua and core.so keep the run path to a SUNDIALS outside the
# system's directories (Debian's own adds none): without it they would load
# Debian's libsundials_cvodes.so.6, the same soname, unoptimised, silently.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
find_package(Lua 5.4 REQUIRED)
# LAPACK is not linked: src/sim/lapack.c loads it on first use (dlopen), the
# reference BLAS + LAPACK of Debian's libblas3/liblapack3 first, so no process
# pays for it at start-up and no OpenBLAS thread pool ever starts for a 6x6
# eigenproblem. Their alternatives' directories under the multiarch libdir:
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(HYD_LIBDIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
else()
  set(HYD_LIBDIR /usr/lib)
endif()
set(HYD_REF_BLAS "${HYD_LIBDIR}/blas/libblas.so.3" CACHE FILEPATH "reference BLAS, loaded on first use")
set(HYD_REF_LAPACK "${HYD_LIBDIR}/lapack/liblapack.so.3" CACHE FILEPATH "reference LAPACK, loaded on first use")
if(NOT EXISTS ${HYD_REF_LAPACK})
  message(WARNING "${HYD_REF_LAPACK} not found (apt-get install liblapack3): "
    "linearize will try the system's liblapack.so.3")
endif()
find_package(Threads REQUIRED)   # src/sim/sweep.c's worker pool
# Levenberg-Marquardt (src/sim/lsq.c, hyd.fit) and NLopt (src/sim/optim.c,
# hyd.optimize): Debian's libcminpack-dev and libnlopt-dev, found by pkg-config
# for their headers. Not linked: src/sim/dynlib.c loads each on first use (each
# library mapped costs every process start-up time), by the soname of the one
# found (libcminpack.so.1, libnlopt.so.0), which these cache entries can change.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMINPACK REQUIRED cminpack)
pkg_check_modules(NLOPT REQUIRED nlopt)
foreach(lib CMINPACK NLOPT)
  string(TOLOWER ${lib} name)
  find_library(HYD_${lib}_FILE NAMES ${name} HINTS ${${lib}_LIBRARY_DIRS} REQUIRED)
  get_filename_component(real ${HYD_${lib}_FILE} REALPATH)
  get_filename_component(real ${real} NAME)
  string(REGEX MATCH "^lib[^/]*\\.so\\.[0-9]+" soname "${real}")
  if(NOT soname)
    set(soname lib${name}.so)
  endif()
  set(HYD_${lib}_LIB ${soname} CACHE STRING "the ${name} library hyd loads on first use (dlopen)")
endforeach()
# The number formatter's digits (src/model/numtext_digits.cc): Debian's
# header-only Dragonbox (libdragonbox-dev), compiled without exceptions or RTTI:
# it needs no C++ runtime at all, so neither hydlua, hyd/core.so nor the FMU maps
# libstdc++ or libgcc_s, each of which would cost every process at start-up
# (libstdc++ about 2 ms here). The targets link with the C driver.
find_package(dragonbox 1.1 CONFIG REQUIRED)
set(HYD_NUMTEXT_LIBS dragonbox::dragonbox -static-libgcc)
# The sparse linear solver for large systems (src/sim/linsol.c): SUNDIALS'
# sunlinsol_klu over SuiteSparse's KLU (Debian: libsuitesparse-dev), linked
# statically (their archives are PIC): as shared libraries these six cost every
# process about 1 ms at start-up, used or not. The band and sparse matrices are
# in libsundials_cvodes already.
foreach(lib klu amd colamd btf suitesparseconfig)
  find_library(HYD_${lib}_A NAMES lib${lib}.a REQUIRED)
endforeach()
set(HYD_KLU_LIBS $<TARGET_FILE:SUNDIALS::sunlinsolklu_static> ${HYD_klu_A} ${HYD_amd_A}
  ${HYD_colamd_A} ${HYD_btf_A} ${HYD_suitesparseconfig_A})
# CVODES, not CVODE: the same API plus forward sensitivities (src/sim/sens.c).
# The two libraries define the same symbols, so only CVODES is linked.
foreach(t cvodes nvecserial sunmatrixdense sunlinsoldense sunlinsolklu_static)
  if(NOT TARGET SUNDIALS::${t})
    message(FATAL_ERROR "SUNDIALS config does not provide SUNDIALS::${t}")
  endif()
endforeach()

# --- the core: model + sim + binding, compiled once -------------------------
file(GLOB HYD_MODEL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/model/*.c
  ${PROJECT_SOURCE_DIR}/src/model/*.cc)
file(GLOB HYD_SIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.c)
file(GLOB HYD_LUA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/lua/*.c)
list(FILTER HYD_LUA_SOURCES EXCLUDE REGEX "/hydlua\\.c$")
# src/fmu: an FMU's description, modelDescription.xml and the zip (for the
# exporter, hyd.fmu.export); its fmi2.c is the FMU's binary alone (below).
file(GLOB HYD_FMU_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/fmu/*.c)
list(FILTER HYD_FMU_SOURCES EXCLUDE REGEX "/fmi2\\.c$")

# The source revision (core.revision, run metadata): `git describe` at every build.
set(HYD_REVISION_C ${CMAKE_BINARY_DIR}/generated/revision.c)
add_custom_target(hyd_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${HYD_REVISION_C}
          -P ${PROJECT_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${HYD_REVISION_C} VERBATIM)

add_library(hyd_objs OBJECT
  ${HYD_MODEL_SOURCES} ${HYD_SIM_SOURCES} ${HYD_FMU_SOURCES} ${HYD_LUA_SOURCES}
  ${HYD_REVISION_C})
add_dependencies(hyd_objs hyd_revision)
# Hidden by default: core.so exports luaopen_hyd_core alone (HYD_EXPORT in
# src/lua/binding.h), so no core name can capture a same-named function of a C
# module loaded later, and hydlua (-Wl,-E below) re-exports none of them.
set_target_properties(hyd_objs PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# ... and nothing of libgcc's static archives (-static-libgcc) either
# (tests/symbols.cmake): neither core.so nor hydlua (-Wl,-E) re-exports them.
set(HYD_HIDE_ARCHIVES "LINKER:--exclude-libs,libgcc_eh.a:libgcc.a:libsundials_sunlinsolklu.a:libklu.a:libamd.a:libcolamd.a:libbtf.a:libsuitesparseconfig.a")
target_include_directories(hyd_objs PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Only the binding sees lua.h: a model or sim file including it fails to build.
set_source_files_properties(${HYD_LUA_SOURCES} PROPERTIES
  INCLUDE_DIRECTORIES "${LUA_INCLUDE_DIR}")
set(HYD_LINK_LIBS
  SUNDIALS::cvodes SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense ${HYD_KLU_LIBS} ${HYD_NUMTEXT_LIBS}
  Threads::Threads ${CMAKE_DL_LIBS} m)
target_link_libraries(hyd_objs PUBLIC ${HYD_LINK_LIBS})
target_include_directories(hyd_objs PRIVATE ${CMINPACK_INCLUDE_DIRS} ${NLOPT_INCLUDE_DIRS})
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sim/dynlib.c PROPERTIES
  COMPILE_DEFINITIONS "HYD_CMINPACK_LIB=\"${HYD_CMINPACK_LIB}\";HYD_NLOPT_LIB=\"${HYD_NLOPT_LIB}\"")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/model/numtext_digits.cc PROPERTIES
  COMPILE_OPTIONS "-fno-exceptions;-fno-rtti")
# klu.h, which sunlinsol_klu.h includes, is in SuiteSparse's directory
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sim/linsol.c PROPERTIES
  INCLUDE_DIRECTORIES "$<TARGET_PROPERTY:SUNDIALS::KLU,INTERFACE_INCLUDE_DIRECTORIES>")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sim/lapack.c PROPERTIES
  COMPILE_DEFINITIONS "HYD_REF_BLAS=\"${HYD_REF_BLAS}\";HYD_REF_LAPACK=\"${HYD_REF_LAPACK}\"")

# Static archive of the same objects for the C tests: they pull only what
# they use, so a model test needs no Lua symbols.
add_library(hyd_static STATIC $<TARGET_OBJECTS:hyd_objs>)
target_include_directories(hyd_static PUBLIC ${PROJECT_SOURCE_DIR}/src
  ${CMINPACK_INCLUDE_DIRS} ${NLOPT_INCLUDE_DIRS})
target_link_libraries(hyd_static PUBLIC ${HYD_LINK_LIBS})

# The Lua C module hyd.core -> build/hyd/core.so. Not linked to liblua: the
# interpreter that loads it (lua5.4 or hydlua) provides the Lua API.
add_library(hyd_core MODULE $<TARGET_OBJECTS:hyd_objs>)
target_link_libraries(hyd_core PRIVATE ${HYD_LINK_LIBS})
target_link_options(hyd_core PRIVATE ${HYD_HIDE_ARCHIVES})
set_target_properties(hyd_core PROPERTIES LINKER_LANGUAGE C
  PREFIX "" OUTPUT_NAME core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/hyd)

# The FMU's binary, build/fmu/hydfmu.so, which hyd.fmu.export copies into every
# FMU as binaries/linux64/<name>.so: the FMI 2.0 co-simulation functions
# (src/fmu/fmi2.c) over the model and the stepping session, pulled from
# hyd_static's PIC objects (no Lua object is used), and SUNDIALS linked
# statically (Debian's libsundials_*.a are position-independent), so the FMU
# needs nothing installed beside it but libc and libm. Only the fmi2* functions
# are exported: our objects are hidden and --exclude-libs hides SUNDIALS', so an
# importer with its own SUNDIALS (OpenModelica's) never binds to ours.
set(HYD_FMU_SUNDIALS)
foreach(lib ${HYD_LINK_LIBS})   # the static twin of each SUNDIALS library the project links
  if(lib MATCHES "^SUNDIALS::(.+)$")
    list(APPEND HYD_FMU_SUNDIALS SUNDIALS::${CMAKE_MATCH_1}_static)
  endif()
endforeach()
add_library(hyd_fmu MODULE ${PROJECT_SOURCE_DIR}/src/fmu/fmi2.c)
add_dependencies(hyd_fmu hyd_static)
target_include_directories(hyd_fmu PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hyd_fmu PRIVATE $<TARGET_FILE:hyd_static> ${HYD_FMU_SUNDIALS}
  ${HYD_KLU_LIBS} ${HYD_NUMTEXT_LIBS} m -Wl,--exclude-libs,ALL -Wl,--no-undefined)
set_target_properties(hyd_fmu PROPERTIES LINKER_LANGUAGE C PREFIX "" OUTPUT_NAME hydfmu
  C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fmu)

# hyd.fmu.export copies the build tree's binary while it exists, else the installed one.
set(HYD_FMU_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/hydlua CACHE PATH "where hydfmu.so goes")
if(IS_ABSOLUTE "${HYD_FMU_INSTALL_DIR}")
  set(HYD_FMU_INSTALL_ABS "${HYD_FMU_INSTALL_DIR}")
else()
  set(HYD_FMU_INSTALL_ABS "${CMAKE_INSTALL_PREFIX}/${HYD_FMU_INSTALL_DIR}")
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/lua/l_fmu.c PROPERTIES COMPILE_DEFINITIONS
  "HYD_FMU_BINARY_BUILD=\"${CMAKE_BINARY_DIR}/fmu/hydfmu.so\";HYD_FMU_BINARY_INSTALL=\"${HYD_FMU_INSTALL_ABS}/hydfmu.so\";HYD_VERSION=\"${PROJECT_VERSION}\"")

# The host: lua.c-style interpreter with hyd.core preloaded.
# Both may be set (relative to the prefix, or absolute: luarocks passes its tree's
# LUADIR and LIBDIR, hydlua-scm-1.rockspec).
set(HYD_LUA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/lua/5.4 CACHE PATH
  "where the hyd/*.lua modules go")   # share/lua/5.4
# lib/lua/5.4, not ${CMAKE_INSTALL_LIBDIR}: /usr/local/lib/lua/5.4 is on lua5.4's
# default cpath, a multiarch lib/x86_64-linux-gnu/lua/5.4 under /usr/local is not.
set(HYD_CMOD_INSTALL_DIR lib/lua/5.4 CACHE PATH "where hyd/core.so goes")
if(IS_ABSOLUTE "${HYD_LUA_INSTALL_DIR}")
  set(HYD_LUA_INSTALL_ABS "${HYD_LUA_INSTALL_DIR}")
else()
  set(HYD_LUA_INSTALL_ABS "${CMAKE_INSTALL_PREFIX}/${HYD_LUA_INSTALL_DIR}")
endif()

# The source tree's modules compiled by luac (Debian's lua5.4), each under its own
# path as chunk name and stamped with its time (touch -r): hydlua in this build
# tree loads a module from its bytecode while the source still has that time
# (src/lua/hydlua.c, search_bytecode),
# which spares a short script most of what requiring hyd costs it.
find_program(HYD_LUAC NAMES luac5.4 luac)
set(HYD_LUAC_DIR ${CMAKE_BINARY_DIR}/luac)
if(HYD_LUAC)
  file(GLOB HYD_LUA_MODULES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lua/hyd/*.lua)
  set(HYD_LUAC_OUTPUTS)
  foreach(src ${HYD_LUA_MODULES})
    get_filename_component(base ${src} NAME)
    set(out ${HYD_LUAC_DIR}/hyd/${base}c)
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${HYD_LUAC_DIR}/hyd
      COMMAND ${HYD_LUAC} -o ${out} ${src}
      COMMAND touch -r ${src} ${out}
      DEPENDS ${src} VERBATIM)
    list(APPEND HYD_LUAC_OUTPUTS ${out})
  endforeach()
  add_custom_target(hyd_luac ALL DEPENDS ${HYD_LUAC_OUTPUTS})
else()
  message(STATUS "no luac5.4: hydlua loads the modules from source")
endif()

add_executable(hydlua ${PROJECT_SOURCE_DIR}/src/lua/hydlua.c $<TARGET_OBJECTS:hyd_objs>)
target_include_directories(hydlua PRIVATE ${PROJECT_SOURCE_DIR}/src ${LUA_INCLUDE_DIR})
target_link_libraries(hydlua PRIVATE ${LUA_LIBRARIES} ${HYD_LINK_LIBS})
target_compile_definitions(hydlua PRIVATE
  HYD_VERSION="${PROJECT_VERSION}"
  HYD_BUILD_DIR="${CMAKE_BINARY_DIR}"
  HYD_SOURCE_LUA_DIR="${PROJECT_SOURCE_DIR}/lua"
  HYD_INSTALL_LUA_DIR="${HYD_LUA_INSTALL_ABS}"
  HYD_INSTALL_LUA_REL="${HYD_LUA_INSTALL_DIR}"
  HYD_INSTALL_BIN_REL="${CMAKE_INSTALL_BINDIR}"
  $<$<BOOL:${HYD_LUAC}>:HYD_LUAC_DIR="${HYD_LUAC_DIR}">)
# Export the host's symbols (-Wl,-E) so C modules loaded by hydlua (lfs,
# system.core used by busted) resolve the Lua API as they do under lua5.4, also
# when liblua is linked statically. The hyd objects are hidden (above), so what
# is exported is the Lua API and luaopen_hyd_core (tests/symbols.cmake checks).
target_link_options(hydlua PRIVATE ${HYD_HIDE_ARCHIVES})
set_target_properties(hydlua PROPERTIES LINKER_LANGUAGE C
  ENABLE_EXPORTS ON RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# hyd.fmu.export needs the FMU's binary wherever hyd.core is built
add_dependencies(hydlua hyd_fmu)
add_dependencies(hyd_core hyd_fmu)

# --- install ------------------------------------------------------------------
install(TARGETS hydlua RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hyd_core LIBRARY DESTINATION ${HYD_CMOD_INSTALL_DIR}/hyd)
install(TARGETS hyd_fmu LIBRARY DESTINATION ${HYD_FMU_INSTALL_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lua/hyd DESTINATION ${HYD_LUA_INSTALL_DIR}
  FILES_MATCHING PATTERN "*.lua")
# `man hydlua` (tests/spec/manpage_spec.lua keeps it equal to `hydlua --help`)
install(FILES ${PROJECT_SOURCE_DIR}/doc/hydlua.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
# The scenario scripts as examples and the docs they cite, where Debian puts a
# package's (share/doc/hydlua, share/doc/hydlua/examples); each script is
# self-contained, so `hydlua .../examples/case2.lua` runs from any directory
# (tests/spec/install_spec.lua).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
  FILES_MATCHING PATTERN "*.lua")
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/MODEL.md
  ${PROJECT_SOURCE_DIR}/docs/EXTENDING.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# lua-language-server definitions of hyd (types/: README, "Editor support"), for
# an editor's workspace.library; the rockspec puts them in the rock's directory.
set(HYD_LUALS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/hydlua/luals CACHE PATH
  "where the LuaLS definition files (types/*.lua) go")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/types/ DESTINATION ${HYD_LUALS_INSTALL_DIR}
  FILES_MATCHING PATTERN "*.lua")
# `cmake --build build --target luals` regenerates types/hyd_tables.lua from the C
# tables (tools/luals.lua; tests/spec/luals_spec.lua fails while it is stale).
add_custom_target(luals
  COMMAND hydlua ${PROJECT_SOURCE_DIR}/tools/luals.lua ${PROJECT_SOURCE_DIR}/types/hyd_tables.lua
  VERBATIM)

# --- benchmarks (bench/rhs.c; the Lua ones run under hydlua) ----------------
option(HYD_BENCH "build the benchmarks (bench/)" ON)
if(HYD_BENCH)
  add_subdirectory(bench)
endif()

# --- tests --------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
