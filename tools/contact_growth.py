#!/usr/bin/env python3
"""Growth spectra of the three trains under both options of one model choice (docs/model.md).

Runs `railwear run` (one iteration of 1e5 passages, one train at a time) for every train,
pad stiffness, damper (none, lumped_mass), option of the choice and seed 1..5, two runs at a
time, and writes the per-band growth rates, their means over the seeds and the paired (same
seed) ratio second option / first option per band (mean and sd over the seeds) to OUT
(JSON), printing a table. Choices:

- `contact` (default): wear.tangential quasi_steady, non_steady (the paper's 2D march, §7.5)
  and linear_3d (the default, §7.7), default OUT docs/contact-model/growth.json; the paired
  ratios are of each later option to the first (`paired_ratio_*` of the second, as before;
  `paired_ratio_by_model` of every one);
- `rail_loss`: track.rail.loss_model stiffness_proportional vs constant (§1.4),
  default OUT docs/rail-loss/growth.json.

Usage: python3 tools/contact_growth.py [--choice contact|rail_loss] [BIN] [OUT]
(BIN defaults to target/release/railwear).

The tables of docs/model.md that quote OUT (§7.5: the growth per band and the damper verdict;
§1.4: the ratio range) are not copied from what this prints: the docs test
(tests/engine/docs.rs) renders them from the committed OUT and fails where the document
differs. After a new OUT, `RAILWEAR_BLESS_DOCS=1 cargo test --release --test engine docs::`
writes the generated tables; the figures quoted in prose (docs/figures.json) must be edited.
"""
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import tempfile

ARGS = sys.argv[1:]
CHOICE = "contact"
if ARGS[:1] == ["--choice"]:
    CHOICE, ARGS = ARGS[1], ARGS[2:]
# choice → (spec section path, field, [first option, second option], default output)
CHOICES = {
    "contact": (["wear"], "tangential", ["quasi_steady", "non_steady", "linear_3d"],
                "docs/contact-model/growth.json"),
    "rail_loss": (["track", "rail"], "loss_model", ["stiffness_proportional", "constant"],
                  "docs/rail-loss/growth.json"),
}
SECTION, FIELD, MODELS, DEFAULT_OUT = CHOICES[CHOICE]
BIN = ARGS[0] if len(ARGS) > 0 else "target/release/railwear"
OUT = ARGS[1] if len(ARGS) > 1 else DEFAULT_OUT
TRAINS = ["freight", "regional", "ice"]
PADS = ["soft", "stiff"]
DAMPERS = ["none", "lumped_mass"]
SEEDS = [1, 2, 3, 4, 5]
BANDS = [0.08, 0.063, 0.05, 0.04, 0.0315, 0.025, 0.02, 0.016, 0.0125]


def run(case):
    train, pads, damper, model, seed = case
    spec = {
        "traffic": [{"train": train, "share": 1}],
        "track": {"pads": pads, "damper": damper},
        "iterations": 1,
        "passes_per_iteration": 100000,
        "initial_roughness": {"seed": seed},
    }
    section = spec
    for key in SECTION:
        section = section.setdefault(key, {})
    section[FIELD] = model
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "spec.json")
        out = os.path.join(d, "out.json")
        with open(path, "w") as f:
            json.dump(spec, f)
        subprocess.run([BIN, "run", path, "--quiet", "--threads", "1", "--out", out],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            result = json.load(f)
    centres = result["band_centre_m"]
    growth = result["iterations"][0]["growth_rate_per_pass"]
    by_band = {}
    for b in BANDS:
        i = min(range(len(centres)), key=lambda k: abs(centres[k] - b))
        by_band[str(b)] = growth[i]
    return case, by_band


def main():
    cases = [(t, p, d, m, s) for t in TRAINS for p in PADS for d in DAMPERS for m in MODELS
             for s in SEEDS]
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for case, by_band in pool.map(run, cases):
            results["/".join(map(str, case))] = by_band
    summary = []
    for t in TRAINS:
        for p in PADS:
            for d in DAMPERS:
                row = {"train": t, "pads": p, "damper": d, "bands_m": BANDS}
                for m in MODELS:
                    row[m + "_mean_per_pass"] = [
                        statistics.mean(results[f"{t}/{p}/{d}/{m}/{s}"][str(b)] for s in SEEDS)
                        for b in BANDS]
                ratios = [[results[f"{t}/{p}/{d}/{MODELS[1]}/{s}"][str(b)]
                           / results[f"{t}/{p}/{d}/{MODELS[0]}/{s}"][str(b)] for s in SEEDS]
                          for b in BANDS]
                row["paired_ratio_mean"] = [statistics.mean(r) for r in ratios]
                row["paired_ratio_sd"] = [statistics.stdev(r) for r in ratios]
                row["paired_ratio_by_model"] = {}
                for m in MODELS[1:]:
                    rs = [[results[f"{t}/{p}/{d}/{m}/{s}"][str(b)]
                           / results[f"{t}/{p}/{d}/{MODELS[0]}/{s}"][str(b)] for s in SEEDS]
                          for b in BANDS]
                    row["paired_ratio_by_model"][m] = {
                        "mean": [statistics.mean(r) for r in rs],
                        "sd": [statistics.stdev(r) for r in rs]}
                row["peak_band_m"] = {
                    m: BANDS[max(range(len(BANDS)), key=lambda i: row[m + "_mean_per_pass"][i])]
                    for m in MODELS}
                summary.append(row)
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump({"runs": results, "summary": summary}, f, indent=1)
    for row in summary:
        peaks = " / ".join(str(row["peak_band_m"][m]) for m in MODELS)
        print(f"{row['train']:8} {row['pads']:5} {row['damper']:11} peak {peaks} m")
        for m in MODELS:
            vals = " ".join(f"{v * 1e7:6.2f}" for v in row[m + "_mean_per_pass"])
            print(f"   {m:22} {vals}")
        ratio = " ".join(f"{m:4.2f}±{sd:4.2f}" for m, sd in
                         zip(row["paired_ratio_mean"], row["paired_ratio_sd"]))
        print(f"   {'paired ratio':22} {ratio}")


if __name__ == "__main__":
    main()
