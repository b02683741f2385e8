#!/usr/bin/env bash
# Replicas that share the work, on loopback (docs/performance.md, "Replicas"). Usage:
#   bench/service/replicas.sh [BUILD_DIR]      (PART=throughput or PART=growth runs one part only)
# 1. throughput (requests/s) of a pool of 1, 2 and 4 replicas (--workers 1 each), lumped7 and coarse FE,
#    as ratios to one replica;
# 2. as the pool grows to 8: the pool's discovery time (all replicas started at once until every one has
#    seen every other join), a replica's resident memory and CPU per request, the sequential overhead.
# Prints figures; never passes or fails on time.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../build}"
export CYCLONEDDS_URI="file://$here/../../tests/dds/loopback.xml"
export SEATPAN_DDS_TAG="bench-replicas-$$"
domain=23
work="$(mktemp -d)"
pids=()
stop_all() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  pids=()
}
trap 'stop_all; rm -rf "$work"' EXIT
now() { date +%s.%N; }

# start N: N replicas at once, fresh stores; waits until each logged ready.
start() {
  local n=$1 i
  rm -f "$work"/r*.log "$work"/r*.sqlite*
  for ((i = 1; i <= n; i++)); do
    "$build/bin/seatpan-service" --domain "$domain" --pool bench --workers 1 --max-queue 1000 \
      --service-id "r$i" --store "$work/r$i.sqlite" >"$work/r$i.log" 2>&1 </dev/null &
    pids+=($!)
  done
  for ((i = 1; i <= n; i++)); do
    for _ in $(seq 200); do grep -q '"event":"ready"' "$work/r$i.log" && break; sleep 0.05; done
  done
}
# joined N: waits until every replica has seen the N-1 others join; settled N: and settled.
joined() {
  local n=$1 i
  for ((i = 1; i <= n; i++)); do
    for _ in $(seq 1500); do
      [[ $(grep -c '"event":"pool.joined"' "$work/r$i.log") -ge $((n - 1)) ]] && break
      sleep 0.02
    done
  done
}
settled() {
  local n=$1 i
  joined "$n"
  for ((i = 1; i <= n; i++)); do
    for _ in $(seq 500); do grep -q '"event":"pool.settled"' "$work/r$i.log" && break; sleep 0.02; done
  done
}
cpu_ticks() {  # utime + stime of the running replicas, in clock ticks
  local t=0 p
  for p in "${pids[@]}"; do t=$((t + $(awk '{print $14 + $15}' "/proc/$p/stat"))); done
  echo "$t"
}

part="${PART:-all}"
if [[ $part != growth ]]; then
echo "== throughput: a pool of 1, 2, 4 replicas, --workers 1 each, $(nproc) cores"
for model in lumped7 coarse; do
  if [[ $model == lumped7 ]]; then count=120; else count=12; fi
  base=""
  for n in 1 2 4; do
    start "$n"
    settled "$n"
    out="$("$build/bin/bench_replicas" --domain "$domain" --replicas "$n" --model "$model" --requests "$count")"
    echo "$out" | grep -v '^THROUGHPUT'
    rate="$(echo "$out" | awk '/^THROUGHPUT/ {print $2}')"
    [[ -z "$base" ]] && base="$rate"
    awk -v r="$rate" -v b="$base" -v n="$n" -v m="$model" 'BEGIN { printf "RATIO %s %d replicas: %.2f x one replica\n", m, n, r / b }'
    stop_all
  done
done

fi
[[ $part == throughput ]] && exit 0
echo "== growth to 8 replicas: discovery, memory and CPU per replica, sequential overhead (lumped7)"
seq_count=100
for n in 1 2 4 8; do
  t0=$(now)
  start "$n"
  joined "$n"
  t1=$(now)
  settled "$n"
  rss=$(awk '/VmRSS/ {print $2}' "/proc/${pids[0]}/status")
  c0=$(cpu_ticks)
  out="$("$build/bin/bench_replicas" --domain "$domain" --replicas "$n" --mode overhead --requests "$seq_count")"
  c1=$(cpu_ticks)
  tck=$(getconf CLK_TCK)
  echo "$out" | grep -v '^OVERHEAD'
  awk -v n="$n" -v a="$t0" -v b="$t1" -v rss="$rss" -v c="$((c1 - c0))" -v k="$tck" -v q="$seq_count" \
    -v ov="$(echo "$out" | awk '/^OVERHEAD_MEDIAN_MS/ {print $2}')" 'BEGIN {
      printf "GROWTH replicas %d: pool discovery %.2f s (all started at once until every replica saw every other); replica r1 RSS %d KiB; pool CPU per request %.2f ms (all replicas, the solver included); overhead median %.3f ms\n",
        n, b - a, rss, 1000 * c / k / q, ov }'
  stop_all
done
