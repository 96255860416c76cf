//! `railwear paper`: the seed paper (Croft, Jones & Thompson) recomputed figure by figure,
//! drawn as SVG, stored as JSON, and compared claim by claim in `REPORT.md`.
//!
//! One physics route: everything is computed through the engine. Each track (pads × damper
//! design) gets one shared `TrackContext`, used for its receptance and for every case on it;
//! a single-train case is one `Engine::step` of a one-train scenario (share 1, one iteration
//! of 2e5 wheel passages), the mixed-traffic cases are engine steps of the 44/22/34 mix. Every
//! roughness-dependent case runs over a seed ensemble, and the claims are judged over it
//! ([`claims`]). Independent tracks run on two threads.

pub mod claims;
pub mod compute;
mod figures;
mod files;
mod markdown;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

pub use files::ReportError;

pub use compute::{
    FULL_SEEDS, PAPER_PASSES, PaperData, QUICK_SEEDS, compute, mixed_step, paper_scenario,
    paper_step, track_context,
};

/// Options of `railwear paper`.
#[derive(clap::Args, Debug, Clone)]
pub struct PaperArgs {
    /// Output directory (created if missing): REPORT.md, one SVG and one JSON per figure.
    #[arg(long)]
    pub out: PathBuf,
    /// Fewer cases and passages (soft pads only for the damper variants, a short evolution):
    /// under a minute, for tests.
    #[arg(long)]
    pub quick: bool,
}

/// What a generation run produced.
#[derive(Debug, Clone)]
pub struct Generated {
    /// Files written (relative to the output directory).
    pub files: Vec<String>,
    /// Wall-clock time of the whole run, s.
    pub elapsed_s: f64,
}

/// Computes everything, writes the JSON data, the SVG figures and `REPORT.md` into `out`.
pub fn generate(out: &Path, quick: bool) -> Result<Generated, ReportError> {
    let start = Instant::now();
    std::fs::create_dir_all(out).map_err(|source| ReportError::Io {
        path: out.to_path_buf(),
        source,
    })?;
    let data = compute(quick).map_err(ReportError::Compute)?;
    let mut files = figures::write_all(out, &data)?;
    let elapsed_s = start.elapsed().as_secs_f64();
    files.push(markdown::write(out, &data, elapsed_s, &files)?);
    Ok(Generated { files, elapsed_s })
}

/// Entry point of `railwear paper`.
pub fn run(args: PaperArgs) -> ExitCode {
    match generate(&args.out, args.quick) {
        Ok(g) => {
            println!(
                "railwear paper: wrote {} files to {} in {:.1} s",
                g.files.len(),
                args.out.display(),
                g.elapsed_s
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("railwear: {e}");
            ExitCode::FAILURE
        }
    }
}
