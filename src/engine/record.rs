//! A measured roughness record as a text file (CSV or TSV) → a uniformly sampled
//! [`Profile`], with every failure naming its line and column (1-based).
//!
//! Accepted form (documented in `docs/measured.md`):
//! - UTF-8 text, at most [`MAX_RECORD_BYTES`] bytes (8 MiB: a 100 m record every 0.5 mm is
//!   about 4 MB).
//! - Lines starting with `#` and blank lines are ignored anywhere.
//! - The first other line is the header of exactly two columns, separated by a tab, a
//!   semicolon or a comma (the first of these found in the header is the separator for the
//!   whole file): the distance, then the displacement (rail surface height). Each names its
//!   unit, as `name_unit`, `name [unit]` or `name (unit)`: distance `m` or `mm`;
//!   displacement `m`, `mm`, `um`, `µm` (micro sign or Greek mu) or `nm`. Names are free
//!   text (`distance_m`, `x [mm]`, `z (µm)`, `displacement_um`, …).
//! - Then one sample per line: two numbers. With a tab or semicolon separator a decimal comma
//!   is accepted (`0,5`).
//! - The distance increases strictly with a constant step: every step must lie within ±10 % of
//!   the first step; a step over 1.5 times it is a gap, anything else outside the band is an
//!   irregular step. The step must be from 0.01 mm to 5 mm.
//!
//! The record becomes a [`Profile`] with x0 the first distance, dx the mean step
//! (last − first)/(n − 1), heights in m. Whether it is long enough is decided by the
//! processing parameters ([`ProcessingParams::min_record_m`]), checked here too so that the
//! error names the last line.

use serde::Serialize;

use super::spec::{MeasuredData, MeasuredMode, PROFILE_DX_M};
use crate::physics::bands::ISO3095_LIMIT_DB;
use crate::physics::measured::{
    BandSpectrum, MeasuredError, Processed, ProcessingParams, SpikeReport, process,
};
use crate::physics::profile::Profile;

/// Largest accepted record file, bytes (8 MiB).
pub const MAX_RECORD_BYTES: usize = 8 * 1024 * 1024;

/// Smallest and largest accepted sample spacing, m.
pub const SPACING_RANGE_M: (f64, f64) = (1e-5, 5e-3);

/// A bad record file: where (1-based line and column; column 0 when the whole line is meant)
/// and what.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}, column {column}: {kind}")]
pub struct RecordError {
    /// Line, 1-based.
    pub line: usize,
    /// Column (field), 1-based.
    pub column: usize,
    /// What is wrong.
    pub kind: RecordErrorKind,
}

/// The classes of bad record files.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordErrorKind {
    /// The file is larger than [`MAX_RECORD_BYTES`] (the line where the limit is crossed).
    #[error("the file is {bytes} bytes, more than the limit of {limit} bytes (8 MiB)")]
    TooLarge {
        /// File size, bytes.
        bytes: usize,
        /// The limit, bytes.
        limit: usize,
    },
    /// The file is not UTF-8 text.
    #[error("not UTF-8 text")]
    NotText,
    /// No header line.
    #[error("no header line: expected e.g. `distance_m,displacement_um`")]
    MissingHeader,
    /// A line has another number of fields than two.
    #[error("expected 2 fields (distance, displacement) separated by {separator:?}, found {found}")]
    FieldCount {
        /// Fields found.
        found: usize,
        /// The file's separator.
        separator: char,
    },
    /// A header cell names no unit.
    #[error("the {quantity} column {header:?} names no unit: write e.g. {example}")]
    MissingUnit {
        /// `distance` or `displacement`.
        quantity: &'static str,
        /// The header cell.
        header: String,
        /// An accepted form.
        example: &'static str,
    },
    /// A header cell names a unit that is not accepted.
    #[error("the {quantity} column {header:?} has unit {unit:?}; allowed: {allowed}")]
    WrongUnit {
        /// `distance` or `displacement`.
        quantity: &'static str,
        /// The header cell.
        header: String,
        /// The unit found.
        unit: String,
        /// Allowed units.
        allowed: &'static str,
    },
    /// A value is not a number.
    #[error("{text:?} is not a number")]
    NotANumber {
        /// The text.
        text: String,
    },
    /// A value is a number but not finite.
    #[error("{text:?} is not a finite number")]
    NotFinite {
        /// The text.
        text: String,
    },
    /// The distance does not increase.
    #[error("distance {x_m} m does not increase (previous {previous_m} m)")]
    NonIncreasing {
        /// This distance, m.
        x_m: f64,
        /// The previous one, m.
        previous_m: f64,
    },
    /// A step over 1.5 times the record's step.
    #[error("gap: step {step_m} m after {previous_m} m, the record's step is {expected_m} m")]
    Gap {
        /// This step, m.
        step_m: f64,
        /// Distance before the gap, m.
        previous_m: f64,
        /// The record's step, m.
        expected_m: f64,
    },
    /// A step outside ±10 % of the record's step (but not a gap).
    #[error("irregular step {step_m} m, the record's step is {expected_m} m (±10 % allowed)")]
    IrregularStep {
        /// This step, m.
        step_m: f64,
        /// The record's step, m.
        expected_m: f64,
    },
    /// The step is outside [`SPACING_RANGE_M`].
    #[error("sample step {step_m} m is outside 1e-5 to 5e-3 m")]
    Spacing {
        /// The step, m.
        step_m: f64,
    },
    /// The record is too short for the processing asked for.
    #[error(
        "the record is {length_m:.4} m long; the longest band asked for ({longest_band_m} m) \
         needs at least {needed_m:.4} m"
    )]
    TooShort {
        /// Length, m.
        length_m: f64,
        /// Least length, m.
        needed_m: f64,
        /// The longest band asked for, m.
        longest_band_m: f64,
    },
}

