---@meta hyd
-- types/hyd.lua: lua-language-server (LuaLS) definitions of `require "hyd"`: its
-- functions, the methods of its objects (hyd.System, hyd.Run, hyd.Signal, hyd.Study,
-- ...) and their classes, written by hand. The parameter sections, columns and
-- option tables are generated from the C tables into types/hyd_tables.lua
-- (tools/luals.lua). tests/spec/luals_spec.lua keeps both true: every public
-- function and method has a block here, and every name here exists.
-- Not code: LuaLS reads it (README, "Editor support").

---A command, reference or load input: a signal, a constant, a Lua function of t or a hyd.Fn.
---@alias hyd.Input hyd.Signal|number|hyd.Fn|(fun(t: number): number)

---The module: the C core (hyd.core) with the pure-Lua half (lua/hyd/).
---@class hyd
---@field version string hydlua's version
---@field core hyd.core the C module
---@field columns hyd.Column[] every column a run can have, in order (src/model/columns.c)
---@field column_table hyd.ColumnInfo[] each column's unit, SI unit and factor, when it appears, meaning
---@field states hyd.StateInfo[] the continuous states (src/model/states.c)
---@field dist hyd.dist distributions for hyd.montecarlo (hyd.sweep.dist)
---@field fmu hyd.fmu FMI 2.0 co-simulation export
local hyd = {}

---A validated system: every field checked (type, range, unknown keys, cross rules).
---@param p hyd.Params a parameter set (hyd.presets.tm101644(), edited)
---@return hyd.System
function hyd.system(p) end

---A deep copy of p with overrides merged in (`{ valve = { bandwidth_hz = 50 } }` or
---`{ ["valve.bandwidth_hz"] = 50 }`); unknown keys refused with a "did you mean".
---@param p hyd.Params
---@param overrides table
---@return hyd.Params
function hyd.merge(p, overrides) end

---Every parameter, one line each: path, value, unit, listing name, meaning.
---@param p hyd.Params
---@param file? file* also written to this open file
---@return string
function hyd.describe(p, file) end

---A Monte Carlo study (hyd.sweep.montecarlo).
---@param o hyd.MonteCarloOptions
---@return hyd.Study
function hyd.montecarlo(o) end

-- --- hyd.presets -------------------------------------------------------------------

---Parameter sets.
---@class hyd.presets
hyd.presets = {}

---NASA TM-101644's system: the listing's CONSTANT lines with Table I's three values
---(default), or `{ variant = "listing" }` exactly as printed; `{ units = "si" }` in SI.
---@param opts? hyd.PresetOptions
---@return hyd.Params
function hyd.presets.tm101644(opts) end

---The paper's three commands with their times and run lengths.
---@return hyd.Case[]
function hyd.presets.tm101644_cases() end

---One of the paper's cases (hyd.presets.tm101644_cases()).
---@class hyd.Case
---@field name string "case1", "case2", "case3"
---@field what string the command's kind ("step", ...)
---@field figure integer the paper's figure number
---@field command hyd.Signal the servovalve command
---@field t_open number when the valve starts to open, s
---@field t_close number when the command is back at neutral, s
---@field t_hold number[] the hold intervals
---@field t_end number the run length the scripts use, s
local Case = {}

-- --- hyd.signal --------------------------------------------------------------------

---Command signals, evaluated in C; they tell the solver their breakpoints.
---@class hyd.signal
hyd.signal = {}

---v at all times.
---@param v number
---@return hyd.Signal
function hyd.signal.const(v) end

---ACSL STEP: 0 before t0, 1 from t0.
---@param t0 number s
---@return hyd.Signal
function hyd.signal.step(t0) end

---ACSL RAMP: 0 before t0, t - t0 after.
---@param t0 number s
---@return hyd.Signal
function hyd.signal.ramp(t0) end

---amp on [t0, t0 + width).
---@param o hyd.PulseOptions|number[]
---@return hyd.Signal
function hyd.signal.pulse(o) end

---amp sin(2 pi freq_hz (t - t0) + phase) from t0.
---@param o hyd.SineOptions|number[]
---@return hyd.Signal
function hyd.signal.sine(o) end

---+amp for the first `duty` of each period, -amp for the rest, from t0.
---@param o hyd.SquareOptions|number[]
---@return hyd.Signal
function hyd.signal.square(o) end

---amp sin(phase) on [t0, t1), frequency from f0_hz to f1_hz.
---@param o hyd.ChirpOptions|number[]
---@return hyd.Signal
function hyd.signal.chirp(o) end

---True for a hyd.Signal.
---@param v any
---@return boolean
function hyd.signal.is_signal(v) end

---A Lua function command. Without options, f itself; with them a hyd.Fn that declares
---where f jumps and caps the solver's step.
---@param f fun(t: number): number
---@param opts? hyd.FnOptions
---@return hyd.Fn|fun(t: number): number
function hyd.signal.fn(f, opts) end

---Piecewise linear through the knots `{ { t, v }, ... }`, held at the ends.
---@class hyd.signal.table
---@overload fun(knots: number[][]): hyd.Signal
hyd.signal.table = {}

---The same from two columns of a CSV file (1-based index or header name; defaults 1, 2).
---@param path string
---@param tcol? integer|string
---@param vcol? integer|string
---@return hyd.Signal|nil
---@return string? message
function hyd.signal.table.from_csv(path, tcol, vcol) end

