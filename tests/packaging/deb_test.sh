# `make deb`'s package, unpacked into a temporary root with dpkg-deb -x, then `polywall report` from an
# empty folder with that root's bin on PATH. dpkg --root would want a whole dpkg database in the root and
# cannot satisfy the Depends there, so the files are unpacked instead; the Depends are checked apart.
# Usage: deb_test.sh CPACK BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
CPACK=$1 BUILD_DIR=$2 SOURCE_DIR=$3 WORK=$4
. "$(dirname "$0")/common.sh"
rm -rf "$WORK" && mkdir -p "$WORK"

(cd "$BUILD_DIR" && "$CPACK" -G DEB -B "$WORK/pkg") > "$WORK/cpack.log" 2>&1 ||
  { cat "$WORK/cpack.log"; fail "cpack"; }
debs=("$WORK"/pkg/polywall_*.deb)
[ -f "${debs[0]}" ] || { cat "$WORK/cpack.log"; fail "cpack made no .deb"; }
deb=${debs[0]}

# Depends: runtime packages only, each one installed here (so `dpkg -i` on this machine can succeed).
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for want in fonts-dejavu-core ffmpeg python3-numpy libosmesa6 libcairo2; do
  grep -q -E "(^|, )$want( |,|$)" <<< "$depends" || fail "Depends lacks $want"
done
for dep in $(tr ',|' '\n\n' <<< "$depends" | sed 's/(.*)//; s/ //g'); do
  case $dep in *-dev) fail "Depends names a -dev package: $dep" ;; esac
  dpkg-query -W -f='${Status}\n' "$dep" 2> /dev/null | grep -q "install ok installed" ||
    fail "$dep is not installed here"
done

R=$WORK/root
dpkg-deb -x "$deb" "$R"
[ -x "$R/usr/bin/polywall" ] || fail "no usr/bin/polywall in the .deb"
[ -x "$R/usr/lib/polywall/polywall-draw" ] || fail "no usr/lib/polywall/polywall-draw in the .deb"
no_tree_paths "$R/usr/bin/polywall" "$R/usr/lib/polywall/polywall-draw"

user_env "$R/usr" sh -c 'polywall report --quiet --no-video && pwd' > "$WORK/report.log" 2>&1 ||
  { cat "$WORK/report.log"; fail "polywall report from an empty folder"; }
index="$(tail -1 "$WORK/report.log")/out/report/index.html"
[ -f "$index" ] || { cat "$WORK/report.log"; fail "no $index"; }
for name in paper-diamond paper-three-obstacles; do
  grep -q "$name" "$index" || fail "the report does not show $name"
done
user_env "$R/usr" /usr/bin/python3 -c "import polywall; polywall.simulate" ||
  fail "import polywall from the .deb"
echo "deb OK: $deb"
