-- tools_spec.lua: hyd.tools (lua/hyd/tools.lua): merge deep-merges overrides
-- into a copy and refuses keys the schema does not have; describe lists every
-- parameter with its value, unit, listing name and meaning.
local tools = require("hyd.tools")
local presets = require("hyd.presets")
local params = require("hyd.params")

describe("hyd.tools", function()
  describe("merge", function()
    it("deep-merges into a copy, leaving both arguments alone", function()
      local p = presets.tm101644()
      local over = { valve = { deadband = 0.05 }, accumulator = { volume = 10 } }
      local q = tools.merge(p, over)
      assert.equal(0.05, q.valve.deadband)
      assert.equal(10, q.accumulator.volume)
      assert.equal(p.valve.rated_flow, q.valve.rated_flow)    -- the rest is kept
      assert.equal(0.02, p.valve.deadband)
      assert.equal(5.0, p.accumulator.volume)
      assert.are_not.equal(p.valve, q.valve)
      assert.same({ valve = { deadband = 0.05 }, accumulator = { volume = 10 } }, over)
      assert.truthy(params.validate(q))
    end)

    it("takes dotted paths and no overrides", function()
      local p = presets.tm101644()
      assert.equal(50, tools.merge(p, { ["valve.bandwidth_hz"] = 50 }).valve.bandwidth_hz)
      assert.same(p, tools.merge(p))
      assert.are_not.equal(p, tools.merge(p, {}))
    end)

    it("treats valve.tau and valve.bandwidth_hz as alternatives", function()
      local q = tools.merge(presets.tm101644(), { valve = { tau = 0.01 } })
      assert.equal(0.01, q.valve.tau)
      assert.is_nil(q.valve.bandwidth_hz)
      assert.truthy(params.validate(q))
      local r = tools.merge(presets.tm101644{ variant = "listing" }, { valve = { bandwidth_hz = 30 } })
      assert.is_nil(r.valve.tau)
      assert.equal(30, r.valve.bandwidth_hz)
    end)

    it("refuses unknown keys with a suggestion", function()
      local p = presets.tm101644()
      assert.error_matches(function() tools.merge(p, { valve = { bandwith_hz = 50 } }) end,
        "hyd.merge: unknown parameter valve.bandwith_hz; did you mean valve.bandwidth_hz?", 1, true)
      assert.error_matches(function() tools.merge(p, { ["valve.bandwith_hz"] = 50 }) end,
        "did you mean valve.bandwidth_hz?", 1, true)
      assert.error_matches(function() tools.merge(p, { valv = { deadband = 0 } }) end,
        'hyd.merge: unknown parameter section "valv"; did you mean valve?', 1, true)
    end)

    it("refuses structural mistakes and bad arguments", function()
      local p = presets.tm101644()
      assert.error_matches(function() tools.merge(p, { valve = 5 }) end,
        "hyd.merge: valve = 5: expected a table of overrides for the section", 1, true)
      assert.error_matches(function() tools.merge(p, { name = 5 }) end,
        "hyd.merge: name = 5: expected a string", 1, true)
      assert.error_matches(function() tools.merge(nil, {}) end,
        "hyd.merge: params must be a table, got nil", 1, true)
      assert.error_matches(function() tools.merge(p, 3) end,
        "hyd.merge: overrides must be a table, got number", 1, true)
    end)

    it("leaves value checks to hyd.system", function()
      local q = tools.merge(presets.tm101644(), { valve = { rated_flow = -5 } })
      local ok, msg = params.validate(q)
      assert.is_nil(ok)
      assert.matches("valve.rated_flow = -5", msg, 1, true)
    end)
  end)

  describe("describe", function()
    it("lists every parameter with value, unit, listing name and meaning", function()
      local text = tools.describe(presets.tm101644(), false)
      local lines = {}
      for line in text:gmatch("[^\n]+") do lines[#lines + 1] = line end
      assert.equal(#params.schema + 2, #lines)   -- title, column header, one per field
      assert.matches("variant table1", lines[1], 1, true)
      assert.matches("valve%.rated_flow%s+40%.0%s+gpm%s+SERVFL%s+servovalve flow", text)
      assert.matches("valve%.tau%s+%(unset%)%s+s%s+TAU", text)
      assert.matches('actuator%.end_stop%s+"listing"', text)
      for _, row in ipairs(params.schema) do
        assert.matches(row[1] .. "." .. row[2], text, 1, true)
      end
    end)

    it("gives an SI set's values with their SI units", function()
      local text = tools.describe(presets.tm101644 { units = "si" }, false)
      assert.matches("actuator%.bore%s+0%.0508%s+m%s+CYDIA", text)
      assert.matches("supply%.pressure%s+[%d.e+]+%s+Pa %(gauge%)%s+POILCG", text)
      assert.matches("valve%.rated_flow%s+[%d.e+-]+%s+m%^3/s%s+SERVFL", text)
    end)

    it("returns the text and prints nothing by itself: print(hyd.describe(p)) shows it once", function()
      local r = require("helpers").hydlua { "-e",
        'local hyd = require "hyd"; print(hyd.describe(hyd.presets.tm101644()))' }
      assert.are.equal(0, r.code, r.stderr)
      local _, n = r.stdout:gsub("hyd parameters", "")
      assert.are.equal(1, n)
      assert.matches("valve%.rated_flow", r.stdout)
    end)

    it("writes to a file when given one", function()
      local path = os.tmpname()
      local f = assert(io.open(path, "w"))
      local text = tools.describe(presets.tm101644(), f)
      f:close()
      f = assert(io.open(path))
      assert.equal(text, f:read("a"))
      f:close()
      os.remove(path)
      assert.error_matches(function() tools.describe(presets.tm101644(), "x") end,
        "hyd.describe: file must be an open file or false, got string", 1, true)
      assert.error_matches(function() tools.describe(3) end,
        "hyd.describe: params must be a table, got number", 1, true)
    end)
  end)
end)
