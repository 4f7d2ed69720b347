" Vim (ALE): MGF filetype and the mgfls language server.
" Put this file in ~/.vim/plugin/ (with ALE installed: Debian's `vim-ale`, then `packadd ale`
" in your vimrc). `mgfls` must be on PATH. ALE shows diagnostics as you type and hover with
" :ALEHover.
autocmd BufRead,BufNewFile *.mgf setfiletype mgf

call ale#linter#Define('mgf', {
\   'name': 'mgfls',
\   'lsp': 'stdio',
\   'executable': 'mgfls',
\   'command': '%e',
\   'project_root': {buffer -> fnamemodify(bufname(buffer), ':p:h')},
\   'initialization_options': {'diagnostics': {'debounce': {'minMs': 30, 'maxMs': 300}}},
\})
