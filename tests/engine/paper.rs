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
    // Carter's and the paper's non-steady contact run in the report beside the default
    // (soft pads in --quick): their section, every model's rows and the damper line.
    assert!(
        report.contains("## Tangential contact: the default beside Carter's and the paper's model")
    );
    assert!(report.contains("| soft | lumped_mass | non-steady 2D |"));
    assert!(report.contains("| soft | none | quasi-steady |"));
    assert!(report.contains("| soft | none | linear 3D |"));
    assert!(report.contains("% non-steady 2D ("));
    let v: serde_json::Value = serde_json::from_str(&data).expect("data");
    let other: Vec<Vec<String>> = v["tracks"]
        .as_array()
        .expect("tracks")
        .iter()
        .filter_map(|t| t["other_contacts"].as_array())
        .filter(|o| !o.is_empty())
        .map(|o| {
            o.iter()
                .map(|c| c["model"].as_str().unwrap_or("").to_string())
                .collect()
        })
        .collect();
    assert_eq!(
        other,
        vec![vec!["quasi_steady".to_string(), "non_steady".to_string()]; 2],
        "quick: soft undamped and lumped carry the freight step under both other models"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
