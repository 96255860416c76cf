#!/usr/bin/env bash
# Contract check: schemathesis against the live release binary and api/openapi.yaml.
#
# Needs the release binary (built by `cargo test --release`; `cargo build --release` works
# too) and python3. Installs the pinned schemathesis into a virtual environment outside the
# repository if it is not there yet. Starts `railwear serve` on an ephemeral loopback port with
# a temporary SQLite file, waits for /readyz, runs the checks with 30 examples per operation,
# stops the server, prints `schemathesis: N passed, F failed` and exits non-zero on any failure
# or error.
#
# The server runs with the settings a user starts it with — every default (iterations,
# track size, queue length, request timeout, compute pool) — plus one setting an operator
# exposing it sets too: an API token. Schemathesis is one trusted client sending hundreds of
# costly requests back to back from one address; with the token it is not subject to the
# per-client rate limit (which would answer most of its requests 429, a documented answer
# but one that tests nothing), while every other protection (cost bounds, the on-demand pool
# and its 503s) applies as to anyone. The client waits at most 35 s for any response (the
# service answers every request within its 30 s request timeout, with a 408 at worst).
set -euo pipefail
cd "$(dirname "$0")/.."

ST_VERSION=4.32.5
CHECKS=not_a_server_error,response_schema_conformance,status_code_conformance,content_type_conformance,negative_data_rejection
EXAMPLES=30
SEED=1
VENV=${RAILWEAR_SCHEMATHESIS_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/railwear/schemathesis-$ST_VERSION}
BIN=${CARGO_TARGET_DIR:-target}/release/railwear

