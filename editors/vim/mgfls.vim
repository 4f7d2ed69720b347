" Vim (ALE): MGF filetype and the mgfls language server.
" Put this file in ~/.vim/plugin/ (with ALE installed: Debian's `vim-ale`, then `packadd ale`
" in your vimrc). `mgfls` must be on PATH. ALE shows diagnostics as you type and hover with
" :ALEHover.
"
" One server per project: the project is the top of the Git checkout that holds the file, else
" the nearest folder above it with an .mgflint.json, else the file's own folder. The server
" looks through the whole project for the files that include the one being edited, so a part of
" a scene in a subfolder is checked with the names its scene defines.
autocmd BufRead,BufNewFile *.mgf setfiletype mgf

function! MgflsProjectRoot(buffer) abort
  let l:git = ale#path#FindNearestDirectory(a:buffer, '.git')
  if empty(l:git)
    let l:git = ale#path#FindNearestFile(a:buffer, '.git')
  endif
  if !empty(l:git)
    return fnamemodify(substitute(l:git, '/$', '', ''), ':h')
  endif
  let l:config = ale#path#FindNearestFile(a:buffer, '.mgflint.json')
  if !empty(l:config)
    return fnamemodify(l:config, ':h')
  endif
  return fnamemodify(bufname(a:buffer), ':p:h')
endfunction

call ale#linter#Define('mgf', {
\   'name': 'mgfls',
\   'lsp': 'stdio',
\   'executable': 'mgfls',
\   'command': '%e',
\   'project_root': function('MgflsProjectRoot'),
\   'initialization_options': {'diagnostics': {'debounce': {'minMs': 30, 'maxMs': 300}}},
\})
