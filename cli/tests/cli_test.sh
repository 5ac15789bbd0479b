#!/usr/bin/env bash
# Command-line contract tests (CLI.md): exit statuses, `FILE:LINE: reason` for every kind of bad
# input, and the subcommands' output. Usage: cli_test.sh CIRCUMSPECT_BINARY SOURCE_DIR
# [EXEC_PROGRAMS_DIR] (registry/tests/exec_programs/ as built: the exec: section needs it).
set -u
bin=$1
src=$2
progs=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect STATUS STDERR_SUBSTRING -- COMMAND...: runs COMMAND, checks its status and its stderr.
expect() {
  local status=$1 needle=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" -ne "$status" ]; then
    fail "$* : exit $got, wanted $status; stderr: $(head -c 300 "$tmp/err")"
  elif [ -n "$needle" ] && ! grep -qF -- "$needle" "$tmp/err"; then
    fail "$* : stderr lacks '$needle'; it says: $(head -c 300 "$tmp/err")"
  else
    pass
  fi
}

# A valid mesh for the input errors to be found before: the input is read first.
printf '3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n' >"$tmp/tri.node"
printf '1 3 0\n1 1 2 3\n' >"$tmp/tri.ele"

# bad NAME CONTENT LINE REASON: CONTENT (printf format) in NAME must fail as NAME:LINE: REASON,
# with exit status 2, from both `check` and `triangulate`.
bad() {
  local name=$1 content=$2 line=$3 reason=$4
  printf -- "$content" >"$tmp/$name"
  expect 2 "$tmp/$name:$line: $reason" -- "$bin" check "$tmp/$name" "$tmp/tri"
  expect 2 "$tmp/$name:$line: $reason" -- "$bin" triangulate --impl cgal "$tmp/$name" "$tmp/out-$name"
}

bad nan.node '2 2 0 0\n1 0 0\n2 nan 1\n' 3 "vertex 2: non-finite coordinate 'nan'"
bad inf.node '1 2 0 0\n1 -inf 0\n' 2 "vertex 1: non-finite coordinate '-inf'"
bad overflow.node '1 2 0 0\n1 1e400 0\n' 2 "vertex 1: non-finite coordinate '1e400' (out of range)"
bad missing-field.node '2 2 0 0\n1 0 0\n2 1\n' 3 "vertex 2: expected 2 coordinates, found 1"
bad extra-field.node '1 2 0 0\n1 0 0 7\n' 2 "vertex 1: expected 3 fields, found 4"
bad huge-count.node '1000000000000 2 0 0\n1 0 0\n' 1 "header claims 1000000000000 vertices; the file can hold at most"
bad negative-count.node '-3 2 0 0\n' 1 "negative vertex count -3"
bad dimension-3.node '1 3 0 0\n1 0 0 0\n' 1 "dimension must be 2, found 3"
bad duplicate-index.node '3 2 0 0\n1 0 0\n2 1 0\n2 1 1\n' 4 "duplicate vertex index 2 (first at line 3)"
bad gap.node '2 2 0 0\n1 0 0\n3 1 0\n' 3 "vertex index gap: expected 2, found 3"
bad truncated.node '3 2 0 0\n1 0.000000 0.000000\n2 1.000000 0.000000\n' 3 "file ended after 2 of 3 vertices"
bad junk.node '\001\377\376garbage' 1 "unexpected character 0x01"
bad empty.node '' 0 "empty file"
bad not-integer.node '2.5 2 0 0\n' 1 "vertex count: expected an integer, found '2.5'"
bad segment-range.poly '4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n2 0\n1 1 2\n2 3 9\n0\n' 8 "segment 2: vertex index 9 out of range [1, 4]"
bad segment-truncated.poly '3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n' 4 "file ended before the segments section"
bad json-syntax.json '{"points": [[0, 0],\n [1, 0]\n [0, 1]]}\n' 3 "expected ',' or ']' after a point, found '['"
bad json-nan.json '[[0, 0], [NaN, 1], [0, 1]]' 1 "point 1: non-finite coordinate 'NaN'"
bad off-header.off 'PLY\n3 0 0\n' 1 "expected 'OFF' header, found 'PLY'"
bad unknown.txt '1 2 3\n' 0 "unsupported extension '.txt'; supported: .node, .poly, .off, .json"
expect 2 "$tmp/missing.node:0: cannot be opened" -- "$bin" check "$tmp/missing.node" "$tmp/tri"

