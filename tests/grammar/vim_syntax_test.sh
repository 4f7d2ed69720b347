#!/usr/bin/env bash
# The generated Vim syntax file, loaded by a real Vim in Ex mode: `.mgf` is detected and each
# construct gets its highlight group. Skips (77) when Vim is missing (.ci/setup --e2e installs it).
#   vim_syntax_test.sh REPOSITORY_ROOT
set -u
command -v vim >/dev/null 2>&1 || { echo "SKIP: vim is not installed"; exit 77; }
root=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%s\n' 'm gold =' '	rd .5' 'xf -t 1 2 3' 'fh a b c - d e f' '# comment \' 'sph a 1' \
  'Foo 1' 'i x.mgf -s 2' 'p 1e 2' 'xf' > "$work/scene.mgf"
# line:column expected-group, for the item under that position.
expected='1:1 mgfContext
1:3 mgfDefinition
1:8 mgfOperator
2:2 mgfAttribute
2:5 mgfFloat
3:1 mgfBlock
3:4 mgfOption
3:7 mgfInteger
4:10 mgfSeparator
5:1 mgfComment
6:1 mgfComment
7:1 mgfUnknown
8:3 mgfPath
8:9 mgfOption
8:12 mgfInteger
9:3 mgfEntity_p
9:6 mgfInteger
10:1 mgfBlock'
positions=$(printf '%s\n' "$expected" | awk '{split($1,a,":"); printf "[%s,%s],", a[1], a[2]}')
actual=$(cd "$work" && timeout 30 vim -u NONE -i NONE -N -es --cmd "set rtp^=$root/editors/vim" \
  -c 'syntax on' -c 'filetype on' -c 'e scene.mgf' \
  -c "let r = [] | for [l, c] in [${positions%,}] | call add(r, l . ':' . c . ' ' . synIDattr(synID(l, c, 1), 'name')) | endfor | call writefile(r + ['filetype=' . &ft], 'out.txt')" \
  -c 'qa!' 2>&1; cat out.txt 2>/dev/null)
want="$expected
filetype=mgf"
if [ "$actual" != "$want" ]; then
  echo "FAILED: Vim highlighting differs"
  diff <(printf '%s\n' "$want") <(printf '%s\n' "$actual")
  exit 1
fi
echo PASS