fn fail(line: usize, column: usize, kind: RecordErrorKind) -> RecordError {
    RecordError { line, column, kind }
}

/// Unit of the distance column → metres per unit.
fn distance_unit(u: &str) -> Option<f64> {
    match u {
        "m" => Some(1.0),
        "mm" => Some(1e-3),
        _ => None,
    }
}

/// Unit of the displacement column → metres per unit.
fn displacement_unit(u: &str) -> Option<f64> {
    match u {
        "m" => Some(1.0),
        "mm" => Some(1e-3),
        "um" | "µm" | "μm" => Some(1e-6),
        "nm" => Some(1e-9),
        _ => None,
    }
}

/// The unit of a header cell: the text in `[…]` or `(…)`, else after the last `_`.
fn unit_of(cell: &str) -> Option<String> {
    let c = cell.trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(a), Some(b)) = (c.find(open), c.rfind(close))
            && b > a
        {
            return Some(c[a + open.len_utf8()..b].trim().to_string());
        }
    }
    c.rfind('_').map(|i| c[i + 1..].trim().to_string())
}

/// Parses one header cell into metres per unit.
fn header_unit(
    cell: &str,
    line: usize,
    column: usize,
    quantity: &'static str,
) -> Result<f64, RecordError> {
    let (parse, allowed, example): (fn(&str) -> Option<f64>, _, _) = if column == 1 {
        (distance_unit, "m, mm", "`distance_m` or `x [mm]`")
    } else {
        (
            displacement_unit,
            "m, mm, um, µm, nm",
            "`displacement_um` or `z [µm]`",
        )
    };
    let Some(unit) = unit_of(cell) else {
        return Err(fail(
            line,
            column,
            RecordErrorKind::MissingUnit {
                quantity,
                header: cell.trim().to_string(),
                example,
            },
        ));
    };
    parse(&unit).ok_or_else(|| {
        fail(
            line,
            column,
            RecordErrorKind::WrongUnit {
                quantity,
                header: cell.trim().to_string(),
                unit,
                allowed,
            },
        )
    })
}

fn number(text: &str, decimal_comma: bool, line: usize, column: usize) -> Result<f64, RecordError> {
    let t = text.trim();
    let owned;
    let t = if decimal_comma && t.contains(',') {
        owned = t.replace(',', ".");
        owned.as_str()
    } else {
        t
    };
    let v: f64 = t.parse().map_err(|_| {
        fail(
            line,
            column,
            RecordErrorKind::NotANumber {
                text: text.trim().to_string(),
            },
        )
    })?;
    if !v.is_finite() {
        return Err(fail(
            line,
            column,
            RecordErrorKind::NotFinite {
                text: text.trim().to_string(),
            },
        ));
    }
    Ok(v)
}

