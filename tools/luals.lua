-- tools/luals.lua: writes types/hyd_tables.lua, the generated half of hyd's
-- lua-language-server (LuaLS) definition files (types/hyd.lua is the written half:
-- the functions, methods and classes). Everything here comes from the running
-- module, so nothing is restated beside its owner:
--   * parameter sections, keys, units, listing names, meanings and rules from
--     hyd.core.schema() (src/model/schema.c), and sys:derived()'s fields;
--   * column names, units and meanings from hyd.column_table (src/model/columns.c);
--   * state names (solver.atol's keys) from hyd.states (src/model/states.c);
--   * the keys of every option table from the checker that refuses unknown keys
--     (src/lua/l_options.c, lua/hyd/options.lua): each is called with one unknown
--     key and its "expected one of ..." list is read back.
-- Only the option keys' types and one-line meanings are written here; a
-- key the checker takes that has none, or one it no longer takes, stops the
-- generator naming it. tests/spec/luals_spec.lua checks that the checked-in file
-- is what this produces.
--
--   ./build/hydlua tools/luals.lua [OUT]    writes OUT (default types/hyd_tables.lua
--                                           beside this script's directory)
--   cmake --build build --target luals      the same
--   dofile("tools/luals.lua").text()        the text, for the spec
local hyd = require("hyd")

local M = {}

local PROBE = "zzzzzzzzzzzzzzzzzzzzzzzz"   -- no option is near it ("did you mean" stays off)

-- The keys an option checker takes: f(t) with t = { [PROBE] = true } must raise
-- "...: unknown option|key 'PROBE' (expected one of a, b, c)".
local function probe(what, f)
  local ok, err = pcall(f, { [PROBE] = true })
  local list = not ok and tostring(err):match("unknown %a+ '" .. PROBE .. "' %(expected one of (.-)%)$")
  if not list then
    error(string.format("tools/luals.lua: %s: the option checker did not list its keys (got %s)",
      what, ok and "no error" or tostring(err)), 0)
  end
  local keys = {}
  for k in list:gmatch("[^, ]+") do keys[#keys + 1] = k end
  return keys
end

-- What the run options share (sys:simulate, hyd.sweep, hyd.montecarlo).
local RUN = {
  command = { "hyd.Input|table<string, hyd.Input>", "servovalve command, fraction of full opening (a signal, number or function(t); open loop; a system with axes: a table by axis name, an axis left out at neutral)" },
  reference = { "hyd.Input|table<string, hyd.Input>", "closed loop: the position reference (with controller; by axis name for a system with axes)" },
  controller = { "hyd.PID|hyd.LuaController|table<string, hyd.PID|hyd.LuaController>", "closed loop: hyd.controller.pid{...} or a Lua controller table (a system with axes: a table by axis name, the others on their command)" },
  t_end = { "number", "end time, s (default 1)" },
  output_dt = { "number", "sample interval, s (default t_end / 1000)" },
  solver = { "hyd.SolverOptions", "integrator and tolerances" },
  load_force = { "hyd.Input|table<string, hyd.Input>", "external force on the rod, lbf (N in SI), + along +x (by axis name for a system with axes)" },
  load_torque = { "hyd.Input|table<string, hyd.Input>", "rotary actuator: external torque, lbf in (N m in SI), + along +theta (by axis name for a system with axes)" },
}
local RUN_PARAMS = { "hyd.Params", "the parameter set varied (default hyd.presets.tm101644())" }
local STUDY = {
  params = RUN_PARAMS,
  outputs = { "table<string, string>", "name = reduction spec: \"max:xg\", \"ptp:xg:0.8:1\", \"final:x\", \"at:0.5:x\", \"stat:steps\", ..." },
  workers = { "integer", "worker threads (default: the CPUs online)" },
  progress = { "boolean", "progress lines on stderr (default: when it is a terminal)" },
  shard = { "integer[]", "{ K, N }: run only rows i with (i - 1) % N == K - 1" },
  chunk = { "integer", "parameter sets handed to the C core at a time" },
}
local function with(base, extra)
  local t = {}
  for k, v in pairs(base) do t[k] = v end
  for k, v in pairs(extra or {}) do t[k] = v end
  return t
end

-- Each option table: the class it becomes, how to reach its checker, and what
-- each key is (type, meaning [, true: required]). Classes appear in this order.
local function option_classes(sys, run, lin, st)
  local study_keys = with(with(RUN, STUDY))
  return {
    { "hyd.SimulateOptions", "sys:simulate{...}", function(o) return sys:simulate(o) end, RUN },
    { "hyd.SensitivityOptions", "sys:sensitivity{...}", function(o) return sys:sensitivity(o) end,
      with(RUN, {
        params = { "hyd.ParamPath[]", "the parameters, by path (\"fluid.bulk_modulus\", ...; a closed loop's gains \"controller.kp\", \"controller.ki\", \"controller.kd\" (\"axes.<axis>.controller.kp\"); a system with axes: \"axes.<axis>.<section>.<key>\" per axis, the supply's sections plain)", true },
        columns = { "hyd.Column[]", "the columns differentiated (default: the system's states; a closed loop's \"ycmd\" too; a system with axes: \"aileron.x\", \"pacc\")" },
        reference = { "hyd.Input|table<string, hyd.Input>", "closed loop: the position reference (with controller; by axis name for a system with axes)" },
        controller = { "hyd.PID|table<string, hyd.PID>", "closed loop: hyd.controller.pid{...} (by axis name for a system with axes; a Lua controller is refused)" },
      }) },
    { "hyd.JacobianOptions", "hyd.sensitivity.jacobian{...}",
      function(o) return hyd.sensitivity.jacobian(o) end, {
        params = { "hyd.Params", "the parameter set (default hyd.presets.tm101644())" },
        paths = { "hyd.ParamPath[]", "the parameters differentiated", true },
        x = { "number[]", "their values, put into params (default: params' own)" },
        command = RUN.command, load_force = RUN.load_force, load_torque = RUN.load_torque,
        reference = { "hyd.Input|table<string, hyd.Input>", "closed loop: the position reference (with controller)" },
        controller = { "hyd.PID|table<string, hyd.PID>", "closed loop: hyd.controller.pid{...} (by axis name for a system with axes); its gains' paths \"controller.kp\" take their values from x" },
        t_end = { "number", "end time, s (default: the last of times)" },
        output_dt = RUN.output_dt, solver = RUN.solver,
        times = { "number[]", "sample times, s (exact on the output_dt grid)", true },
        columns = { "hyd.Column[]", "the columns sampled", true },
      } },
    { "hyd.SolverOptions", "the solver table of sys:simulate and hyd.sweep",
      function(o) return sys:simulate{ command = 0, t_end = 0.01, solver = o } end, {
        method = { "\"bdf\"|\"adams\"|\"rk4\"|\"erk\"", "integrator (default \"bdf\"; \"rk4\": fixed-step classical RK4; \"erk\": adaptive embedded Runge-Kutta)" },
        pair = { "\"bs3\"|\"dp5\"", "erk: Bogacki-Shampine 3(2) (default) or Dormand-Prince 5(4)" },
        rtol = { "number", "relative tolerance (CVODE, erk; default 1e-6)" },
        atol = { "number|hyd.Atol", "absolute tolerance, one number or per state (CVODE, erk)" },
        max_steps = { "integer", "step budget" },
        max_events = { "integer", "event (root) budget" },
        h0 = { "number", "first step after each restart, s (CVODE, erk)" },
        hmax = { "number", "largest step, s (CVODE, erk)" },
        max_order = { "integer", "largest order (CVODE: 5 BDF, 12 Adams)" },
        dt = { "number", "rk4: the fixed step, s (default 1e-4)" },
        linear_solver = { "\"auto\"|\"dense\"|\"band\"|\"sparse\"", "bdf/adams: the Newton iteration's linear solver (default \"auto\": dense below 24 states, sparse KLU from there; sys:sensitivity's \"auto\": dense)" },
      } },
    { "hyd.TrimOptions", "sys:trim{...}", function(o) o.x = 8.5 return sys:trim(o) end, {
        x = { "number", "position, in (m in SI)", true },
        ycmd = { "number", "valve command, fraction of full opening (default 0)" },
        direction = { "number", "+1 or -1: the side of the Coulomb friction (default 1)" },
      } },
    { "hyd.LinearizeOptions", "sys:linearize{...}", function(o) o.x = 8.5 return sys:linearize(o) end, {
        x = { "number", "position, in (m in SI)", true },
        ycmd = { "number", "valve command, fraction of full opening (default 0)" },
        direction = { "number", "+1 or -1: the side of the Coulomb friction (default 1)" },
        paper_assumptions = { "boolean", "apply section 2.5's four assumptions and add lin.paper (eqs. 23-29)" },
      } },
    { "hyd.PIDOptions", "hyd.controller.pid{...}", function(o) o.kp = 1 return hyd.controller.pid(o) end, {
        kp = { "number", "proportional gain, per in (per m in SI)", true },
        ki = { "number", "integral gain, per in s (default 0)" },
        kd = { "number", "derivative gain on the measurement, s per in (default 0)" },
        rate_hz = { "number", "sample rate, Hz (default 1000)" },
        out_min = { "number", "lower output limit (default -1)" },
        out_max = { "number", "upper output limit (default 1)" },
        anti_windup = { "boolean", "hold the integral while saturated (default true)" },
        d_filter_hz = { "number", "low-pass of the derivative, Hz (default none)" },
      } },
    { "hyd.LuaController", "a Lua controller table (simulate's controller)", function(o)
        o.update = function() return 0 end
        return sys:simulate{ t_end = 0.01, reference = 0, controller = o }
      end, {
        rate_hz = { "number", "sample rate, Hz (default 1000)" },
        init = { "fun(state: table)", "called once before the first sample with a fresh state table" },
        update = { "fun(t: number, meas: hyd.Measurement, state: table): number", "at each sample: the valve command to hold", true },
      } },
    { "hyd.StepInfoOptions", "hyd.controller.step_info(run, {...})",
      function(o) return hyd.controller.step_info(run, o) end, {
        from = { "number", "the start value (required)", true },
        to = { "number", "the end value (required, not from)", true },
        t0 = { "number", "the step's time, s (required)", true },
        band = { "number", "settling band, fraction of |to - from| (default 0.01)" },
        column = { "hyd.Column|string", "the column measured (default \"x\")" },
        tail = { "number", "seconds at the end for tail_error (default 0.5)" },
      } },
    { "hyd.FnOptions", "hyd.signal.fn(f, {...})",
      function(o) return hyd.signal.fn(function() return 0 end, o) end, {
        breakpoints = { "number[]", "times where f jumps: the solver stops there" },
        max_step = { "number", "largest solver step, s (default: the run's output_dt)" },
      } },
    { "hyd.PulseOptions", "hyd.signal.pulse{...} (or by position)", function(o) return hyd.signal.pulse(o) end, {
        t0 = { "number", "start, s" }, width = { "number", "duration, s (> 0)" },
        amp = { "number", "amplitude (default 1)" },
      } },
    { "hyd.SineOptions", "hyd.signal.sine{...} (or by position)", function(o) return hyd.signal.sine(o) end, {
        amp = { "number", "amplitude (default 1)" }, freq_hz = { "number", "frequency, Hz (>= 0)" },
        phase = { "number", "phase, rad (default 0)" }, t0 = { "number", "start, s (default 0)" },
      } },
    { "hyd.SquareOptions", "hyd.signal.square{...} (or by position)", function(o) return hyd.signal.square(o) end, {
        amp = { "number", "amplitude (default 1)" }, freq_hz = { "number", "frequency, Hz (> 0)" },
        duty = { "number", "fraction of each period at +amp (default 0.5)" },
        t0 = { "number", "start, s (default 0)" },
      } },
    { "hyd.ChirpOptions", "hyd.signal.chirp{...} (or by position)", function(o) return hyd.signal.chirp(o) end, {
        amp = { "number", "amplitude (default 1)" }, f0_hz = { "number", "frequency at t0, Hz" },
        f1_hz = { "number", "frequency at t1, Hz" }, t0 = { "number", "start, s (default 0)" },
        t1 = { "number", "end, s" }, mode = { "\"linear\"|\"log\"", "frequency sweep law (default \"linear\")" },
      } },
    { "hyd.PresetOptions", "hyd.presets.tm101644{...}", function(o) return hyd.presets.tm101644(o) end, {
        variant = { "\"table1\"|\"listing\"", "Table I's values (default) or the listing exactly as printed" },
        units = { "\"si\"|\"in-lbf\"", "\"si\": the set in SI units" },
      } },
    { "hyd.SweepOptions", "hyd.sweep{...}", function(o) return hyd.sweep(o) end, with(study_keys, {
        vary = { "table<hyd.ParamPath, number[]>|(hyd.ParamPath|number[])[][]",
          "{ [path] = values } (paths sorted) or { { path, values }, ... }: the full factorial" },
        zip = { "boolean", "pair equal-length lists instead of the factorial" },
      }) },
    { "hyd.MonteCarloOptions", "hyd.montecarlo{...}", function(o) return hyd.montecarlo(o) end, with(study_keys, {
        samples = { "integer", "number of samples", true },
        seed = { "integer", "generator seed (default 1)" },
        draw = { "table<hyd.ParamPath, hyd.Dist>", "[path] = hyd.dist.uniform(lo, hi), .normal, .lognormal, .choice" },
      }) },
    { "hyd.OptimizeOptions", "hyd.optimize{...}", function(o) return hyd.optimize(o) end, {
        f = { "function", "the objective: f(x) -> number, or in the study form f(run, x)", true },
        x0 = { "number[]", "the start point", true },
        lo = { "number[]", "lower bounds" }, hi = { "number[]", "upper bounds" },
        method = { "\"neldermead\"|\"bobyqa\"|\"cobyla\"", "NLopt's algorithm (default \"neldermead\")" },
        constraints = { "function[]", "cobyla: g(x) (or g(run, x)), feasible where g <= 0" },
        max_evals = { "integer", "evaluation budget (default 1000)" },
        xtol = { "number", "relative tolerance on x (default 1e-6)" },
        ftol = { "number", "relative tolerance on f" }, ftol_abs = { "number", "absolute tolerance on f" },
        step = { "number[]", "initial steps" },
        constraint_tol = { "number", "constraint tolerance (default 0)" },
        paths = { "string[]", "study form: what x is (\"valve.bandwidth_hz\", \"controller.kp\", ...)" },
        params = RUN_PARAMS, command = RUN.command, reference = RUN.reference, controller = RUN.controller,
        load_force = RUN.load_force, load_torque = RUN.load_torque, t_end = RUN.t_end, output_dt = RUN.output_dt,
        solver = RUN.solver,
      } },
    { "hyd.FitOptions", "hyd.fit{...}", function(o) return hyd.fit(o) end, {
        data = { "hyd.Run|string", "the measurements: a run, or a CSV path with a time column t", true },
        match = { "table<string, number>", "[column] = weight (1/sigma of its noise)", true },
        estimate = { "table<hyd.ParamPath|string, number[]>", "[path] = { lo, hi }: the estimated parameters or gains", true },
        t_window = { "number[]", "{ t0, t1 }: the data samples used (default all)" },
        fd_step = { "number", "relative step of the central differences (default 1e-4)" },
        max_evals = { "integer", "residual evaluations (default 200)" },
        ftol = { "number", "lmder's ftol (default 1e-10)" }, xtol = { "number", "lmder's xtol (default 1e-10)" },
        progress = { "boolean", "a line per iteration on stderr (default: when it is a terminal)" },
        workers = { "integer", "threads for the Jacobian's runs (default: CPUs online)" },
        jacobian = { "\"sensitivity\"|\"fd\"", "the Jacobian: CVODES sensitivities or central differences (default: the first that applies)" },
        params = { "hyd.Params", "the start (nominal) set (default hyd.presets.tm101644())" },
        command = RUN.command, reference = RUN.reference, controller = RUN.controller,
        load_force = RUN.load_force, load_torque = RUN.load_torque, t_end = RUN.t_end, output_dt = RUN.output_dt,
        solver = RUN.solver,
      } },
    { "hyd.WriteCsvOptions", "run:write_csv(path, names, {...})",
      function(o) return run:write_csv(os.tmpname(), nil, o) end, {
        meta = { "boolean", "also write <name>.meta.lua (hyd.meta.load, hyd.meta.reproduce)" },
      } },
    { "hyd.PlotOptions", "hyd.plot.run/runs's opts",
      function(o) return hyd.plot.run(run, "x.png", hyd.figures.tm101644(1), o) end, {
        width = { "integer", "pixels (default 900)" }, height = { "integer", "pixels (default 300 per panel)" },
        title = { "string", "overrides layout.title" }, labels = { "string[]", "one key label per run" },
        gnuplot = { "string", "the gnuplot executable" },
      } },
    { "hyd.PlotLayout", "a hyd.plot layout", function(o) return hyd.plot.run(run, "x.png", o) end, {
        title = { "string", "figure title" }, panels = { "hyd.PlotPanel[]", "stacked panels, top first" },
        x = { "hyd.Column|string", "the x column (default \"t\")" }, x_label = { "string", "x axis label" },
        logx = { "boolean", "logarithmic x axis" }, points = { "boolean", "mark every data point" },
      } },
    { "hyd.PlotPanel", "a panel of a hyd.plot layout",
      function(o) return hyd.plot.run(run, "x.png", { panels = { o } }) end, {
        title = { "string", "panel title" }, left = { "(hyd.Column|string)[]", "columns on the left axis" },
        right = { "(hyd.Column|string)[]", "columns on the right axis" },
        left_label = { "string", "left axis label (default \"name [unit]\")" },
        right_label = { "string", "right axis label" },
        style = { "string", "gnuplot style: \"lines\" (default), \"points\", \"boxes\", ..." },
      } },
    { "hyd.BodePlotOptions", "lin:plot_bode(path, {...})", function(o) return lin:plot_bode("x.png", o) end, {
        freqs = { "number[]", "frequencies, Hz (default lin:bode_freqs())" },
        outputs = { "string[]", "outputs drawn (default all)" }, title = { "string", "figure title" },
      } },
    { "hyd.StatsOptions", "study:stats(col, {...})", function(o) return st:stats("a", o) end, {
        percentiles = { "number[]", "percentiles in p (default 5, 25, 50, 75, 95)" },
      } },
    { "hyd.FmuExportOptions", "hyd.fmu.export(p, path, {...})",
      function(o) return hyd.fmu.export(hyd.presets.tm101644(), os.tmpname(), o) end, {
        name = { "string", "modelIdentifier and the binary's name (default \"TM101644Actuator\")" },
        inputs = { "string[]", "of \"ycmd\", \"load_force\" (default both)" },
        outputs = { "(hyd.Column|string)[]", "columns (default every one of a run but t and ycmd)" },
        parameters = { "hyd.ParamPath[]", "tunable parameters (default every numeric field)" },
        tolerance = { "number", "CVODE's relative tolerance unless the importer's (default 1e-6)" },
        binary = { "string", "the FMU's binary (default the build's or installed hydfmu.so)" },
      } },
    { "hyd.StudyPlotOptions", "study:plot(path, {...})", function(o) return st:plot("x.png", o) end, {
        hist = { "string", "histogram of this column" }, bins = { "integer", "histogram bins (default 20)" },
        x = { "string", "scatter: the x column" }, y = { "string", "scatter: the y column" },
        title = { "string", "figure title" },
      } },
  }
end

local out
local function put(fmt, ...) out[#out + 1] = select("#", ...) > 0 and fmt:format(...) or fmt end

-- A meaning on one line, safe after "---@field name type ".
local function text(s) return (tostring(s):gsub("%s+", " ")) end

local function quote(s) return string.format("%q", s) end

local function params(schema)
  put("---A parameter set (hyd.presets.tm101644(), hyd.system): one table per section.")
  put("---Units are inch-lbf-second (psig, gpm, ...); a set with units = \"si\" has every field in SI.")
  put("---@class hyd.Params")
  put("---@field units? \"si\"|\"in-lbf\" the units of every field (default \"in-lbf\")")
  for _, s in ipairs(schema.sections) do put("---@field %s hyd.Params.%s", s, s) end
  put("---@field axes? table<string, hyd.Params.Axis>|hyd.Params.Axis[] several axes on one supply: each axis's own sections, the shared ones at the top (lua/hyd/axes.lua)")
  put("")
  put("---One axis of a set with axes: the sections each axis has of its own (motor only for a rotary one).")
  put("---@class hyd.Params.Axis")
  put("---@field name? string the axis's name in the list form (it prefixes its columns: name.x)")
  local seen = {}
  for _, f in ipairs(schema.params) do
    if not f.shared and not seen[f.section] then
      seen[f.section] = true
      put("---@field %s%s hyd.Params.%s", f.section, f.section == "motor" and "?" or "", f.section)
    end
  end
  put("")
  local last
  -- a dotted key "sub.leaf" is a field of the sub-table section.sub (piping.supply =
  -- { length, diameter, segments }), a class of its own after its section's
  local subs, sub_order = {}, {}
  local function flush()
    for _, name in ipairs(sub_order) do
      put("")
      put("---Sub-table %s, given whole or not at all (src/model/schema.c).", name)
      put("---@class hyd.Params.%s", name)
      for _, line in ipairs(subs[name]) do put("%s", line) end
    end
    subs, sub_order = {}, {}
  end
  for _, f in ipairs(schema.params) do
    if f.section ~= last then
      flush()
      if last then put("") end
      put("---Parameter section %s (src/model/schema.c).", f.section)
      put("---@class hyd.Params.%s", f.section)
      last = f.section
    end
    local ty = "number"
    -- table-valued fields (valve.lap, valve.flow_curve)
    if f.rule == "lap" then ty = "{ pa: number, pb: number, at: number, bt: number }" end
    if f.rule == "curve" then ty = "number[][]" end
    if f.choices then
      local c = {}
      for i, v in ipairs(f.choices) do c[i] = quote(v) end
      ty = table.concat(c, "|")
    end
    local listing = f.listing ~= "-" and f.listing .. "; " or ""
    local sub, leaf = f.key:match("^([^.]+)%.(.+)$")
    if sub then
      local name = f.section .. "." .. sub
      if not subs[name] then
        subs[name], sub_order[#sub_order + 1] = {}, name
        put("---@field %s? hyd.Params.%s a sub-table, given whole or not at all", sub, name)
      end
      table.insert(subs[name], string.format("---@field %s number %s [%s; SI %s] (%s%s)", leaf,
        text(f.meaning), f.unit, f.si_unit, listing, text(f.rule_text)))
    else
      put("---@field %s%s %s %s [%s; SI %s] (%s%s)", f.key, f.optional and "?" or "", ty,
        text(f.meaning), f.unit, f.si_unit, listing, text(f.rule_text))
    end
  end
  flush()
  put("")
  put("---A parameter's path, section.key (hyd.sweep's vary, hyd.montecarlo's draw, hyd.merge).")
  put("---@alias hyd.ParamPath")
  for _, f in ipairs(schema.params) do put("---| %s # %s [%s]", quote(f.path), text(f.meaning), f.unit) end
  put("")
  put("---What sys:derived() gives: the quantities the INITIAL section derives.")
  put("---@class hyd.Derived")
  for _, d in ipairs(schema.derived) do
    put("---@field %s number %s [%s] (%s)", d.name, text(d.meaning), d.unit, text(d.listing))
  end
end

local function columns()
  put("---An output column (src/model/columns.c); when it appears and its scope in a run with")
  put("---axes (axis: \"<axis>.<name>\"; shared: plain; total: both) in brackets.")
  put("---@alias hyd.Column")
  for _, c in ipairs(hyd.column_table) do
    put("---| %s # %s [%s] (%s; %s)", quote(c.name), text(c.meaning), c.unit, c.when, c.scope)
  end
  put("")
  put("---A continuous state (src/model/states.c).")
  put("---@alias hyd.State")
  for _, s in ipairs(hyd.states) do put("---| %s # %s [%s]", quote(s.name), text(s.meaning), s.unit) end
end

local function options(sys, run, lin, st)
  -- solver.atol's keys are the states' names (src/lua/l_options.c reads them from
  -- the same table); its message lists only the nearest few of them
  put("---solver.atol per state (the states of src/model/states.c).")
  put("---@class (exact) hyd.Atol")
  for _, s in ipairs(hyd.states) do
    local ok, err = pcall(sys.simulate, sys, { command = 0, t_end = 1e-3, solver = { atol = { [s.name] = 1e-6 } } })
    if not ok then error("tools/luals.lua: solver.atol refuses state " .. s.name .. ": " .. tostring(err), 0) end
    put("---@field %s? number %s [%s]", s.name, text(s.meaning), s.unit)
  end
  for _, c in ipairs(option_classes(sys, run, lin, st)) do
    local name, what, f, docs = c[1], c[2], c[3], c[4]
    put("")
    for _, line in ipairs(M.option_class(name, what, probe(name, f), docs)) do put(line) end
  end
end

-- The lines of option class name (the options of what) with the checker's keys
-- and their docs; raises for a key without docs, or docs of a key not taken.
function M.option_class(name, what, keys, docs)
  local lines, taken = { ("---The options of %s (keys from its checker)."):format(what),
    "---@class (exact) " .. name }, {}
  for _, k in ipairs(keys) do
    local d = docs[k]
    if not d then
      error(string.format("tools/luals.lua: %s takes the option %s, which it does not describe: "
        .. "add its type and meaning to %s's table", what, k, name), 0)
    end
    taken[k] = true
    lines[#lines + 1] = ("---@field %s%s %s %s"):format(k, d[3] and "" or "?", d[1], d[2])
  end
  for k in pairs(docs) do
    if not taken[k] then
      error(string.format("tools/luals.lua: %s no longer takes the option %s: remove it from %s's table",
        what, k, name), 0)
    end
  end
  return lines
end

-- The generated file's text.
function M.text()
  local p = hyd.presets.tm101644()
  local sys = hyd.system(p)
  local run = sys:simulate{ command = 0.1, t_end = 0.01 }
  local lin = sys:linearize{ x = 8.5 }
  local st = hyd.sweep{ params = p, vary = { ["valve.bandwidth_hz"] = { 25 } }, command = 0.1, t_end = 0.01,
    outputs = { a = "max:x" }, workers = 1, progress = false }
  out = {}
  put("---@meta _")
  put("-- types/hyd_tables.lua: GENERATED by tools/luals.lua from the C tables (parameter")
  put("-- schema, columns, states) and the option checkers; do not edit. Regenerate with")
  put("--   ./build/hydlua tools/luals.lua     (or cmake --build build --target luals)")
  put("-- types/hyd.lua holds the functions, methods and classes written by hand.")
  put("")
  params(hyd.core.schema())
  put("")
  columns()
  put("")
  options(sys, run, lin, st)
  local s = table.concat(out, "\n") .. "\n"
  out = nil
  return s
end

-- Run as a script: write the file through the one writer (hyd.core.write_file).
if arg and arg[0] and arg[0]:match("tools/luals%.lua$") then
  local path = arg[1] or (arg[0]:gsub("tools/luals%.lua$", "") .. "types/hyd_tables.lua")
  assert(hyd.core.write_file(path, M.text()))
  print("tools/luals.lua: wrote " .. path)
end

return M
