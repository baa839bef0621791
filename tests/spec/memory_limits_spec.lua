-- memory_limits_spec.lua: hydlua under `ulimit -v` (issue 12 item 5, second
-- half). LAPACK is loaded on first use (src/sim/lapack.c), the reference BLAS
-- first, so start-up maps no LAPACK and a 6x6 eigenproblem starts no thread
-- pool; a 32-worker sweep under the limit runs (1 MiB worker stacks), and runs
-- that cannot have their rows fail with "out of memory" instead of the process
-- crashing. Children run under `timeout`, so a spin at exit fails the spec
-- instead of hanging it. Sanitizer builds reserve terabytes of shadow memory
-- and cannot run under a limit: those cases are pending there.
local helpers = require "helpers"

local function limited(kb, args)
  local argv = { "sh", "-c", ('ulimit -v %d && exec timeout 60 "$@"'):format(kb), "sh", helpers.HYDLUA }
  for _, a in ipairs(args) do argv[#argv + 1] = a end
  return helpers.run(argv)
end

-- ASan cannot start under a 400 MB limit: find out once.
local sanitized = limited(400000, { "-e", "print(1)" }).code ~= 0

describe("under ulimit -v", function()
  it("hydlua -e 'print(1)' prints and exits at once (100 MB)", function()
    if sanitized then pending("sanitizer build") return end
    local r = limited(100000, { "-e", "print(1)" })
    assert.are.equal(0, r.code, r.stderr)            -- 124 would be timeout's
    assert.are.equal("1\n", r.stdout)
  end)

  it("linearizes (LAPACK loaded then, on one thread) and exits (100 MB)", function()
    if sanitized then pending("sanitizer build") return end
    local r = limited(100000, { "-e", [[
      local hyd = require "hyd"
      local function maps(pat)
        for l in io.lines("/proc/self/maps") do if l:find(pat) then return true end end
        return false
      end
      local function threads()
        for l in io.lines("/proc/self/status") do
          local n = l:match("^Threads:%s*(%d+)") if n then return tonumber(n) end
        end
      end
      local before = maps("liblapack")
      local lin = hyd.system(hyd.presets.tm101644()):linearize{ x = 8.5 }
      print(before, maps("liblapack"), threads(), #lin.poles)]] })
    assert.are.equal(0, r.code, r.stderr)
    assert.are.equal("false\ttrue\t1\t6\n", r.stdout)
  end)

  it("runs a 32-worker sweep (400 MB), and fails rows that cannot get their memory", function()
    if sanitized then pending("sanitizer build") return end
    local code = [[
      local hyd = require "hyd"
      local bw = {}
      for k = 1, 64 do bw[k] = 20 + k end
      local function study(dt)
        return hyd.sweep{ vary = { ["valve.bandwidth_hz"] = bw }, t_end = 1, output_dt = dt,
          command = hyd.presets.tm101644_cases()[1].command, outputs = { xmax = "max:x" },
          workers = 32, progress = false }
      end
      local st = study(1e-3)
      print(st.workers, #st, st.failed)
      -- 1e7 rows of 24 columns (1.9 GB) per run: none fits
      st = study(1e-7)
      print(#st, st.failed, st.rows[1].message)]]
    local r = limited(400000, { "-e", code })
    assert.are.equal(0, r.code, r.stderr)             -- 139 was the segfault
    local workers, n, failed = r.stdout:match("^(%d+)\t(%d+)\t(%d+)\n")
    assert.are.equal("32", workers)
    assert.are.equal("64", n)
    assert.are.equal("0", failed)
    assert.matches("\n64\t64\t[^\n]*out of memory %(the run's 10000001 output rows", r.stdout)
  end)
end)
