//! The report's files: its error and the writers that name the file on failure.

use std::path::{Path, PathBuf};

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
