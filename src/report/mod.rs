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
mod compute;
mod figures;
mod markdown;

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

pub use compute::{
    FULL_SEEDS, MIX, PAPER_PASSES, PaperData, QUICK_SEEDS, compute, mixed_step, paper_scenario,
    track_context,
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

/// Why the paper reproduction failed.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A computation failed.
    #[error("{0}")]
    Compute(String),
    /// A file could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// Cause.
        source: std::io::Error,
    },
    /// A figure could not be drawn.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The SVG file.
        path: PathBuf,
        /// Cause.
        message: String,
    },
}

/// Writes `bytes` to `path`, reporting the path on failure.
pub(crate) fn write_file(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    std::fs::write(path, bytes).map_err(|source| ReportError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Serialises `value` as pretty JSON into `dir/name`.
pub(crate) fn write_json<T: serde::Serialize>(
    dir: &Path,
    name: &str,
    value: &T,
) -> Result<(), ReportError> {
    let path = dir.join(name);
    let text = serde_json::to_string_pretty(value).map_err(|e| ReportError::Io {
        path: path.clone(),
        source: std::io::Error::other(e),
    })?;
    write_file(&path, text.as_bytes())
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
