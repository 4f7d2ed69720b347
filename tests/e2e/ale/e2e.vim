" Vim 9 + ALE 3.3 (silent Ex mode) against mgfls. ALE sends the whole text on every change and
" never sends shutdown or exit: the server sees its input close. Results go to ale_out.txt, one
" line per check and PASS at the end.
set nocompatible
packadd ale
filetype plugin on
let g:ale_hover_to_preview = 1
call ale#linter#Define('mgf', {'name': 'mgfls', 'lsp': 'stdio',
\ 'executable': {b -> $MGFLS_WRAPPER}, 'command': '%e', 'project_root': {b -> getcwd()}})
autocmd BufRead,BufNewFile *.mgf setfiletype mgf

let s:out = []
let s:failures = 0
function! s:Check(ok, what) abort
  call add(s:out, (a:ok ? 'ok   ' : 'FAIL ') . a:what)
  if !a:ok | let s:failures += 1 | endif
endfunction

function! s:Codes() abort
  let l:codes = map(copy(ale#engine#GetLoclist(bufnr(''))),
  \ {_, v -> printf('%s@%d:%d', get(v, 'code', ''), v.lnum, v.col)})
  return join(sort(l:codes), ' ')
endfunction

function! s:WaitFor(expected) abort
  let l:n = 200
  while l:n > 0 && s:Codes() !=# a:expected
    sleep 50m
    let l:n -= 1
  endwhile
  return s:Codes() ==# a:expected
endfunction

" Hover at 1-based line and byte column; returns the preview window's text, or ''.
function! s:Hover(line, col) abort
  pclose
  call cursor(a:line, a:col)
  call ale#hover#Show(bufnr(''), a:line, a:col, {})
  let l:n = 100
  while l:n > 0
    for l:b in range(1, bufnr('$'))
      if bufexists(l:b) && getbufvar(l:b, '&filetype') ==# 'ale-preview.message'
        let l:text = join(getbufline(l:b, 1, '$'), "\n")
        if !empty(l:text) | return l:text | endif
      endif
    endfor
    sleep 50m
    let l:n -= 1
  endwhile
  return ''
endfunction

function! s:Main() abort
  edit typos.mgf
  ALELint
  " `corner` is unused while its only use is misspelt (MGF205).
  let l:expected = 'MGF101@4:2 MGF101@5:1 MGF101@6:1 MGF101@7:1 MGF101@8:1 MGF114@2:1 MGF205@3:3'
  call s:Check(s:WaitFor(l:expected), 'diagnostics on open: ' . s:Codes())
  let l:first = filter(copy(ale#engine#GetLoclist(bufnr(''))), {_, v -> v.lnum == 5})
  call s:Check(len(l:first) == 1 && l:first[0].type ==# 'W'
  \ && l:first[0].text =~# 'unknown entity `Sph`; did you mean `sph`?', 'type and text of line 5')

  let l:h = s:Hover(3, 1)
  " ALE 3.3 asks for plain text; the server marks the hovered argument with brackets there.
  call s:Check(l:h =~# '^v — get or set the vertex context\n\nv \[id \[= \[template\]\]\]',
  \ 'plain-text hover on `v`')

  " Full-text changes: fix two lines, break another, and lint again.
  call setline(5, 'sph corner 0.5')
  call setline(4, "\tp 0 0 0")
  call setline(2, 'sph corner 1 2')
  ALELint
  let l:expected = 'MGF101@6:1 MGF101@7:1 MGF101@8:1 MGF102@2:14'
  call s:Check(s:WaitFor(l:expected), 'diagnostics after full-text changes: ' . s:Codes())
  let l:h = s:Hover(5, 12)
  call s:Check(l:h =~# '^sph vc \[radius\]\n\n\[radius\]: radius (m)', 'hover on the radius')
  " Everything fixed: the list empties.
  call setline(1, ['# fixed', 'v corner =', "\tp 0 0 0", 'sph corner 0.5'])
  call deletebufline(bufnr(''), 5, '$')
  ALELint
  call s:Check(s:WaitFor(''), 'no diagnostics once fixed: ' . s:Codes())
endfunction

try
  call s:Main()
catch
  call s:Check(0, 'script error: ' . v:exception . ' at ' . v:throwpoint)
endtry
if s:failures == 0 | call add(s:out, 'PASS') | endif
call writefile(s:out, 'ale_out.txt')
execute s:failures == 0 ? 'qall!' : 'cquit'
