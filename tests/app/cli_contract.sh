#!/usr/bin/env bash
# The command-line contract (docs/cli.md): --json prints exactly one JSON object on stdout;
# errors go to stderr with a non-zero exit code and nothing on stdout.
set -uo pipefail
seatpan="$1"
source "$(dirname "$0")/cli_checks.sh"  # tmp, pass/fail, check_json, check_error

check_json "optimize lumped7" '.optimal_angle_deg >= 0 and (.evaluations | length) > 0 and .nlopt_result != null and
  (.flat_band_deg["0.5%"] | length) == 2 and (.flat_band_deg["2%"] | length) == 2 and .on_bound == true and
  has("disc_pressure_level")' "$seatpan" optimize --model lumped7 --json
# J is flat for a 1-D model: the answer is a bound and its band is the whole range; stderr says so.
if grep -q "warning: the optimum" "$tmp/err" && grep -q "warning: J is within 0.5 %" "$tmp/err"; then
  pass=$((pass + 1))
else
  echo "FAIL optimize lumped7 warnings: stderr is: $(cat "$tmp/err")"
  fail=$((fail + 1))
fi
check_json "modes kim4" '(.frequencies_hz | length) == 4 and .dofs == 4' "$seatpan" modes --model kim4 --count 4 --json
check_json "stht lumped7" '(.stht | length) >= 200 and (.frequency_hz | length) == (.stht | length) and .peak.stht > 1' \
  "$seatpan" stht --model lumped7 --json
# The apparent mass on the same grid: the tables' 79.994 kg at f -> 0, a peak above it inside the band.
check_json "stht lumped7 apparent mass" '(.apparent_mass_kg | length) == (.frequency_hz | length) and
  (.apparent_mass_phase_deg | length) == (.frequency_hz | length) and ((.static_mass_kg - 79.994) | length) < 1e-6 and
  .apparent_mass_peak.kg > .static_mass_kg and .apparent_mass_peak.frequency_hz >= .frequency_hz[0] and
  .apparent_mass_peak.frequency_hz <= .frequency_hz[-1] and (.apparent_mass_kg | max) <= .apparent_mass_peak.kg' \
  "$seatpan" stht --model lumped7 --json
check_csv_header() {  # name, expected first line, command...
  local name="$1" header="$2"
  shift 2
  if [[ "$("$@" 2>/dev/null | head -1)" == "$header" ]]; then
    pass=$((pass + 1))
  else
    echo "FAIL $name: first line is not '$header'"
    fail=$((fail + 1))
  fi
}
check_csv_header "stht csv columns" "frequency_hz,stht,phase_deg,apparent_mass_kg,apparent_mass_phase_deg" \
  "$seatpan" stht --model kim4 --csv
check_json "modes fe coarse" '(.frequencies_hz | length) == 6 and .dofs > 1000 and .dofs < 20000 and .frequencies_hz[0] > 0' \
  "$seatpan" modes --mesh coarse --count 6 --json
check_json "pressure fe coarse" '(.discs | length) == 23 and (.discs | map(select(.level == "L4-L5")) | length) == 1' \
  "$seatpan" pressure --mesh coarse --angle 10 --json
check_json "sweep fe coarse" '(.rows | length) == 3 and .rows[2].angle_deg == 40' \
  "$seatpan" sweep --from 0 --to 40 --step 20 --mesh coarse --json
check_json "export inp lumped7" '.nodes > 0' "$seatpan" export --model lumped7 --format inp --out "$tmp/m.inp" --json
check_json "export vtu" '.elements > 0' "$seatpan" export --format vtu --out "$tmp/m.vtu" --json

