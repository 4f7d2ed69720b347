#!/usr/bin/env bash
# mgfls's command line: --help, --version, unknown arguments, and --check over every example.
#   usage: cli_test.sh MGFLS EXAMPLES_DIR
set -u
mgfls=$1 examples=$2
fail=0
check() { if ! eval "$1"; then echo "FAILED: $2"; fail=1; fi; }

out=$("$mgfls" --help); check '[ $? = 0 ]' "--help exits 0"
check 'grep -q -- "--check FILE" <<<"$out"' "--help mentions --check"
out=$("$mgfls" --version); check '[[ "$out" =~ ^mgfls\ [0-9]+\.[0-9]+\.[0-9]+$ ]]' "--version prints 'mgfls X.Y.Z' (got '$out')"
"$mgfls" --bogus 2>/dev/null; check '[ $? = 2 ]' "an unknown argument exits 2"
"$mgfls" --check /nonexistent.mgf 2>/dev/null; check '[ $? = 2 ]' "--check on a missing file exits 2"
for f in "$examples"/*.mgf; do
  out=$("$mgfls" --check "$f"); status=$?
  check '[ $status = 0 ] && [ "$(tail -n1 <<<"$out")" = ok ]' "--check $f: $out"
done
# Stdio mode: a complete session piped in, answered, exit status 0.
session() { printf 'Content-Length: %d\r\n\r\n%s' "${#1}" "$1"; }
out=$( { session '{"jsonrpc":"2.0","id":1,"method":"initialize","params":{"capabilities":{}}}'
         session '{"jsonrpc":"2.0","id":2,"method":"shutdown"}'
         session '{"jsonrpc":"2.0","method":"exit"}'; } | "$mgfls" 2>/dev/null); status=$?
check '[ $status = 0 ]' "stdio session exits 0 after shutdown + exit (got $status)"
check 'grep -q "\"hoverProvider\":true" <<<"$out"' "stdio session answers initialize"
check 'grep -q "\"id\":2,\"jsonrpc\":\"2.0\",\"result\":null" <<<"$out"' "stdio session answers shutdown"
exit $fail