# An unreadable mesh is an input error; a mesh naming a vertex it does not have is a finding.
printf '1 3 0\n1 1 2 x\n' >"$tmp/badmesh.ele"
cp "$tmp/tri.node" "$tmp/badmesh.node"
expect 2 "$tmp/badmesh.ele:2: triangle 1: expected an integer vertex index, found 'x'" -- "$bin" check "$tmp/tri.node" "$tmp/badmesh"

# Valid unusual input: CRLF line ends, hexadecimal floats, zero-based indices, a comment.
printf '# zero-based\r\n3 2 0 0\r\n0 0x0p+0 0\r\n1 0x1p0 0 # trailing comment\r\n2 0 0x1.0p0\r\n' >"$tmp/crlf.node"
expect 0 "" -- "$bin" triangulate --impl cgal "$tmp/crlf.node" "$tmp/crlf-mesh"
expect 0 "" -- "$bin" check "$tmp/crlf.node" "$tmp/crlf-mesh"
grep -qx OK "$tmp/out" && pass || fail "check of crlf.node did not print OK"

# Usage errors are status 2; --help and --version are 0.
expect 2 "" -- "$bin"
expect 2 "" -- "$bin" frobnicate
expect 2 "" -- "$bin" check --expect nonsense "$tmp/tri.node" "$tmp/tri"
expect 2 "" -- "$bin" triangulate --kernel fuzzy "$tmp/tri.node" "$tmp/x"
expect 2 "no implementation named 'nope'" -- "$bin" triangulate --impl nope "$tmp/tri.node" "$tmp/x"
expect 0 "" -- "$bin" --help
expect 0 "" -- "$bin" --version
grep -q '^circumspect [0-9]' "$tmp/out" && pass || fail "--version printed: $(cat "$tmp/out")"

# impls: NAME<TAB>KIND<TAB>description, KIND one of dt cdt refine peer.
expect 0 "" -- "$bin" impls
if awk -F'\t' 'NF != 3 || $2 !~ /^(dt|cdt|refine|peer)$/ { bad = 1 } END { exit bad }' "$tmp/out" &&
   grep -q "^cgal	peer	" "$tmp/out"; then pass; else fail "impls output: $(cat "$tmp/out")"; fi

# gen: every family writes a readable input that cgal triangulates and check certifies.
expect 0 "" -- "$bin" gen --list
for family in $(cut -f1 "$tmp/out"); do
  case "$family" in
    pslg-*)  # a PSLG: a .poly, triangulated by cdt, certified as one, crossings included
      expect 0 "" -- "$bin" gen "$family" --n 60 --seed 5 -o "$tmp/g-$family.poly"
      # (OUTBASE.poly holds the mesh's segments: another base, or it would replace the input)
      expect 0 "" -- "$bin" triangulate --impl cdt --convex-hull "$tmp/g-$family.poly" "$tmp/m-$family"
      expect 0 "" -- "$bin" check --expect cdt --convex-hull "$tmp/g-$family.poly" "$tmp/m-$family" ;;
    *)
      expect 0 "" -- "$bin" gen "$family" --n 60 --seed 5 -o "$tmp/g-$family.node"
      expect 0 "" -- "$bin" triangulate --impl cgal "$tmp/g-$family.node" "$tmp/g-$family"
      expect 0 "" -- "$bin" check "$tmp/g-$family.node" "$tmp/g-$family" ;;
  esac
done
expect 2 "a .node cannot hold segments" -- "$bin" gen pslg-crack --n 20 -o "$tmp/crack.node"

