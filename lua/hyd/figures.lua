-- hyd.figures: plot layouts (plain tables for hyd.plot), starting with the paper's.
--
--   figures.tm101644(which) -> the five-panel layout of NASA TM-101644 Figures 3-5:
--     which = 1, 2 or 3: the paper's case; captions "Figure 4a. ... for a Steep Ramp
--                        Command to the Servovalve." as printed;
--     which = a string:  a custom command, e.g. "a Sine Command" -> "(a) ... Versus Time
--                        for a Sine Command to the Servovalve.";
--     which = nil:       captions without the command ("(a) ... Versus Time").
-- The result is a fresh table each call: edit it freely.

local M = {}

-- The paper's cases (section 4 and Table I): figure number and command description.
M.cases = {
  { figure = 3, command = "a Step Command", title = "Case 1, Step Command to Servovalve" },
  { figure = 4, command = "a Steep Ramp Command", title = "Case 2, Steep Ramp Command to Servovalve" },
  { figure = 5, command = "a Shallow Ramp Command", title = "Case 3, Shallow Ramp Command to Servovalve" },
}

-- Figures Na-e: caption subject, then the variables on the left and right y axes.
-- Figure 4d prints "(QROD)"; 3d and 5d print "(QRODG)", the plotted flow in GPM.
M.tm101644_panels = {
  { "a", "Servovalve Command (YCMD) and Actuator Position (X)", { "ycmd" }, { "x" } },
  { "b", "Actuator Velocity (XDOT) and Acceleration (XG)", { "xdot" }, { "xg" } },
  { "c", "Cap Side Flow (QCAPG) and Pressure (PCAP)", { "qcapg" }, { "pcap" } },
  { "d", "Rod Side Flow (QRODG) and Pressure (PROD)", { "qrodg" }, { "prod" } },
  { "e", "Supply Pressure (PACC) and Supply Flow (QSUPG)", { "pacc" }, { "qsupg" } },
}

function M.tm101644(which)
  local case, command, title
  if math.type(which) == "integer" then
    case = M.cases[which]
    if not case then
      error(string.format("hyd.figures.tm101644: case %d: expected 1, 2 or 3", which), 2)
    end
    command, title = case.command, "NASA TM-101644 " .. case.title
  elseif type(which) == "string" then
    command, title = which, "Response to " .. which .. " to the Servovalve"
  elseif which ~= nil then
    error("hyd.figures.tm101644: expected a case number (1-3), a command description or nil, got "
      .. type(which), 2)
  end
  local panels = {}
  for i, p in ipairs(M.tm101644_panels) do
    local letter, subject, left, right = p[1], p[2], p[3], p[4]
    local caption = subject .. " Versus Time"
    if command then caption = caption .. " for " .. command .. " to the Servovalve." end
    if case then
      caption = string.format("Figure %d%s. %s", case.figure, letter, caption)
    else
      caption = string.format("(%s) %s", letter, caption)
    end
    panels[i] = { title = caption, left = { table.unpack(left) }, right = { table.unpack(right) } }
  end
  return { title = title, panels = panels }
end

-- figures.axes(names [, command]) -> a layout for a run of a system with axes
-- (lua/hyd/axes.lua): every axis's position and velocity, the shared supply's
-- pressure with the total flow out of it, and each axis's own supply flow. names:
-- the axis names, or a run (its "<axis>.x" columns name them).
function M.axes_of(run)
  local names = {}
  for _, c in ipairs(run:columns()) do
    local a = c:match("^(.+)%.x$")
    if a then names[#names + 1] = a end
  end
  return names
end

function M.axes(names, command)
  if type(names) == "userdata" or (type(names) == "table" and names.columns) then
    names = M.axes_of(names)
  elseif type(names) ~= "table" then
    error("hyd.figures.axes: expected a list of axis names or a run, got " .. type(names), 2)
  end
  local function each(col)
    local t = {}
    for i, a in ipairs(names) do t[i] = a .. "." .. col end
    return t
  end
  local suffix = command and (" for " .. command) or ""
  return {
    title = "Several Axes on One Supply" .. suffix,
    panels = {
      { title = "(a) Servovalve Commands and Actuator Positions Versus Time", left = each("ycmd"),
        right = each("x") },
      { title = "(b) Actuator Velocities Versus Time", left = each("xdot") },
      { title = "(c) Supply Pressure (PACC) and Total Supply Flow (QSUPG) Versus Time", left = { "pacc" },
        right = { "qsupg" } },
      { title = "(d) Each Axis's Supply Flow Versus Time", left = each("qsupg") },
    },
  }
end

return M
