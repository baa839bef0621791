-- hydlua-scm-1.rockspec: `luarocks make` builds hyd with CMake (the cmake build
-- type) and installs hyd.core, the Lua modules and the hydlua host into the rock
-- tree, and the LuaLS definitions (types/) into the rock's directory. Debian 12's
-- packages provide the C dependencies (setup.sh lists them).
-- .ci/run's luarocks stage (tests/luarocks.sh) installs it into a temporary tree
-- and requires "hyd" from there.
rockspec_format = "3.0"
package = "hydlua"
version = "scm-1"
source = {
  url = "git+file://.",   -- `luarocks make` builds the working tree it runs in
}
description = {
  summary = "NASA TM-101644's servovalve/actuator simulation for Lua 5.4",
  detailed = [[
    A C core (SUNDIALS CVODE, LAPACK) registered as Lua userdata (require "hyd"),
    with signals, parameter sets, studies, linearisation and gnuplot figures.
  ]],
  license = "see the repository",
}
dependencies = {
  "lua >= 5.4, < 5.5",
}
build = {
  type = "cmake",
  variables = {
    CMAKE_BUILD_TYPE = "Release",
    CMAKE_INSTALL_PREFIX = "$(PREFIX)",
    HYD_LUA_INSTALL_DIR = "$(LUADIR)",
    HYD_CMOD_INSTALL_DIR = "$(LIBDIR)",
    CMAKE_INSTALL_BINDIR = "$(BINDIR)",
    HYD_LUALS_INSTALL_DIR = "$(PREFIX)/luals",   -- `luarocks show --rock-dir hydlua`/luals
    CMAKE_INSTALL_DOCDIR = "$(PREFIX)/doc",       -- README, docs/, examples/ (scripts)
    BUILD_TESTING = "OFF",
    HYD_BENCH = "OFF",
  },
}