# Constrained: a crossing becomes a Steiner point, which `dt` forbids and `cdt` accepts with a
# note on stderr (stdout keeps the verdict last); --no-steiner makes it an input error (exit 2).
printf '4 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4.1\n2 0\n1 1 3\n2 2 4\n0\n' >"$tmp/xin.poly"
expect 0 "" -- "$bin" triangulate --impl cdt "$tmp/xin.poly" "$tmp/x"
[ "$(head -n 1 "$tmp/x.node" | cut -d' ' -f1)" = 5 ] && pass || fail "one Steiner point expected: $(head -n 1 "$tmp/x.node")"
expect 0 "" -- "$bin" check --expect cdt "$tmp/xin.poly" "$tmp/x"
tail -n 1 "$tmp/out" | grep -q '^OK$' && pass || fail "verdict last: $(tail -n 1 "$tmp/out")"
grep -q "^note: vertices: 1 Steiner points accepted" "$tmp/err" && pass || fail "tolerance note: $(cat "$tmp/err")"
expect 2 "cross near" -- "$bin" triangulate --impl cdt --no-steiner "$tmp/xin.poly" "$tmp/x2"
cp "$tmp/xin.poly" "$tmp/keep.poly"
expect 2 "would replace the input" -- "$bin" triangulate --impl cdt "$tmp/xin.poly" "$tmp/xin"
expect 2 "would replace the input" -- "$bin" triangulate --impl cdt "$tmp/xin.poly" "$tmp/xin.poly"
cmp -s "$tmp/xin.poly" "$tmp/keep.poly" && pass || fail "triangulate replaced its input"
printf '0 2 0 0\n1 0\n1 1 3\n0\n' >"$tmp/pts.poly"
printf '4 2 0 0\n1 0 0\n2 4 0\n3 4 4\n4 0 4.1\n' >"$tmp/pts.node"
expect 2 "would replace the input" -- "$bin" triangulate --impl cdt "$tmp/pts.poly" "$tmp/pts"
expect 1 "" -- "$bin" check --expect dt "$tmp/xin.poly" "$tmp/x"
expect 2 "no family named 'nope'" -- "$bin" gen nope -o "$tmp/x.node"

# A finding is status 1: a mesh with one triangle turned clockwise.
printf '1 3 0\n1 1 3 2\n' >"$tmp/cw.ele"
cp "$tmp/tri.node" "$tmp/cw.node"
expect 1 "" -- "$bin" check "$tmp/tri.node" "$tmp/cw"
tail -n 1 "$tmp/out" | grep -q '^FAIL [0-9]* violations$' && pass || fail "last line of a failing check: $(tail -n 1 "$tmp/out")"
grep -q '^valid: ' "$tmp/out" && pass || fail "no 'valid:' violation line for a clockwise triangle"
expect 1 "" -- "$bin" check --json "$tmp/tri.node" "$tmp/cw"
grep -q '"property": "valid"' "$tmp/out" && pass || fail "--json lacks the valid violation"

