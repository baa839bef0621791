-- hyd.scenario: what the paper's case scripts share: their command-line options,
-- the files they write and the summary they print.
local core = require("hyd.core")

local M = {}

local USAGE = "options: --variant table1|listing, --t-end SECONDS, --out DIR, --no-plot"

-- Options from a script's arg table: { variant, t_end, out, plot, out_given } (out_given:
-- --out was on the command line, out is then exactly that directory).
function M.args(argv)
  local o = { variant = "table1", out = "out", plot = true }
  local i = 1
  argv = argv or {}
  while argv[i] do
    local a = argv[i]
    local function value()
      i = i + 1
      if argv[i] == nil then error(a .. " needs a value; " .. USAGE, 0) end
      return argv[i]
    end
    if a == "--variant" then o.variant = value()
    elseif a == "--t-end" then
      o.t_end = tonumber(value())
      if not o.t_end or o.t_end <= 0 then error("--t-end: expected a number > 0, got " .. argv[i], 0) end
    elseif a == "--out" then o.out, o.out_given = value(), true
    elseif a == "--no-plot" then o.plot = false
    elseif a == "--help" or a == "-h" then io.write(USAGE, "\n"); os.exit(0)
    else require("hyd.options").flag_error(a, { "--variant", "--t-end", "--out", "--no-plot", "--help" }, USAGE) end
    i = i + 1
  end
  return o
end

-- The extremes section 4 talks about, as numbers.
function M.summary(run)
  local s = {}
  s.qcapg_max, s.t_qcapg_max = run:max("qcapg")
  s.qrodg_min, s.t_qrodg_min = run:min("qrodg")
  s.qsupg_max, s.t_qsupg_max = run:max("qsupg")
  s.xg_max, s.t_xg_max = run:max("xg")
  s.xg_min, s.t_xg_min = run:min("xg")
  s.xdot_max = run:max("xdot")
  s.pacc_min = run:min("pacc")
  local t = run:get("t")
  s.t_final = t[#t]
  s.x_final = run:at(s.t_final, "x")
  return s
end

-- Writes DIR/NAME.csv (and DIR/NAME.png unless opts.plot is false), prints the
-- summary, and raises after the CSV is safely written if the figure failed.
-- figure: a layout (hyd.plot), or what hyd.figures.tm101644 takes (a case number,
-- a command description), its layout made only when the figure is drawn.
function M.report(run, name, opts, figure)
  core.mkdir_p(opts.out)
  local csv = opts.out .. "/" .. name .. ".csv"
  local ok, err = run:write_csv(csv)
  if not ok then error(err, 0) end
  local s = M.summary(run)
  local st = run.stats
  local lines = {
    string.format("%s on tm101644 (%s)%s", name, opts.variant,
      run.status == "ok" and "" or ("  ** " .. run.status .. ": " .. tostring(run.message))),
    string.format("  peak cap flow       %+8.2f gpm  at t = %.3f s", s.qcapg_max, s.t_qcapg_max),
    string.format("  peak rod flow       %+8.2f gpm  at t = %.3f s", s.qrodg_min, s.t_qrodg_min),
    string.format("  peak supply flow    %+8.2f gpm  at t = %.3f s", s.qsupg_max, s.t_qsupg_max),
    string.format("  peak acceleration   %+8.3f g    at t = %.3f s (most negative %+.3f g at %.3f s)",
      s.xg_max, s.t_xg_max, s.xg_min, s.t_xg_min),
    string.format("  peak velocity       %8.3f in/s", s.xdot_max),
    string.format("  final position      %8.4f in   at t = %.3f s", s.x_final, s.t_final),
    string.format("  min accumulator     %8.1f psig", s.pacc_min),
    string.format("  solver: %d steps, %d RHS evaluations, %d Jacobians, %d events, %d restarts",
      st.steps, st.rhs_evals, st.jac_evals, st.events, st.restarts),
  }
  local wrote = { csv }
  local plot_err
  if opts.plot then
    local png = opts.out .. "/" .. name .. ".png"
    if type(figure) ~= "table" then figure = require("hyd.figures").tm101644(figure) end
    local drawn, perr = require("hyd.plot").run(run, png, figure)
    if drawn then wrote[#wrote + 1] = png else plot_err = perr end
  end
  lines[#lines + 1] = "  wrote " .. table.concat(wrote, ", ")
  io.write(table.concat(lines, "\n"), "\n")
  if plot_err then error(plot_err, 0) end
  if run.status ~= "ok" then error(name .. ": " .. tostring(run.message), 0) end
  return s
end

return M
