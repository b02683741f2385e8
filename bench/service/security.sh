#!/usr/bin/env bash
# DDS Security's cost: the same lumped7 requests against an unsecured and a secured seatpan-service
# (scripts/dds-security profile: authentication, access control, everything encrypted), on loopback,
# one after the other with fresh stores. Prints both figures and secured/unsecured as ratios.
# Usage: bench/service/security.sh [BUILD_DIR] [COUNT]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../../build}"
count="${2:-200}"
export CYCLONEDDS_URI="file://$here/../../tests/dds/loopback.xml"
export SEATPAN_DDS_TAG="bench-sec-$$"
unset SEATPAN_SECURITY SEATPAN_IDENTITY
work="$(mktemp -d)"
svc=""
trap '[[ -n "$svc" ]] && kill "$svc" 2>/dev/null; rm -rf "$work"' EXIT
"$here/../../scripts/dds-security" --no-rogue "$work/profile" >/dev/null

# run NAME [--security DIR]: one service, bench_service against it; its figures in $work/NAME.out.
run() {
  local name=$1
  shift
  timeout 600 "$build/bin/seatpan-service" --domain 23 --workers 2 --max-queue 256 --store "$work/$name.sqlite" \
    "$@" >"$work/$name.log" 2>&1 </dev/null &
  svc=$!
  for _ in $(seq 100); do grep -q '"event":"ready"' "$work/$name.log" && break; sleep 0.1; done
  echo "== seatpan-service $name (lumped7, loopback, $count sequential requests, burst of 100)"
  timeout 600 "$build/bin/bench_service" --domain 23 --count "$count" "$@" | tee "$work/$name.out"
  kill -TERM "$svc"
  wait "$svc" || true
  svc=""
}
run unsecured
run secured --security "$work/profile"
fig() { awk -v k="$1" '$1 == k {print $2}' "$work/$2.out"; }
awk -v u="$(fig ROUNDTRIP_MEDIAN_MS unsecured)" -v s="$(fig ROUNDTRIP_MEDIAN_MS secured)" \
  'BEGIN { printf "secured / unsecured request round trip (median) = %.2f (%.3f ms vs %.3f ms)\n", s / u, s, u }'
awk -v u="$(fig OVERHEAD_MEDIAN_MS unsecured)" -v s="$(fig OVERHEAD_MEDIAN_MS secured)" \
  'BEGIN { printf "secured / unsecured service overhead (median)   = %.2f (%.3f ms vs %.3f ms)\n", s / u, s, u }'
awk -v u="$(fig BURST_PER_S unsecured)" -v s="$(fig BURST_PER_S secured)" \
  'BEGIN { printf "secured / unsecured burst throughput            = %.2f (%.1f vs %.1f requests/s)\n", s / u, s, u }'
