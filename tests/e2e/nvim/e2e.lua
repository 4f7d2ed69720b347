-- Neovim (built-in LSP client, headless) against mgfls: diagnostics on open, hover, incremental
-- edits (Neovim sends minimal ranged changes), UTF-16 columns after non-ASCII text, navigation,
-- completion, rename, shutdown.
-- Prints one line per check and PASS at the end; any failure quits with status 1.
local failures = 0
local function check(ok, what)
  io.stdout:write((ok and "ok   " or "FAIL ") .. what .. "\n")
  if not ok then failures = failures + 1 end
end

local function start(file)
  vim.cmd("edit " .. file)
  local bufnr = vim.api.nvim_get_current_buf()
  local id = vim.lsp.start_client({ name = "mgfls", cmd = { os.getenv("MGFLS") }, root_dir = vim.fn.getcwd() })
  vim.lsp.buf_attach_client(bufnr, id)
  return bufnr, vim.lsp.get_client_by_id(id)
end

local function codes(bufnr)
  local out = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    table.insert(out, string.format("%s@%d:%d", tostring(d.code), d.lnum + 1, d.col))
  end
  table.sort(out)
  return table.concat(out, " ")
end

local function hover(client, bufnr, line, character)
  local res = client.request_sync("textDocument/hover", {
    textDocument = { uri = vim.uri_from_bufnr(bufnr) },
    position = { line = line, character = character },
  }, 3000, bufnr)
  return res and res.result and res.result.contents and res.result.contents.value or ""
end

local function main()
-- 1. typos.mgf: six warnings on open.
local bufnr, client = start("typos.mgf")
-- The vertex `corner` is unused while its only use is misspelt (MGF205).
local expected = "MGF101@4:1 MGF101@5:0 MGF101@6:0 MGF101@7:0 MGF101@8:0 MGF114@2:0 MGF205@3:2"
check(vim.wait(10000, function() return codes(bufnr) == expected end, 20),
  "diagnostics on open: " .. codes(bufnr))
local first = vim.diagnostic.get(bufnr, { lnum = 4 })[1]
check(first and first.severity == vim.diagnostic.severity.WARN and first.source == "mgf"
  and first.message == "unknown entity `Sph`; did you mean `sph`?", "message, severity and source of line 5")

-- 2. Hover on a keyword and on an argument.
local h = hover(client, bufnr, 2, 0)
check(h:find("**`v`** — get or set the vertex context", 1, true) ~= nil, "hover on `v`")
h = hover(client, bufnr, 2, 3)
check(h:find("**`corner`** — vertex\n\np (0, 0, 0) (no `p` line: the origin)", 1, true) == 1,
  "hover on the vertex name being defined: its values")

-- 3. Fix `Sph` (one-character incremental change) and add the missing `p` on line 4.
vim.api.nvim_buf_set_text(bufnr, 4, 0, 4, 1, { "s" })
vim.api.nvim_buf_set_text(bufnr, 3, 1, 3, 1, { "p " })
expected = "MGF101@6:0 MGF101@7:0 MGF101@8:0 MGF114@2:0"
check(vim.wait(10000, function() return codes(bufnr) == expected end, 20),
  "diagnostics after two edits: " .. codes(bufnr))
h = hover(client, bufnr, 4, 11)
check(h:find("`sph` vc **radius**", 1, true) == 1, "hover on the radius after the fix")
-- An edit that breaks the line again, with a multi-line insertion.
vim.api.nvim_buf_set_lines(bufnr, 1, 1, false, { "sph corner", "o" })
-- `o` with nothing open is an unmatched close (MGF302).
expected = "MGF101@10:0 MGF101@8:0 MGF101@9:0 MGF102@2:0 MGF114@4:0 MGF302@3:0"
check(vim.wait(10000, function() return codes(bufnr) == expected end, 20),
  "diagnostics after inserting lines: " .. codes(bufnr))

-- 4. UTF-16: the surplus argument after `é😀` is at byte column 13 (UTF-16 column 10).
local ubuf, uclient = start("unicode.mgf")
check(vim.wait(10000, function() return codes(ubuf):find("MGF102@4:13", 1, true) ~= nil end, 20),
  "UTF-16 diagnostic column after non-ASCII text: " .. codes(ubuf))
-- Delete " 2" at the end of line 4 (byte columns 12-14 here; Neovim sends the UTF-16 range).
vim.api.nvim_buf_set_text(ubuf, 3, 12, 3, 14, { "" })
check(vim.wait(10000, function() return codes(ubuf):find("MGF102", 1, true) == nil end, 20),
  "the surplus argument is gone after a ranged deletion: " .. codes(ubuf))
