-- Headless Neovim with the shipped configuration (editors/nvim/mgfls.lua, loaded first), started
-- in a part's folder of a Git project: the server runs from PATH, is rooted at the top of the
-- checkout (so the part is checked through the scene that includes it), and serves both parts
-- of the project with one process. Prints one line per check and PASS at the end.
local failures = 0
local function check(ok, what)
  io.stdout:write((ok and "ok   " or "FAIL ") .. what .. "\n")
  if not ok then failures = failures + 1 end
end

local function codes(bufnr)
  local out = {}
  for _, d in ipairs(vim.diagnostic.get(bufnr)) do
    table.insert(out, string.format("%s@%d:%d", tostring(d.code), d.lnum + 1, d.col))
  end
  table.sort(out)
  return table.concat(out, " ")
end

local function main()
  local project = vim.fn.fnamemodify(vim.fn.getcwd(), ":h")
  vim.cmd("edit room.mgf")
  local room = vim.api.nvim_get_current_buf()
  -- The misspelt `Sph` alone: `wall` is the scene's.
  check(vim.wait(10000, function() return codes(room) == "MGF101@10:0" end, 20),
    "diagnostics of a part, through its scene: " .. codes(room))
  vim.cmd("edit desk.mgf")
  local desk = vim.api.nvim_get_current_buf()
  check(vim.wait(10000, function() return codes(desk) == "MGF101@10:0" end, 20),
    "diagnostics of the other part: " .. codes(desk))
  local clients = vim.lsp.get_active_clients()
  check(#clients == 1, "one server for the project: " .. #clients)
  check(clients[1] and clients[1].name == "mgfls" and clients[1].config.root_dir == project,
    "rooted at the top of the checkout: " .. tostring(clients[1] and clients[1].config.root_dir))
  check(clients[1] and vim.lsp.buf_is_attached(room, clients[1].id)
    and vim.lsp.buf_is_attached(desk, clients[1].id), "both parts attached to it")
end

local ok, err = pcall(main)
check(ok, "script ran: " .. tostring(err))
if failures == 0 then io.stdout:write("PASS\n") end
for _, c in ipairs(vim.lsp.get_active_clients()) do c.stop() end
vim.wait(2000, function() return #vim.lsp.get_active_clients() == 0 end, 20)
vim.cmd(failures == 0 and "qall!" or "cquit!")
