" Vim + ALE with the shipped configuration (editors/vim/mgfls.vim, sourced first), started in a
" part's folder of a Git project: the server runs from PATH, rooted at the top of the checkout, so
" the part is checked through the scene that includes it. Outside a checkout, the root is the
" nearest folder with an .mgflint.json. Results go to ale_out.txt, PASS at the end.
let s:out = []
let s:failures = 0
function! s:Check(ok, what) abort
  call add(s:out, (a:ok ? 'ok   ' : 'FAIL ') . a:what)
  if !a:ok | let s:failures += 1 | endif
endfunction

function! s:Codes() abort
  let l:codes = map(copy(ale#engine#GetLoclist(bufnr(''))),
  \ {_, v -> printf('%s@%d', get(v, 'code', ''), v.lnum)})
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

function! s:Main() abort
  let l:project = fnamemodify(getcwd(), ':h')
  edit room.mgf
  call s:Check(MgflsProjectRoot(bufnr('')) ==# l:project,
  \ 'rooted at the top of the checkout: ' . MgflsProjectRoot(bufnr('')))
  ALELint
  call s:Check(s:WaitFor('MGF101@10'), 'diagnostics of a part, through its scene: ' . s:Codes())
  let l:plain = fnamemodify(l:project, ':h') . '/plain'
  call mkdir(l:plain . '/sub', 'p')
  call writefile(['{}'], l:plain . '/.mgflint.json')
  execute 'edit ' . fnameescape(l:plain . '/sub/lone.mgf')
  call s:Check(MgflsProjectRoot(bufnr('')) ==# l:plain,
  \ 'outside a checkout, the folder of .mgflint.json: ' . MgflsProjectRoot(bufnr('')))
endfunction

try
  call s:Main()
catch
  call s:Check(0, 'script error: ' . v:exception . ' at ' . v:throwpoint)
endtry
if s:failures == 0 | call add(s:out, 'PASS') | endif
call writefile(s:out, 'ale_out.txt')
execute s:failures == 0 ? 'qall!' : 'cquit'
