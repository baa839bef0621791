-- hyd.sweep: design studies. A parameter sweep (the full factorial of lists of
-- values, or the lists zipped) or a Monte Carlo study (seeded draws) of one
-- scenario, each run reduced to a few numbers, all runs done by the C core on
-- worker threads (src/sim/sweep.c). Results are a study: rows of the varied
-- values and the outputs, with status and message per row, CSV output, and
-- sharding (K-th of N disjoint slices, merged back by merge()).
--
--   local sweep = require("hyd.sweep")          -- also hyd.sweep, hyd.montecarlo, hyd.dist
--   local st = sweep{ params = p, vary = { ["valve.bandwidth_hz"] = { 10, 25, 50 } },
--                     command = sig, t_end = 1, outputs = { peak = "max:xg" }, workers = 2 }
--   st:write_csv("out/study.csv")
--
-- Design: vary = { [path] = values } (paths sorted) or { { path, values }, ... }
-- (in that order); the first path is the outer loop, the last varies fastest.
-- Paths are section.key of hyd.params.schema; valve.tau and valve.bandwidth_hz
-- replace each other (as hyd.merge). montecarlo{ samples, seed = 1, draw = {
-- [path] = hyd.dist.uniform(lo, hi) | normal(mu, sigma) | lognormal(mu, sigma) |
-- choice{...} } }: draw j of sample i is a pure function of (seed, i, j), so the
-- values do not depend on workers, chunks or shards.
--
-- Outputs (name = spec, or { { name, spec }, ... }): "max:col", "min:col",
-- "absmax:col", "ptp:col" (max - min), "mean:col", "rms:col", "tmax:col" / "tmin:col"
-- (time of the extreme), each also over a window "op:col:t0:t1"; "final:col",
-- "at:T:col" (as run:at); "stat:name" (run.stats: steps, rhs_evals, events, ...).
-- Every value equals what the same run done with sys:simulate gives, exactly.
--
-- Units: on an SI set (params.units = "si") the varied and drawn values are SI,
-- and the outputs are in the units of an SI run (the C column table's); each row's
-- set is converted to inch-lbf once, as hyd.system converts it.
--
-- Runs: the command, load_force (a motor's load_torque), t_end, output_dt and solver options are
-- sys:simulate's and shared by every run. A signal command runs on `workers` threads (default: the
-- CPUs online); a Lua function command runs one run after another on the calling
-- thread, since only it may call into Lua (study.note says so). Each row is ok or
-- failed with its message: an invalid parameter set ("hyd.system: ..."), a solver
-- failure (run.message's words), an error in a command function. A failure never
-- stops the sweep. Progress (runs, rate, time left) goes to stderr when it is a
-- terminal; progress = true also prints it to a file or pipe, a line each ~10 % of
-- the runs; progress = false silences it.
--
-- This file holds the entry points and expands the designs: the options' readers
-- are lua/hyd/study_options.lua, the draws lua/hyd/study_draws.lua, the runs
-- lua/hyd/study_run.lua, the study object lua/hyd/study.lua, its CSV, reading and
-- merging lua/hyd/study_csv.lua, the scripts' options lua/hyd/study_script.lua
-- (the last two loaded when first used). Misuse (an unknown option, parameter
-- path or column, a bad output spec) raises before any run.
local opts = require("hyd.study_options")
local draws = require("hyd.study_draws")
local run = require("hyd.study_run")
local study = require("hyd.study")

local M = {}
local bad, entry, show, check_keys, check_int = opts.bad, opts.entry, opts.show, opts.check_keys, opts.check_int
local check_path, named_list, SWEEP_KEYS, MC_KEYS = opts.check_path, opts.named_list, opts.SWEEP_KEYS, opts.MC_KEYS
local run_design, Dist = run.run_design, draws.Dist

M.uniform01, M.dist = draws.uniform01, draws.dist
M.core_set = run.core_set   -- for hyd.fit, which runs its sets through core.sweep too
M.run_core = run.run_core   -- hyd.fit's runs, likewise

-- lua/hyd/study_csv.lua, loaded when first used (tail calls: their error levels
-- still point at the caller).
function M.parse_csv(s, path) return require("hyd.study_csv").parse_csv(s, path) end
function M.read_csv(path) return require("hyd.study_csv").read_csv(path) end
function M.merge(paths, out) return require("hyd.study_csv").merge(paths, out) end

local function sweep(o)
  local what = "hyd.sweep"
  if type(o) ~= "table" then bad("%s: expected a table of options, got %s", what, type(o)) end
  check_keys(o, SWEEP_KEYS, what)
  local names, lists = named_list(o.vary or {}, what .. ": vary")
  for k, name in ipairs(names) do
    check_path(name, what .. ": vary")
    local l = lists[k]
    if type(l) ~= "table" or #l == 0 then bad("%s: vary[%s]: expected a non-empty array of values", what, show(name)) end
  end
  local n
  if o.zip then
    n = #names > 0 and #lists[1] or 1
    for k, name in ipairs(names) do
      if #lists[k] ~= n then
        bad("%s: zip: vary[%s] has %d values, vary[%s] %d", what, show(name), #lists[k], show(names[1]), n)
      end
    end
  else
    n = 1
    for _, l in ipairs(lists) do n = n * #l end
  end
  local design = { names = names, n = n, definition = { lists = lists, zip = o.zip and true or false } }
  if o.zip then
    function design.value(i)
      local v = {}
      for k, l in ipairs(lists) do v[k] = l[i] end
      return v
    end
  else
    -- Row i in nested-loop order: the first name outermost, the last fastest.
    function design.value(i)
      local v, r = {}, i - 1
      for k = #lists, 1, -1 do
        local l = lists[k]
        v[k] = l[r % #l + 1]
        r = r // #l
      end
      return v
    end
  end
  return run_design(o, what, design, { kind = o.zip and "zip" or "factorial" })
end

local function montecarlo(o)
  local what = "hyd.montecarlo"
  if type(o) ~= "table" then bad("%s: expected a table of options, got %s", what, type(o)) end
  check_keys(o, MC_KEYS, what)
  local samples = check_int(o.samples, what, "samples", 1)
  if not samples then bad("%s: samples is required (an integer >= 1)", what) end
  local seed = o.seed == nil and 1 or math.tointeger(o.seed)
  if not seed then bad("%s: seed = %s: expected an integer", what, show(o.seed)) end
  local names, dists = named_list(o.draw or {}, what .. ": draw")
  if #names == 0 then bad("%s: draw is required: { [\"section.key\"] = hyd.dist.normal(mu, sigma), ... }", what) end
  for k, name in ipairs(names) do
    check_path(name, what .. ": draw")
    if getmetatable(dists[k]) ~= Dist then
      bad("%s: draw[%s]: expected a distribution (hyd.dist.uniform, normal, lognormal, choice), got %s",
        what, show(name), type(dists[k]))
    end
  end
  local design = { names = names, n = samples, definition = { seed = seed, draw = dists } }
  function design.value(i)
    local v = {}
    for j, d in ipairs(dists) do
      v[j] = d:sample(M.uniform01(seed, i, j, 0), M.uniform01(seed, i, j, 1))
    end
    return v
  end
  return run_design(o, what, design, { kind = "montecarlo", seed = seed })
end

--- sweep{ params =, vary = { [path] = { values } } | { { path, { values } }, ... },
---   zip = false, command =, t_end =, output_dt =, solver =, outputs = { name = "max:xg" },
---   workers = cpu count, shard = { K, N }, progress = true, chunk = n } -> study
function M.sweep(o)
  local st = entry(sweep, o)   -- not a tail call: error levels
  return st
end

--- montecarlo{ params =, samples = n, seed = 1, draw = { [path] = hyd.dist.* }, ... } -> study
function M.montecarlo(o)
  local st = entry(montecarlo, o)
  return st
end

-- --- scripts: --shard K/N and friends (lua/hyd/study_script.lua) -----------------------------

M.USAGE = "options: --shard K/N, --workers N, --out DIR, --no-plot, --merge FILE..."

--- Options from a study script's arg: { shard = { K, N }, workers, out = "out",
--- plot = true, merge = { files } }. Raises (plain message) on a bad option.
function M.args(argv, usage) return require("hyd.study_script").args(argv, usage or M.USAGE) end

--- "out/study.csv", { 2, 4 } -> "out/study.shard-2-of-4.csv" (the path itself without a shard).
function M.shard_path(path, shard) return require("hyd.study_script").shard_path(path, shard) end

M.Study = study.Study


return setmetatable(M, { __call = function(_, o)
  local st = entry(sweep, o)
  return st
end })
