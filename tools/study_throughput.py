#!/usr/bin/env python3
"""Wall time of one study through `railwear study` and through `railwear serve --workers N`.

For each of ROUNDS rounds: the CLI run (`railwear study SPEC --out TMP`), then a fresh service
on a temporary SQLite file, the same study POSTed to /v1/studies and polled every 100 ms until
it ends (timed from the POST to the terminal status), then its results fetched (retried on a
503 while the track facts are computed; timed from the POST too).
Prints every round and the medians. The release binary must be built (`cargo build --release`).

    python3 tools/study_throughput.py [SPEC] [--rounds 3] [--workers 2]

Default SPEC: examples/studies/damper-tuning.json (the committed mixed-traffic tuning study).
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")), "release", "railwear")


def cli_round(spec):
    with tempfile.TemporaryDirectory() as out:
        t = time.monotonic()
        subprocess.run([BIN, "study", spec, "--out", out], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        return time.monotonic() - t


def request(url, method="GET", body=None):
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.load(r)


def service_round(spec, workers):
    with tempfile.TemporaryDirectory() as work:
        log = open(os.path.join(work, "serve.log"), "w+")
        server = subprocess.Popen(
            [BIN, "serve", "--db", f"sqlite://{work}/s.db", "--bind", "127.0.0.1:0",
             "--workers", str(workers), "--log", "warn"],
            stdout=log, stderr=log)
        try:
            url = None
            for _ in range(300):
                log.seek(0)
                m = re.search(r"listening on (http://[0-9.:]+)", log.read())
                if m:
                    url = m.group(1)
                    break
                time.sleep(0.1)
            if url is None:
                raise RuntimeError("the service did not start")
            body = json.load(open(spec))
            t = time.monotonic()
            study = request(url + "/v1/studies", "POST", body)
            while True:
                s = request(f"{url}/v1/studies/{study['id']}")
                if s["status"] in ("succeeded", "failed", "cancelled"):
                    break
                time.sleep(0.1)
            wall = time.monotonic() - t
            if s["status"] != "succeeded":
                raise RuntimeError(f"study ended {s['status']}")
            # The results (the track facts of every point are computed on the first request;
            # a 503 with Retry-After while they are).
            while True:
                try:
                    request(f"{url}/v1/studies/{study['id']}/results")
                    break
                except urllib.error.HTTPError as e:
                    if e.code != 503:
                        raise
                    time.sleep(float(e.headers.get("Retry-After", "1")))
            return wall, time.monotonic() - t
        finally:
            server.terminate()
            server.wait()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("spec", nargs="?", default=os.path.join(ROOT, "examples/studies/damper-tuning.json"))
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--workers", type=int, default=2)
    a = p.parse_args()
    cli, svc, res = [], [], []
    for r in range(a.rounds):
        cli.append(cli_round(a.spec))
        print(f"round {r + 1}: cli {cli[-1]:.1f} s (results written)", flush=True)
        done, results = service_round(a.spec, a.workers)
        svc.append(done)
        res.append(results)
        print(f"round {r + 1}: serve --workers {a.workers}: study done {done:.1f} s, "
              f"results {results:.1f} s", flush=True)
    mc, ms, mr = statistics.median(cli), statistics.median(svc), statistics.median(res)
    print(f"median: cli {mc:.1f} s; serve: done {ms:.1f} s ({ms / mc:.3f}x), "
          f"results {mr:.1f} s ({mr / mc:.3f}x)")


if __name__ == "__main__":
    sys.exit(main())
