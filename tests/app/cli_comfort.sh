#!/usr/bin/env bash
# `seatpan comfort` end to end on the lumped7 model (docs/cli.md): the JSON keys of the contract, the CSV
# row, the human-readable table, and the refusals of bad excitations with exit code 2 and FILE:LINE.
set -uo pipefail
seatpan="$1"
source "$(dirname "$0")/cli_checks.sh"  # tmp, pass/fail, check_json, check_error

keys='has("a_w_seat_ms2") and has("a_w_head_ms2") and has("vdv_head_ms175") and has("mtvv_head_ms2") and
  has("crest_factor") and has("seat_percent") and has("comfort_label") and has("stht_peak") and
  has("disc_pressure_max_mpa")'
# The sine: a rigid seat, so the seat is the floor (SEAT 100 %); the lumped model has no discs (null).
check_json "comfort sine" "$keys"' and .seat_percent == 100 and .a_w_head_ms2 > 0 and .stht_peak.stht > 1 and
  .disc_pressure_max_mpa == null and (.excitation | test("sine"))' "$seatpan" comfort --model lumped7 --json
check_json "comfort road" "$keys"' and .a_w_seat_ms2 > 0.5 and (.comfort_label | length) > 0 and
  .band_hz == [0.5, 20]' "$seatpan" comfort --model lumped7 --excitation road:C:60 --json
# A class up doubles every a_w (the floor PSD scales by 4): the command carries the road through.
"$seatpan" comfort --model lumped7 --excitation road:D:60 --json >"$tmp/d.json" 2>/dev/null
check_json "comfort road D = 2 x C" "((.a_w_head_ms2 * 2 - $(jq .a_w_head_ms2 "$tmp/d.json")) | length) < 1e-9 * .a_w_head_ms2" \
  "$seatpan" comfort --model lumped7 --excitation road:C:60 --json

# A PSD file and a time-history file.
{
  echo "# flat 0.01 (m/s^2)^2/Hz"
  echo "frequency [Hz], psd [(m/s^2)^2/Hz]"
  echo "0.5, 0.01"
  echo "20, 0.01"
} >"$tmp/flat.csv"
check_json "comfort psd file" "$keys"' and .a_w_seat_ms2 > 0 and .excitation == "psd:'"$tmp"'/flat.csv"' \
  "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/flat.csv" --json
{
  echo "time [s], acceleration [m/s^2]"
  awk 'BEGIN { for (i = 0; i < 4000; ++i) printf "%.6f, %.9f\n", i / 1000, sin(2 * 3.141592653589793 * 5 * i / 1000) }'
} >"$tmp/sine5.csv"
check_json "comfort time file" "$keys"' and ((.duration_s - 4) | length) < 1e-9 and .a_w_seat_ms2 > 0.6 and .a_w_seat_ms2 < 0.8' \
  "$seatpan" comfort --model lumped7 --excitation "time:$tmp/sine5.csv" --json

# CSV: a header and one row with as many fields.
"$seatpan" comfort --model lumped7 --excitation road:B:80 --csv >"$tmp/out" 2>/dev/null
if [[ $(wc -l <"$tmp/out") == 2 && $(head -1 "$tmp/out" | awk -F, '{print NF}') == $(tail -1 "$tmp/out" | awk -F, '{print NF}') ]] &&
  head -1 "$tmp/out" | grep -q "^angle_deg,excitation,a_w_seat_ms2,a_w_head_ms2" && tail -1 "$tmp/out" | grep -q "^0,road:B:80,"; then
  pass=$((pass + 1))
else
  echo "FAIL comfort csv: $(cat "$tmp/out")"
  fail=$((fail + 1))
fi
# The table names every figure.
"$seatpan" comfort --model lumped7 >"$tmp/out" 2>/dev/null
if grep -q "^ *head " "$tmp/out" && grep -q "SEAT 100.0 %" "$tmp/out" && grep -q "comfort (Annex C" "$tmp/out"; then
  pass=$((pass + 1))
else
  echo "FAIL comfort table: $(cat "$tmp/out")"
  fail=$((fail + 1))
fi

# Refusals: exit code 2, nothing on stdout, the field and the reason (FILE:LINE for a file).
{
  echo "frequency [Hz], psd [(m/s^2)^2/Hz]"
  echo "1, 0.1"
  echo "2, -0.1"
} >"$tmp/negative.csv"
check_error "negative psd" 2 "negative.csv:3: PSD" "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/negative.csv" --json
printf 'frequency [Hz], psd [(m/s^2)^2/Hz]\n2, 0.1\n1, 0.1\n' >"$tmp/unsorted.csv"
check_error "unsorted psd" 2 "unsorted.csv:3:" "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/unsorted.csv"
printf 'freq, psd\n1, 0.1\n2, 0.1\n' >"$tmp/units.csv"
check_error "psd without units" 2 "units.csv:1:" "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/units.csv"
check_error "missing file" 2 "cannot open" "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/none.csv"
printf 'time [s], acceleration [m/s^2]\n0, 0\n0.1, 0.1\n' >"$tmp/short.csv"
check_error "short time history" 2 "too short" "$seatpan" comfort --model lumped7 --excitation "time:$tmp/short.csv"
check_error "unknown road class" 2 "A, B, C, D, E" "$seatpan" comfort --model lumped7 --excitation road:F:60
check_error "road too fast" 2 "(0, 300]" "$seatpan" comfort --model lumped7 --excitation road:C:400
check_error "road speed zero" 2 "(0, 300]" "$seatpan" comfort --model lumped7 --excitation road:C:0
check_error "unknown form" 2 "excitation" "$seatpan" comfort --model lumped7 --excitation bumpy
check_error "csv and json" 2 "" "$seatpan" comfort --model lumped7 --csv --json
# A PSD outside the band of the figures (fmax 20 Hz) is refused before any solve.
printf 'frequency [Hz], psd [(m/s^2)^2/Hz]\n30, 0.1\n40, 0.1\n' >"$tmp/high.csv"
check_error "psd outside the band" 2 "no frequency in the band" "$seatpan" comfort --model lumped7 --excitation "psd:$tmp/high.csv"

# The comfort weights in a search: the answer carries the head's figures; J includes the term.
check_json "optimize with a comfort weight" '.head_aw_ms2 > 0 and .head_aw_term > 0 and
  ((.objective - .stht_term - .head_aw_term) | length) < 1e-12 and .request.excitation.input == "road:C:60"' \
  "$seatpan" optimize --model lumped7 --weights 1,0 --weight-head-aw 1 --excitation road:C:60 --maxeval 5 --json
# An excitation without a comfort weight changes nothing and says so.
"$seatpan" optimize --model lumped7 --excitation road:C:60 --maxeval 5 --json >"$tmp/out" 2>"$tmp/err"
if grep -q "enters only the comfort terms" "$tmp/err" && ! jq -e 'has("head_aw_ms2")' "$tmp/out" >/dev/null; then
  pass=$((pass + 1))
else
  echo "FAIL excitation without weight: $(cat "$tmp/err")"
  fail=$((fail + 1))
fi

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
