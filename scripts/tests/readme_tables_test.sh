#!/usr/bin/env bash
# scripts/readme-tables.sh on a copy of a fixture README with markers, at tiny sizes: the tables
# between the markers are replaced by `circumspect bench` tables, everything else is kept, and a
# missing or misordered marker fails before anything is measured, leaving the file alone.
# Usage: readme_tables_test.sh CIRCUMSPECT_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
script="$src/scripts/readme-tables.sh"
fixture="$src/scripts/tests/readme_fixture.md"
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# The lines outside every marked region (the markers themselves included).
outside() { awk '/^<!-- bench:/ { print; skip = 1; next } /^<!-- \/bench:/ { skip = 0 } !skip' "$1"; }

cp "$fixture" "$tmp/README.md"
if bash "$script" --circumspect "$bin" --readme "$tmp/README.md" --n 40 --repeat 1 2>"$tmp/err"; then
  pass
else
  fail "readme-tables.sh failed: $(tail -c 600 "$tmp/err")"
fi
diff <(outside "$fixture") <(outside "$tmp/README.md") >/dev/null && pass \
  || fail "text outside the markers changed: $(diff <(outside "$fixture") <(outside "$tmp/README.md") | head -20)"
grep -q STALE "$tmp/README.md" && fail "a stale table survived" || pass

# Each region: a table whose rows all have the header's number of cells, a certified verdict,
# and the baseline of its kind; then the provenance comment.
region() { awk -v name="$2" '$0 == "<!-- bench:" name " -->" { on = 1; next } $0 == "<!-- /bench:" name " -->" { on = 0 } on' "$1"; }
for spec in dt:cgal:uniform dt-degenerate:cgal:rounded-circle cdt:cgal-cdt:pslg-star-polygon; do
  IFS=: read -r name baseline family <<<"$spec"
  region "$tmp/README.md" "$name" >"$tmp/$name"
  header=$(head -1 "$tmp/$name")
  [[ $header == "| family | n |"*"| / $baseline |"* ]] && pass || fail "$name: header '$header'"
  cells=$(head -1 "$tmp/$name" | tr -cd '|' | wc -c)
  bad=$(grep '^|' "$tmp/$name" | awk -F'|' -v want="$cells" 'NF - 1 != want' | wc -l)
  [ "$bad" -eq 0 ] && pass || fail "$name: $bad rows with another number of cells"
  rows=$(grep -c "^| $family | " "$tmp/$name" || true)
  [ "$rows" -ge 2 ] && pass || fail "$name: $rows rows of $family: $(cat "$tmp/$name")"
  grep "^| $family | " "$tmp/$name" | grep -q "| $baseline | [0-9]* | 1.00 |" && pass \
    || fail "$name: no baseline row with ratio 1.00"
  tail -1 "$tmp/$name" | grep -q '^<!-- made by scripts/readme-tables.sh at commit ' && pass \
    || fail "$name: no provenance line: $(tail -1 "$tmp/$name")"
done
# Our implementations are certified on these families (a peer may be flagged; that is a finding
# the table shows, not an error).
uncertified=$(grep -h '^| ' "$tmp/dt" "$tmp/cdt" | grep -v '^| family' | grep -v '| qhull |' | grep -v '| certified |$' | wc -l)
[ "$uncertified" -eq 0 ] && pass || fail "rows not certified: $(grep -h '^| ' "$tmp/dt" "$tmp/cdt" | grep -v '| certified |$')"

# Run again: the same shape (tables replaced, not appended).
cp "$tmp/README.md" "$tmp/first.md"
bash "$script" --circumspect "$bin" --readme "$tmp/README.md" --only cdt --n 40 --repeat 1 2>/dev/null \
  && [ "$(wc -l <"$tmp/README.md")" -eq "$(wc -l <"$tmp/first.md")" ] && pass \
  || fail "a second run changed the number of lines"

# A missing marker: exit 1 naming it, the file untouched, nothing measured.
grep -vxF '<!-- /bench:cdt -->' "$fixture" >"$tmp/broken.md"
cp "$tmp/broken.md" "$tmp/broken-before.md"
bash "$script" --circumspect "$bin" --readme "$tmp/broken.md" --n 40 --repeat 1 2>"$tmp/err"
status=$?
[ "$status" -eq 1 ] && grep -qF "'<!-- /bench:cdt -->' found 0 times" "$tmp/err" && pass \
  || fail "missing marker: exit $status, $(cat "$tmp/err")"
cmp -s "$tmp/broken.md" "$tmp/broken-before.md" && pass || fail "a failed run changed the file"
grep -q 'circumspect bench' "$tmp/err" && fail "a table was measured before the markers were checked" || pass

# Markers in the wrong order.
awk '$0 == "<!-- bench:dt -->" { print "<!-- /bench:dt -->"; next } $0 == "<!-- /bench:dt -->" { print "<!-- bench:dt -->"; next } 1' \
  "$fixture" >"$tmp/swapped.md"
bash "$script" --circumspect "$bin" --readme "$tmp/swapped.md" 2>"$tmp/err"
status=$?
[ "$status" -eq 1 ] && grep -q 'comes before' "$tmp/err" && pass || fail "swapped markers: exit $status, $(cat "$tmp/err")"

# A bench that fails (a bad size) fails the script and leaves the file alone.
cp "$fixture" "$tmp/bad-n.md"
bash "$script" --circumspect "$bin" --readme "$tmp/bad-n.md" --only cdt --n x 2>"$tmp/err"
status=$?
[ "$status" -eq 1 ] && grep -q 'exited 2' "$tmp/err" && cmp -s "$fixture" "$tmp/bad-n.md" && pass \
  || fail "bad --n: exit $status, $(cat "$tmp/err")"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
