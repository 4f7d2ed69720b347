-- Neovim: MGF filetype and the mgfls language server.
-- Put this file in ~/.config/nvim/plugin/ (or `require` it from init.lua). `mgfls` must be on
-- PATH, or change `cmd`. Works with Neovim 0.7 (the version in Debian 12) and later.
if vim.fn.has("nvim-0.8") == 1 then
  vim.filetype.add({ extension = { mgf = "mgf" } })
else
  vim.cmd("autocmd BufRead,BufNewFile *.mgf setfiletype mgf")
end

vim.api.nvim_create_autocmd("FileType", {
  pattern = "mgf",
  callback = function(args)
    local config = {
      name = "mgfls",
      cmd = { "mgfls" },
      root_dir = vim.fs and vim.fs.dirname(vim.api.nvim_buf_get_name(args.buf)) or vim.fn.getcwd(),
      -- Sent as initializationOptions; the same object answers workspace/configuration.
      init_options = { diagnostics = { debounce = { minMs = 30, maxMs = 300 } } },
    }
    if vim.lsp.start then
      vim.lsp.start(config, { bufnr = args.buf })  -- Neovim 0.8+: reuses a running client
    else
      local id = vim.lsp.start_client(config)   -- Neovim 0.7
      if id then vim.lsp.buf_attach_client(args.buf, id) end
    end
  end,
})
