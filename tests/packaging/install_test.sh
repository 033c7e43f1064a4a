# cmake --install into a fresh prefix, then the installed polywall and Python module, from an empty folder.
# Usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
CMAKE=$1 BUILD_DIR=$2 SOURCE_DIR=$3 WORK=$4
. "$(dirname "$0")/common.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
P=$WORK/prefix

"$CMAKE" --install "$BUILD_DIR" --prefix "$P" > "$WORK/install.log" ||
  { cat "$WORK/install.log"; fail "cmake --install"; }

for f in bin/polywall lib/polywall/polywall-draw share/polywall/fonts.conf share/polywall/scenarios/paper-diamond.json \
         share/polywall/scenarios/paper-three-obstacles.json share/man/man1/polywall.1 \
         lib/python3/dist-packages/polywall.pyi; do
  [ -f "$P/$f" ] || fail "$f is not installed"
done
ls "$P"/lib/python3/dist-packages/polywall.cpython-*.so > /dev/null || fail "the module is not installed"
no_tree_paths "$P/bin/polywall" "$P/lib/polywall/polywall-draw" "$P"/lib/python3/dist-packages/polywall.cpython-*.so

help=$(user_env "$P" polywall --help) || fail "polywall --help"
grep -q "^usage: polywall COMMAND" <<< "$help" || fail "polywall --help printed: $help"

# The man page holds every command's --help text, as roff that man can lay out.
man=$P/share/man/man1/polywall.1
grep -q '^\.TH POLYWALL 1' "$man" || fail "polywall.1 has no .TH"
for cmd in run validate render report diff; do
  first=$(user_env "$P" polywall $cmd --help | head -1)
  grep -q -F -- "$first" "$man" || fail "polywall.1 lacks '$first' of polywall $cmd --help"
done
if command -v man > /dev/null; then
  MANWIDTH=100 man -l "$man" 2> "$WORK/man.err" | grep -q "polywall validate" ||
    fail "man -l: $(cat "$WORK/man.err")"
fi

user_env "$P" polywall validate "$P"/share/polywall/scenarios/paper-*.json > /dev/null ||
  fail "validate the installed scenarios"

user_env "$P" /usr/bin/python3 - "$P" <<'PY' || fail "the installed module"
import pathlib, sys
import polywall
prefix = pathlib.Path(sys.argv[1])
assert pathlib.Path(polywall.__file__).parent == prefix / "lib/python3/dist-packages", polywall.__file__
sc = polywall.load_scenario(str(prefix / "share/polywall/scenarios/paper-diamond.json"))
r = polywall.simulate(sc, "polygon_wall", steps=20)
assert r.trajectory.shape == (21, 1600, 2), r.trajectory.shape
PY
echo "installed tree OK: $P"
