#!/usr/bin/env bash
# Issue 11, with real processes: (1) SIGKILL in the cell phase, (2) SIGKILL in the output phase,
# each resumed into byte-identical files (every file of the folder) to an uninterrupted run;
# (3) a second run into a folder another run holds exits 2 naming the holder's pid, and the first
# run is unaffected.
# usage: kill_resume.sh QUADFAULT MATRIX.yaml WORK_DIR
set -uo pipefail
cli=$1 matrix=$2 root=$3
rm -rf "$root" && mkdir -p "$root"
fail() { echo "FAIL: $*" >&2; exit 1; }
total=$("$cli" matrix cells "$matrix" | wc -l)
run() { "$cli" matrix run "$matrix" -j 2 --out "$@" >/dev/null 2>&1; }
json_count() { find "$1/cells" -name '*.json' 2>/dev/null | wc -l; }
outputs_started() { [[ -n $(find "$1" -maxdepth 1 -type f ! -name .quadfault.lock 2>/dev/null | head -n 1) ]]; }

run "$root/reference" || fail "uninterrupted run exited $?"
[[ $(json_count "$root/reference") == "$total" ]] || fail "reference run lacks cells"

# (1) The cell phase: kill once a tenth of the cells is written.
"$cli" matrix run "$matrix" -j 2 --out "$root/cells-phase" >/dev/null 2>&1 &
pid=$!
until (($(json_count "$root/cells-phase") >= total / 10)) || ! kill -0 $pid 2>/dev/null; do sleep 0.005; done
kill -KILL $pid 2>/dev/null
wait $pid
status=$?
[[ $status == 137 ]] || fail "the cell-phase run was not killed (exit $status)"
written=$(json_count "$root/cells-phase")
((written < total)) || fail "killed after every cell was written, not in the cell phase"
outputs_started "$root/cells-phase" && fail "killed in the output phase, not the cell phase"
run "$root/cells-phase" || fail "resume after the cell-phase kill exited $?"
diff -r "$root/reference" "$root/cells-phase" >&2 || fail "cell-phase kill + resume differs from the uninterrupted run"
echo "cell phase: killed with $written of $total cells written; resumed: identical"

# (2) The output phase: start from the finished cells, kill once the first output file appears.
caught=0
for attempt in 1 2 3 4 5; do
  dir="$root/output-phase-$attempt"
  mkdir -p "$dir" && cp -r "$root/reference/cells" "$dir/"
  "$cli" matrix run "$matrix" -j 2 --out "$dir" >/dev/null 2>&1 &
  pid=$!
  until outputs_started "$dir" || ! kill -0 $pid 2>/dev/null; do sleep 0.002; done
  kill -KILL $pid 2>/dev/null
  wait $pid
  [[ $? == 137 ]] || continue  # it finished first: try again
  [[ -f $dir/index.md ]] && continue  # index.md is written last: the outputs were complete
  caught=1
  leftovers=$(find "$dir" -name '*.tmp-*' | wc -l)
  run "$dir" || fail "resume after the output-phase kill exited $?"
  [[ -z $(find "$dir" -name '*.tmp-*') ]] || fail "resume left temporary files"
  diff -r "$root/reference" "$dir" >&2 || fail "output-phase kill + resume differs from the uninterrupted run"
  echo "output phase: killed before index.md ($leftovers temporary files left); resumed: identical"
  break
done
((caught)) || fail "no attempt was killed inside the output phase"

# (3) Two runs into one folder: the second refuses with exit 2 and the holder's pid.
"$cli" matrix run "$matrix" -j 1 --out "$root/shared" --no-resume >/dev/null 2>&1 &
pid=$!
until [[ -e $root/shared/.quadfault.lock ]] && (($(json_count "$root/shared") >= 1)) || ! kill -0 $pid 2>/dev/null; do
  sleep 0.005
done
kill -0 $pid 2>/dev/null || fail "the first run ended before the second started"
second=$("$cli" matrix run "$matrix" -j 1 --out "$root/shared" 2>&1 >/dev/null)
status=$?
[[ $status == 2 ]] || fail "the second run exited $status, expected 2: $second"
[[ $second == *"in use by another quadfault run (pid $pid)"* ]] || fail "the holder is not named: $second"
wait $pid || fail "the first run exited $? after the second one tried"
diff -r "$root/reference" "$root/shared" >&2 || fail "the first run's folder differs from the uninterrupted run"
echo "concurrent runs: the second exited 2 ($second); the first finished identical"
