//! What a committed result was made with, written beside it so that a document quoting it can
//! name it: the railwear version and the git commit of the checkout the command ran in
//! (`provenance.json` of `railwear study --out` and `railwear optimise --out`, with the spec as
//! run and its base job spec with every default; `made_with` of the paper report). The docs
//! test (`tests/engine/docs.rs`) renders each study document's setup block from it.
//!
//! The commit is read from the checkout at run time (`git rev-parse HEAD`), not compiled into
//! the binary: a build-time commit would recompile the library at every commit. So it names
//! the binary's source only when the binary was built from that checkout, as with
//! `cargo run --release -- study …`.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The version and commit a result was made with.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MadeWith {
    /// The crate version (`CARGO_PKG_VERSION`).
    pub railwear: String,
    /// `git rev-parse HEAD` in the working directory; `None` outside a git checkout or
    /// without git.
    pub commit: Option<String>,
    /// Whether `src/`, `Cargo.toml` or `Cargo.lock` differed from that commit when the
    /// command started (the sources of the numbers; documents and results do not count);
    /// `None` without a commit.
    pub uncommitted_source: Option<bool>,
}

impl MadeWith {
    /// The version and the commit of the checkout in the working directory, now.
    pub fn here() -> Self {
        let git = |args: &[&str]| {
            std::process::Command::new("git")
                .args(args)
                .stderr(std::process::Stdio::null())
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        };
        let commit = git(&["rev-parse", "HEAD"]).filter(|c| !c.is_empty());
        let uncommitted_source = commit.as_ref().and_then(|_| {
            git(&[
                "status",
                "--porcelain",
                "--untracked-files=no",
                "--",
                ":/src",
                ":/Cargo.toml",
                ":/Cargo.lock",
            ])
            .map(|s| !s.is_empty())
        });
        Self {
            railwear: env!("CARGO_PKG_VERSION").to_string(),
            commit,
            uncommitted_source,
        }
    }

    /// "railwear 0.1.0 at commit 0123456789ab" (the commit's first 12 digits), with
    /// "(and uncommitted changes to its sources)" where they differed, or "(no git commit)".
    pub fn describe(&self) -> String {
        match &self.commit {
            Some(c) => format!(
                "railwear {} at commit {}{}",
                self.railwear,
                &c[..c.len().min(12)],
                if self.uncommitted_source == Some(true) {
                    " (and uncommitted changes to its sources)"
                } else {
                    ""
                }
            ),
            None => format!("railwear {} (no git commit)", self.railwear),
        }
    }
}

/// The record written beside the results of a study or an optimisation.
#[derive(Clone, Debug, Serialize)]
pub struct Provenance {
    /// `study` or `optimise`.
    pub command: &'static str,
    /// The spec as run: the study or optimisation spec, its seeds as a list.
    pub spec: Value,
    /// Its base job spec with every default filled in (what each point varies from: the
    /// traffic, the model choices, the passages).
    pub base: Value,
    /// The version and commit.
    pub made_with: MadeWith,
}