# Broken meshes, each flagged by name (exit 1), and correct unusual ones (exit 0).
# mesh NAME "x y;x y;..." "a b c;a b c;..." writes NAME.node/.ele (1-based).
mesh() {
  local name=$1 IFS=';'
  local -a vs=($2) ts=($3)
  { echo "${#vs[@]} 2 0 0"; local i=1; for v in "${vs[@]}"; do echo "$i $v"; i=$((i + 1)); done; } >"$tmp/$name.node"
  { echo "${#ts[@]} 3 0"; local j=1; for t in "${ts[@]}"; do [ -n "$t" ] && echo "$j $t"; j=$((j + 1)); done; } >"$tmp/$name.ele"
  [ -n "$3" ] || echo "0 3 0" >"$tmp/$name.ele"
}
# flagged INPUT MESH PROPERTY: check must fail with a "PROPERTY:" line.
flagged() {
  expect 1 "" -- "$bin" check "$tmp/$1.node" "$tmp/$2"
  grep -q "^$3: " "$tmp/out" && pass || fail "$2: no '$3:' violation in: $(head -c 400 "$tmp/out")"
}
square="0 0;2 0;2 2;0 2;1 1"
mesh sq "$square" "1 2 5;2 3 5;3 4 5;4 1 5"
expect 0 "" -- "$bin" check "$tmp/sq.node" "$tmp/sq"
mesh clockwise "$square" "1 5 2;2 3 5;3 4 5;4 1 5";            flagged sq clockwise valid
mesh repeated "$square" "1 2 5;2 3 5;3 4 5;4 1 5;5 1 2";        flagged sq repeated valid
mesh gap "$square" "1 2 5;2 3 5;4 1 5";                         flagged sq gap valid
mesh overlap "$square" "1 2 5;2 3 5;3 4 5;4 1 5;1 2 3";         flagged sq overlap valid
mesh outofrange "$square" "1 2 5;2 3 5;3 4 5;4 1 9";            flagged sq outofrange valid
mesh nohullvertex "$square" "1 2 5;1 5 4";                     flagged sq nohullvertex hull
mesh nocentre "$square" "1 2 3;1 3 4";                          flagged sq nocentre vertices
mesh steiner "$square;1 0.5" "1 2 6;2 5 6;2 3 5;3 4 5;4 1 5;1 6 5"; flagged sq steiner vertices
edge="0 0;1 0;2 0;2 2;0 2;1 1"
mesh e "$edge" "1 2 6;2 3 6;3 4 6;4 5 6;5 1 6"
expect 0 "" -- "$bin" check "$tmp/e.node" "$tmp/e"
mesh flat "$edge" "1 2 6;2 3 6;3 4 6;4 5 6;5 1 6;1 3 2";       flagged e flat valid
kite="0 0;2 -1;4 0;2 1"
mesh k "$kite" "1 2 4;2 3 4"
expect 0 "" -- "$bin" check "$tmp/k.node" "$tmp/k"
mesh flipped "$kite" "1 2 3;1 3 4";                             flagged k flipped delaunay
# Reports number vertices and triangles as the mesh files do: from 1 here (as `mesh` writes),
# from 0 in a -z style copy of the same mesh. LIST is "triangles" or "vertices"; prints it sorted.
listed() { grep '^delaunay: ' "$tmp/out" | sed -n "s/.* $1 \([0-9,]*\).*/\1/p" | tr ',' '\n' | sort -n | paste -sd, -; }
expect 1 "" -- "$bin" check "$tmp/k.node" "$tmp/flipped"
grep -q '^delaunay: .*: edge (1, 3) is not locally Delaunay' "$tmp/out" && pass || fail "1-based flipped edge: $(cat "$tmp/out")"
[ "$(listed vertices)" = "1,2,3,4" ] && [ "$(listed triangles)" = "1,2" ] && pass || fail "1-based delaunay lists: $(cat "$tmp/out")"
expect 1 "" -- "$bin" check --json "$tmp/k.node" "$tmp/flipped"
grep -q '"index_base": 1' "$tmp/out" && grep -q '"reason": "edge (1, 3) is not locally Delaunay' "$tmp/out" && pass || fail "--json 1-based: $(cat "$tmp/out")"
printf '4 2 0 0\n0 0 0\n1 2 -1\n2 4 0\n3 2 1\n' >"$tmp/flipped0.node"
printf '2 3 0\n0 0 1 2\n1 0 2 3\n' >"$tmp/flipped0.ele"
expect 1 "" -- "$bin" check "$tmp/flipped0.node" "$tmp/flipped0"
grep -q '^delaunay: .*: edge (0, 2) is not locally Delaunay' "$tmp/out" && pass || fail "0-based flipped edge: $(cat "$tmp/out")"
[ "$(listed vertices)" = "0,1,2,3" ] && [ "$(listed triangles)" = "0,1" ] && pass || fail "0-based delaunay lists: $(cat "$tmp/out")"
expect 1 "" -- "$bin" check --json "$tmp/flipped0.node" "$tmp/flipped0"
grep -q '"index_base": 0' "$tmp/out" && pass || fail "--json 0-based: $(cat "$tmp/out")"
# Both diagonals of four cocircular points are Delaunay.
mesh c4 "0 0;2 0;2 2;0 2" "1 2 3;1 3 4"
mesh c4alt "0 0;2 0;2 2;0 2" "1 2 4;2 3 4"
expect 0 "" -- "$bin" check "$tmp/c4.node" "$tmp/c4"
expect 0 "" -- "$bin" check "$tmp/c4.node" "$tmp/c4alt"
# All collinear: no triangles is right, a flat triangle is not. Duplicates use their first copy.
mesh line "0 0;1 1;3 3" ""
expect 0 "" -- "$bin" check "$tmp/line.node" "$tmp/line"
mesh lineflat "0 0;1 1;3 3" "1 2 3";                            flagged line lineflat valid
mesh dup "0 0;2 0;0 2;2 0" "1 2 3"
expect 0 "" -- "$bin" check "$tmp/dup.node" "$tmp/dup"
mesh dupsecond "0 0;2 0;0 2;2 0" "1 4 3";                       flagged dup dupsecond vertices

