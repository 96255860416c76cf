#!/usr/bin/env bash
# The worked example of docs/measured.md, against a running service (default
# http://127.0.0.1:8080; needs curl and jq): two records of one site → their spectra → the
# calibrated wear coefficient → days until the ISO 3095 limit without and with rail dampers.
set -euo pipefail
base=${RAILWEAR_URL:-http://127.0.0.1:8080}
here=$(cd "$(dirname "$0")" && pwd)
upload() { curl -sf -X POST -H 'content-type: text/csv' --data-binary "@$here/$1" "$base/v1/roughness?name=$2" | jq -r .id; }
before=$(upload synthetic-site.csv before)
after=$(upload synthetic-site-after.csv after-30-days)
echo "records: before $before, after $after"
traffic=$(jq -c .traffic "$here/site.json")
cal=$(curl -sf -X POST -H 'content-type: application/json' "$base/v1/calibrations" -d "{
  \"name\": \"site A\", \"before\": \"$before\", \"after\": \"$after\",
  \"between\": {\"days\": 30}, \"spec\": {\"traffic\": $traffic}}")
echo "over the limit now: $(curl -sf "$base/v1/roughness/$after" | jq .max_exceedance_db) dB"
echo "$cal" | jq '{coefficient_kg_per_n_m, interval_95_kg_per_n_m, r_squared, rms_residual_db, max_predicted_growth_db}'
cal_id=$(echo "$cal" | jq -r .id)
# The later record is over the limit: grind. After grinding (assumed: the measured spectrum
# 8 dB lower in every band), how many days until the limit again, without and with dampers?
ground=$(curl -sf "$base/v1/roughness/$after" | jq -c '[.report.spectrum.level_db[] - 8]')
# A study: no dampers against lumped dampers, 3 roughness seeds each, 10 iterations of 10 days.
study=$(curl -sf -X POST -H 'content-type: application/json' "$base/v1/studies" -d "{
  \"name\": \"site A after grinding\",
  \"base\": {\"traffic\": $traffic, \"iterations\": 10, \"passes_per_iteration\": 46800,
            \"initial_roughness\": {\"levels_db\": $ground},
            \"wear_calibration\": {\"id\": \"$cal_id\"}},
  \"axes\": [{\"path\": \"track.damper\", \"values\": [\"none\", \"lumped_mass\"]}],
  \"seeds\": 3}" | jq -r .id)
until [ "$(curl -sf "$base/v1/studies/$study" | jq -r .status)" = succeeded ]; do sleep 5; done
curl -sf "$base/v1/studies/$study/results" | jq -c '
  (.columns | map(.[0]) | index("days_to_limit")) as $d
  | .rows[] | {point, values, baseline, days_to_limit: .metrics[$d].stat, extrapolated: .passes_to_limit_extrapolated}'
