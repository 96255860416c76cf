//! One track interface: `railwear receptance | decay | forces` take the same track options
//! and `--spec FILE` (a job specification, whose track they use); with `--spec` the command
//! line gives the same numbers, bit for bit, as the job's own routes, and with the options
//! the same as the canonical routes given the same fields.

use std::process::{Command, Output};

use serde_json::{Value, json};

use crate::helpers::TestApp;

fn railwear(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_railwear"))
        .args(args)
        .output()
        .expect("railwear runs")
}

fn json_of(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// A job on a track that is not the canonical one in several fields.
fn job() -> Value {
    json!({
        "name": "own track",
        "track": {
            "pads": "stiff",
            "damper": "lumped_mass",
            "tuning_hz": 800.0,
            "clip_length_m": 0.0,
            "rail": { "loss_factor": 0.03 }
        },
        "traffic": [{ "train": "regional", "share": 1.0 }],
        "iterations": 1,
        "passes_per_iteration": 1e4
    })
}

/// Without its wall-clock time (the one field two runs cannot share).
fn timeless(mut v: Value) -> Value {
    if let Some(o) = v.as_object_mut() {
        o.remove("elapsed_s");
    }
    v
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_command_line_computes_on_a_jobs_track_as_the_jobs_routes_do() {
    let app = TestApp::spawn().await;
    let dir = tempfile::tempdir().expect("dir");
    let spec = dir.path().join("job.json");
    std::fs::write(&spec, job().to_string()).expect("spec");
    let spec = spec.to_str().expect("utf-8");
    let id = app.submit_ok(&job()).await;

    // Receptance: `--spec` equals GET /v1/jobs/{id}/receptance, bit for bit.
    let (code, _, served) = app.get(&format!("/v1/jobs/{id}/receptance")).await;
    assert_eq!(code, 200, "{served}");
    let cli = json_of(&railwear(&["receptance", "--spec", spec]));
    assert_eq!(cli, served, "receptance --spec and the job's route differ");

    // Decay rate: `--spec` equals GET /v1/jobs/{id}/decay (the job's own rail loss factor,
    // 0.03, is the default of both).
    let (code, _, served) = app.get(&format!("/v1/jobs/{id}/decay")).await;
    assert_eq!(code, 200, "{served}");
    assert_eq!(served["rail_loss_factor"], 0.03, "{served}");
    let cli = json_of(&railwear(&["decay", "--spec", spec]));
    assert_eq!(cli, served, "decay --spec and the job's route differ");

    // The canonical track's options are the canonical routes' fields, with the same answer.
    let options = [
        "--pads",
        "stiff",
        "--damper",
        "lumped_mass",
        "--tuning-hz",
        "800",
        "--clip-length-m",
        "0",
    ];
    let (code, _, served) = app
        .get("/v1/receptance?pads=stiff&damper=lumped_mass&tuning_hz=800&clip_length_m=0")
        .await;
    assert_eq!(code, 200, "{served}");
    let cli = json_of(&railwear(&[&["receptance"][..], &options].concat()));
    assert_eq!(timeless(cli.clone()), timeless(served));
    // The job's track differs from that one only in its rail loss factor, which the direct
    // route's receptance sees: the curves differ, the frequencies do not.
    let (_, _, own) = app.get(&format!("/v1/jobs/{id}/receptance")).await;
    assert_eq!(own["frequency_hz"], cli["frequency_hz"]);
    assert_ne!(own["mid_span"], cli["mid_span"]);
    let (code, _, served) = app
        .get("/v1/decay?pads=stiff&damper=lumped_mass&tuning_hz=800&clip_length_m=0")
        .await;
    assert_eq!(code, 200, "{served}");
    let cli = json_of(&railwear(&[&["decay"][..], &options].concat()));
    assert_eq!(cli, served);
    // Forces take the same options (and `--spec`).
    let forces = json_of(&railwear(
        &[&["forces", "--train", "regional"][..], &options].concat(),
    ));
    assert_eq!(
        (forces["pads"].as_str(), forces["damper"].as_str()),
        (Some("stiff"), Some("lumped_mass"))
    );
    let own = json_of(&railwear(&[
        "forces", "--train", "regional", "--spec", spec,
    ]));
    assert_ne!(own["force_level_db"], forces["force_level_db"]);

    // Bad options: exit status 2 and the option named.
    for (args, named) in [
        (
            vec!["receptance", "--spec", spec, "--pads", "soft"],
            "--pads",
        ),
        (
            vec!["decay", "--tuning-hz", "50", "--damper", "lumped_mass"],
            "--tuning-hz",
        ),
        (
            vec!["forces", "--tuning-hz", "50", "--damper", "lumped_mass"],
            "--tuning-hz",
        ),
        (
            vec![
                "receptance",
                "--clip-length-m",
                "2",
                "--damper",
                "lumped_mass",
            ],
            "--clip-length-m",
        ),
        (
            vec!["receptance", "--spec", "no-such-file.json"],
            "no-such-file.json",
        ),
    ] {
        let out = railwear(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(named), "{args:?}: {stderr}");
    }
    let (code, _, problem) = app
        .get("/v1/receptance?damper=lumped_mass&clip_length_m=2")
        .await;
    assert_eq!(
        (code, problem["field"].as_str()),
        (422, Some("clip_length_m"))
    );
    app.stop().await;
}