# run: bad usage is exit 2 with a reason; a small clean campaign is exit 0 with its matrix; the
# naive kernel makes findings (exit 1 or 3), each saved, shrunk and readable again.
expect 2 "--shard wants I/N" -- "$bin" run --shard 3/2 --no-corpus
expect 2 "no implementation named 'nonesuch'" -- "$bin" run --impl nonesuch --no-corpus
expect 2 "no family named 'nonesuch'" -- "$bin" run --families nonesuch --no-corpus
expect 2 "no such file or directory" -- "$bin" run --corpus "$tmp/no-such-corpus"
expect 0 "" -- "$bin" run --impl dnc,flip --families grid,lattice-circle --sizes 4,40 --no-corpus \
  --quiet --json "$tmp/run.json" --junit "$tmp/run.xml" --report "$tmp/report"
grep -q '^lattice-circle *8 ok *8 ok' "$tmp/out" && grep -q '"clean": true' "$tmp/run.json" \
  && grep -q '<testsuite name="flip" tests="2" failures="0"' "$tmp/run.xml" \
  && [ -f "$tmp/report/index.html" ] && pass || fail "clean run output: $(cat "$tmp/out")"
"$bin" run --impl flip --kernel naive --families kettner --sizes 8,16,32 --no-corpus --quiet \
  --save "$tmp/found" >"$tmp/out" 2>"$tmp/err"
status=$?
saved=$(ls "$tmp/found"/flip-naive-kettner-*.node 2>/dev/null | head -1)
if [ "$status" -ne 1 ] && [ "$status" -ne 3 ]; then fail "naive run: exit $status: $(cat "$tmp/out")"
elif [ -z "$saved" ] || ! grep -q '^FINDING 1: flip' "$tmp/out"; then fail "naive run saved nothing: $(cat "$tmp/out")"
else pass; fi
# --shard I/N: the shards of a campaign run every case exactly once between them.
cases_of() { "$bin" run --impl dnc --families grid,kettner --sizes 4,16,300 --no-corpus --quiet "$@" \
  | sed -n 's/^\([0-9]*\) cases in .*/\1/p'; }
all=$(cases_of); one=$(cases_of --shard 1/3); two=$(cases_of --shard 2/3); three=$(cases_of --shard 3/3)
[ -n "$all" ] && [ "$all" -gt 0 ] && [ $((one + two + three)) -eq "$all" ] && [ "$one" -lt "$all" ] \
  && pass || fail "shards: $one + $two + $three != $all"
# shrink: the saved finding still fails the same way and stays small; a passing input has nothing
# to shrink (exit 0).
if [ -n "$saved" ]; then
  "$bin" shrink "$saved" --impl flip --kernel naive -o "$tmp/shrunk.node" >"$tmp/out" 2>"$tmp/err"
  status=$?
  points=$(grep -v '^#' "$tmp/shrunk.node" | head -1 | cut -d' ' -f1)
  { [ "$status" -eq 1 ] || [ "$status" -eq 3 ]; } && [ "$points" -le 8 ] \
    && grep -q 'options.kernel = circumspect::Kernel::naive' "$tmp/out" && pass \
    || fail "shrink: exit $status, $points points: $(head -c 400 "$tmp/out")"
