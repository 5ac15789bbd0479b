#!/usr/bin/env bash
# Regenerates the benchmark tables of the README with `circumspect bench … --markdown`.
#
#   scripts/readme-tables.sh [--circumspect BIN] [--readme FILE] [--only NAME,…] [--n LIST]
#                            [--repeat K]
#
# Each table sits between two marker lines of its own, exactly
#     <!-- bench:NAME -->
#     …the table…
#     <!-- /bench:NAME -->
# and everything between them is replaced; the rest of the file is kept byte for byte. The
# tables and the arguments that make them are listed below, here and nowhere else. A missing,
# repeated or misordered marker is an error before anything runs, and the file is replaced (a
# temporary file renamed over it) only when every table was made. `circumspect bench` exiting
# 1 or 3 (a mesh flagged, an implementation threw) still gives a table, which shows it; a
# warning says so.
#
# Measure in a Release build (the default BIN is build-rel/cli/circumspect), on a quiet machine.
# --n and --repeat override every table's sizes and repeats (the tests use tiny sizes).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

ours_dt=bowyer-watson,dnc,flip,sweep,lift
# The degenerate families without qhull: on rounded-circle at 10^5 points one Qhull run had
# taken over 4 minutes of CPU when it was stopped (and bench has no time limit, it runs in one
# process); Qhull's answers on these families are oracle/tests/peers_test.cpp's subject.
# Without collinear: CGAL takes quadratic time on it (17.6 s at 10^5).
declare -A args=(
  [dt]="--impl $ours_dt,cgal,qhull --family uniform,grid --n 10000,100000,1000000"
  [dt-degenerate]="--impl $ours_dt,cgal --n 100000 --family grid-rotated,grid-duplicates,lattice-circle,nested-circles,rectangles,collinear-hull,exact-lines,kettner,rounded-circle,large-offset,huge,clusters,convex,mixture"
  [cdt]="--impl cdt,cgal-cdt --family pslg-points-segments,pslg-star-polygon --n 100000 --repeat 5"
)
order=(dt dt-degenerate cdt)

bin=${CIRCUMSPECT_BIN:-$root/build-rel/cli/circumspect}
readme=$root/README.md
only=""
n_override=""
repeat_override=""
while [ $# -gt 0 ]; do
  case $1 in
    --circumspect) bin=$2; shift 2 ;;
    --readme) readme=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --n) n_override=$2; shift 2 ;;
    --repeat) repeat_override=$2; shift 2 ;;
    *) echo "readme-tables.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

die() { echo "readme-tables.sh: $*" >&2; exit 1; }

[ -x "$bin" ] || die "no circumspect binary at $bin (build one, or give --circumspect BIN)"
[ -f "$readme" ] || die "no file $readme"

names=("${order[@]}")
if [ -n "$only" ]; then
  IFS=, read -r -a names <<<"$only"
  for name in "${names[@]}"; do
    [ -n "${args[$name]+set}" ] || die "no table named '$name' (tables: ${order[*]})"
  done
fi

# Every marker of every table must be there once, the opening one first: checked for all tables
# before any is measured, so that a broken README costs no benchmark time.
for name in "${names[@]}"; do
  open="<!-- bench:$name -->"
  close="<!-- /bench:$name -->"
  opens=$(grep -cxF -- "$open" "$readme" || true)
  closes=$(grep -cxF -- "$close" "$readme" || true)
  [ "$opens" -eq 1 ] || die "$readme: marker line '$open' found $opens times, wanted once"
  [ "$closes" -eq 1 ] || die "$readme: marker line '$close' found $closes times, wanted once"
  open_line=$(grep -nxF -- "$open" "$readme" | cut -d: -f1)
  close_line=$(grep -nxF -- "$close" "$readme" | cut -d: -f1)
  [ "$open_line" -lt "$close_line" ] || die "$readme: '$close' (line $close_line) comes before '$open' (line $open_line)"
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)

for name in "${names[@]}"; do
  # The table's arguments; word splitting is intended (no argument holds a space).
  read -r -a table_args <<<"${args[$name]}"
  # --n and --repeat replace the table's own values (an option given twice is an error).
  for override in "--n=$n_override" "--repeat=$repeat_override"; do
    flag=${override%%=*} value=${override#*=}
    [ -n "$value" ] || continue
    kept=()
    for ((i = 0; i < ${#table_args[@]}; i++)); do
      if [ "${table_args[i]}" = "$flag" ]; then i=$((i + 1)); else kept+=("${table_args[i]}"); fi
    done
    table_args=("${kept[@]}" "$flag" "$value")
  done
  echo "readme-tables.sh: $name: circumspect bench ${table_args[*]} --markdown" >&2
  status=0
  "$bin" bench "${table_args[@]}" --markdown >"$tmp/$name.md" || status=$?
  case $status in
    0) ;;
    1|3) echo "readme-tables.sh: warning: $name: bench exited $status (a mesh was flagged or an implementation threw); the table shows which" >&2 ;;
    *) die "$name: circumspect bench exited $status" ;;
  esac
  header=$(head -1 "$tmp/$name.md")
  [[ $header == "| family | n |"* ]] || die "$name: bench printed no table: $(head -c 300 "$tmp/$name.md")"
  [ "$(grep -c '^$' "$tmp/$name.md" || true)" -eq 0 ] || die "$name: bench printed more than one table"
  printf '<!-- made by scripts/readme-tables.sh at commit %s: circumspect bench %s --markdown -->\n' \
    "$commit" "${table_args[*]}" >>"$tmp/$name.md"
done

# One pass: each table's lines between its markers are replaced by its new table.
out="$tmp/readme.new"
cp "$readme" "$out"
for name in "${names[@]}"; do
  awk -v opening="<!-- bench:$name -->" -v closing="<!-- /bench:$name -->" -v table="$tmp/$name.md" '
    $0 == opening { print; while ((getline line < table) > 0) print line; skip = 1; next }
    $0 == closing { skip = 0 }
    !skip { print }
  ' "$out" >"$out.next"
  mv "$out.next" "$out"
done
# The file is replaced only now that every table exists, by a rename beside it.
cp "$out" "$readme.tables.tmp" && mv "$readme.tables.tmp" "$readme"
echo "readme-tables.sh: ${#names[@]} tables written to $readme" >&2