---An immutable signal: an expression tree evaluated in C. Combine with + - * and numbers.
---@class hyd.Signal
---@operator add(hyd.Signal|number): hyd.Signal
---@operator sub(hyd.Signal|number): hyd.Signal
---@operator mul(hyd.Signal|number): hyd.Signal
---@operator unm: hyd.Signal
---@operator call(number): number
local Signal = {}

---The corners up to t_end (an error past limit, default 100000).
---@param t_end? number
---@param limit? integer
---@return number[]
function Signal:breakpoints(t_end, limit) end

---min(max(sig, lo), hi); nil for no bound.
---@param lo number|nil
---@param hi number|nil
---@return hyd.Signal
function Signal:clamp(lo, hi) end

---sig(t - dt), dt >= 0.
---@param dt number s
---@return hyd.Signal
function Signal:delay(dt) end

---sig with its slope limited to +-r per second (piecewise-linear inputs).
---@param r number per s
---@return hyd.Signal
function Signal:rate_limit(r) end

---True when the signal has infinitely many breakpoints (a square wave).
---@return boolean
function Signal:periodic() end

---A Lua function command with declared breakpoints and step cap (hyd.signal.fn).
---@class hyd.Fn
---@operator call(number): number
local Fn = {}

---The declared breakpoints.
---@return number[]
function Fn:breakpoints() end

---The step cap, s (nil when none).
---@return number|nil
function Fn:max_step() end

---Releases the function; later use raises.
function Fn:close() end

-- --- hyd.controller ----------------------------------------------------------------

---Closed-loop controllers for `sys:simulate{ reference =, controller = }`.
---@class hyd.controller
---@field step_info_options table<string, boolean> step_info's option names
hyd.controller = {}

---The PID in C, sampled at rate_hz with a zero-order hold.
---@param o hyd.PIDOptions
---@return hyd.PID
function hyd.controller.pid(o) end

---The same PID as a Lua controller, step for step the same arithmetic.
---@param o hyd.PIDOptions
---@return hyd.LuaController
function hyd.controller.lua_pid(o) end

---Figures of a step response from `from` to `to` starting at t0.
---@param run hyd.Run|hyd.Slice
---@param o hyd.StepInfoOptions
---@return hyd.StepInfo
function hyd.controller.step_info(run, o) end

---An immutable PID configuration (fields read back).
---@class hyd.PID
---@field kind "pid"
---@field kp number
---@field ki number
---@field kd number
---@field rate_hz number
---@field out_min number
---@field out_max number
---@field anti_windup boolean
---@field d_filter_hz number|nil
local PID = {}

---Closes the controller; later use raises.
function PID:close() end

---What a Lua controller's update reads, in the parameter set's units.
---@class hyd.Measurement
---@field x number
---@field xdot number
---@field pcap number
---@field prod number
---@field pacc number
---@field ftotl number
---@field ref number
---@field err number ref - x
local Measurement = {}

---hyd.controller.step_info's result (the column's unit and seconds).
---@class hyd.StepInfo
---@field t10 number first crossing of 10 % of the move
---@field t90 number first crossing of 90 % of the move
---@field rise_time number t90 - t10
---@field peak number
---@field t_peak number
---@field overshoot number past `to`, a fraction of the move
---@field settling_time number|nil from t0 until it stays within the band
---@field ss_error number to minus the last sample
---@field tail_error number largest |to - value| over the last `tail` seconds
local StepInfo = {}

-- --- hyd.System ----------------------------------------------------------------------

---A system built by hyd.system.
---@class hyd.System
local System = {}

---Integrates the system (CVODE BDF by default). A solver failure does not raise: the
---run has status "failed", a message and the rows so far.
---@param opts hyd.SimulateOptions
---@return hyd.Run
function System:simulate(opts) end

---A run of simulate's options plus forward sensitivities (CVODES): the columns
---`d(<col>)/d(<section.key>)` and `run.sensitivity` (docs/MODEL.md section 12); open
---loop, or closed by a hyd.controller.pid (its gains `controller.kp` ... as paths); a
---system with axes: `d(aileron.x)/d(axes.aileron.valve.rated_flow)`, `d(pacc)/d(fluid.bulk_modulus)`.
---@param opts hyd.SensitivityOptions
---@return hyd.Run
function System:sensitivity(opts) end

---The parameters as the core holds them (inch-lbf).
---@return hyd.Params
function System:params() end

---"in-lbf" or "si": the units of its runs.
---@return "in-lbf"|"si"
function System:units() end

---What the INITIAL section derives (areas, Kv, initial pressures, gas volume, ...).
---A system with axes: that axis's, or with no axis a table of them by axis name.
---@param axis? string
---@return hyd.Derived|table<string, hyd.Derived>
function System:derived(axis) end