fi
expect 0 "" -- "$bin" shrink "$tmp/c4.node" --impl dnc
grep -q 'nothing to shrink' "$tmp/out" && pass || fail "shrink of a passing input: $(cat "$tmp/out")"
# render: a picture of a good mesh is exit 0, of a broken one exit 1 with its violations drawn.
expect 0 "" -- "$bin" render "$tmp/c4.node" "$tmp/c4" -o "$tmp/c4.svg"
head -c 200 "$tmp/c4.svg" | grep -q '<svg' && pass || fail "render wrote no svg"
expect 1 "" -- "$bin" render "$tmp/line.node" "$tmp/lineflat" -o "$tmp/flat.svg"
grep -q 'violations drawn' "$tmp/out" && grep -q 'valid' "$tmp/flat.svg" && pass || fail "render of a broken mesh: $(cat "$tmp/out")"
# corpus readable: a binary unit becomes a .node file with the same points.
printf '\000\000\000\000\000\000\000\000\000\000\360\077\000\000\000\000\000\000\000\100' >"$tmp/unit"
mkdir -p "$tmp/readable"
expect 0 "" -- "$bin" corpus readable "$tmp/unit" -o "$tmp/readable"
node=$(ls "$tmp/readable"/fuzz-*.node | head -1)
grep -q '^1 1 2$' "$node" && pass || fail "corpus readable: $(cat "$node")"

# exec: external programs (CLI.md). Bad specs are usage errors (2); `triangulate` through exec
# writes the program's mesh; in `run` a program of each misbehaving kind is a finding (exit 3)
# with its verdict named and its input saved, and `circumspect triangulate` itself passes.
if [ -n "$progs" ]; then
  expect 2 "unterminated ' quote" -- "$bin" run --impl "exec:$progs/segv.sh 'x" --no-corpus
  expect 2 "no program 'circumspect-nonesuch' on PATH" -- \
    "$bin" triangulate --impl exec:circumspect-nonesuch "$tmp/c4.node" "$tmp/x"
  expect 2 "there is no exec: item" -- "$bin" run --impl dnc --expect cdt --no-corpus
  expect 0 "" -- "$bin" triangulate --impl "exec:$bin triangulate --impl dnc" "$tmp/c4.node" \
    "$tmp/viaexec"
  expect 0 "" -- "$bin" check "$tmp/c4.node" "$tmp/viaexec"
  expect 3 "exit status 7; it said: exit7: cannot triangulate" -- \
    "$bin" triangulate --impl "exec:$progs/exit7.sh" "$tmp/c4.node" "$tmp/x"
  # [families=F] [sizes=S] exec_run STATUS VERDICT DETAIL SPEC [RUN OPTIONS]: a small campaign
  # of SPEC (uniform at 4 and 8 points) must end with STATUS; unless STATUS is 0 its finding is
  # VERDICT with DETAIL, saved and readable again.
  exec_run() {
    local want=$1 verdict=$2 detail=$3 spec=$4
    shift 4
    rm -rf "$tmp/exec-found"
    "$bin" run --impl "$spec" --no-corpus --families "${families:-uniform}" --sizes "${sizes:-4,8}" \
      --seconds 60 --quiet \
      --save "$tmp/exec-found" "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$? saved
    saved=$(ls "$tmp/exec-found"/exec-*.node 2>/dev/null | head -1)
    if [ "$got" -ne "$want" ]; then
      fail "run $spec: exit $got, wanted $want: $(head -c 600 "$tmp/out") $(head -c 300 "$tmp/err")"
    elif [ "$want" -eq 0 ]; then
      grep -q ': 0 failed, 0 not run' "$tmp/out" && pass || fail "run $spec: $(cat "$tmp/out")"
    elif ! grep -qF -- "FINDING 1: $spec: $verdict — $detail" "$tmp/out"; then
      fail "run $spec: no '$verdict — $detail' finding: $(cat "$tmp/out")"
    elif [ -z "$saved" ] || ! "$bin" triangulate --impl dnc "$saved" "$tmp/reread" 2>"$tmp/err"; then
      fail "run $spec: finding not saved readable: $(ls "$tmp/exec-found" 2>&1) $(cat "$tmp/err")"
    else
      pass
    fi
  }
  exec_run 3 crashed "crashed (signal 11, Segmentation fault)" "exec:$progs/segv.sh"
  exec_run 3 crashed "exit status 7" "exec:$progs/exit7.sh"
  exec_run 3 threw "unreadable output: output.ele:1:" "exec:$progs/garbage.sh"
  exec_run 3 threw "unreadable output: output.node" "exec:$progs/silent.sh"
  sizes=4 exec_run 3 out-of-memory "ran out of memory (limit 256 MB" "exec:$progs/exec_alloc" --memory-mb 256
  sizes=4 exec_run 3 timed-out "timed out after 0.9 s" "exec:$progs/hang.sh $tmp/grandchild" \
    --case-seconds 1 --no-shrink
  # The last case's grandchild (hang.sh's background sleep) went with it.
  if [ -s "$tmp/grandchild" ] && ! kill -0 "$(cat "$tmp/grandchild")" 2>/dev/null; then pass
  else fail "hang.sh's grandchild $(cat "$tmp/grandchild" 2>/dev/null) outlived the run"; fi
  exec_run 1 violation "valid:" "exec:$progs/exec_good --clockwise"
  families=uniform,grid,kettner sizes=4,16,64 exec_run 0 "" "" "exec:$bin triangulate --impl dnc"
  # A PSLG goes to the program as a .poly; --expect cdt certifies (and compares) its meshes so.
  families=pslg-polygon-holes,pslg-crossing-stars sizes=8,24 exec_run 0 "" "" \
    "exec:$bin triangulate --impl cdt" --expect cdt
  # shrink against a program: its wrong mesh (a clockwise triangle) shrinks to one triangle, and
  # the Catch2 test it prints makes the program from its spec.
  "$bin" gen uniform --n 30 -o "$tmp/u30.node" >/dev/null
  "$bin" shrink "$tmp/u30.node" --impl "exec:$progs/exec_good --clockwise" -o "$tmp/u30-small.node" \
    >"$tmp/out" 2>"$tmp/err"
  status=$?
  points=$(grep -v '^#' "$tmp/u30-small.node" | head -1 | cut -d' ' -f1)
  [ "$status" -eq 1 ] && [ "$points" -eq 3 ] && grep -qF 'circumspect::exec_implementation("exec:' "$tmp/out" \
    && pass || fail "shrink exec: exit $status, $points points: $(head -c 400 "$tmp/out")"
  # A list may name ours first; the exec: item takes the rest of it, commas and all.
  expect 0 "" -- "$bin" run --impl "dnc,exec:$progs/args.sh 'two words' \$HOME;*,x $bin triangulate --impl flip" \
    --no-corpus --families grid --sizes 4,16 --quiet
  grep -q "^grid *8 ok *8 ok" "$tmp/out" && pass || fail "dnc,exec: run: $(cat "$tmp/out")"