check_error "unknown mesh" 2 "mesh" "$seatpan" modes --mesh huge --json
check_error "angle out of range" 2 "angle" "$seatpan" modes --angle 55 --json
check_error "weights both zero" 2 "weights" "$seatpan" optimize --model lumped7 --weights 0,0 --json
check_error "inverted range" 2 "range" "$seatpan" optimize --model lumped7 --range 30,10 --json
check_error "unknown algorithm" 2 "algorithm" "$seatpan" optimize --model lumped7 --algorithm SIMPLEX --json
check_error "unknown disc level" 2 "L9-L10" "$seatpan" optimize --disc L9-L10 --json
check_error "pressure of a lumped model" 2 "model" "$seatpan" pressure --model kim4 --json
check_error "bad sweep step" 2 "step" "$seatpan" sweep --from 0 --to 10 --step 3 --model lumped7 --json
check_error "no subcommand" 2 "" "$seatpan"
# The FE spine exports whole: rotary inertia as satellite masses on the rigid bodies, the facet springs as
# tied SPRINGA (ccx runs it; spine.SpineCcx.* compares the frequencies).
check_json "export inp fe coarse" '.nodes > 1000' "$seatpan" export --format inp --out "$tmp/fe.inp" --json
if grep -q '^\*RIGID BODY' "$tmp/fe.inp" && grep -q '^\*EQUATION' "$tmp/fe.inp" && grep -q 'rotary inertia' "$tmp/fe.inp"; then
  pass=$((pass + 1))
else
  echo "FAIL inp of the FE spine: no *RIGID BODY, *EQUATION or rotary-inertia satellites in the deck"
  fail=$((fail + 1))
fi
check_error "unknown seat contact" 2 "seat_contact" "$seatpan" modes --seat-contact foam --json
check_error "unknown calibration" 2 "calibration" "$seatpan" modes --calibration standing --json
check_error "calibration with a seat contact" 2 "calibration" "$seatpan" modes --calibration seated --seat-contact tissue --json

# The job schema's limits (docs/job-schema.md), the same as the service's, and options that would be
# ignored refused instead.
check_error "points beyond the wire's curve" 2 "'points'" "$seatpan" stht --model kim4 --points 1001 --json
check_error "maxeval beyond the wire's list" 2 "'maxeval'" "$seatpan" optimize --model lumped7 --maxeval 501 --json
check_error "body that buckles the spine" 2 "body-mass index" "$seatpan" modes --body-mass 110 --stature 1.40 --json
check_error "body mass without stature" 2 "stature_m" "$seatpan" modes --body-mass 70 --json
check_error "preset next to a custom body" 2 "occupant" "$seatpan" modes --occupant f05 --body-mass 70 --stature 1.7 --json
check_error "mesh of a lumped model" 2 "'mesh'" "$seatpan" stht --model lumped7 --mesh fine --json
check_error "csv and json" 2 "csv" "$seatpan" stht --model kim4 --csv --json
check_error "unknown algorithm name" 2 "algorithm" "$seatpan" optimize --model lumped7 --algorithm GN_CRS2_LM --json

# The seat's options (docs/cli.md): they reach the model, and what the seat cannot take is refused.
check_json "export with a backrest" '.description | test("cushion") and test("backrest at 30.0 deg") and test("lumbar support 20 mm")' \
  "$seatpan" export --format vtu --out "$tmp/seat.vtu" --seat-contact cushion --back-angle 30 --lumbar-support 20 --json
check_error "back angle beyond the data" 2 "'back_angle_deg'" "$seatpan" modes --back-angle 75 --json
check_error "back angle not a number" 2 "'back_angle_deg'" "$seatpan" modes --back-angle steep --json
check_error "lumbar support without a backrest" 2 "needs a backrest" "$seatpan" modes --lumbar-support 20 --json
check_error "cushion foam without the cushion" 2 "'cushion_stiffness_n_per_mm3'" "$seatpan" modes --cushion-k 5e-4 --json
check_error "seat of a lumped model" 2 "'spine_share'" "$seatpan" stht --model kim4 --spine-share 0.2 --json

echo "$pass passed, $fail failed"
[[ $fail == 0 ]]
