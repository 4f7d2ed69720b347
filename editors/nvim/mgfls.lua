-- Neovim: MGF filetype and the mgfls language server.
-- Put this file in ~/.config/nvim/plugin/ (or `require` it from init.lua). `mgfls` must be on
-- PATH, or change `cmd`. Works with Neovim 0.7 (the version in Debian 12) and later.
--
-- One server per project: the project is the top of the Git checkout that holds the file, else
-- the nearest folder above it with an .mgflint.json, else the file's own folder. The server
-- looks through the whole project for the files that include the one being edited, so a part of
-- a scene in a subfolder is checked with the names its scene defines.
if vim.fn.has("nvim-0.8") == 1 then
  vim.filetype.add({ extension = { mgf = "mgf" } })
else
  vim.cmd("autocmd BufRead,BufNewFile *.mgf setfiletype mgf")
end

-- The server's settings (the keys of the VS Code extension's `mgf.*` settings, nested). Sent at
-- initialize and, on Neovim 0.8 and later, the answer to the server's workspace/configuration.
local settings = { mgf = { diagnostics = { debounce = { minMs = 30, maxMs = 300 } } } }

local function project_root(file)
  local dir = file ~= "" and vim.fn.fnamemodify(file, ":p:h") or vim.fn.getcwd()
  local git = vim.fn.finddir(".git", dir .. ";")
  if git == "" then
    git = vim.fn.findfile(".git", dir .. ";") -- a worktree or submodule: .git is a file
  end
  if git ~= "" then
    local top = vim.fn.fnamemodify(git, ":p"):gsub("/$", ""):match("^(.*)/[^/]*$")
    return top ~= "" and top or "/"
  end
  local config = vim.fn.findfile(".mgflint.json", dir .. ";")
  if config ~= "" then return vim.fn.fnamemodify(config, ":p:h") end
  return dir
end

local clients = {} -- project root -> client id (Neovim 0.7 has no vim.lsp.start to reuse one)

vim.api.nvim_create_autocmd("FileType", {
  pattern = "mgf",
  callback = function(args)
    local root = project_root(vim.api.nvim_buf_get_name(args.buf))
    local config = {
      name = "mgfls",
      cmd = { "mgfls" },
      root_dir = root,
      init_options = settings.mgf,
      settings = settings,
    }
    if vim.lsp.start then
      vim.lsp.start(config, { bufnr = args.buf }) -- Neovim 0.8+: reuses the project's client
      return
    end
    local id = clients[root]
    if not (id and vim.lsp.get_client_by_id(id)) then -- none yet, or it stopped
      id = vim.lsp.start_client(config)
      clients[root] = id
    end
    if id then vim.lsp.buf_attach_client(args.buf, id) end
  end,
})
