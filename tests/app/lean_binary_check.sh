#!/bin/sh
# polywall links no renderer, and hands the drawing commands to polywall-draw (app/draw_binary.h): the
# libraries the dynamic loader maps for each binary, the commands passed on with their arguments and exit
# codes, and the message when polywall-draw is missing. Usage: lean_binary_check.sh POLYWALL WORKDIR
set -u
polywall=$1 work=$2
fail() { echo "FAIL: $*"; exit 1; }
draw="$(dirname "$polywall")/polywall-draw"
renderer='libOSMesa|libLLVM|libEGL|libGL|libcairo|libpango'
ldd "$polywall" > /dev/null || fail "ldd $polywall"
if ldd "$polywall" | grep -E "$renderer"; then fail "polywall maps the renderer's libraries (above)"; fi
ldd "$draw" | grep -q libOSMesa || fail "polywall-draw does not link OSMesa: the check above tests nothing"

"$polywall" render --help | head -1 | grep -q "^usage: polywall render SCENARIO" || fail "render --help"
"$polywall" diff only-one.png > "$work.out" 2>&1
code=$?
[ $code -eq 2 ] || fail "polywall diff with one image exited $code, expected 2: $(cat "$work.out")"
grep -q "^polywall diff: " "$work.out" || fail "the message does not name polywall diff: $(cat "$work.out")"

# A polywall copied without its polywall-draw runs and validates, but cannot draw: exit 1, saying why.
rm -rf "$work" && mkdir -p "$work/bin"
cp "$polywall" "$work/bin/polywall"
"$work/bin/polywall" validate --help > /dev/null || fail "the lone polywall does not run"
"$work/bin/polywall" render x.json > "$work.out" 2>&1
code=$?
[ $code -eq 1 ] || fail "render without polywall-draw exited $code, expected 1: $(cat "$work.out")"
grep -q "cannot start polywall-draw.*$work/bin/polywall-draw.*$work/lib/polywall/polywall-draw" "$work.out" ||
  fail "the message does not say where it looked: $(cat "$work.out")"
rm -rf "$work" "$work.out"
echo "polywall maps no renderer; render, diff and a missing polywall-draw behave"
