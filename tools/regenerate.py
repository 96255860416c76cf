#!/usr/bin/env python3
"""Regenerate every committed result from its own provenance, with today's defaults.

Every study and optimisation committed under docs/ carries the specification it was run from
(`provenance.json`, written by `railwear study|optimise --out`); a trade-off carries the
optimisation it was drawn from (`tradeoff-provenance.json`). This script runs each again
with the release binary into the same directory, so a change of a default (the contact model,
the clip model) reaches every committed result in one command, and writes a log of what ran
and how long it took.

With `--contact quasi_steady` (or `both`) each study and optimisation is also run with
`base.wear.tangential = "quasi_steady"` into a `carter/` directory beside its results: the
quasi-steady Carter counterpart every design answer is stated against (docs/model.md §7.7).
A `carter/` directory is never itself a source.

After the results: the paper report (`railwear paper --out docs/paper`) and the contact
growth table (`tools/contact_growth.py`) unless `--skip-extras`. Then bless the generated
tables (`RAILWEAR_BLESS_DOCS=1 cargo test --release --test engine docs::`) and re-read the
prose that quotes them (docs/figures.json).

Usage: python3 tools/regenerate.py [--bin BIN] [--only SUBSTR]... [--contact default|quasi_steady|both]
                                   [--threads N] [--skip-extras] [--dry-run] [--log FILE]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def sources(only):
    """(directory, provenance) of every committed result under docs/, trade-offs last."""
    found, tradeoffs = [], []
    for top, dirs, files in os.walk(os.path.join(ROOT, "docs")):
        dirs[:] = sorted(d for d in dirs if d != "carter")
        rel = os.path.relpath(top, ROOT)
        if only and not any(s in rel for s in only):
            continue
        if "provenance.json" in files:
            with open(os.path.join(top, "provenance.json")) as f:
                found.append((rel, json.load(f)))
        if "tradeoff-provenance.json" in files:
            with open(os.path.join(top, "tradeoff-provenance.json")) as f:
                tradeoffs.append((rel, json.load(f)))
    return found, tradeoffs


def with_carter(spec):
    """The spec with its base's tangential contact set to quasi-steady Carter."""
    spec = json.loads(json.dumps(spec))
    base = spec.setdefault("base", {})
    base.setdefault("wear", {})["tangential"] = "quasi_steady"
    name = spec.get("name")
    suffix = " (quasi-steady Carter)"
    if isinstance(name, str) and "quasi-steady Carter" not in name:
        # A name holds at most 200 characters (engine::spec::MAX_NAME_CHARS); the runs'
        # names are shortened by the engine itself (engine::study::expand::run_name).
        room = 200
        if len(name) + len(suffix) > room:
            name = name[: room - len(suffix) - 1].rstrip() + "…"
        spec["name"] = name + suffix
    return spec


def run(cmd, log, dry):
    print("$ " + " ".join(cmd), flush=True)
    if dry:
        return 0.0
    t = time.monotonic()
    subprocess.run(cmd, cwd=ROOT, check=True)
    took = time.monotonic() - t
    log.write(json.dumps({"cmd": cmd, "seconds": round(took, 1)}) + "\n")
    log.flush()
    return took


def run_tradeoff(rel, prov, carter, bin_, log, dry):
    """The trade-off of `rel` from its optimisation (in `carter/` for the Carter copy)."""
    spec = prov.get("spec", {})
    result = spec.get("result")
    metric = spec.get("metric")
    if not result or not metric:
        print(f"skip {rel}: no result or metric", file=sys.stderr)
        return 0.0
    src, out = result, rel
    if carter:
        src = os.path.join(os.path.dirname(result), "carter", os.path.basename(result))
        out = os.path.join(rel, "carter")
    return run([bin_, "tradeoff", src, "--metric", metric, "--out", out], log, dry)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.path.join(ROOT, "target/release/railwear"))
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("--contact", choices=["default", "quasi_steady", "both"], default="both")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--skip-extras", action="store_true")
    ap.add_argument("--dry-run", action="store_true")
    ap.add_argument("--log", default=os.path.join(ROOT, "target/regenerate.log"))
    a = ap.parse_args()
    found, tradeoffs = sources(a.only)
    models = {"default": [False], "quasi_steady": [True], "both": [False, True]}[a.contact]
    total = 0.0
    os.makedirs(os.path.dirname(a.log), exist_ok=True)
    with open(a.log, "a") as log, tempfile.TemporaryDirectory() as tmp:
        for rel, prov in found:
            command = prov.get("command")
            if command not in ("study", "optimise"):
                print(f"skip {rel}: command {command!r}", file=sys.stderr)
                continue
            for carter in models:
                spec = with_carter(prov["spec"]) if carter else prov["spec"]
                out = os.path.join(rel, "carter") if carter else rel
                path = os.path.join(tmp, "spec.json")
                with open(path, "w") as f:
                    json.dump(spec, f, indent=2)
                total += run([a.bin, command, path, "--out", out, "--threads",
                              str(a.threads), "--quiet"], log, a.dry_run)
                # A trade-off drawn from this optimisation, at once: a run stopped part way
                # leaves no optimisation without its trade-off.
                for trel, tprov in tradeoffs:
                    if trel == rel:
                        total += run_tradeoff(trel, tprov, carter, a.bin, log, a.dry_run)
        # A trade-off kept apart from its optimisation's directory: after every source.
        for trel, tprov in tradeoffs:
            if not any(rel == trel for rel, _ in found):
                for carter in models:
                    total += run_tradeoff(trel, tprov, carter, a.bin, log, a.dry_run)
        if not a.skip_extras and not a.only:
            total += run([a.bin, "paper", "--out", "docs/paper"], log, a.dry_run)
            total += run([sys.executable, "tools/contact_growth.py", a.bin], log, a.dry_run)
    print(f"regenerated in {total:.0f} s; log {a.log}")


if __name__ == "__main__":
    main()