fi

# bench: one Markdown table, the baseline (cgal) first with ratio 1.00, every row certified and as
# wide as the header; unknown names are usage errors that name them.
expect 0 "" -- "$bin" bench --n 200 --impl dnc,cgal --family uniform --markdown
{ [ "$(wc -l <"$tmp/out")" -eq 4 ] \
  && head -1 "$tmp/out" | grep -qxF '| family | n | implementation | ns/point | / cgal | growth from previous n | peak heap bytes/point | runs | verdict |' \
  && sed -n 2p "$tmp/out" | grep -qx '|---|---:|---|---:|---:|---:|---:|---:|---|' \
  && sed -n 3p "$tmp/out" | grep -qE '^\| uniform \| 200 \| cgal \| [0-9]+ \| 1\.00 \| — \| [0-9]+ \| 3 \| certified \|$' \
  && sed -n 4p "$tmp/out" | grep -qE '^\| uniform \| 200 \| dnc \| [0-9]+ \| [0-9]+\.[0-9]{2} \| — \| [0-9]+ \| 3 \| certified \|$'; } \
  && pass || fail "bench --markdown: $(cat "$tmp/out")"
expect 2 "no implementation named 'nope'" -- "$bin" bench --n 20 --impl dnc,nope --family uniform
expect 2 "no family named 'nope'" -- "$bin" bench --n 20 --impl dnc --family uniform,nope
expect 2 "--n wants point counts" -- "$bin" bench --n 20,x --impl dnc --family uniform

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
