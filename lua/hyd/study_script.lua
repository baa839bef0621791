-- hyd.study_script: what a study script takes from its command line (--shard K/N
-- and friends) and where its shard's file goes (hyd.sweep.args,
-- hyd.sweep.shard_path). Loaded when first used.
local options = require("hyd.options")

local M = {}
local fmt = string.format

--- Options from a study script's arg: { shard = { K, N }, workers, out = "out",
--- plot = true, merge = { files } }. Raises (plain message) on a bad option.
function M.args(argv, usage)
  local o = { out = "out", plot = true }
  local i = 1
  argv = argv or {}
  while argv[i] do
    local a = argv[i]
    local key, inline = a:match("^(%-%-[%w-]+)=(.*)$")
    if key then a = key end
    local function value()
      if inline then return inline end
      i = i + 1
      if argv[i] == nil then error(a .. " needs a value; " .. usage, 0) end
      return argv[i]
    end
    if a == "--shard" then
      local v = value()
      local k, n = v:match("^(%d+)/(%d+)$")
      k, n = math.tointeger(tonumber(k)), math.tointeger(tonumber(n))
      if not k or n < 1 or k < 1 or k > n then
        error("--shard: expected K/N with 1 <= K <= N, got " .. v, 0)
      end
      o.shard = { k, n }
    elseif a == "--workers" then
      local v = value()
      o.workers = math.tointeger(tonumber(v))
      if not o.workers or o.workers < 1 then error("--workers: expected an integer >= 1, got " .. v, 0) end
    elseif a == "--out" then o.out = value()
    elseif a == "--no-plot" then o.plot = false
    elseif a == "--merge" then
      o.merge = {}
      for j = i + 1, #argv do o.merge[#o.merge + 1] = argv[j] end
      if #o.merge == 0 then error("--merge needs the shard files; " .. usage, 0) end
      break
    elseif a == "--help" or a == "-h" then io.write(usage, "\n"); os.exit(0)
    else options.flag_error(a, { "--shard", "--workers", "--out", "--no-plot", "--merge", "--help" }, usage) end
    i = i + 1
  end
  return o
end

--- "out/study.csv", { 2, 4 } -> "out/study.shard-2-of-4.csv" (the path itself without a shard).
function M.shard_path(path, shard)
  if not shard then return path end
  local stem, ext = path:match("^(.*)(%.[^./]*)$")
  if not stem then stem, ext = path, "" end
  return fmt("%s.shard-%d-of-%d%s", stem, shard[1], shard[2], ext)
end

return M
