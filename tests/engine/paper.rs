//! `railwear paper --quick`: every figure is written as SVG (with a title) and JSON, and
//! REPORT.md carries the claim table. Release mode (`cargo test --release`); the run time is
//! printed, not asserted (speed belongs in benches).

use std::path::PathBuf;
use std::time::Instant;

fn temp_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railwear-paper-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn quick_paper_run_writes_figures_data_and_the_claim_table() {
    let dir = temp_dir();
    let start = Instant::now();
    let generated = railwear::report::generate(&dir, true).expect("paper --quick");
    let elapsed = start.elapsed().as_secs_f64();
    println!(
        "paper --quick: {} files in {elapsed:.1} s",
        generated.files.len()
    );

    let expected = [
        "fig05_elastomer",
        "fig06_receptance",
        "fig07_forces_soft",
        "fig08_forces_stiff",
        "fig10_growth_undamped",
        "fig11_growth_freight_dampers",
        "fig12_roughness_freight",
        "fig13_bay_profile",
        "fig14_growth_mixed",
        "fig15_roughness_mixed",
        "fig16_evolution_bands",
        "fig17_evolution_spectra",
    ];
    for name in expected {
        let svg = std::fs::read_to_string(dir.join(format!("{name}.svg"))).expect("svg");
        assert!(
            svg.trim_start().starts_with("<svg") || svg.trim_start().starts_with("<?xml"),
            "{name}: not SVG"
        );
        assert!(
            svg.trim_end().ends_with("</svg>"),
            "{name}: unterminated SVG"
        );
        assert!(svg.contains("<text"), "{name}: no text");
        assert!(
            svg.contains("Fig. ") || svg.contains("Beyond the paper"),
            "{name}: no title"
        );
        assert_eq!(svg.matches("<svg").count(), 1, "{name}");
        let json = std::fs::read_to_string(dir.join(format!("{name}.json"))).expect("json");
        let v: serde_json::Value = serde_json::from_str(&json).expect("json parses");
        assert!(
            v["panels"].as_array().is_some_and(|p| !p.is_empty()),
            "{name}: no panels"
        );
    }
    let data = std::fs::read_to_string(dir.join("paper_data.json")).expect("data");
    let _: serde_json::Value = serde_json::from_str(&data).expect("data parses");

    let report = std::fs::read_to_string(dir.join("REPORT.md")).expect("report");
    assert!(report.contains("## Claim table"));
    assert!(report.contains("| # | where | paper | this model | verdict | basis | reason |"));
    // The tally counts tested claims only; by-construction and beyond-the-paper ones apart.
    assert!(report.contains("tested claims of the paper"));
    assert!(report.contains("## Beyond the paper"));
    assert!(report.contains("| by construction |"));
    let rows = report
        .lines()
        .filter(|l| {
            l.contains("| **agree**")
                || l.contains("| **partly**")
                || l.contains("| **disagree**")
                || l.contains("| **within scatter**")
        })
        .count();
    assert!(rows >= 10, "only {rows} judged claims");
    assert!(report.contains("Parameter choices"));
    assert!(report.contains("Run time"));
    assert!(report.contains("roughness seeds"), "no seed ensemble");
    assert!(
        report.contains("quasi-steady"),
        "choices table lacks the wear-model flag"
    );
    assert!(!report.contains("engine_vs_combination"));
    // The paper's non-steady contact runs in the report beside the default (soft pads in
    // --quick): its section, both models' rows and the damper line under each.
    assert!(
        report.contains("## Tangential contact: the paper's non-steady model beside the default")
    );
    assert!(report.contains("| soft | lumped_mass | non-steady |"));
    assert!(report.contains("| soft | none | quasi-steady |"));
    assert!(report.contains("% non-steady ("));
    let v: serde_json::Value = serde_json::from_str(&data).expect("data");
    let ns = v["tracks"]
        .as_array()
        .expect("tracks")
        .iter()
        .filter(|t| t["non_steady_freight"].is_object())
        .count();
    assert_eq!(
        ns, 2,
        "quick: soft undamped and lumped carry the non-steady freight step"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
