#!/usr/bin/env bash
# Service overhead vs ddsperf's round trip, on loopback. Usage: bench/service/run.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../build}"
export CYCLONEDDS_URI="file://$here/../../tests/dds/loopback.xml"
export SEATPAN_DDS_TAG="bench-$$"
work="$(mktemp -d)"
trap 'kill "$svc" 2>/dev/null || true; rm -rf "$work"' EXIT
timeout 300 "$build/bin/seatpan-service" --domain 21 --workers 2 --max-queue 256 --store "$work/bench.sqlite" \
  >"$work/service.log" 2>&1 </dev/null &
svc=$!
for _ in $(seq 100); do grep -q '"event":"ready"' "$work/service.log" && break; sleep 0.1; done
echo "== seatpan-service (lumped7, loopback)"
rc=0
out="$(timeout 300 "$build/bin/bench_service" --domain 21)" || rc=$?  # set -e would drop its output
echo "$out"
if [[ $rc -ne 0 ]]; then echo "bench_service failed (exit $rc); service log:" >&2; tail -20 "$work/service.log" >&2; fi
kill -TERM "$svc"; wait "$svc" || true
# ddsperf's round trip on the same machine and config, for two sample sizes: its minimal 12-byte sample
# and 2 KiB, about the size of a lumped7 DesignResult (16-25 evaluations and a 50-point STHT curve).
ddsperf_median_us() {
  timeout 20 ddsperf -D 12 -i 22 pong >/dev/null 2>&1 &
  local pong=$!
  local out
  out="$(timeout 20 ddsperf -D 8 -i 22 -Qminmatch:1 -Qinitwait:5 ping "$@" 2>&1 || true)"
  kill "$pong" 2>/dev/null || true
  wait "$pong" 2>/dev/null || true
  echo "$out" | grep -E " 50% " | tail -3 >&2
  echo "$out" | grep -oE ' 50%=? *[0-9.]+' | tail -1 | grep -oE '[0-9.]+$' || true
}
ov_ms="$(echo "$out" | awk '/OVERHEAD_MEDIAN_MS/ {print $2}')"
# "2k 40Hz" paces the pings like the sequential requests above (one per ~25 ms solve): between two
# round trips every thread sleeps, and the first wake-up after a sleep costs far more than in
# ddsperf's back-to-back default (docs/performance.md, "Service").
for run in 12 2k "2k 40Hz"; do
  read -r size rate <<<"$run"
  echo "== ddsperf ping/pong, size $size${rate:+, paced at $rate} (same machine, same config)"
  if [[ "$size" == 12 ]]; then rt_us="$(ddsperf_median_us)"; else rt_us="$(ddsperf_median_us $rate size "$size")"; fi
  if [[ -n "$rt_us" && -n "$ov_ms" ]]; then
    awk -v o="$ov_ms" -v r="$rt_us" -v s="$run" 'BEGIN { printf "service overhead / ddsperf round trip (size %s) = %.1f (median %.3f ms vs %.3f ms)\n", s, (o*1000)/r, o, r/1000 }'
  fi
done
exit "$rc"