/// 1-based line number of byte offset `at` in `bytes`.
fn line_at(bytes: &[u8], at: usize) -> usize {
    1 + bytes[..at.min(bytes.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
}

/// Parses a record file (module docs) into a uniformly sampled profile, checking that it is
/// long enough for `params` ([`ProcessingParams::min_record_m`]).
pub fn parse_record(bytes: &[u8], params: &ProcessingParams) -> Result<Profile, RecordError> {
    if bytes.len() > MAX_RECORD_BYTES {
        return Err(fail(
            line_at(bytes, MAX_RECORD_BYTES),
            1,
            RecordErrorKind::TooLarge {
                bytes: bytes.len(),
                limit: MAX_RECORD_BYTES,
            },
        ));
    }
    let text = std::str::from_utf8(bytes)
        .map_err(|e| fail(line_at(bytes, e.valid_up_to()), 1, RecordErrorKind::NotText))?;
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((header_line, header)) = lines.next() else {
        return Err(fail(1, 1, RecordErrorKind::MissingHeader));
    };
    let separator = ['\t', ';', ',']
        .into_iter()
        .find(|c| header.contains(*c))
        .unwrap_or(',');
    let decimal_comma = separator != ',';
    let cells: Vec<&str> = header.split(separator).collect();
    if cells.len() != 2 {
        return Err(fail(
            header_line,
            cells.len().min(3),
            RecordErrorKind::FieldCount {
                found: cells.len(),
                separator,
            },
        ));
    }
    let x_unit = header_unit(cells[0], header_line, 1, "distance")?;
    let z_unit = header_unit(cells[1], header_line, 2, "displacement")?;

    let mut xs: Vec<f64> = Vec::new();
    let mut zs: Vec<f64> = Vec::new();
    let mut step: Option<f64> = None;
    let mut last_line = header_line;
    for (line, l) in lines {
        let fields: Vec<&str> = l.split(separator).collect();
        if fields.len() != 2 {
            return Err(fail(
                line,
                fields.len().min(3),
                RecordErrorKind::FieldCount {
                    found: fields.len(),
                    separator,
                },
            ));
        }
        let x = number(fields[0], decimal_comma, line, 1)? * x_unit;
        let z = number(fields[1], decimal_comma, line, 2)? * z_unit;
        if let Some(&prev) = xs.last() {
            let d = x - prev;
            if d <= 0.0 {
                return Err(fail(
                    line,
                    1,
                    RecordErrorKind::NonIncreasing {
                        x_m: x,
                        previous_m: prev,
                    },
                ));
            }
            match step {
                None => {
                    if !(SPACING_RANGE_M.0..=SPACING_RANGE_M.1).contains(&d) {
                        return Err(fail(line, 1, RecordErrorKind::Spacing { step_m: d }));
                    }
                    step = Some(d);
                }
                Some(s) => {
                    if d > 1.5 * s {
                        return Err(fail(
                            line,
                            1,
                            RecordErrorKind::Gap {
                                step_m: d,
                                previous_m: prev,
                                expected_m: s,
                            },
                        ));
                    }
                    if (d / s - 1.0).abs() > 0.1 {
                        return Err(fail(
                            line,
                            1,
                            RecordErrorKind::IrregularStep {
                                step_m: d,
                                expected_m: s,
                            },
                        ));
                    }
                }
            }
        }
        xs.push(x);
        zs.push(z);
        last_line = line;
    }
    let n = xs.len();
    let too_short = |length_m: f64| {
        fail(
            last_line,
            1,
            RecordErrorKind::TooShort {
                length_m,
                needed_m: params.min_record_m(),
                longest_band_m: params.spectrum.longest_band_m,
            },
        )
    };
    let (Some(&first), Some(&last), true) = (xs.first(), xs.last(), n >= 3) else {
        return Err(too_short(0.0));
    };
    let dx = (last - first) / (n - 1) as f64;
    // the record covers n samples of dx each (the processing's length measure)
    let length_m = n as f64 * dx;
    if length_m + 1e-9 < params.min_record_m() {
        return Err(too_short(length_m));
    }
    Profile::new(first, dx, zs)
        .map_err(|_| fail(last_line, 1, RecordErrorKind::Spacing { step_m: dx }))
}

/// Why a record could not be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalyseError {
    /// The file is bad (line and column named).
    #[error("{0}")]
    Record(#[from] RecordError),
    /// A processing parameter is out of range.
    #[error("{0}")]
    Params(MeasuredError),
}

/// The record as parsed: where it starts, its step and length.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RecordSummary {
    /// First distance, m.
    pub x0_m: f64,
    /// Sample step, m.
    pub dx_m: f64,
    /// Samples.
    pub samples: usize,
    /// Length n·dx, m.
    pub length_m: f64,
    /// Rms of the displacement about its mean, m (raw record).
    pub rms_m: f64,
}

/// A processed record's spectrum against the ISO 3095 limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoughnessReport {
    /// The processing parameters used (every step's).
    pub params: ProcessingParams,
    /// The raw record.
    pub record: RecordSummary,
    /// What spike removal did.
    pub spikes: SpikeReport,
    /// Length of the processed profile (pre-filter end zones removed), m.
    pub processed_length_m: f64,
    /// Band spectrum, dB re 1 µm (`null`: not estimated).
    pub spectrum: BandSpectrum,
    /// ISO 3095:2013 limit per band, dB re 1 µm.
    pub iso3095_limit_db: Vec<f64>,
    /// Level minus limit per band, dB (`null` where not estimated).
    pub exceedance_db: Vec<Option<f64>>,
    /// Largest exceedance over the estimated bands, dB (negative: below the limit everywhere).
    pub max_exceedance_db: Option<f64>,
}

impl RoughnessReport {
    /// The spectrum as CSV ([`spectrum_csv`]).
    pub fn to_csv(&self) -> String {
        spectrum_csv(&self.spectrum.wavelength_m, &self.spectrum.level_db)
    }
}