h = hover(uclient, ubuf, 3, 8)
check(h:find("`sph` vc **radius**", 1, true) == 1, "hover addressed in UTF-16 after an emoji")

-- 5. Navigation across an include: definitions requested directly, then through Neovim's own
-- go-to-definition (which opens the included file and moves the cursor), and hover on a name.
local function definition(c, buf, line, character)
  local res = c.request_sync("textDocument/definition", {
    textDocument = { uri = vim.uri_from_bufnr(buf) },
    position = { line = line, character = character },
  }, 3000, buf)
  local r = res and res.result
  if r and r[1] then r = r[1] end
  if not r or not r.uri then return "none" end
  return string.format("%s@%d:%d-%d:%d", vim.fn.fnamemodify(vim.uri_to_fname(r.uri), ":t"),
    r.range.start.line, r.range.start.character, r.range["end"].line, r.range["end"].character)
end
local nbuf, nclient = start("nav_scene.mgf")
-- The client sends didOpen on its own schedule: until then the document is unknown.
local d = "none"
vim.wait(10000, function() d = definition(nclient, nbuf, 7, 4); return d ~= "none" end, 20)
check(d == "nav_lib.mgf@3:2-3:4", "definition of vertex p0 in the included file: " .. d)
d = definition(nclient, nbuf, 3, 4)
check(d == "nav_lib.mgf@1:2-1:6", "definition of the colour warm: " .. d)
d = definition(nclient, nbuf, 8, 0)
check(d == "nav_scene.mgf@5:0-5:2", "definition of a closing xf is its opening xf: " .. d)
h = hover(nclient, nbuf, 7, 7)
check(h == "**`p1`** — vertex, defined at nav_lib.mgf:6\n\np (1, 0, 0)\n\n" ..
  "in world space (under `-t 0 0 2`): p (1, 0, 2)", "hover on a vertex of a face: values and world position")
h = hover(nclient, nbuf, 6, 3)
check(h:find("**`wall`** — material, defined at line 3", 1, true) == 1 and h:find("rd 0.5", 1, true) ~= nil,
  "hover on a material selection")
vim.api.nvim_win_set_cursor(0, { 8, 9 })
vim.lsp.buf.definition()
check(vim.wait(5000, function()
  local pos = vim.api.nvim_win_get_cursor(0)
  return vim.fn.expand("%:t") == "nav_lib.mgf" and pos[1] == 8 and pos[2] == 2
end, 20), "vim.lsp.buf.definition() jumps to `v p2 =` in nav_lib.mgf: " .. vim.fn.expand("%:t") ..
  " " .. table.concat(vim.api.nvim_win_get_cursor(0), ":"))

-- 6. Completion through Neovim's client, then rename with vim.lsp.buf.rename(), which applies
-- the workspace edit to both files' buffers (nav_lib.mgf is loaded by the jump above).
local lbuf = vim.api.nvim_get_current_buf()
vim.cmd("buffer " .. nbuf)
local res = nclient.request_sync("textDocument/completion", {
  textDocument = { uri = vim.uri_from_bufnr(nbuf) }, position = { line = 7, character = 11 },
}, 3000, nbuf)
local labels = {}
for _, item in ipairs(res and res.result and res.result.items or {}) do table.insert(labels, item.label) end
-- The cursor ends the word `p2`: the name typed in full first, then the library's by name.
check(table.concat(labels, " ") == "p2 p0 p1", "completion of a face vertex: " .. table.concat(labels, " "))
vim.api.nvim_win_set_cursor(0, { 8, 6 })
vim.lsp.buf.rename("q1")
check(vim.wait(5000, function()
  return vim.api.nvim_buf_get_lines(nbuf, 7, 8, false)[1] == "\tf p0 q1 p2"
    and vim.api.nvim_buf_get_lines(lbuf, 5, 6, false)[1] == "v q1 ="
end, 20), "vim.lsp.buf.rename() renamed p1 in both files: " ..
  tostring(vim.api.nvim_buf_get_lines(nbuf, 7, 8, false)[1]) .. " / " ..
  tostring(vim.api.nvim_buf_get_lines(lbuf, 5, 6, false)[1]))

-- 7. Shutdown and exit.
client.stop()
check(vim.wait(5000, function() return client.is_stopped() end, 20), "the server stopped on shutdown/exit")
end

local ok, err = pcall(main)
if not ok then check(false, "script error: " .. tostring(err)) end
if failures == 0 then io.stdout:write("PASS\n") end
vim.cmd(failures == 0 and "qall!" or "cquit! 1")