---The parameters as the core holds them, by C field name (a system with axes: that
---axis's, or with no axis a table of them by axis name).
---@param axis? string
---@return table<string, number>|table<string, table<string, number>>
function System:core_params(axis) end

---The axis names of a system built from a set with `axes`, in the order of its
---columns and states; {} for a system without axes.
---@return string[]
function System:axes() end

---The state at rest at an operating point.
---@param opts hyd.TrimOptions
---@return table<string, number>
function System:trim(opts) end

---State-space matrices, poles and modes at an operating point.
---@param opts hyd.LinearizeOptions
---@return hyd.Linear
function System:linearize(opts) end

---Releases the system; later use raises.
function System:close() end

-- --- hyd.Run and hyd.Slice ------------------------------------------------------------

---A run's solver statistics.
---@class hyd.RunStats
---@field steps integer
---@field rhs_evals integer
---@field jac_evals integer
---@field lin_rhs_evals integer
---@field root_evals integer
---@field err_test_fails integer
---@field conv_fails integer
---@field events integer
---@field restarts integer
---@field rows integer
---@field samples integer controller samples (closed loop)
local RunStats = {}

---A run: sampled columns, statistics and status. `#run` is its row count.
---@class hyd.Run
---@field stats hyd.RunStats
---@field status "ok"|"failed"|"interrupted"
---@field message string|nil why it failed
---@field t_fail number|nil when it failed, s
---@operator len: integer
local Run = {}

---The column names, in order.
---@return hyd.Column[]
function Run:columns() end

---A column's unit.
---@param name hyd.Column|string
---@return string
function Run:unit(name) end

---A column as an array.
---@param name hyd.Column|string
---@return number[]
function Run:get(name) end

---A column at time t (linear interpolation).
---@param t number s
---@param name hyd.Column|string
---@return number
function Run:at(t, name) end

---A column's largest value and its time.
---@param name hyd.Column|string
---@return number value
---@return number t
function Run:max(name) end

---A column's smallest value and its time.
---@param name hyd.Column|string
---@return number value
---@return number t
function Run:min(name) end

---The number of rows (= #run).
---@return integer
function Run:nrows() end

---Writes the CSV (`name [unit]` header) atomically; `{ meta = true }` also the sidecar.
---@param path string
---@param names? (hyd.Column|string)[]
---@param opts? hyd.WriteCsvOptions
---@return true|nil
---@return string? message
---@return integer? errno
function Run:write_csv(path, names, opts) end

---Releases the run; later use raises.
function Run:close() end

---The extremes of each column (all, or the listed names).
---@param names? (hyd.Column|string)[]
---@return table<string, hyd.ColumnSummary>
function Run:summary(names) end

---The samples with t0 <= t <= t1, copied out.
---@param t0 number
---@param t1 number
---@return hyd.Slice
function Run:slice(t0, t1) end

---The run drawn with hyd.plot (the paper's five-panel layout by default).
---@param path string .png or .svg
---@param layout? hyd.PlotLayout
---@param opts? hyd.PlotOptions
---@return string|nil path
---@return string? message
function Run:plot(path, layout, opts) end

---One column's extremes (run:summary).
---@class hyd.ColumnSummary
---@field min number
---@field t_min number
---@field max number
---@field t_max number
---@field first number
---@field last number
---@field unit string
local ColumnSummary = {}

---A time window of a run (run:slice), valid after the run is closed.
---@class hyd.Slice
---@field t0 number the window asked for
---@field t1 number
---@field status string the run's
---@field message string|nil the run's
---@operator len: integer
local Slice = {}

---@return hyd.Column[]
function Slice:columns() end

---@param name hyd.Column|string
---@return string
function Slice:unit(name) end

---@param name hyd.Column|string
---@return number[]
function Slice:get(name) end

---@return integer
function Slice:nrows() end

---Interpolated within the slice's own first and last sample.
---@param t number
---@param name hyd.Column|string
---@return number
function Slice:at(t, name) end

---@param name hyd.Column|string
---@return number value
---@return number t
function Slice:max(name) end

---@param name hyd.Column|string
---@return number value
---@return number t
function Slice:min(name) end

---@param names? (hyd.Column|string)[]
---@return table<string, hyd.ColumnSummary>
function Slice:summary(names) end

---@param t0 number
---@param t1 number
---@return hyd.Slice
function Slice:slice(t0, t1) end

---Same format and writer as run:write_csv.
---@param path string
---@param names? (hyd.Column|string)[]
---@return true|nil
---@return string? message
function Slice:write_csv(path, names) end

-- --- hyd.params, hyd.units --------------------------------------------------------------

---A row of the parameter schema (src/model/schema.c).
---@class hyd.ParamField
---@field section string
---@field key string
---@field path string section.key
---@field unit string
---@field si_unit string
---@field si_factor number
---@field listing string the listing's name ("-" if none)
---@field meaning string
---@field rule string
---@field rule_text string
---@field optional boolean
---@field choices string[]|nil
local ParamField = {}

---An output column's row (src/model/columns.c).
---@class hyd.ColumnInfo
---@field name hyd.Column
---@field unit string
---@field si_unit string
---@field si_factor number
---@field when "always"|"si"|"closed_loop"|"rotary"
---@field meaning string
local ColumnInfo = {}

---A state's row (src/model/states.c).
---@class hyd.StateInfo
---@field name hyd.State
---@field unit string
---@field si_unit string
---@field si_factor number
---@field scale number
---@field meaning string
local StateInfo = {}

---The parameter schema and validation.
---@class hyd.params
---@field schema hyd.ParamField[] one row per field
---@field sections string[] section names in order
---@field cross_rules string[] the cross-field rules in words
---@field derived table[] the quantities sys:derived() gives
---@field subtables table<string, table<string, table<string, hyd.ParamField>>> section -> sub-table -> leaf -> row
hyd.params = {}

---p, or nil and a message naming the first bad field, its value and what was expected.
---@param p hyd.Params
---@return hyd.Params|nil
---@return string? message
function hyd.params.validate(p) end

---A deep copy.
---@param p table
---@return table
function hyd.params.copy(p) end

---The value of field section.key in p, or nil; a dotted key ("supply.length") is read
---from its sub-table (p.piping.supply.length).
---@param p hyd.Params
---@param section string
---@param key string
---@return any
function hyd.params.get(p, section, key) end

---Sets field section.key of p to v, making the section and sub-table it needs.
---@param p hyd.Params
---@param section string
---@param key string
---@param v any
function hyd.params.set(p, section, key, v) end

---The schema row of section.key, or nil.
---@param section string
---@param key string
---@return hyd.ParamField|nil
function hyd.params.field(section, key) end

---"; did you mean X?" for the candidate nearest to name, or "".
---@param name string
---@param candidates string[]
---@return string
function hyd.params.suggest(name, candidates) end

---"; did you mean X?" for an unknown "section.key", or "".
---@param path string
---@return string
function hyd.params.suggest_path(path) end

---Writes p as a readable Lua table literal (units and meanings as comments), atomically.
---@param p hyd.Params
---@param path string
---@return true|nil
---@return string? message
function hyd.params.save(p, path) end

---Reads a parameter file back (parsed, never run).
---@param path string
---@return hyd.Params|nil
---@return string? message "path:line: ..."
function hyd.params.load(path) end

---Unit conversions with exact factors, and parameter sets in SI.
---@class hyd.units
---@field constants table<string, number> the exact factors (m_per_in, n_per_lbf, ...)
---@field columns table<string, string> each column's inch-lbf unit
---@field param_units table<string, table> unit -> SI unit, factor (from the schema)
hyd.units = {}

---v in unit `from` expressed in unit `to`.
---@param v number
---@param from string
---@param to string
---@return number
function hyd.units.convert(v, from, to) end

---The factor: convert(v, from, to) == v * factor.
---@param from string
---@param to string
---@return number
function hyd.units.factor(from, to) end

---@param v number
---@param unit string
---@return number
function hyd.units.to_si(v, unit) end

---@param v number
---@param unit string
---@return number
function hyd.units.from_si(v, unit) end

---"length", "force", ... or nil for an unknown unit.
---@param unit string
---@return string|nil
function hyd.units.dimension(unit) end

---An inch-lbf set as an SI set (units = "si").
---@param p hyd.Params
---@return hyd.Params
function hyd.units.params_to_si(p) end

---An SI set back in inch-lbf, without its units key.
---@param p hyd.Params
---@return hyd.Params
function hyd.units.params_from_si(p) end

---A field's unit in either system.
---@param section string
---@param key string
---@param system? "si"
---@return string
function hyd.units.param_unit(section, key, system) end

---A validator's message about an SI set, with the values and units as given.
---@param msg string
---@param p hyd.Params
---@return string
function hyd.units.si_message(msg, p) end

---A column's unit in either system, and the factor an SI run shows it with ("<axis>.<column>" too).
---@param name hyd.Column|string
---@param system? "si"
---@return string unit
---@return number factor
function hyd.units.column_unit(name, system) end

-- --- hyd.linear and hyd.Linear --------------------------------------------------------

---A linearisation (sys:linearize); matrices in the system's units (lin.units).
---@class hyd.Linear
---@field states hyd.State[]
---@field A number[][]
---@field B number[]|number[][] a system with axes: rows of one input per axis (lin.axes: their names; lin.inputs: "<axis>.ycmd")
---@field C number[][]
---@field D number[]|number[][]
---@field outputs string[] x xdot pcap prod (a system with axes: each axis's, "aileron.x", ...)
---@field op table<string, number> the operating point
---@field poles { re: number, im: number }[]
---@field modes { wn: number, hz: number, zeta: number, re: number, im: number, axes: table<string, number>?, coupled: string[]? }[] axes: each axis's participation share and the supply's; coupled: the axes taking part (>= 5 % each) when two or more do
---@field real_poles { pole: number, tau: number, axes: table<string, number>?, coupled: string[]? }[]
---@field velocity_gain number|table<string, number> xdot per unit command at low frequency (by axis for a system with axes)
---@field paper_assumptions boolean
---@field paper table|nil eqs. 23-26 (wn, zeta, gain, flow_gain, ...) with paper_assumptions
---@field units "in-lbf"|"si"
local Linear = {}

---Per output per unit command: mag_db and phase_deg at each frequency (a system
---with axes: per unit of axis's command, default the first axis's).
---@param freqs_hz number[]
---@param axis? string
---@return table
function Linear:bode(freqs_hz, axis) end

---Increasing frequencies (Hz), a log grid dense around each mode.
---@param f0? number
---@param f1? number
---@param per_decade? integer
---@return number[]
function Linear:bode_freqs(f0, f1, per_decade) end

---Magnitude (dB) over phase (deg) on a log frequency axis, per output (gnuplot).
---@param path string .png or .svg
---@param opts? hyd.BodePlotOptions
---@return string|nil path
---@return string? message
function Linear:plot_bode(path, opts) end

---Linear analysis (sys:linearize and sys:trim are its front doors).
---@class hyd.linear
---@field Linear hyd.Linear the method table
hyd.linear = {}

---sys:linearize's body (c_make builds the paper-assumptions system).
---@param sys hyd.System
---@param opts hyd.LinearizeOptions
---@param make_system fun(p: hyd.Params): hyd.System
---@return hyd.Linear
function hyd.linear.linearize(sys, opts, make_system) end

---sys:trim's body over the C trim.
---@param c_trim function
---@param sys hyd.System
---@param opts hyd.TrimOptions
---@return table<string, number>
function hyd.linear.trim(c_trim, sys, opts) end

---Eqs. 23-29 of the paper at position x (inches).
---@param sys hyd.System
---@param x number
---@return table
function hyd.linear.paper_figures(sys, x) end

---msg with x shown in the system's units.
---@param sys hyd.System
---@param opts table
---@param msg string
---@return string
function hyd.linear.si_note(sys, opts, msg) end

---per_decade frequencies per decade from f0 to f1.
---@param f0 number
---@param f1 number
---@param per_decade integer
---@return number[]
function hyd.linear.logspace(f0, f1, per_decade) end

---A lin:bode result as CSV (the one writer).
---@param bode table
---@param path string
---@param outputs? string[]
---@return true|nil
---@return string? message
function hyd.linear.write_bode_csv(bode, path, outputs) end

---A lin:bode result as a run-like object for hyd.plot.
---@param bode table
---@param outputs? string[]
---@return table
function hyd.linear.bode_run(bode, outputs) end

-- --- hyd.plot, hyd.figures, hyd.scenario ---------------------------------------------

---Figures by gnuplot. `hyd.plot(path, layout, runs [, opts])` is hyd.plot.runs.
---@class hyd.plot
---@field colors string[]
---@field default_width integer
---@field panel_height integer
---@field install_hint string
---@overload fun(path: string, layout: hyd.PlotLayout, runs: table[], opts?: hyd.PlotOptions): string|nil, string?
hyd.plot = {}

---One run.
---@param run hyd.Run|hyd.Slice|hyd.Study|table
---@param path string .png or .svg
---@param layout hyd.PlotLayout
---@param opts? hyd.PlotOptions
---@return string|nil path
---@return string? message
function hyd.plot.run(run, path, layout, opts) end

---Several runs overlaid, one key entry each.
---@param path string
---@param layout hyd.PlotLayout
---@param runs table[]
---@param opts? hyd.PlotOptions
---@return string|nil path
---@return string? message
function hyd.plot.runs(path, layout, runs, opts) end

---The gnuplot script hyd.plot.runs would run (its output OUT, its data DATA).
---@param path string
---@param layout hyd.PlotLayout
---@param runs table[]
---@param opts? hyd.PlotOptions
---@return string script
function hyd.plot.script(path, layout, runs, opts) end

---Plot layouts.
---@class hyd.figures
---@field cases table the paper's cases: figure number and command description
---@field tm101644_panels table Figures Na-e's subjects and variables
hyd.figures = {}

---The paper's five-panel layout: which = 1, 2, 3 (its cases), a command's words, or nil.
---@param which? integer|string
---@return hyd.PlotLayout
function hyd.figures.tm101644(which) end

---The layout for a run of a system with axes: every axis's command, position and
---velocity, the shared supply's pressure and total flow, each axis's supply flow.
---@param names string[]|hyd.Run the axis names, or a run (its "<axis>.x" columns name them)
---@param command? string the command's words, for the title
---@return hyd.PlotLayout
function hyd.figures.axes(names, command) end

---The axis names of a run of a system with axes (from its "<axis>.x" columns); {} otherwise.
---@param run hyd.Run
---@return string[]
function hyd.figures.axes_of(run) end

---What the case scripts share.
---@class hyd.scenario
hyd.scenario = {}

---Options from a script's arg: --variant, --t-end, --out, --no-plot.
---@param argv? string[]
---@return { variant: string, t_end: number|nil, out: string, plot: boolean, out_given: boolean|nil }
function hyd.scenario.args(argv) end

---The extremes section 4 talks about.
---@param run hyd.Run
---@return table<string, number>
function hyd.scenario.summary(run) end

---Writes DIR/NAME.csv (and .png), prints the summary.
---@param run hyd.Run
---@param name string
---@param opts table hyd.scenario.args's result
---@param figure? hyd.PlotLayout
function hyd.scenario.report(run, name, opts, figure) end

-- --- hyd.sweep, hyd.dist, hyd.Study -------------------------------------------------------

---Design studies in C on worker threads. `hyd.sweep{...}` is hyd.sweep.sweep.
---@class hyd.sweep
---@field USAGE string the study scripts' usage line
---@field Study hyd.Study the method table
---@field dist hyd.dist
---@overload fun(o: hyd.SweepOptions): hyd.Study
hyd.sweep = {}

---A parameter sweep: the full factorial of vary (or zipped).
---@param o hyd.SweepOptions
---@return hyd.Study
function hyd.sweep.sweep(o) end

---A Monte Carlo study: seeded draws.
---@param o hyd.MonteCarloOptions
---@return hyd.Study
function hyd.sweep.montecarlo(o) end

---Options of a study script: --shard K/N, --workers N, --out DIR, --no-plot, --merge.
---@param argv? string[]
---@param usage? string
---@return { shard: integer[]|nil, workers: integer|nil, out: string, plot: boolean, merge: string[]|nil }
function hyd.sweep.args(argv, usage) end

---"out/study.csv", { 2, 4 } -> "out/study.shard-2-of-4.csv".
---@param path string
---@param shard? integer[]
---@return string
function hyd.sweep.shard_path(path, shard) end

---RFC 4180 records of a CSV text: arrays of fields, a quoted field as { quoted = text }.
---@param s string
---@param path string for messages
---@return (string|{ quoted: string })[][]
function hyd.sweep.parse_csv(s, path) end

---The set core.sweep runs for p (an SI set converted), or nil and hyd.system's message.
---@param p hyd.Params
---@param si boolean
---@return hyd.Params|nil
---@return string? message
function hyd.sweep.core_set(p, si) end

---core.sweep(sets, copts): its rows and info, or nil and the message of its argument
---checks under the study's name what (raised by the caller at its caller).
---@param sets table[]
---@param copts table
---@param what string the study, for messages ("hyd.fit")
---@return table[]|nil rows
---@return table|string info, or the message
function hyd.sweep.run_core(sets, copts, what) end

---Joins shard files into the unsharded study (written to out when given).
---@param paths string[]
---@param out? string
---@return hyd.Study
function hyd.sweep.merge(paths, out) end

---Reads a study's CSV back (raises when it cannot).
---@param path string
---@return hyd.Study
function hyd.sweep.read_csv(path) end

---The counter-based generator: a uniform [0, 1) of (seed, sample, variable, k).
---@param seed integer
---@param i integer
---@param j integer
---@param k integer
---@return number
function hyd.sweep.uniform01(seed, i, j, k) end

---Distributions for hyd.montecarlo's draw.
---@class hyd.dist
hyd.sweep.dist = {}

---Uniform on [lo, hi).
---@param lo number
---@param hi number
---@return hyd.Dist
function hyd.sweep.dist.uniform(lo, hi) end

---Normal with mean mu and standard deviation sigma.
---@param mu number
---@param sigma number
---@return hyd.Dist
function hyd.sweep.dist.normal(mu, sigma) end

---exp(X), X normal(mu, sigma) (the median is e^mu).
---@param mu number
---@param sigma number
---@return hyd.Dist
function hyd.sweep.dist.lognormal(mu, sigma) end

---One of the listed values, each equally likely.
---@param list any[]
---@return hyd.Dist
function hyd.sweep.dist.choice(list) end

---A distribution (hyd.dist.*).
---@class hyd.Dist
---@field kind "uniform"|"normal"|"lognormal"|"choice"
---@field text string
---@field sample fun(self: hyd.Dist, u1: number, u2?: number): any
local Dist = {}

---A study: rows of varied values and outputs. `#st` is its row count.
---@class hyd.Study
---@field rows table[] each: i, the varied values, the outputs, status, message
---@field n integer rows
---@field total integer rows of the whole (unsharded) study
---@field failed integer failed rows
---@field workers integer
---@field elapsed number seconds
---@field note string|nil e.g. why the runs ran on the calling thread
---@field kind "sweep"|"montecarlo"
---@field varied string[] the varied paths
---@field outputs string[] the output names
---@field digest string the study's identity (shards)
---@field shard integer[]|nil { K, N }
---@operator len: integer
local Study = {}

---i, the varied parameters, the outputs, status, message.
---@return string[]
function Study:columns() end

---@param name string
---@return string
function Study:unit(name) end

---A column as an array (NaN where a failed row has no value).
---@param name string
---@return any[]
function Study:get(name) end

---A sub-study: the rows where f(row) is true, or that match { col = value }.
---@param f (fun(row: table): boolean)|table<string, any>
---@return hyd.Study
function Study:where(f) end

---The distinct values of a column, in order.
---@param name string
---@return any[]
function Study:values(name) end

---The study as CSV (the one writer).
---@param path string
---@return true|nil
---@return string? message
function Study:write_csv(path) end

---n, missing, mean, sd, min, max, median and p[q] of a column.
---@param col string
---@param opts? hyd.StatsOptions
---@return hyd.ColumnStats
function Study:stats(col, opts) end

---A histogram `{ hist = col }` or a scatter `{ x =, y = }` (gnuplot).
---@param path string
---@param opts hyd.StudyPlotOptions
---@return string|nil path
---@return string? message
function Study:plot(path, opts) end

---study:stats's result.
---@class hyd.ColumnStats
---@field n integer rows with a finite value
---@field missing integer rows without
---@field mean number
---@field sd number sample standard deviation (n - 1)
---@field min number
---@field max number
---@field median number
---@field p table<number, number> percentiles (type 7)
local ColumnStats = {}

-- --- hyd.optimize, hyd.fit, hyd.paths -----------------------------------------------------------

---Derivative-free minimisation over NLopt (Nelder-Mead, BOBYQA, COBYLA); with paths,
---the study form: each evaluation runs the system with x put in and calls f(run, x).
---@param o hyd.OptimizeOptions
---@return hyd.OptimizeResult
function hyd.optimize(o) end

---hyd.optimize's result.
---@class hyd.OptimizeResult
---@field x number[] the best point
---@field f number f at x
---@field evals integer evaluations
---@field status "ok"|"max_evals"|"failed"
---@field message string
---@field code integer NLopt's result code
---@field params hyd.Params|nil study form: the set at x
---@field controller hyd.PID|nil study form: the PID at x
---@field run hyd.Run|nil study form: the run at x
local OptimizeResult = {}

---Parameter estimation by Levenberg-Marquardt (cminpack) from a run or a CSV; the
---result: names, estimates, se, interval (95 %), cov, correlation, rms (per channel),
---sigma, ssr, m, dof, rank, t_quantile, iterations, evals, jacobian_evals, jacobian,
---jacobian_note, jacobian_matrix, status,
---message, params, controller, run (README: Estimation).
---@param o hyd.FitOptions
---@return table
function hyd.fit(o) end

---The names a study varies: "section.key" parameters and "controller.key" PID options.
---@class hyd.paths
---@field pid_keys string[] the PID's option names (hyd.core.pid_keys)
hyd.paths = {}

---The axis (false for "controller.kp") and the key of a controller path
---("axes.aileron.controller.kp": "aileron", "kp"); nil for another path.
---@param path string
---@return string|false|nil axis
---@return string? key
function hyd.paths.controller_of(path) end

---"controller" or "param", or nil and the message for an unknown path.
---@param path string
---@param what string the caller, for messages
---@return "controller"|"param"|nil
---@return string? message
function hyd.paths.kind(path, what) end

---The unit of a controller path's values (per in, or per m for an SI set).
---@param path string
---@param si? boolean
---@return string
function hyd.paths.controller_unit(path, si) end

---nil, or the message when controller paths are named without a hyd.controller.pid
---to vary (a set p with axes: controller[axis] for "axes.<axis>.controller.<key>",
---and no plain "controller.<key>").
---@param names string[]
---@param controller any
---@param what string
---@param p? hyd.Params the study's set
---@return string|nil
function hyd.paths.check_controller(names, controller, what, p) end

---nil, or the message when the parameter path names a field p has not: an axis it has
---not, or a per-axis field without its axis in a set with axes.
---@param p hyd.Params
---@param path string
---@param what string the caller, for messages
---@return string|nil
function hyd.paths.check_param(p, path, what) end

---The section and key of a parameter path's field ("axes.aileron.actuator.bore":
---"actuator", "bore").
---@param path string
---@return string section
---@return string key
function hyd.paths.field_of(path) end

---The value of the field at path in p, nil when absent ("axes.<axis>.<section>.<key>"
---reads that axis's field).
---@param p hyd.Params
---@param path string
---@return any
function hyd.paths.get_param(p, path) end

---Sets p[section][key] = v (valve.tau and valve.bandwidth_hz replace each other);
---"axes.<axis>.<section>.<key>" sets that axis's field (an axis p has not raises).
---@param p hyd.Params
---@param path string
---@param v any
function hyd.paths.set_param(p, path, v) end

---The PID with the values of the controller paths among names put in (a set with
---axes: a copy of the table by axis name, a new PID for each axis named).
---@param base hyd.PID|table<string, hyd.PID|hyd.LuaController>
---@param names string[]
---@param values number[]
---@return hyd.PID|table<string, hyd.PID|hyd.LuaController>
function hyd.paths.controller(base, names, values) end

---A copy of the set with the values of the parameter paths among names.
---@param base hyd.Params
---@param names string[]
---@param values number[]
---@return hyd.Params
function hyd.paths.params(base, names, values) end

-- --- hyd.sensitivity -------------------------------------------------------------------

---The sensitivity Jacobian for estimation (lua/hyd/sensitivity.lua, over sys:sensitivity).
---@class hyd.sensitivity
hyd.sensitivity = {}

---One sys:sensitivity run of params with x put in at paths, sampled at times for columns:
---{ run, status, message, rows = { { column =, t = }, ... } (column-major), y[k],
---jac[k][j] = d y[k] / d x[j], cols[j][k] } (y, jac, cols only when the run is "ok").
---@param o hyd.JacobianOptions
---@return table
function hyd.sensitivity.jacobian(o) end

-- --- hyd.meta --------------------------------------------------------------------------

---Run metadata: what a run was made from, beside its CSV.
---@class hyd.meta
---@field format string the sidecar's format line
---@field systems table<hyd.System, hyd.Params> weak: each system's parameter set
---@field runs table<hyd.Run, table> weak: each run's system and options
hyd.meta = {}

---Reads a sidecar (parsed, not run).
---@param path string
---@return table|nil
---@return string? message
function hyd.meta.load(path) end

---Runs a sidecar's run again (raises when it is not reproducible).
---@param m table hyd.meta.load's result
---@return hyd.Run
function hyd.meta.reproduce(m) end

---Writes path's sidecar for run.
---@param run hyd.Run
---@param csv string
---@param names? string[]
---@return true|nil
---@return string? message
function hyd.meta.write(run, csv, names) end

---The sidecar's text.
---@param run hyd.Run
---@param csv string
---@param names? string[]
---@return string|nil
---@return string? message
function hyd.meta.text(run, csv, names) end

---The sidecar's path: case2.csv -> case2.meta.lua.
---@param csv string
---@return string
function hyd.meta.path_for(csv) end

---Remembers what run was made from (sys:simulate calls it).
---@param run hyd.Run
---@param sys hyd.System
---@param opts hyd.SimulateOptions
function hyd.meta.record(run, sys, opts) end

---simulate's options as plain values, and whether they can be reproduced.
---@param opts hyd.SimulateOptions
---@return table
---@return boolean reproducible
function hyd.meta.describe_options(opts) end

-- --- hyd.core ----------------------------------------------------------------------------

---The C module (src/lua/): what the pure-Lua half builds on.
---@class hyd.core
---@field version string
---@field revision string `git describe` at build time, or "unknown"
---@field columns hyd.Column[]
---@field column_table hyd.ColumnInfo[]
---@field states hyd.StateInfo[]
---@field units table<string, string> each column's unit
---@field si_factors table<string, number>
---@field stat_names string[] the run statistics a study may reduce (stat:name)
---@field pid_keys string[] hyd.controller.pid's option names
---@field signal hyd.core.signal the C signal constructors
---@field System hyd.System the method table
---@field Run hyd.Run the method table
hyd.core = {}

---hyd.signal's constructors as C registers them; table is a plain function here.
---@class hyd.core.signal: hyd.signal
hyd.core.signal = {}

---Piecewise linear through the knots `{ { t, v }, ... }` (hyd.signal.table).
---@param knots number[][]
---@return hyd.Signal
function hyd.core.signal.table(knots) end

---The parameter schema: { params = rows, sections, cross_rules, derived }, fresh each call.
---@return { params: hyd.ParamField[], sections: string[], cross_rules: string[], derived: table[] }
function hyd.core.schema() end

---Each schema row's section and key, in order (what hyd.params checks a set's names with).
---@return string[] sections
---@return string[] keys
function hyd.core.schema_keys() end

---nil, or the message naming the first bad field of t.
---@param t hyd.Params
---@return string|nil
function hyd.core.check_params(t) end

---A system from a validated inch-lbf set ("si": its runs in SI).
---@param p hyd.Params
---@param units? "in-lbf"|"si"
---@return hyd.System
function hyd.core.system(p, units) end

---The C PID (hyd.controller.pid).
---@param o hyd.PIDOptions
---@return hyd.PID
function hyd.core.pid(o) end

---Runs parameter sets on worker threads, each reduced to outputs (hyd.sweep's engine).
---@param sets hyd.Params[]
---@param opts table
---@return table
function hyd.core.sweep(sets, opts) end

---Bounded Levenberg-Marquardt (cminpack lmder): f("residuals", p) returns m numbers,
---f("jacobian", p) n columns of m, f("progress", p, iter, ssr) reports (hyd.fit's engine).
---@param o { f: function, x0: number[], lo?: number[], hi?: number[], m: integer, ftol?: number, xtol?: number, gtol?: number, max_evals?: integer }
---@return { x: number[], residuals: number[], jacobian: number[][], cov: number[][], ssr: number, rank: integer, nfev: integer, njev: integer, iterations: integer, status: "ok"|"max_evals"|"failed", message: string, info: integer }
function hyd.core.lsq(o) end

---NLopt's minimisation (hyd.optimize's engine, without the study form).
---@param o hyd.OptimizeOptions
---@return hyd.OptimizeResult
function hyd.core.optimize(o) end

---Whether stderr is a terminal (hyd.fit's progress lines).
---@return boolean
function hyd.core.stderr_is_tty() end

---Eigenvalues of a square matrix (LAPACK, loaded on first use).
---@param A number[][]
---@return { re: number, im: number }[]
function hyd.core.eig(A) end

---C (jwI - A)^-1 B over w.
---@param A number[][]
---@param B number[]
---@param C number[][]
---@param w number[] rad/s
---@return number[][][]
function hyd.core.freqresp(A, B, C, w) end

---The shortest decimal that reads back exactly.
---@param v number
---@return string
function hyd.core.fmt(v) end

---data written to path by the one writer (atomic for a regular file).
---@param path string
---@param data string
---@param what? string the caller, for messages
---@return true|nil
---@return string? message
---@return integer? errno
function hyd.core.write_file(path, data, what) end

---Creates path and its missing parents.
---@param path string
---@return true
function hyd.core.mkdir_p(path) end

---Processors online (at least 1).
---@return integer
function hyd.core.cpu_count() end

---Wall-clock seconds on a monotonic clock.
---@return number
function hyd.core.clock() end

---The message for the first key of t not allowed, or nil (the one option checker).
---@param t table
---@param allowed string[]|table<string, boolean>
---@param what string
---@param noun? string
---@return string|nil
function hyd.core.option_error(t, allowed, what, noun) end

---The candidate nearest to name if near enough for "did you mean", else nil.
---@param name string
---@param candidates string[]|table<string, boolean>
---@return string|nil
function hyd.core.suggest(name, candidates) end

---hyd.fmu.export's C half: an in-lbf set hyd.system validated, the names, CVODE's rtol.
---@param params hyd.Params
---@param path string
---@param name string
---@param inputs string[]
---@param outputs string[]
---@param parameters string[]
---@param rtol number
---@param binary? string the FMU's binary (default hyd.core.fmu_binary())
---@return true|nil
---@return string guid_or_message
---@return integer? nvars_or_errno
function hyd.core.fmu_export(params, path, name, inputs, outputs, parameters, rtol, binary) end

---The FMU's binary hyd.fmu.export copies: the build tree's while it exists, else the installed one.
---@return string
function hyd.core.fmu_binary() end

-- --- hyd.fmu -------------------------------------------------------------------------

---FMI 2.0 co-simulation export (src/lua/l_fmu.c, src/fmu/; README "FMU export").
---@class hyd.fmu
---@field default_name string the modelIdentifier when opts.name is not given
---@field default_inputs string[] { "ycmd", "load_force" }
---@field usage string the command line's usage line (hydlua --fmu)
hyd.fmu = {}

---Writes p's system as an FMU (a zip: modelDescription.xml, binaries/linux64/<name>.so,
---resources/hydfmu.txt) through the one atomic writer.
---@param p hyd.Params
---@param path string
---@param opts? hyd.FmuExportOptions
---@return true|nil
---@return string guid_or_message the FMU's GUID, or "path: reason"
---@return integer? nvars_or_errno
function hyd.fmu.export(p, path, opts) end

---Every column an open-loop run of p's system shows but t and ycmd. With axes (names and
---each axis's complete set, hyd.axes.check's): the shared and total columns plain, then
---each axis's own and total ones as "<axis>.<column>".
---@param p hyd.Params
---@param names? string[]
---@param sets? hyd.Params[]
---@return string[]
function hyd.fmu.default_outputs(p, names, sets) end

---Every numeric field of the schema (not a kind, nor valve.order), of two alternatives the one p gives.
---With axes: the shared sections' fields once, then each axis's own as "axes.<axis>.<path>".
---@param p hyd.Params
---@param names? string[]
---@param sets? hyd.Params[]
---@return hyd.ParamPath[]
function hyd.fmu.default_parameters(p, names, sets) end

---The command line `hydlua --fmu out.fmu [--params file] [--name id] [--outputs a,b]
---[--parameters a,b] [--tolerance rtol]`.
---@param args string[]
---@return true
function hyd.fmu.main(args) end

return hyd
