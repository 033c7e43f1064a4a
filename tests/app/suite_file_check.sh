#!/bin/sh
# One suite scenario as a user meets it: it validates, and a short run of both methods writes both
# methods' metrics. Usage: suite_file_check.sh POLYWALL FILE STEPS OUTDIR
set -e
polywall=$1 file=$2 steps=$3 out=$4
rm -rf "$out"
"$polywall" validate "$file"
"$polywall" run "$file" --steps "$steps" --save-every "$steps" --quiet --out "$out"
for m in potential polygon_wall; do
  test -s "$out/$m/metrics.json" || { echo "no $out/$m/metrics.json"; exit 1; }
  grep -q "\"method\": \"$m\"" "$out/$m/metrics.json" || { echo "$out/$m/metrics.json is not $m's"; exit 1; }
done
rm -rf "$out"
echo "$file: both methods ran $steps steps"
