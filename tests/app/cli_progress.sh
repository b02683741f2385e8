#!/usr/bin/env bash
# The CLI's progress on a terminal (counts, elapsed time, ETA) and Ctrl-C during `seatpan report`: no
# report directory, complete or partial, is left behind.
set -uo pipefail
seatpan="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail=0
pass=0
ok() { pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# 1. A sweep of 5 angles on a pseudo-terminal (script(1)): the last count is 5/5, never out of 6.
script -qefc "'$seatpan' sweep --model lumped7 --from 0 --to 40 --step 10" /dev/null </dev/null >"$tmp/tty" 2>&1
rc=$?
counts="$(grep -ao '[0-9]*/[0-9]* *angles' "$tmp/tty" | tr -s ' ' | sort -u | tr '\n' ';')"
if [[ $rc == 0 && $counts == *"5/5 angles"* && $counts != *"/6"* ]] && grep -aq "elapsed" "$tmp/tty"; then
  ok
else
  bad "sweep progress: rc=$rc, counts seen: '$counts'"
fi

# 2. The same on a pipe: no progress at all.
"$seatpan" sweep --model lumped7 --from 0 --to 40 --step 10 >"$tmp/out" 2>"$tmp/err"
if grep -aq $'\r' "$tmp/err" || grep -aq "elapsed" "$tmp/err"; then
  bad "progress written to a pipe: $(head -c 200 "$tmp/err" | od -c | head -3)"
else
  ok
fi

# 3. Ctrl-C (SIGINT) in the middle of a report: it stops inside the running evaluation, exits non-zero,
# and leaves neither --out nor a staging directory. The signal is sent a second after the staging directory appears: the report computes
# everything (about 6 s on coarse) before it writes its first data file.
# A background job of a script starts with SIGINT ignored: perl restores the default first, as a shell
# does for a foreground command.
perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV or die' "$seatpan" report --mesh coarse --step 2 --out "$tmp/r" \
  >"$tmp/out" 2>"$tmp/err" &
pid=$!
for _ in $(seq 600); do
  compgen -G "$tmp/.r.partial-*" >/dev/null && sleep 1 && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.5
done
kill -INT $pid 2>/dev/null
wait $pid
rc=$?
left="$(ls -A "$tmp" | grep -E '^(r|\.r\.partial-.*)$' | tr '\n' ' ')"
# The signal lands while an FE evaluation runs (the report is nothing but evaluations until it writes):
# it stops inside that evaluation, at its next analysis step, not after it.
if [[ $rc != 0 && -z "$left" ]] && grep -q "interrupted" "$tmp/err" &&
  grep -q "cancelled inside an evaluation" "$tmp/err"; then
  ok
else
  bad "Ctrl-C in report: rc=$rc, left behind: '$left', stderr: $(tail -3 "$tmp/err")"
fi

# 4. An earlier report under --out is replaced whole by a new one; a directory that is not a report is
# refused before any work.
"$seatpan" report --model lumped7 --step 20 --vtu-modes 0 --out "$tmp/again" >/dev/null 2>&1
touch "$tmp/again/stale-file"
"$seatpan" report --model lumped7 --step 10 --vtu-modes 0 --out "$tmp/again" >/dev/null 2>"$tmp/err"
rc=$?
if [[ $rc == 0 && ! -e "$tmp/again/stale-file" ]] && [[ $(($(wc -l <"$tmp/again/fig5_6_angle_study.csv"))) == 6 ]]; then
  ok
else
  bad "report over an earlier report: rc=$rc, $(ls "$tmp/again" | tr '\n' ' '), stderr: $(cat "$tmp/err")"
fi
mkdir -p "$tmp/precious" && echo keep >"$tmp/precious/notes.txt"
"$seatpan" report --model lumped7 --step 20 --vtu-modes 0 --out "$tmp/precious" >/dev/null 2>"$tmp/err"
rc=$?
if [[ $rc == 2 && $(ls "$tmp/precious") == notes.txt ]] && grep -q "holds no earlier output" "$tmp/err"; then
  ok
else
  bad "report into a foreign directory: rc=$rc, $(ls "$tmp/precious" | tr '\n' ' '), stderr: $(cat "$tmp/err")"
fi

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
