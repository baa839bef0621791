-- hyd.linear_axes: sys:linearize of a system with several axes on one supply
-- (lua/hyd/axes.lua). The C binding's Jacobian (src/lua/l_axes.c) names the states
-- "<axis>.x", ... and the shared ones plainly (delvol, pnode), and has one input per
-- axis (its valve command). Besides the poles and modes of hyd.linear, each mode
-- says which axes move in it: its participation factors (|w_i v_i| of the right
-- and left eigenvectors, summed over each axis's states; scale-free, summing to 1
-- with the shared states' share), so a mode that two axes share through the supply
-- shows as { aileron = 0.5, elevator = 0.45, supply = 0.05 } and `coupled`.
local core = require("hyd.core")

local M = {}

-- A participation of at least this share makes an axis take part in a mode.
M.COUPLED_SHARE = 0.05

-- Solves (A - s I) x = b (transposed A when tr) for complex s = (sr, si) and b = 1
-- everywhere, by Gaussian elimination with partial pivoting: x as arrays of real
-- and imaginary parts. Near an eigenvalue this is a step of inverse iteration.
local function shifted_solve(A, sr, si, tr)
  local n = #A
  local R, I, br, bi = {}, {}, {}, {}
  for i = 1, n do
    R[i], I[i] = {}, {}
    for j = 1, n do
      R[i][j] = tr and A[j][i] or A[i][j]
      I[i][j] = 0
    end
    R[i][i], I[i][i] = R[i][i] - sr, -si
    br[i], bi[i] = 1, 0
  end
  for k = 1, n do
    local p, best = k, -1
    for i = k, n do
      local m = R[i][k] ^ 2 + I[i][k] ^ 2
      if m > best then p, best = i, m end
    end
    R[k], R[p], I[k], I[p] = R[p], R[k], I[p], I[k]
    br[k], br[p], bi[k], bi[p] = br[p], br[k], bi[p], bi[k]
    local pr, pi = R[k][k], I[k][k]
    local d = pr * pr + pi * pi
    if d == 0 then pr, d = 1e-150, 1e-300 end
    for i = k + 1, n do
      -- f = a_ik / a_kk
      local ar, ai = R[i][k], I[i][k]
      local fr, fi = (ar * pr + ai * pi) / d, (ai * pr - ar * pi) / d
      if fr ~= 0 or fi ~= 0 then
        local Ri, Ii, Rk, Ik = R[i], I[i], R[k], I[k]
        for j = k, n do
          Ri[j] = Ri[j] - (fr * Rk[j] - fi * Ik[j])
          Ii[j] = Ii[j] - (fr * Ik[j] + fi * Rk[j])
        end
        br[i] = br[i] - (fr * br[k] - fi * bi[k])
        bi[i] = bi[i] - (fr * bi[k] + fi * br[k])
      end
    end
  end
  local xr, xi = {}, {}
  for i = n, 1, -1 do
    local sr2, si2 = br[i], bi[i]
    for j = i + 1, n do
      sr2 = sr2 - (R[i][j] * xr[j] - I[i][j] * xi[j])
      si2 = si2 - (R[i][j] * xi[j] + I[i][j] * xr[j])
    end
    local pr, pi = R[i][i], I[i][i]
    local d = pr * pr + pi * pi
    if d == 0 then pr, d = 1e-150, 1e-300 end
    xr[i], xi[i] = (sr2 * pr + si2 * pi) / d, (si2 * pr - sr2 * pi) / d
  end
  -- normalised, so a second step starts from a unit vector
  local norm = 0
  for i = 1, n do norm = math.max(norm, math.abs(xr[i]) + math.abs(xi[i])) end
  if norm > 0 then for i = 1, n do xr[i], xi[i] = xr[i] / norm, xi[i] / norm end end
  return xr, xi
end

-- Participation factors of the mode at eigenvalue (re, im): shares per state.
local function participation(A, re, im)
  local mag = math.sqrt(re * re + im * im)
  local eps = 1e-9 * math.max(mag, 1)
  local sr, si = re + eps, im + eps
  local vr, vi = shifted_solve(A, sr, si, false)
  local wr, wi = shifted_solve(A, sr, si, true)
  local p, sum = {}, 0
  for i = 1, #A do
    local r, q = vr[i] * wr[i] - vi[i] * wi[i], vr[i] * wi[i] + vi[i] * wr[i]
    p[i] = math.sqrt(r * r + q * q)
    sum = sum + p[i]
  end
  for i = 1, #A do p[i] = sum > 0 and p[i] / sum or 0 end
  return p
end

-- Adds to each mode of lin (oscillatory, and each real pole) its axes' shares and
-- `coupled` (the axes taking part, when two or more do: a mode the supply couples).
-- A zero pole (an integrator: a piston's position with its valve shut) has none.
function M.add_participation(lin, j)
  local all = {}
  for _, mode in ipairs(lin.modes) do all[#all + 1] = { mode, mode.re, mode.im } end
  for _, r in ipairs(lin.real_poles) do
    if r.pole ~= 0 then all[#all + 1] = { r, r.pole, 0 } end
  end
  for _, e in ipairs(all) do
    local mode = e[1]
    local p = participation(lin.A, e[2], e[3])
    local share = { supply = 0 }
    for _, name in ipairs(j.axes) do share[name] = 0 end
    for i, s in ipairs(p) do
      local a = j.state_axis[i]
      local key = a == 0 and "supply" or j.axes[a]
      share[key] = share[key] + s
    end
    mode.axes = share
    local coupled = {}
    for _, name in ipairs(j.axes) do
      if share[name] >= M.COUPLED_SHARE then coupled[#coupled + 1] = name end
    end
    mode.coupled = #coupled >= 2 and coupled or nil
  end
end

-- The outputs of each axis: its x, xdot, pcap and prod, "<axis>.x", ...
local OUTPUTS = { "x", "xdot", "pcap", "prod" }

function M.linearize(sys, _, j, modes_of)
  local n, na = #j.states, #j.axes
  local lin = { states = j.states, A = j.A, B = j.B, C = {}, D = {}, outputs = {}, op = j.op,
    axes = j.axes, inputs = {}, paper_assumptions = false, units = sys:units() }
  for k, name in ipairs(j.axes) do lin.inputs[k] = name .. ".ycmd" end
  local index = {}
  for i, s in ipairs(j.states) do index[s] = i end
  for _, axis in ipairs(j.axes) do
    for _, o in ipairs(OUTPUTS) do
      local name, row = axis .. "." .. o, {}
      for i = 1, n do row[i] = 0 end
      row[index[name]] = 1
      lin.outputs[#lin.outputs + 1] = name
      lin.C[#lin.C + 1] = row
      local d = {}
      for k = 1, na do d[k] = 0 end
      lin.D[#lin.D + 1] = d
    end
  end
  lin.poles = core.eig(lin.A)
  lin.modes, lin.real_poles = modes_of(lin.poles)
  M.add_participation(lin, j)
  -- each axis's xdot per unit of its own command at low frequency
  lin.velocity_gain = {}
  for k, axis in ipairs(j.axes) do
    local b = {}
    for i = 1, n do b[i] = j.B[i][k] end
    local g = core.freqresp(lin.A, b, { lin.C[(k - 1) * #OUTPUTS + 2] }, { 1e-9 })[1][1]
    lin.velocity_gain[axis] = math.sqrt(g[1] ^ 2 + g[2] ^ 2)
  end
  return lin
end

-- The column of B for input `axis` (the first axis's by default) as a vector.
function M.input_column(lin, axis)
  local k = 1
  if axis ~= nil then
    k = nil
    for i, name in ipairs(lin.axes) do if name == axis then k = i end end
    if not k then
      error(string.format("bode: unknown input axis %q (the axes: %s)%s", tostring(axis),
        table.concat(lin.axes, ", "), require("hyd.options").suggest(axis, lin.axes)), 3)
    end
  end
  local b = {}
  for i = 1, #lin.B do b[i] = lin.B[i][k] end
  return b
end

return M
