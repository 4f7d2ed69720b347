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
# The client process named by initialize's processId is gone: the server exits (status 1)
# although its input stays open (found by review: it ran on).
# serve_while_open INIT SECONDS: runs the server on INIT, its input kept open for SECONDS; sets
# `status` and `took` (how long the server ran).
serve_while_open() {
  local dir; dir=$(mktemp -d)
  mkfifo "$dir/in"
  { session "$1"; sleep "$2"; } >"$dir/in" &
  local writer=$!
  local began=$SECONDS
  timeout 20 "$mgfls" <"$dir/in" >/dev/null 2>&1; status=$?
  took=$((SECONDS - began))
  kill "$writer" 2>/dev/null; wait "$writer" 2>/dev/null
  rm -rf "$dir"
}
sleep 0 & gone=$!; wait $gone
serve_while_open "{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"initialize\",\"params\":{\"processId\":$gone,\"capabilities\":{}}}" 30
check '[ $status = 1 ] && [ $took -lt 10 ]' "exits 1 when the client process is gone (got $status after $took s)"
# A live client process keeps it running until the input ends.
serve_while_open "{\"jsonrpc\":\"2.0\",\"id\":1,\"method\":\"initialize\",\"params\":{\"processId\":$$,\"capabilities\":{}}}" 5
check '[ $status = 1 ] && [ $took -ge 4 ]' "runs while the client process lives, until its input ends (got $status after $took s)"
exit $fail