[ -x "$BIN" ] || { echo "schemathesis.sh: $BIN is missing (run cargo test --release first)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "schemathesis.sh: python3 is required" >&2; exit 1; }

if ! "$VENV/bin/st" --version 2>/dev/null | grep -qF "version $ST_VERSION"; then
    echo "schemathesis.sh: installing schemathesis $ST_VERSION into $VENV" >&2
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install --quiet --disable-pip-version-check "schemathesis==$ST_VERSION"
fi

work=$(mktemp -d)
server=
cleanup() {
    if [ -n "$server" ] && kill -0 "$server" 2>/dev/null; then
        kill "$server" 2>/dev/null || true
        wait "$server" 2>/dev/null || true
    fi
    rm -rf "$work"
}
trap cleanup EXIT

TOKEN=$(python3 -c "import secrets; print(secrets.token_hex(16))")
RAILWEAR_API_TOKEN=$TOKEN "$BIN" serve --db "sqlite://$work/st.db" --bind 127.0.0.1:0 \
    --log warn 2>"$work/serve.log" &
server=$!

# The service prints `railwear: listening on http://ADDR` once the API is up.
url=
for _ in $(seq 1 200); do
    url=$(sed -n 's/^railwear: listening on \(http:\/\/[0-9.:]*\).*/\1/p' "$work/serve.log" | head -n 1)
    [ -n "$url" ] && break
    kill -0 "$server" 2>/dev/null || { cat "$work/serve.log" >&2; echo "schemathesis.sh: the server exited" >&2; exit 1; }
    sleep 0.1
done
[ -n "$url" ] || { cat "$work/serve.log" >&2; echo "schemathesis.sh: no listening line" >&2; exit 1; }
ready=
for _ in $(seq 1 100); do
    if python3 -c "import sys, urllib.request; urllib.request.urlopen(sys.argv[1], timeout=2)" "$url/readyz" 2>/dev/null; then
        ready=1
        break
    fi
    sleep 0.1
done
[ -n "$ready" ] || { cat "$work/serve.log" >&2; echo "schemathesis.sh: $url/readyz never answered" >&2; exit 1; }

# Fixtures. A roughness record is a measured profile with a constant step: no generator makes
# one from the body's `type: string`, so every generated upload is (rightly) a 422 naming its
# line, and a calibration needs two records. The records and calibrations schemathesis works
# on are therefore uploaded here, through the API: the committed synthetic site before and
# after 30 days, a calibration between them, and separate ones for the DELETE operations to
# remove. Schemathesis draws the ids from these dictionaries (most of the time; otherwise it
# generates an id, which must be a 404).
fixture() {  # fixture METHOD PATH FILE|JSON CONTENT-TYPE → prints the created id
    # A calibration computes for seconds; on a loaded machine it may meet the request
    # timeout (408) or a full pool (503): those are retried, up to five times.
    python3 -c '
import json, sys, time, urllib.error, urllib.request
url, token, method, path, body, ctype = sys.argv[1:7]
data = open(body, "rb").read() if ctype != "application/json" else body.encode()
for attempt in range(5):
    req = urllib.request.Request(url + path, data=data, method=method, headers={
        "Authorization": "Bearer " + token, "Content-Type": ctype})
    try:
        print(json.load(urllib.request.urlopen(req, timeout=300))["id"])
        break
    except urllib.error.HTTPError as e:
        if e.code not in (408, 429, 503) or attempt == 4:
            detail = e.read().decode("utf-8", "replace")
            sys.exit(f"fixture {method} {path}: {e.code} {detail}")
        time.sleep(2)
' "$url" "$TOKEN" "$@"
}
# A short job, created first so that it has finished long before schemathesis reaches its
# event stream: the stream of a finished job answers at once, where the stream of a running
# job (schemathesis reuses the ids its generated jobs got) lasts until that job ends — with
# generated jobs of hundreds of iterations that was most of this script's time.
job=$(fixture POST /v1/jobs '{"name": "schemathesis fixture", "iterations": 1, "passes_per_iteration": 1000}' application/json)
# Short jobs for DELETE /v1/jobs/{id} to remove (finished by the time it runs).
doomed_jobs=$(for _ in 1 2 3; do fixture POST /v1/jobs '{"name": "schemathesis fixture (to delete)", "iterations": 1, "passes_per_iteration": 1000}' application/json; done)
before=$(fixture POST /v1/roughness examples/roughness/synthetic-site.csv text/csv)
after=$(fixture POST /v1/roughness examples/roughness/synthetic-site-after.csv text/csv)
doomed_records=$(for _ in 1 2 3; do fixture POST /v1/roughness examples/roughness/synthetic-site.csv text/csv; done)
calibration_body="{\"before\": \"$before\", \"after\": \"$after\", \"between\": {\"wheel_passages\": 140400}, \"seeds\": [1]}"
calibration=$(fixture POST /v1/calibrations "$calibration_body" application/json)
doomed_calibration=$(fixture POST /v1/calibrations "$calibration_body" application/json)
# A study of two tunings × two pads (so that heat maps exist), one seed, one short iteration:
# its id operations (results, charts, events, cancel, delete) then have a real study to work on.
study_body='{"name": "schemathesis fixture", "base": {"iterations": 1}, "axes": [{"path": "track.tuning_hz", "values": [800, 1000]}, {"path": "track.pads", "values": ["soft", "stiff"]}], "seeds": 1}'
study=$(fixture POST /v1/studies "$study_body" application/json)
doomed_study=$(fixture POST /v1/studies "$study_body" application/json)
# An optimisation of four variables (so that every variable chart exists), one seed, two
# evaluations of one short iteration: its id operations (show, result, charts, cancel,
# delete) work on it; the doomed one is for DELETE (a 409 while it still runs).
optimisation_body='{"name": "schemathesis fixture", "base": {"iterations": 1, "passes_per_iteration": 1000, "track": {"damper": "lumped_mass"}}, "variables": [{"path": "track.tuning_hz", "min": 600, "max": 1200}, {"path": "track.lumped_mass_kg", "min": 6, "max": 30}, {"path": "contact_stiffness_n_per_m", "min": 1e9, "max": 2e9}, {"path": "passes_per_iteration", "min": 1000, "max": 2000}], "objective": {"metric": "peak_growth_per_pass", "direction": "minimise"}, "seeds": 1, "budget": 2}'
optimisation=$(fixture POST /v1/optimisations "$optimisation_body" application/json)
doomed_optimisation=$(fixture POST /v1/optimisations "$optimisation_body" application/json)
quoted() { printf '"%s", ' "$@" | sed 's/, $//'; }

# No crash cache and no example database: every run starts from the seed alone, and nothing
# is written into the repository. Warnings are shown, not failed on; there should be none:
# the request schemas are as tight as the validation (a study axis has one variant per field
# it may name, its values that field's own schema: tools/study_axes.py), the id operations
# draw real ids from the fixtures above, and the document's links carry created ids into the
# stateful phase. A generated roughness upload is negative data whatever its schema says (a
# record needs a constant step); the record operations work on the fixtures.
cat >"$work/schemathesis.toml" <<TOML
[cache]
enabled = false

# The stateful phase follows the document's own links only. Inferred links (from Location
# headers and from dependency analysis) led it from a generated job to that job's event
# stream, which lasts until the job ends: one fresh-clone run spent 92 s there (8 s on the
# next), a time set by what the generator drew, not by the service.
[phases.stateful.inference]
algorithms = []

# Negative data may be refused by its size before anything reads it: a body above the
# service's 256 KiB limit is a 413 whatever it holds (documented on every operation with a
# body). A per-path study axis of 1000 generated train lists is such a body.
[checks.negative_data_rejection]
expected-statuses = ["400", "401", "403", "404", "405", "406", "409", "413", "415", "422", "428", "429", "5xx"]

[dictionaries.jobs]
values = ["$job"]
[dictionaries.doomed_jobs]
values = [$(quoted $doomed_jobs)]
[dictionaries.records]
values = [$(quoted "$before" "$after")]
[dictionaries.before]
values = ["$before"]
[dictionaries.after]
values = ["$after"]
[dictionaries.doomed_records]
values = [$(quoted $doomed_records)]
[dictionaries.studies]
values = ["$study"]
[dictionaries.doomed_studies]
values = ["$doomed_study"]
[dictionaries.optimisations]
values = ["$optimisation"]
[dictionaries.doomed_optimisations]
values = ["$doomed_optimisation"]
[dictionaries.calibrations]
values = ["$calibration"]
[dictionaries.doomed_calibrations]
values = ["$doomed_calibration"]

[[operations]]
include-operation-id = "jobEvents"
parameters = { "path.id" = { dictionary = "jobs", probability = 0.95 } }

[[operations]]
include-operation-id = "deleteJob"
parameters = { "path.id" = { dictionary = "doomed_jobs", probability = 0.9 } }

[[operations]]
include-operation-id = ["getRoughness", "getRoughnessChart"]
parameters = { "path.id" = { dictionary = "records", probability = 0.9 } }

[[operations]]
include-operation-id = "deleteRoughness"
parameters = { "path.id" = { dictionary = "doomed_records", probability = 0.9 } }

# A study axis has one schema per job-spec field it may name (StudyAxis), so the coverage
# phase, which derives boundary and negative cases from every constraint of every branch,
# made 9 400 cases for this one operation (three times the rest of the run's time), nearly
# all of them the job spec's own boundaries again, which submitJob's coverage already
# tests field by field. The examples and fuzzing phases test it, positive and negative.
[[operations]]
include-operation-id = "submitStudy"
phases.coverage.enabled = false

[[operations]]
include-operation-id = ["getStudy", "studyEvents", "studyResults", "getStudyChart", "cancelStudy"]
parameters = { "path.id" = { dictionary = "studies", probability = 0.9 } }

[[operations]]
include-operation-id = "deleteStudy"
parameters = { "path.id" = { dictionary = "doomed_studies", probability = 0.9 } }

[[operations]]
include-operation-id = ["getOptimisation", "optimisationEvents", "optimisationResult", "getOptimisationChart", "cancelOptimisation", "optimisationPage"]
parameters = { "path.id" = { dictionary = "optimisations", probability = 0.9 } }

[[operations]]
include-operation-id = "deleteOptimisation"
parameters = { "path.id" = { dictionary = "doomed_optimisations", probability = 0.9 } }

[[operations]]
include-operation-id = ["getCalibration", "getCalibrationChart"]
parameters = { "path.id" = { dictionary = "calibrations", probability = 0.9 } }

[[operations]]
include-operation-id = "deleteCalibration"
parameters = { "path.id" = { dictionary = "doomed_calibrations", probability = 0.9 } }

# A calibration's records are ids of stored records: the examples and fuzzing phases draw them
# from the fixtures; the coverage phase (boundary and negative values of every field) takes no
# dictionary, so its calibrations named records that do not exist and were, rightly, all
# 422s, which schemathesis reports as a schema looser than the validation. The fields it
# would vary are the request's own (between, seeds), which the fuzzing phase covers,
# positive and negative.
[[operations]]
include-operation-id = "submitCalibration"
parameters = { "body.before" = { dictionary = "before", probability = 0.9 }, "body.after" = { dictionary = "after", probability = 0.9 } }
phases.coverage.enabled = false
TOML
status=0
"$VENV/bin/st" --config-file "$work/schemathesis.toml" run api/openapi.yaml --url "$url" \
    --checks "$CHECKS" --max-examples "$EXAMPLES" --seed "$SEED" --generation-database none \
    --request-timeout 35 --no-color --header "Authorization: Bearer $TOKEN" \
    --report json --report-json-path "$work/report.json" "$@" || status=$?

# Summary from the run report: passed = generated test cases without a failure or error;
# failed = unique failures plus errored test cases.
summary=$(python3 - "$work/report.json" <<'EOF'
import json, sys
try:
    r = json.load(open(sys.argv[1]))
    t = r["test_cases"]
    failed = t["unique_failures"] + t["errored"]
    print(f'{t["generated"] - t["with_failures"] - t["errored"]} passed, {failed} failed')
except Exception as e:  # no report: schemathesis could not run
    print(f"0 passed, 1 failed (no report: {e})")
EOF
)
echo "schemathesis: $summary"
if [ "$status" -ne 0 ]; then
    echo "schemathesis.sh: server log:" >&2
    tail -n 50 "$work/serve.log" >&2
    exit "$status"
fi
case "$summary" in
    *", 0 failed") ;;
    *) exit 1 ;;
esac
