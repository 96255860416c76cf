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
# and its 503s) applies as to anyone. The client waits at most 10 s for any response.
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

# No crash cache and no example database: every run starts from the seed alone, and nothing
# is written into the repository.
printf '[cache]\nenabled = false\n' >"$work/schemathesis.toml"
status=0
"$VENV/bin/st" --config-file "$work/schemathesis.toml" run api/openapi.yaml --url "$url" \
    --checks "$CHECKS" --max-examples "$EXAMPLES" --seed "$SEED" --generation-database none \
    --request-timeout 10 --no-color --header "Authorization: Bearer $TOKEN" \
    --report json --report-json-path "$work/report.json" || status=$?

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
