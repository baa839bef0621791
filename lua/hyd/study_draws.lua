-- hyd.study_draws: hyd.montecarlo's draws: the counter-based generator
-- (uniform01) and the distributions (hyd.dist, whose values are tagged with the
-- metatable Dist, which hyd.montecarlo checks).
local show = require("hyd.study_options").show

local M = {}
local fmt = string.format

-- --- the counter-based generator ----------------------------------------------------------

-- SplitMix64's finaliser (Lua integers wrap on overflow). A draw is a pure function
-- of (seed, sample, variable, k): no stream is consumed, so the values do not depend
-- on how many workers or shards share the samples.
local GOLDEN = 0x9e3779b97f4a7c15
local function mix(z)
  z = (z ~ (z >> 30)) * 0xbf58476d1ce4e5b9
  z = (z ~ (z >> 27)) * 0x94d049bb133111eb
  return z ~ (z >> 31)
end

-- Uniform on (0, 1): 53 random bits, never 0 or 1.
function M.uniform01(seed, i, j, k)
  local h = mix(seed + GOLDEN)
  h = mix(h + i + GOLDEN)
  h = mix(h + j + GOLDEN)
  h = mix(h + (k or 0) + GOLDEN)
  return ((h >> 11) + 0.5) * 2.0 ^ -53
end

-- --- distributions ---------------------------------------------------------------------------

local Dist = {}
Dist.__index = Dist
Dist.__tostring = function(d) return d.text end

local function finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end

M.dist = {}

-- Uniform on [lo, hi).
function M.dist.uniform(lo, hi)
  if not (finite(lo) and finite(hi) and lo < hi) then
    error(fmt("hyd.dist.uniform(%s, %s): expected finite lo < hi", show(lo), show(hi)), 2)
  end
  return setmetatable({ kind = "uniform", text = fmt("uniform(%s, %s)", lo, hi),
    sample = function(_, u) return lo + (hi - lo) * u end }, Dist)
end

local function gauss(u1, u2) return math.sqrt(-2 * math.log(u1)) * math.cos(2 * math.pi * u2) end

-- Normal with mean mu and standard deviation sigma (Box-Muller on two draws).
function M.dist.normal(mu, sigma)
  if not (finite(mu) and finite(sigma) and sigma >= 0) then
    error(fmt("hyd.dist.normal(%s, %s): expected a finite mean and sigma >= 0", show(mu), show(sigma)), 2)
  end
  return setmetatable({ kind = "normal", text = fmt("normal(%s, %s)", mu, sigma),
    sample = function(_, u1, u2) return mu + sigma * gauss(u1, u2) end }, Dist)
end

-- exp(X) with X normal(mu, sigma): mu and sigma are those of the logarithm (the
-- median is exp(mu)).
function M.dist.lognormal(mu, sigma)
  if not (finite(mu) and finite(sigma) and sigma >= 0) then
    error(fmt("hyd.dist.lognormal(%s, %s): expected a finite mu and sigma >= 0 (of the log)",
      show(mu), show(sigma)), 2)
  end
  return setmetatable({ kind = "lognormal", text = fmt("lognormal(%s, %s)", mu, sigma),
    sample = function(_, u1, u2) return math.exp(mu + sigma * gauss(u1, u2)) end }, Dist)
end

-- One of the listed values, each equally likely.
function M.dist.choice(list)
  if type(list) ~= "table" or #list == 0 then
    error("hyd.dist.choice(list): expected a non-empty array of values", 2)
  end
  local copy = { table.unpack(list) }
  return setmetatable({ kind = "choice", text = fmt("choice(%d values)", #copy),
    sample = function(_, u) return copy[math.floor(u * #copy) + 1] end }, Dist)
end

M.Dist = Dist

return M