/// A band spectrum as CSV: `wavelength_m,level_db,iso3095_limit_db,exceedance_db`, one line
/// per band, longest first (empty fields where a band is not estimated).
pub fn spectrum_csv(wavelength_m: &[f64], level_db: &[Option<f64>]) -> String {
    let mut s = String::from("wavelength_m,level_db,iso3095_limit_db,exceedance_db\n");
    let opt = |v: Option<f64>| v.map(|x| x.to_string()).unwrap_or_default();
    for (i, w) in wavelength_m.iter().enumerate() {
        let l = level_db.get(i).copied().flatten();
        let lim = ISO3095_LIMIT_DB.get(i).copied();
        s.push_str(&format!(
            "{w},{},{},{}\n",
            opt(l),
            opt(lim),
            opt(l.zip(lim).map(|(a, b)| a - b))
        ));
    }
    s
}

/// The report of a processed record.
pub fn report_of(
    record: &Profile,
    processed: &Processed,
    params: &ProcessingParams,
) -> RoughnessReport {
    let n = record.len();
    let mean = record.heights_m.iter().sum::<f64>() / n.max(1) as f64;
    let rms = (record
        .heights_m
        .iter()
        .map(|z| (z - mean) * (z - mean))
        .sum::<f64>()
        / n.max(1) as f64)
        .sqrt();
    let exceedance_db: Vec<Option<f64>> = processed
        .spectrum
        .level_db
        .iter()
        .zip(ISO3095_LIMIT_DB)
        .map(|(l, lim)| l.map(|v| v - lim))
        .collect();
    let max_exceedance_db = exceedance_db.iter().flatten().copied().reduce(f64::max);
    RoughnessReport {
        params: *params,
        record: RecordSummary {
            x0_m: record.x0_m,
            dx_m: record.dx_m,
            samples: n,
            length_m: n as f64 * record.dx_m,
            rms_m: rms,
        },
        spikes: processed.spikes.clone(),
        processed_length_m: processed.profile.len() as f64 * processed.profile.dx_m,
        spectrum: processed.spectrum.clone(),
        iso3095_limit_db: ISO3095_LIMIT_DB.to_vec(),
        exceedance_db,
        max_exceedance_db,
    }
}

/// Parses and processes a record file: the profile, the processed result and its report.
pub fn analyse(
    bytes: &[u8],
    params: &ProcessingParams,
) -> Result<(Profile, Processed, RoughnessReport), AnalyseError> {
    params.validate().map_err(AnalyseError::Params)?;
    let record = parse_record(bytes, params)?;
    let processed = process(&record, params).map_err(AnalyseError::Params)?;
    let report = report_of(&record, &processed, params);
    Ok((record, processed, report))
}

/// Why a processed record cannot start a job.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JobDataError {
    /// A job needs all 20 bands; this one was not estimated.
    #[error(
        "the record does not estimate the {band_m} m band (it was processed with \
         longest_band_m = {longest_m}); a job needs all 20 bands"
    )]
    MissingBand {
        /// The first band not estimated, m.
        band_m: f64,
        /// The longest band the record was processed for, m.
        longest_m: f64,
    },
    /// Mode `profile`: the processed profile is shorter than the result window.
    #[error(
        "the record's processed profile is {have_m:.3} m long, shorter than the {need_m:.3} m \
         result window: use mode spectrum, or a shorter window"
    )]
    TooShort {
        /// Length of the processed profile, m.
        have_m: f64,
        /// Length of the window, m.
        need_m: f64,
    },
}

/// The data a job starts from, of the processed record `record` (an id or a file name): its
/// 20 band levels, and in mode `profile` its processed profile resampled (linear
/// interpolation) every 0.5 mm from its start over `window_samples` samples.
pub fn job_data(
    record: &str,
    processed: &Processed,
    params: &ProcessingParams,
    mode: MeasuredMode,
    window_samples: usize,
) -> Result<MeasuredData, JobDataError> {
    let levels = processed
        .spectrum
        .complete_levels_db()
        .map_err(|(_, band_m)| JobDataError::MissingBand {
            band_m,
            longest_m: params.spectrum.longest_band_m,
        })?;
    let profile_m = match mode {
        MeasuredMode::Spectrum => None,
        MeasuredMode::Profile => {
            let p = &processed.profile;
            let resampled = p.resampled(PROFILE_DX_M, window_samples).ok_or_else(|| {
                JobDataError::TooShort {
                    have_m: p.len() as f64 * p.dx_m,
                    need_m: window_samples as f64 * PROFILE_DX_M,
                }
            })?;
            Some(resampled)
        }
    };
    Ok(MeasuredData {
        record: record.to_string(),
        levels_db: levels.to_vec(),
        profile_m,
    })
}
