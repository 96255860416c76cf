//! The command line: thin wrappers that parse options, call the library, print JSON or CSV.

use std::io::Write;
use std::process::ExitCode;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use crate::engine::evolution::{Engine, IterationResult};
use crate::engine::receptance::{ReceptanceRequest, receptance_report};
use crate::engine::spec::{
    JobSpec, RoughnessSpec, Scenario, TrackSpec, TrafficEntry, TrainRef, parse_spec,
};
use crate::physics::bands::{ISO3095_LIMIT_DB, nominal_centres_m};
use crate::physics::contact::ContactKind;
use crate::physics::damper::DamperDesign;
use crate::physics::decay::MAX_DECAY_THREADS;
use crate::physics::interaction::InteractionResult;
use crate::physics::interrupt::Interrupt;
use crate::physics::receptance::Method;
use crate::physics::track::Pads;
use crate::physics::vehicle::TrainKind;

/// railwear: rail roughness growth under traffic, with and without rail dampers.
#[derive(Parser, Debug)]
#[command(name = "railwear", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Track receptance above a sleeper (x = 15.0 m) and at mid-span (x = 15.3 m).
    Receptance(ReceptanceArgs),
    /// Vertical track decay rate per one-third-octave band, 100–5000 Hz (EN 15461 summation).
    Decay(DecayArgs),
    /// Rolling noise (TWINS-type, docs/noise.md): per one-third-octave band the rail and
    /// sleeper sound power, the A-weighted pass-by level at 7.5 m of each train, and the
    /// traffic's equivalent level over the day (with trains per day).
    Noise(NoiseArgs),
    /// The rail damper against the elastomer temperature: each absorber mass's natural
    /// frequency on a rigid rail and the elastomer's loss factor there, the elastomer tuned at
    /// its reference temperature (20 °C) and shifted by time–temperature superposition
    /// (docs/model.md §2.4). A table, or JSON, and an SVG chart.
    Damper(DamperArgs),
    /// Wheel–rail interaction forces of one train over the default initial roughness.
    Forces(ForcesArgs),
    /// The wear response of the quasi-steady and the non-steady tangential contact to a
    /// harmonic normal load (gain and phase per wavelength), over the corrugation bands or at
    /// one wavelength (docs/model.md §7.5–7.7).
    Contact(ContactArgs),
    /// Process a measured roughness record (CSV/TSV: distance and displacement with units in
    /// the header) by the EN 15610 chain: its one-third-octave spectrum against ISO 3095.
    Roughness(RoughnessArgs),
    /// Fit the wear coefficient K to two records of one site and the traffic between them
    /// (docs/measured.md): K with its interval, the residual per band, the fit quality.
    Calibrate(CalibrateArgs),
    /// Run an evolution job (JSON spec) with a progress bar; print the result as JSON.
    Run(RunArgs),
    /// Print an example job specification, or validate one.
    Spec(SpecArgs),
    /// Run a study (JSON: base spec × axes × seeds) on this machine: results as JSON, CSV and
    /// SVG charts, the same numbers as the service's `/v1/studies/{id}/results`.
    Study(StudyArgs),
    /// Optimise 1–4 job-spec fields (JSON: base spec, variables with bounds, an objective
    /// metric, constraints, seeds, a budget) with argmin's particle swarm on this machine:
    /// every evaluation, the best feasible point and the convergence, as JSON, CSV and SVG
    /// charts.
    Optimise(OptimiseArgs),
    /// The trade-off of an optimisation's objective against one of its metric constraints
    /// (e.g. corrugation growth against the noise at fitting) over the points it evaluated: the
    /// Pareto front as an ε-constraint sweep, as JSON and an SVG chart (docs/optimise.md).
    Tradeoff(TradeoffArgs),
    /// Reproduce the seed paper: figures (SVG), data (JSON) and a claim-by-claim REPORT.md.
    Paper(crate::report::PaperArgs),
    /// Run the HTTP job service (REST API under /v1, live progress; SQLite file or shared
    /// PostgreSQL queue).
    Serve(crate::service::config::ServeArgs),
    /// Run workers only, on a PostgreSQL queue shared with `serve` nodes (no API).
    Worker(crate::service::config::WorkerArgs),
    /// Back up the SQLite store while the service runs: a consistent, checked copy of every
    /// job, iteration, study, optimisation, record and calibration (PostgreSQL: pg_dump).
    Backup(BackupArgs),
    /// Put a backup in place of an SQLite store no process has open, and apply this
    /// release's migrations to it (running jobs resume from their last stored iteration).
    Restore(RestoreArgs),
}

use crate::engine::context::ContextCache;

/// `--threads`: the one definition of how much of the machine a command may use.
#[derive(clap::Args, Debug, Clone, Copy)]
struct ThreadsArg {
    /// Threads computing at once (1 to 64): the trains of a job or a calibration, the jobs
    /// of a study, or the points × seeds of an optimisation's generation.
    #[arg(long = "threads", default_value_t = 2,
          value_parser = clap::value_parser!(u16).range(1..=64))]
    count: u16,
}

impl ThreadsArg {
    fn get(self) -> usize {
        usize::from(self.count)
    }
}

/// `--context-cache-mb`: how much memory a study or an optimisation keeps its track contexts
/// in (FE model, modal basis, moving-load data: 5–40 MB each, `TrackContext::heap_bytes`).
/// **Choice**, default 2048 MiB: the 220-run tuning study's 22 contexts fit many times over, and
/// a 260-point robust study held 3.3 GB with 64 contexts kept; past the budget the cache drops
/// contexts (quick_cache's eviction) and rebuilds one if a point needs it again.
#[derive(clap::Args, Debug, Clone, Copy)]
struct ContextCacheArg {
    /// Memory for cached track contexts, MiB (16 to 1048576)
    #[arg(long = "context-cache-mb", default_value_t = 2048,
          value_parser = clap::value_parser!(u32).range(16..=1_048_576))]
    mib: u32,
}

impl ContextCacheArg {
    fn cache(self) -> ContextCache {
        ContextCache::with_budget_bytes(u64::from(self.mib) << 20)
    }
}

#[derive(clap::Args, Debug)]
struct BackupArgs {
    /// The live store: an SQLite URL or path (as `serve --db`).
    #[arg(long = "db", env = "RAILWEAR_DB", value_name = "URL",
          default_value = crate::service::config::DEFAULT_DB)]
    db: String,
    /// The backup file to write (must not exist).
    #[arg(long, value_name = "FILE")]
    out: std::path::PathBuf,
}

#[derive(clap::Args, Debug)]
struct RestoreArgs {
    /// The backup file (`railwear backup --out`).
    backup: std::path::PathBuf,
    /// The store to restore into: an SQLite URL or path (as `serve --db`).
    #[arg(long = "db", env = "RAILWEAR_DB", value_name = "URL",
          default_value = crate::service::config::DEFAULT_DB)]
    db: String,
    /// Replace an existing database (refused while a process has it open).
    #[arg(long)]
    force: bool,
}

/// `railwear backup` and `railwear restore`: the contents written, as JSON on stdout.
fn run_backup_or_restore(
    work: impl std::future::Future<
        Output = Result<
            crate::service::store::backup::Contents,
            crate::service::store::backup::BackupError,
        >,
    >,
) -> ExitCode {
    let runtime = match tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
    {
        Ok(r) => r,
        Err(e) => return failure(&format!("cannot start the runtime: {e}")),
    };
    match runtime.block_on(work) {
        Ok(contents) => finish(write_json(&mut std::io::stdout().lock(), &contents)),
        Err(e) if e.is_usage() => usage_error(&e.to_string()),
        Err(e) => failure(&e.to_string()),
    }
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum PadsArg {
    Soft,
    Stiff,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum DamperArg {
    None,
    #[value(name = "lumped_mass")]
    LumpedMass,
    #[value(name = "discrete_beam")]
    DiscreteBeam,
    #[value(name = "continuous_beam")]
    ContinuousBeam,
    #[value(name = "two_frequency")]
    TwoFrequency,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum MethodArg {
    Direct,
    Modal,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum FormatArg {
    Json,
    Csv,
}

impl From<PadsArg> for Pads {
    fn from(p: PadsArg) -> Self {
        match p {
            PadsArg::Soft => Pads::Soft,
            PadsArg::Stiff => Pads::Stiff,
        }
    }
}

impl From<DamperArg> for DamperDesign {
    fn from(d: DamperArg) -> Self {
        match d {
            DamperArg::None => DamperDesign::None,
            DamperArg::LumpedMass => DamperDesign::LumpedMass,
            DamperArg::DiscreteBeam => DamperDesign::DiscreteBeam,
            DamperArg::ContinuousBeam => DamperDesign::ContinuousBeam,
            DamperArg::TwoFrequency => DamperDesign::TwoFrequency,
        }
    }
}

/// The track a command computes on, the same options for `receptance`, `decay` and `forces`:
/// the canonical track with its pads, damper, tuning and clip, or a job specification's track
/// (`--spec`, which excludes the others).
#[derive(clap::Args, Debug)]
#[command(next_help_heading = "Track")]
struct TrackArgs {
    /// Compute on the track of this job specification (JSON, as `railwear run` takes; its
    /// `track` is used, with every field it sets) instead of the canonical track.
    #[arg(long, value_name = "FILE",
          conflicts_with_all = ["pads", "damper", "tuning_hz", "tunings_hz", "clip_length_m"])]
    spec: Option<std::path::PathBuf>,
    /// Rail pads: soft (2e8 N/m) or stiff (8e8 N/m) [default: soft].
    #[arg(long, value_enum)]
    pads: Option<PadsArg>,
    /// Rail damper design [default: none].
    #[arg(long, value_enum)]
    damper: Option<DamperArg>,
    /// Tuning of lumped_mass, discrete_beam or continuous_beam, Hz (100 to 5000).
    #[arg(long, allow_negative_numbers = true)]
    tuning_hz: Option<f64>,
    /// The two tunings of two_frequency, Hz, e.g. 500,1000 (each 100 to 5000).
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 2,
        allow_negative_numbers = true
    )]
    tunings_hz: Option<Vec<f64>>,
    /// Length of rail the lumped or two-frequency absorber is clipped over, m (0 to 0.6;
    /// 0 puts it on one rail node) [default: 0.3].
    #[arg(long, allow_negative_numbers = true)]
    clip_length_m: Option<f64>,
}

/// The track [`TrackArgs`] chose.
enum ChosenTrack {
    /// The canonical track with these choices.
    Canonical(crate::engine::track_choice::CanonicalTrack),
    /// A job specification's (validated) scenario, whose track is used.
    Spec(Box<Scenario>),
}

impl TrackArgs {
    /// The chosen track; a spec that cannot be read or is invalid is the exit status.
    fn choose(&self) -> Result<ChosenTrack, ExitCode> {
        if let Some(path) = &self.spec {
            return read_job(path).map(|s| ChosenTrack::Spec(Box::new(s)));
        }
        Ok(ChosenTrack::Canonical(
            crate::engine::track_choice::CanonicalTrack {
                pads: self.pads.map_or(Pads::Soft, Pads::from),
                damper: self.damper.map_or(DamperDesign::None, DamperDesign::from),
                tuning_hz: self.tuning_hz,
                tunings_hz: self.tunings_hz.as_ref().map(|t| [t[0], t[t.len() - 1]]),
                clip_length_m: self.clip_length_m,
            },
        ))
    }
}

#[derive(clap::Args, Debug)]
struct ReceptanceArgs {
    #[command(flatten)]
    track: TrackArgs,
    /// Route: exact FE frequency response, or the truncated modal basis.
    #[arg(long, value_enum, default_value = "direct")]
    method: MethodArg,
    /// Lowest frequency, Hz (> 0).
    #[arg(long, default_value_t = 50.0)]
    from: f64,
    /// Highest frequency, Hz (> from).
    #[arg(long, default_value_t = 5000.0)]
    to: f64,
    /// Number of log-spaced frequencies (1 to 100000).
    #[arg(long, default_value_t = 400)]
    points: i64,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: FormatArg,
}

#[derive(clap::Args, Debug)]
struct RoughnessArgs {
    /// The record file (`distance_m,displacement_um`, `x [mm]; z [µm]`, … see docs/measured.md).
    file: std::path::PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: FormatArg,
    #[command(flatten)]
    processing: ProcessingArgs,
}

/// The EN 15610 processing options of a record (docs/measured.md).
#[derive(clap::Args, Debug)]
struct ProcessingArgs {
    /// Apply the curvature processing for a wheel of `--wheel-radius-m`.
    #[arg(long)]
    curvature: bool,
    /// Wheel radius of the curvature processing, m.
    #[arg(long, default_value_t = 0.46)]
    wheel_radius_m: f64,
    /// Longest band to estimate, m (a nominal centre, 0.25 to 0.00315).
    #[arg(long, default_value_t = 0.25)]
    longest_band_m: f64,
    /// Cut-off of the long-wavelength pre-filter, m.
    #[arg(long, default_value_t = 1.0)]
    cutoff_m: f64,
    /// Skip the spike and pit removal.
    #[arg(long)]
    no_spike_removal: bool,
}

impl ProcessingArgs {
    fn params(&self) -> crate::physics::measured::ProcessingParams {
        let mut params = crate::physics::measured::ProcessingParams::default();
        params.curvature.enabled = self.curvature;
        params.curvature.wheel_radius_m = self.wheel_radius_m;
        params.spectrum.longest_band_m = self.longest_band_m;
        params.pre_filter.cutoff_m = self.cutoff_m;
        params.spikes.enabled = !self.no_spike_removal;
        params
    }
}

/// Reads and processes a record file (a usage error, exit 2, names the file, line and
/// column of a bad one).
fn read_record(
    file: &std::path::Path,
    params: &crate::physics::measured::ProcessingParams,
) -> Result<
    (
        crate::physics::measured::Processed,
        crate::engine::record::RoughnessReport,
    ),
    ExitCode,
> {
    use crate::engine::record::{AnalyseError, analyse};
    let bytes = std::fs::read(file)
        .map_err(|e| usage_error(&format!("cannot read {}: {e}", file.display())))?;
    match analyse(&bytes, params) {
        Ok((_, processed, report)) => Ok((processed, report)),
        Err(AnalyseError::Record(e)) => Err(usage_error(&format!("{}: {e}", file.display()))),
        Err(AnalyseError::Params(e)) => Err(usage_error(&e.to_string())),
    }
}

fn run_roughness(args: &RoughnessArgs) -> ExitCode {
    let report = match read_record(&args.file, &args.processing.params()) {
        Ok((_, r)) => r,
        Err(code) => return code,
    };
    let mut stdout = std::io::stdout().lock();
    finish(match args.format {
        FormatArg::Json => write_json(&mut stdout, &report),
        FormatArg::Csv => stdout.write_all(report.to_csv().as_bytes()),
    })
}

#[derive(clap::Args, Debug)]
struct CalibrateArgs {
    /// The earlier record file.
    before: std::path::PathBuf,
    /// The later record file (processed with the same options).
    after: std::path::PathBuf,
    /// Wheel passages over the site between the records.
    #[arg(long, conflicts_with = "days", required_unless_present = "days")]
    wheel_passages: Option<f64>,
    /// Days between the records (the spec's traffic must give trains_per_day).
    #[arg(long)]
    days: Option<f64>,
    /// The site's job spec (track, traffic, model choices); default the default job.
    #[arg(long)]
    spec: Option<std::path::PathBuf>,
    /// How the prediction starts from the earlier record.
    #[arg(long, value_enum, default_value = "profile")]
    mode: ModeArg,
    /// Roughness seeds, comma-separated (default: the spec's seed for `profile`, 1,2,3 for
    /// `spectrum`).
    #[arg(long, value_delimiter = ',')]
    seeds: Vec<u64>,
    #[command(flatten)]
    threads: ThreadsArg,
    #[command(flatten)]
    processing: ProcessingArgs,
}

/// How a job starts from a measured record.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum ModeArg {
    /// Its processed profile over the result window.
    Profile,
    /// Its spectrum with seeded random phases.
    Spectrum,
}

fn run_calibrate(args: &CalibrateArgs) -> ExitCode {
    use crate::engine::calibrate::{CalibrationError, CalibrationInput, MeasuredPair, calibrate};
    use crate::engine::spec::{MeasuredMode, MeasuredRoughness};
    let params = args.processing.params();
    let (before, before_report) = match read_record(&args.before, &params) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let (_, after_report) = match read_record(&args.after, &params) {
        Ok(r) => r,
        Err(code) => return code,
    };
    let mut spec = match &args.spec {
        Some(path) => match read_job(path) {
            Ok(s) => s.spec,
            Err(code) => return code,
        },
        None => JobSpec::default(),
    };
    let mode = match args.mode {
        ModeArg::Profile => MeasuredMode::Profile,
        ModeArg::Spectrum => MeasuredMode::Spectrum,
    };
    let name = args.before.display().to_string();
    let data =
        match crate::engine::record::job_data(&name, &before, &params, mode, spec.window_samples())
        {
            Ok(d) => d,
            Err(e) => return usage_error(&format!("{name}: {e}")),
        };
    spec.initial_roughness.measured = Some(MeasuredRoughness {
        record: name,
        mode,
        data: Some(data),
    });
    spec.initial_roughness.levels_db = None;
    let scenario = match spec.validate() {
        Ok(s) => s,
        Err(e) => return usage_error(&format!("spec: {e}")),
    };
    let wheel_passages = match (args.wheel_passages, args.days) {
        (Some(n), _) => n,
        (None, Some(d)) => match scenario.wheel_passages_per_day {
            Some(p) if d.is_finite() && d > 0.0 => d * p,
            Some(_) => return usage_error(&format!("--days must be above 0 (got {d})")),
            None => {
                return usage_error(
                    "--days needs the traffic per day: give every traffic entry of the spec \
                     trains_per_day (or use --wheel-passages)",
                );
            }
        },
        (None, None) => return usage_error("give --wheel-passages or --days"),
    };
    let seeds = if !args.seeds.is_empty() {
        args.seeds.clone()
    } else if matches!(mode, MeasuredMode::Profile) {
        vec![scenario.spec.initial_roughness.seed]
    } else {
        vec![1, 2, 3]
    };
    let input = CalibrationInput {
        spec: scenario.spec,
        measured: MeasuredPair {
            before_db: before_report.spectrum.level_db,
            after_db: after_report.spectrum.level_db,
            processing: params,
        },
        wheel_passages,
        seeds,
    };
    let contexts = crate::engine::context::ContextCache::new(1);
    let interrupt = crate::physics::interrupt::Interrupt::new();
    match calibrate(&input, &contexts, args.threads.get(), &interrupt) {
        Ok(fit) => finish(write_json(&mut std::io::stdout().lock(), &fit)),
        Err(CalibrationError::Invalid { field, message }) => {
            usage_error(&format!("{field}: {message}"))
        }
        Err(e) => failure(&e.to_string()),
    }
}

/// A one-line usage error: printed to stderr, exit status 2.
fn usage_error(message: &str) -> ExitCode {
    eprintln!("railwear: error: {message}");
    ExitCode::from(2)
}

/// A run-time failure: printed to stderr, exit status 1.
fn failure(message: &str) -> ExitCode {
    eprintln!("railwear: {message}");
    ExitCode::FAILURE
}

fn write_json(out: &mut impl Write, value: &impl Serialize) -> std::io::Result<()> {
    serde_json::to_writer(&mut *out, value).map_err(std::io::Error::other)?;
    writeln!(out)
}

fn finish(written: std::io::Result<()>) -> ExitCode {
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => failure(&format!("cannot write output: {e}")),
    }
}

fn run_receptance(args: &ReceptanceArgs) -> ExitCode {
    use crate::engine::receptance::{ReceptanceReportError as E, receptance_of_track};
    use crate::physics::receptance::log_frequencies;
    if args.points < 1 {
        return usage_error(&format!(
            "--points must be between 1 and 100000 (got {})",
            args.points
        ));
    }
    let method = match args.method {
        MethodArg::Direct => Method::Direct,
        MethodArg::Modal => Method::Modal,
    };
    let d = ReceptanceRequest::default();
    let mut req = ReceptanceRequest {
        method,
        from_hz: args.from,
        to_hz: args.to,
        points: args.points as usize,
        ..d
    };
    let invalid = |e: E| match e {
        E::Invalid { field, message } => {
            usage_error(&format!("--{} {message}", field.replace('_', "-")))
        }
        e => failure(&e.to_string()),
    };
    match args.track.choose() {
        Err(code) => code,
        Ok(ChosenTrack::Canonical(t)) => {
            req.pads = t.pads;
            req.damper = t.damper;
            req.tuning_hz = t.tuning_hz;
            req.tunings_hz = t.tunings_hz;
            req.clip_length_m = t.clip_length_m;
            match receptance_report(&req) {
                Ok(o) => print_receptance(
                    args.format,
                    &o,
                    &o.frequency_hz,
                    &o.above_sleeper,
                    &o.mid_span,
                ),
                Err(e) => invalid(e),
            }
        }
        // A job's track: the same numbers as its `GET /v1/jobs/{id}/receptance`.
        Ok(ChosenTrack::Spec(scenario)) => {
            if let Err(e) = req.validate() {
                return invalid(e);
            }
            let freqs = log_frequencies(req.from_hz, req.to_hz, req.points);
            let track = (&scenario.track, &scenario.spec.modal);
            match receptance_of_track(track.0, track.1, method, &freqs, &Interrupt::new()) {
                Ok(r) => print_receptance(
                    args.format,
                    &r,
                    &r.frequency_hz,
                    &r.above_sleeper,
                    &r.mid_span,
                ),
                Err(e) => invalid(e),
            }
        }
    }
}

/// Prints a receptance as JSON (`value`) or as the CSV of its two curves.
fn print_receptance(
    format: FormatArg,
    value: &impl Serialize,
    frequency_hz: &[f64],
    above: &crate::engine::receptance::Curve,
    mid: &crate::engine::receptance::Curve,
) -> ExitCode {
    let mut stdout = std::io::stdout().lock();
    finish(match format {
        FormatArg::Json => write_json(&mut stdout, value),
        FormatArg::Csv => write_receptance_csv(&mut stdout, frequency_hz, above, mid),
    })
}

fn write_receptance_csv(
    w: &mut impl Write,
    frequency_hz: &[f64],
    above: &crate::engine::receptance::Curve,
    mid: &crate::engine::receptance::Curve,
) -> std::io::Result<()> {
    writeln!(
        w,
        "frequency_hz,above_sleeper_magnitude_m_per_n,above_sleeper_phase_rad,mid_span_magnitude_m_per_n,mid_span_phase_rad"
    )?;
    for (i, f) in frequency_hz.iter().enumerate() {
        writeln!(
            w,
            "{},{:e},{},{:e},{}",
            f,
            above.magnitude_m_per_n[i],
            above.phase_rad[i],
            mid.magnitude_m_per_n[i],
            mid.phase_rad[i]
        )?;
    }
    Ok(())
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum RailDampingArg {
    #[value(name = "stiffness_proportional")]
    StiffnessProportional,
    Hysteretic,
}

#[derive(clap::Args, Debug)]
struct DecayArgs {
    #[command(flatten)]
    track: TrackArgs,
    /// Rail damping of the solve: a constant hysteretic loss factor (--loss-factor; the
    /// default) or the viscous β K_r (loss factor 0.02·f/1 kHz).
    #[arg(long, value_enum, default_value = "hysteretic")]
    rail_damping: RailDampingArg,
    /// Hysteretic rail loss factor (0 to 1) [default: the track's own, 0.02 for the
    /// canonical rail].
    #[arg(long, allow_negative_numbers = true)]
    loss_factor: Option<f64>,
    /// Bays of 0.6 m of the decay track (80 to 400; shorter tracks reflect too much).
    #[arg(long, default_value_t = crate::engine::decay::DEFAULT_DECAY_BAYS as i64, allow_negative_numbers = true)]
    bays: i64,
    /// Response positions summed: every rail node (dense) or the 29 of EN 15461 (en15461).
    #[arg(long, value_enum, default_value = "dense")]
    positions: PositionsArg,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: FormatArg,
}

#[derive(clap::Args, Debug)]
struct ContactArgs {
    /// Take the contact parameters (`wear`, every field it sets) and the speed, static wheel
    /// load and wheel radius of train `--train` from this job specification (JSON, as
    /// `railwear run` takes) instead of the options.
    #[arg(long, value_name = "FILE",
          conflicts_with_all = ["speed_m_s", "mean_load_n", "radius_m", "element_m",
                                "reference_length_m", "offsets", "lateral_elements"])]
    spec: Option<std::path::PathBuf>,
    /// With `--spec`: the train, by its index in the job's traffic (from 0).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    train: i64,
    /// One wavelength, m (0.003 to 1); without it, every corrugation band centre
    /// (0.063 to 0.016 m).
    #[arg(long, allow_negative_numbers = true)]
    wavelength_m: Option<f64>,
    /// Rolling speed, m/s (1 to 100).
    #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
    speed_m_s: f64,
    /// Mean wheel load, N (1e3 to 5e5).
    #[arg(long, default_value_t = 100e3, allow_negative_numbers = true)]
    mean_load_n: f64,
    /// Wheel radius, m (0.2 to 0.7).
    #[arg(long, default_value_t = 0.46, allow_negative_numbers = true)]
    radius_m: f64,
    /// Strip element of the non-steady model, m (3.125e-5 to 5e-4).
    #[arg(long, default_value_t = crate::physics::wear::WearParams::default().non_steady_element_m, allow_negative_numbers = true)]
    element_m: f64,
    /// Shifted grids the 2D model and the 3D march average (1 to 128; docs/model.md §7.6).
    /// Jobs average 8 (`wear.non_steady_offsets`); the default 1 is the single grid the
    /// default contact's 3D table is identified with.
    #[arg(long, default_value_t = 1, allow_negative_numbers = true)]
    offsets: i64,
    /// Relative load fluctuation ε of the harmonic load (0.001 to 0.2).
    #[arg(long, default_value_t = crate::physics::wear_response::LOAD_FLUCTUATION, allow_negative_numbers = true)]
    load_fluctuation: f64,
    /// Also compute Kalker's exact 3D model with this element along the rail, m (1e-4 to
    /// 1e-3; 5e-4 takes about a second per wavelength, 2.5e-4 about five).
    #[arg(long, allow_negative_numbers = true)]
    element_3d_m: Option<f64>,
    /// Elements across the contact width of the 3D model (2 to 64).
    #[arg(long, default_value_t = crate::physics::kalker3d::DEFAULT_LATERAL_ELEMENTS as i64, allow_negative_numbers = true)]
    lateral_elements: i64,
    /// Reference length of the 2D elastic kernel, m (0.005 to 1); default the width-averaged
    /// 3D strip value (9.0 mm).
    #[arg(long, allow_negative_numbers = true)]
    reference_length_m: Option<f64>,
    /// Output: a JSON report or a table.
    #[arg(long, value_enum, default_value = "table")]
    format: TableFormatArg,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum TableFormatArg {
    Json,
    Table,
}

fn run_contact(args: &ContactArgs) -> ExitCode {
    use crate::engine::contact::ContactRequest;
    let defaults = ContactRequest::default();
    if let Some(path) = &args.spec {
        let scenario = match read_job(path) {
            Ok(s) => s,
            Err(code) => return code,
        };
        let count = scenario.trains.len();
        let Some(t) = usize::try_from(args.train)
            .ok()
            .and_then(|i| scenario.trains.get(i))
        else {
            return usage_error(&format!(
                "--train must be from 0 to {} (the job's trains; got {})",
                count.saturating_sub(1),
                args.train
            ));
        };
        let req = ContactRequest {
            wavelength_m: args.wavelength_m,
            speed_m_s: t.train.speed_m_s,
            mean_load_n: t.train.static_load_n,
            radius_m: t.train.wheel_radius_m,
            wear: scenario.spec.wear,
            load_fluctuation: args.load_fluctuation,
            kalker3d_element_m: args.element_3d_m,
        };
        return print_contact(&req, args.format);
    }
    let req = ContactRequest {
        wavelength_m: args.wavelength_m,
        speed_m_s: args.speed_m_s,
        mean_load_n: args.mean_load_n,
        radius_m: args.radius_m,
        wear: crate::physics::wear::WearParams {
            non_steady_element_m: args.element_m,
            reference_length_m: args.reference_length_m,
            non_steady_offsets: usize::try_from(args.offsets).unwrap_or(0),
            lateral_elements: usize::try_from(args.lateral_elements).unwrap_or(0),
            ..defaults.wear
        },
        load_fluctuation: args.load_fluctuation,
        kalker3d_element_m: args.element_3d_m,
    };
    print_contact(&req, args.format)
}

/// Computes the contact diagnostic of `req` and prints it as `format`.
fn print_contact(req: &crate::engine::contact::ContactRequest, format: TableFormatArg) -> ExitCode {
    use crate::engine::contact::contact_report;
    let report = match contact_report(req) {
        Ok(r) => r,
        Err(e) => {
            return usage_error(&format!("--{} {}", e.field.replace('_', "-"), e.message));
        }
    };
    let mut stdout = std::io::stdout().lock();
    finish(match format {
        TableFormatArg::Json => write_json(&mut stdout, &report),
        TableFormatArg::Table => (|| {
            writeln!(
                stdout,
                "V = {} m/s, F0 = {} N (±{:.0} %), R = {} m: a = {:.2} mm, c = {:.2} mm, \
                 L = {:.2} mm, element {} mm; steady gain {:.3}",
                report.speed_m_s,
                report.mean_load_n,
                report.load_fluctuation * 100.0,
                report.radius_m,
                report.semi_length_m * 1e3,
                report.stick_half_length_m * 1e3,
                report.reference_length_m * 1e3,
                report.non_steady_element_m * 1e3,
                report.steady_gain
            )?;
            let three_d = report.kalker3d_element_m.is_some();
            write!(
                stdout,
                "{:>10} {:>7}   {:>12} {:>10}   {:>12} {:>10}",
                "λ (m)", "λ/2a", "quasi gain", "phase (°)", "2D gain", "phase (°)"
            )?;
            if three_d {
                write!(
                    stdout,
                    "   {:>12} {:>10}   {:>12} {:>10}",
                    "3D gain", "phase (°)", "linear-3D", "phase (°)"
                )?;
            }
            writeln!(stdout)?;
            for r in &report.rows {
                write!(
                    stdout,
                    "{:>10} {:>7.2}   {:>12.3} {:>10.1}   {:>12.3} {:>10.1}",
                    r.wavelength_m,
                    r.wavelength_over_contact_length,
                    r.quasi_steady.gain,
                    r.quasi_steady.phase_deg,
                    r.non_steady.gain,
                    r.non_steady.phase_deg
                )?;
                for k in [r.kalker3d, r.linear_3d].into_iter().flatten() {
                    write!(stdout, "   {:>12.3} {:>10.1}", k.gain, k.phase_deg)?;
                }
                writeln!(stdout)?;
            }
            Ok(())
        })(),
    })
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum PositionsArg {
    Dense,
    #[value(name = "en15461")]
    En15461,
}

fn run_decay(args: &DecayArgs) -> ExitCode {
    use crate::engine::decay::{
        DecayOptions, DecayReportError, DecayRequest, MAX_DECAY_BAYS, MIN_DECAY_BAYS, decay_report,
        track_decay,
    };
    use crate::physics::decay::Positions;
    use crate::physics::receptance::RailDamping;
    let Ok(bays) = usize::try_from(args.bays) else {
        return usage_error(&format!(
            "--bays must be from {MIN_DECAY_BAYS} to {MAX_DECAY_BAYS} (got {})",
            args.bays
        ));
    };
    let chosen = match args.track.choose() {
        Ok(c) => c,
        Err(code) => return code,
    };
    // The hysteretic loss factor defaults to the track's own (a job spec may set it).
    let own_loss_factor = match &chosen {
        ChosenTrack::Spec(scenario) => scenario.track.rail.loss_factor,
        ChosenTrack::Canonical(_) => crate::physics::track::RailParams::default().loss_factor,
    };
    let options = DecayOptions {
        bays,
        rail_damping: match args.rail_damping {
            RailDampingArg::StiffnessProportional => RailDamping::StiffnessProportional,
            RailDampingArg::Hysteretic => RailDamping::Hysteretic {
                loss_factor: args.loss_factor.unwrap_or(own_loss_factor),
            },
        },
        positions: match args.positions {
            PositionsArg::Dense => Positions::Dense,
            PositionsArg::En15461 => Positions::En15461,
        },
        ..DecayOptions::default()
    };
    let report = match chosen {
        ChosenTrack::Canonical(t) => decay_report(&DecayRequest {
            pads: t.pads,
            damper: t.damper,
            tuning_hz: t.tuning_hz,
            tunings_hz: t.tunings_hz,
            clip_length_m: t.clip_length_m,
            options,
        }),
        // A job's track: the same numbers as its `GET /v1/jobs/{id}/decay`.
        ChosenTrack::Spec(scenario) => track_decay(&scenario.track, &options),
    };
    let out = match report {
        Ok(o) => o,
        Err(DecayReportError::Invalid { field, message }) => {
            return usage_error(&format!("--{} {message}", field.replace('_', "-")));
        }
        Err(e) => return failure(&e.to_string()),
    };
    let mut stdout = std::io::stdout().lock();
    finish(match args.format {
        FormatArg::Json => write_json(&mut stdout, &out),
        FormatArg::Csv => (|| {
            writeln!(stdout, "band_centre_hz,decay_rate_db_per_m,beyond_validity")?;
            for ((f, d), beyond) in out
                .band_centre_hz
                .iter()
                .zip(&out.decay_rate_db_per_m)
                .zip(&out.beyond_validity)
            {
                writeln!(stdout, "{f},{d},{beyond}")?;
            }
            Ok(())
        })(),
    })
}

#[derive(clap::Args, Debug)]
struct DamperArgs {
    #[command(flatten)]
    track: TrackArgs,
    /// First elastomer temperature, °C (-40 to 60).
    #[arg(long, default_value_t = -30.0, allow_negative_numbers = true)]
    from_c: f64,
    /// Last elastomer temperature, °C (-40 to 60, at least --from-c).
    #[arg(long, default_value_t = 50.0, allow_negative_numbers = true)]
    to_c: f64,
    /// Temperature step, °C (> 0; at most 1001 temperatures).
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    step_c: f64,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Also draw natural frequency and loss factor against temperature into this SVG file.
    #[arg(long, value_name = "FILE.svg")]
    chart: Option<std::path::PathBuf>,
    /// The temperature the elastomer's constants and tuning hold at, °C [default: 20].
    #[arg(long, allow_negative_numbers = true)]
    reference_temperature_c: Option<f64>,
    /// WLF C1 about the reference temperature (> 0) [default: 8.985, butyl-type].
    #[arg(long, allow_negative_numbers = true, requires = "wlf_c2_k")]
    wlf_c1: Option<f64>,
    /// WLF C2 about the reference temperature, K (> 0) [default: 192.15].
    #[arg(long, allow_negative_numbers = true, requires = "wlf_c1")]
    wlf_c2_k: Option<f64>,
    /// Shift by Arrhenius with this activation energy, kJ/mol (> 0), instead of WLF.
    #[arg(long, allow_negative_numbers = true, conflicts_with_all = ["wlf_c1", "wlf_c2_k"])]
    activation_energy_kj_per_mol: Option<f64>,
    /// Keep the static stiffness constant (default: k_d ∝ T, entropic elasticity).
    #[arg(long)]
    constant_static_stiffness: bool,
}

impl DamperArgs {
    /// The elastomer's temperature dependence these options give on top of `shift`; an
    /// option out of range is a usage error naming it.
    fn shift(
        &self,
        shift: crate::physics::temperature::TemperatureShift,
    ) -> Result<crate::physics::temperature::TemperatureShift, ExitCode> {
        use crate::physics::temperature::{ShiftError, ShiftField, ShiftLaw};
        let mut out = shift;
        if let Some(t) = self.reference_temperature_c {
            out.reference_temperature_c = t;
        }
        if let (Some(c1), Some(c2_k)) = (self.wlf_c1, self.wlf_c2_k) {
            out.law = ShiftLaw::Wlf { c1, c2_k };
        }
        if let Some(e) = self.activation_energy_kj_per_mol {
            out.law = ShiftLaw::Arrhenius {
                activation_energy_j_per_mol: e * 1e3,
            };
        }
        if self.constant_static_stiffness {
            out.entropic_static_stiffness = false;
        }
        let ShiftError::OutOfRange {
            field,
            value,
            allowed,
        } = match out.check(out.reference_temperature_c) {
            Ok(()) => return Ok(out),
            Err(e) => e,
        };
        let flag = match field {
            ShiftField::Temperature | ShiftField::ReferenceTemperature => {
                "--reference-temperature-c"
            }
            ShiftField::C1 => "--wlf-c1",
            ShiftField::C2 => "--wlf-c2-k",
            ShiftField::ActivationEnergy => "--activation-energy-kj-per-mol",
        };
        let shown = if field == ShiftField::ActivationEnergy {
            value / 1e3
        } else {
            value
        };
        Err(usage_error(&format!(
            "{flag} must be {} (got {shown})",
            allowed.replace(" J/mol", " kJ/mol")
        )))
    }
}

/// `railwear damper`: the absorber against temperature, as a table or JSON, and a chart.
fn run_damper(args: &DamperArgs) -> ExitCode {
    use crate::engine::absorber::{TemperatureSweep, absorber_temperature_report};
    let mut track = match args.track.choose() {
        Ok(ChosenTrack::Spec(s)) => s.track,
        Ok(ChosenTrack::Canonical(t)) => match t.params() {
            Ok(p) => p,
            Err(e) => {
                return usage_error(&format!("--{} {}", e.field.replace('_', "-"), e.message));
            }
        },
        Err(code) => return code,
    };
    track.damper.elastomer_shift = match args.shift(track.damper.elastomer_shift) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let sweep = TemperatureSweep {
        from_c: args.from_c,
        to_c: args.to_c,
        step_c: args.step_c,
    };
    let report = match absorber_temperature_report(&track, &sweep) {
        Ok(r) => r,
        Err(e) => return usage_error(&format!("--{} {}", e.field.replace('_', "-"), e.message)),
    };
    if let Some(path) = &args.chart {
        let fig = crate::chart::damper::absorber_temperature_figure(&report);
        let written = crate::chart::render_svg(&fig, &[], 560, 400)
            .map_err(|e| e.to_string())
            .and_then(|svg| std::fs::write(path, svg).map_err(|e| e.to_string()));
        if let Err(e) = written {
            return failure(&format!("cannot write {}: {e}", path.display()));
        }
    }
    let mut stdout = std::io::stdout().lock();
    finish(if args.json {
        write_json(&mut stdout, &report)
    } else {
        write_damper_table(&mut stdout, &report)
    })
}

/// The table of `railwear damper`: one row per temperature, a frequency and a loss factor
/// column per absorber mass.
fn write_damper_table(
    out: &mut impl Write,
    r: &crate::engine::absorber::AbsorberTemperatureReport,
) -> std::io::Result<()> {
    writeln!(
        out,
        "{} damper; elastomer tuned at {} °C, shifted by {}; static stiffness {}",
        r.damper.name(),
        r.shift.reference_temperature_c,
        r.shift.law,
        if r.shift.entropic_static_stiffness {
            "∝ T (entropic)"
        } else {
            "constant"
        }
    )?;
    let mut head = format!("{:>8} {:>12} {:>8}", "T (°C)", "a_T", "k_d/k_d0");
    for a in &r.absorbers {
        head += &format!(
            " {:>14} {:>8}",
            format!("f {:.0} kg (Hz)", a.mass_kg),
            "loss"
        );
    }
    writeln!(out, "{head}")?;
    for row in &r.rows {
        let mut line = format!(
            "{:>8} {:>12.4e} {:>8.4}",
            row.temperature_c, row.shift_factor, row.static_stiffness_ratio
        );
        for (f, l) in row.natural_frequency_hz.iter().zip(&row.loss_factor) {
            let f = f.map_or("–".to_string(), |f| format!("{f:.1}"));
            let l = l.map_or("–".to_string(), |l| format!("{l:.3}"));
            line += &format!(" {f:>14} {l:>8}");
        }
        writeln!(out, "{line}")?;
    }
    Ok(())
}

#[derive(clap::Args, Debug)]
struct NoiseArgs {
    #[command(flatten)]
    track: TrackArgs,
    /// Without --spec: the train (the paper's Table 1). With --spec the job's traffic is used.
    #[arg(long, value_enum, default_value = "freight", conflicts_with = "spec")]
    train: TrainArg,
    /// Without --spec: trains per day (0 to 10000), for the day's equivalent level.
    #[arg(long, allow_negative_numbers = true, conflicts_with = "spec")]
    trains_per_day: Option<f64>,
    /// Rail roughness, dB re 1 µm: 20 comma-separated band levels from 0.25 m to 0.00315 m
    /// [default: the job's initial roughness with --spec, else the ISO 3095 limit − 5 dB].
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    rail_roughness_db: Option<Vec<f64>>,
    /// Wheel roughness, dB re 1 µm: 20 band levels [default: the ISO 3095 limit].
    #[arg(
        long,
        value_delimiter = ',',
        allow_negative_numbers = true,
        conflicts_with = "smooth_wheel"
    )]
    wheel_roughness_db: Option<Vec<f64>>,
    /// A smooth wheel: the rail's roughness alone.
    #[arg(long)]
    smooth_wheel: bool,
    /// Receiver distance from the track centre line, m (1 to 1000).
    #[arg(long, default_value_t = 7.5, allow_negative_numbers = true)]
    receiver_distance_m: f64,
    /// Output: a JSON report, CSV (one row per train and band) or a table.
    #[arg(long, value_enum, default_value = "json")]
    format: NoiseFormatArg,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum NoiseFormatArg {
    Json,
    Csv,
    Table,
}

/// The traffic, contact, rail roughness and noise parameters `railwear noise` computes with.
fn noise_inputs(
    args: &NoiseArgs,
    chosen: &ChosenTrack,
) -> Result<
    (
        Vec<crate::engine::noise::NoiseTraffic>,
        crate::engine::noise::ContactSpec,
        Vec<f64>,
        crate::physics::noise::NoiseParams,
    ),
    ExitCode,
> {
    use crate::engine::noise::{ContactSpec, named_traffic, scenario_traffic};
    use crate::physics::bands::{BAND_COUNT, default_initial_spectrum_db};
    let (traffic, contact, initial) = match chosen {
        ChosenTrack::Spec(s) => (
            scenario_traffic(s),
            ContactSpec::of_scenario(s),
            s.initial_levels_db.to_vec(),
        ),
        ChosenTrack::Canonical(_) => {
            let kind = match args.train {
                TrainArg::Freight => TrainKind::Freight,
                TrainArg::Regional => TrainKind::Regional,
                TrainArg::Ice => TrainKind::Ice,
            };
            let t = named_traffic(kind, args.trains_per_day)
                .map_err(|e| usage_error(&format!("--{}", e.to_string().replace('_', "-"))))?;
            (
                vec![t],
                ContactSpec::default(),
                default_initial_spectrum_db().to_vec(),
            )
        }
    };
    let rail = args.rail_roughness_db.clone().unwrap_or(initial);
    if rail.len() != BAND_COUNT
        || rail
            .iter()
            .any(|l| !(l.is_finite() && (-60.0..=40.0).contains(l)))
    {
        return Err(usage_error(&format!(
            "--rail-roughness-db must be 20 band levels (0.25 m to 0.00315 m), each from -60 to 40 dB (got {} values)",
            rail.len()
        )));
    }
    let mut params = crate::physics::noise::NoiseParams {
        receiver_distance_m: args.receiver_distance_m,
        ..Default::default()
    };
    if args.smooth_wheel {
        params.wheel_roughness_db = vec![-400.0; BAND_COUNT];
    } else if let Some(w) = &args.wheel_roughness_db {
        if w.len() != BAND_COUNT
            || w.iter()
                .any(|l| !(l.is_finite() && (-60.0..=40.0).contains(l)))
        {
            return Err(usage_error(&format!(
                "--wheel-roughness-db must be 20 band levels (0.25 m to 0.00315 m), each from -60 to 40 dB (got {} values)",
                w.len()
            )));
        }
        params.wheel_roughness_db = w.clone();
    }
    if let Err(e) = params.validate() {
        return Err(usage_error(&format!(
            "--{}",
            e.to_string().replace('_', "-")
        )));
    }
    Ok((traffic, contact, rail, params))
}

fn run_noise(args: &NoiseArgs) -> ExitCode {
    use crate::engine::decay::DecayOptions;
    use crate::engine::noise::{NoiseReportError, noise_report, noise_track};
    let chosen = match args.track.choose() {
        Ok(c) => c,
        Err(code) => return code,
    };
    let (traffic, contact, rail, params) = match noise_inputs(args, &chosen) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let track = match &chosen {
        ChosenTrack::Spec(s) => Ok(s.track),
        ChosenTrack::Canonical(t) => t.params().map_err(|e| NoiseReportError::Invalid {
            field: e.field.to_string(),
            message: e.message,
        }),
    };
    let report = track
        .and_then(|t| {
            noise_track(
                &t,
                &DecayOptions::default(),
                &Interrupt::new(),
                MAX_DECAY_THREADS,
            )
        })
        .and_then(|t| noise_report(&t, &traffic, &contact, &rail, &params));
    let report = match report {
        Ok(r) => r,
        Err(NoiseReportError::Invalid { field, message }) => {
            return usage_error(&format!("--{} {message}", field.replace('_', "-")));
        }
        Err(e) => return failure(&e.to_string()),
    };
    let mut stdout = std::io::stdout().lock();
    finish(match args.format {
        NoiseFormatArg::Json => write_json(&mut stdout, &report),
        NoiseFormatArg::Csv => write_noise_csv(&mut stdout, &report),
        NoiseFormatArg::Table => write_noise_table(&mut stdout, &report),
    })
}

/// A CSV cell of an optional level (empty when absent).
fn cell(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| x.to_string())
}

fn write_noise_csv(
    out: &mut impl Write,
    report: &crate::engine::noise::NoiseReport,
) -> std::io::Result<()> {
    writeln!(
        out,
        "train,band_centre_hz,wavelength_m,roughness_db,contact_filter_db,decay_rate_db_per_m,\
         rail_velocity_db,wheel_velocity_db,rail_power_db,sleeper_power_db,total_power_db"
    )?;
    for t in &report.trains {
        for b in &t.bands {
            let n = &b.noise;
            writeln!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{}",
                t.label,
                n.band_centre_hz,
                n.wavelength_m,
                cell(n.roughness_db),
                n.contact_filter_db,
                n.decay_rate_db_per_m,
                cell(n.rail_velocity_db),
                cell(n.wheel_velocity_db),
                cell(b.rail_power_db),
                cell(b.sleeper_power_db),
                cell(b.total_power_db)
            )?;
        }
    }
    Ok(())
}

fn write_noise_table(
    out: &mut impl Write,
    report: &crate::engine::noise::NoiseReport,
) -> std::io::Result<()> {
    let shown = |v: Option<f64>| v.map_or_else(|| "-".to_string(), |x| format!("{x:.1}"));
    for t in &report.trains {
        writeln!(
            out,
            "{} at {} m/s: pass-by at {} m {:.1} dB(A) (rail {:.1}, sleepers {:.1}); \
             day level {}",
            t.label,
            t.speed_m_s,
            report.receiver_distance_m,
            t.passby_dba,
            t.rail_passby_dba,
            t.sleeper_passby_dba,
            shown(t.day_level_dba)
        )?;
        writeln!(
            out,
            "{:>8} {:>9} {:>9} {:>8} {:>10} {:>10} {:>10}",
            "f (Hz)", "λ (m)", "L_r (dB)", "DR dB/m", "rail (dB)", "sleeper", "total"
        )?;
        for b in &t.bands {
            writeln!(
                out,
                "{:>8} {:>9.4} {:>9} {:>8.2} {:>10} {:>10} {:>10}",
                b.noise.band_centre_hz,
                b.noise.wavelength_m,
                shown(b.noise.roughness_db),
                b.noise.decay_rate_db_per_m,
                shown(b.rail_power_db),
                shown(b.sleeper_power_db),
                shown(b.total_power_db)
            )?;
        }
    }
    writeln!(
        out,
        "day level of the traffic: {} dB(A)",
        shown(report.day_level_dba)
    )?;
    writeln!(out, "wheel: {}", report.wheel_component)
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum TrainArg {
    Freight,
    Regional,
    Ice,
}

#[derive(Clone, Copy, Debug, ValueEnum)]
enum ContactArg {
    Linear,
    Hertz,
}

#[derive(clap::Args, Debug)]
struct ForcesArgs {
    /// Train (the paper's Table 1).
    #[arg(long, value_enum, default_value = "freight")]
    train: TrainArg,
    #[command(flatten)]
    track: TrackArgs,
    /// Seed of the initial roughness (default spectrum: ISO 3095 limit − 5 dB).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Contact law.
    #[arg(long, value_enum, default_value = "linear")]
    contact: ContactArg,
    /// Write t (s), x (m) and the force (N) of each wheel at every step to this CSV file.
    #[arg(long)]
    history: Option<std::path::PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    format: FormatArg,
}

#[derive(Serialize)]
struct ForceLevels {
    leading: Vec<f64>,
    trailing: Vec<f64>,
}

#[derive(Serialize)]
struct ForcesOutput {
    train: &'static str,
    pads: &'static str,
    damper: &'static str,
    seed: u64,
    band_centre_m: Vec<f64>,
    roughness_level_db: Vec<f64>,
    force_level_db: ForceLevels,
    static_load_n: f64,
    max_force_n: f64,
    min_force_n: f64,
    contact_lost: bool,
    steps: usize,
    modal_states: usize,
    elapsed_s: f64,
}

fn run_forces(args: &ForcesArgs) -> ExitCode {
    let start = Instant::now();
    let kind = match args.train {
        TrainArg::Freight => TrainKind::Freight,
        TrainArg::Regional => TrainKind::Regional,
        TrainArg::Ice => TrainKind::Ice,
    };
    // The track: a job spec's whole `track`, or the canonical one with the chosen options.
    let track = match args.track.choose() {
        Err(code) => return code,
        Ok(ChosenTrack::Spec(scenario)) => scenario.spec.track.clone(),
        Ok(ChosenTrack::Canonical(t)) => {
            if let Err(e) = t.params() {
                return usage_error(&format!("--{} {}", e.field.replace('_', "-"), e.message));
            }
            let mut track = TrackSpec {
                pads: t.pads,
                damper: t.damper,
                tuning_hz: t.tuning_hz,
                ..TrackSpec::default()
            };
            if let Some(c) = t.clip_length_m {
                track.clip_length_m = c;
            }
            if let Some(f) = t.tunings_hz {
                track.two_frequency.tunings_hz = f;
            }
            track
        }
    };
    let (pads, design) = (track.pads, track.damper);
    let spec = JobSpec {
        name: format!("forces {} {} {}", kind.name(), pads.name(), design.name()),
        track,
        traffic: vec![TrafficEntry::with_share(TrainRef::Named(kind), 1.0)],
        iterations: 1,
        initial_roughness: RoughnessSpec {
            seed: args.seed,
            ..RoughnessSpec::default()
        },
        contact: match args.contact {
            ContactArg::Linear => ContactKind::Linear,
            ContactArg::Hertz => ContactKind::Hertz,
        },
        ..JobSpec::default()
    };
    // The forces of the engine's own route: the same scenario, context and interaction a job
    // with this single train computes in its first iteration.
    let computed = (|| -> Result<(ForcesOutput, InteractionResult), String> {
        let scenario = spec.validate().map_err(|e| e.to_string())?;
        let train = scenario.trains[0].train;
        let engine = Engine::new(scenario).map_err(|e| e.to_string())?;
        let r = engine
            .train_forces(engine.initial_profile(), 0)
            .map_err(|e| e.to_string())?;
        let out = ForcesOutput {
            train: kind.name(),
            pads: pads.name(),
            damper: design.name(),
            seed: args.seed,
            band_centre_m: nominal_centres_m().to_vec(),
            roughness_level_db: engine.initial_levels_db(),
            force_level_db: ForceLevels {
                leading: r.band_levels_db(1).to_vec(),
                trailing: r.band_levels_db(0).to_vec(),
            },
            static_load_n: train.static_load_n,
            max_force_n: r.max_force_n(),
            min_force_n: r.min_force_n(),
            contact_lost: r.contact_lost,
            steps: r.steps(),
            modal_states: engine.modal_states(),
            elapsed_s: start.elapsed().as_secs_f64(),
        };
        Ok((out, r))
    })();
    let (out, result) = match computed {
        Ok(v) => v,
        Err(e) => return failure(&e),
    };
    if let Some(path) = &args.history {
        let written = std::fs::File::create(path).and_then(|f| {
            let mut w = std::io::BufWriter::new(f);
            writeln!(
                w,
                "t_s,x_trailing_m,force_trailing_n,x_leading_m,force_leading_n"
            )?;
            for n in 0..result.force_n[0].len() {
                writeln!(
                    w,
                    "{:e},{},{},{},{}",
                    n as f64 * result.dt_s,
                    result.position_m(0, n),
                    result.force_n[0][n],
                    result.position_m(1, n),
                    result.force_n[1][n]
                )?;
            }
            w.flush()
        });
        if let Err(e) = written {
            return failure(&format!("cannot write {}: {e}", path.display()));
        }
    }
    let mut stdout = std::io::stdout().lock();
    finish(match args.format {
        FormatArg::Json => write_json(&mut stdout, &out),
        FormatArg::Csv => (|| {
            writeln!(
                stdout,
                "band_centre_m,roughness_level_db,force_trailing_db,force_leading_db"
            )?;
            for i in 0..out.band_centre_m.len() {
                writeln!(
                    stdout,
                    "{},{},{},{}",
                    out.band_centre_m[i],
                    out.roughness_level_db[i],
                    out.force_level_db.trailing[i],
                    out.force_level_db.leading[i]
                )?;
            }
            Ok(())
        })(),
    })
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    /// Job specification (JSON; `railwear spec --example` prints one).
    job: std::path::PathBuf,
    /// Write the full result here instead of standard output.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
    #[command(flatten)]
    threads: ThreadsArg,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

#[derive(Serialize)]
struct RunOutput<'a> {
    spec: &'a JobSpec,
    band_centre_m: Vec<f64>,
    initial_roughness_level_db: Vec<f64>,
    iso3095_limit_db: Vec<f64>,
    iterations: Vec<IterationResult>,
}

/// Reads and validates a job spec file (see [`read_spec`]).
fn read_job(path: &std::path::Path) -> Result<Scenario, ExitCode> {
    read_spec(path, |t| parse_spec(t)?.validate())
}

fn run_job(args: &RunArgs) -> ExitCode {
    let scenario = match read_job(&args.job) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let start = Instant::now();
    let iterations = scenario.spec.iterations;
    let passes = scenario.spec.passes_per_iteration;
    let engine = match Engine::new(scenario) {
        Ok(e) => e,
        Err(e) => return failure(&e.to_string()),
    };
    let bar = progress_bar(
        args.quiet,
        u64::from(iterations),
        "{spinner} iteration {pos}/{len} [{bar:30}] {msg} elapsed {elapsed_precise} eta {eta_precise}",
    );
    let cancel = AtomicBool::new(false);
    let mut results = Vec::with_capacity(iterations as usize);
    let outcome = engine.run(
        engine.initial_state(),
        iterations,
        args.threads.get(),
        &cancel,
        |r, _| {
            bar.set_position(u64::from(r.iteration));
            bar.set_message(format!("{:.3e} passes", r.cumulative_passes));
            results.push(r.clone());
        },
    );
    bar.finish_and_clear();
    if let Err(e) = outcome {
        return failure(&e.to_string());
    }
    let centres = nominal_centres_m();
    if let Some(last) = results.last() {
        let mut order: Vec<usize> = (0..centres.len()).collect();
        order.sort_by(|&a, &b| {
            last.growth_rate_per_pass[b].total_cmp(&last.growth_rate_per_pass[a])
        });
        eprintln!(
            "{} iterations of {passes:.3e} wheel passages in {:.1} s; fastest-growing bands:",
            results.len(),
            start.elapsed().as_secs_f64()
        );
        eprintln!("  band (m)   growth per passage   level (dB re 1 µm)");
        for &i in order.iter().take(5) {
            eprintln!(
                "  {:<9}  {:>+18.3e}   {:>8.2}",
                centres[i], last.growth_rate_per_pass[i], last.roughness_level_db[i]
            );
        }
    }
    let out = RunOutput {
        spec: &engine.scenario().spec,
        band_centre_m: centres.to_vec(),
        initial_roughness_level_db: engine.initial_levels_db(),
        iso3095_limit_db: ISO3095_LIMIT_DB.to_vec(),
        iterations: results,
    };
    let written = match &args.out {
        Some(path) => std::fs::File::create(path)
            .and_then(|f| {
                let mut w = std::io::BufWriter::new(f);
                write_json(&mut w, &out)?;
                w.flush()
            })
            .map_err(|e| std::io::Error::other(format!("{}: {e}", path.display()))),
        None => write_json(&mut std::io::stdout().lock(), &out),
    };
    finish(written)
}

#[derive(clap::Args, Debug)]
struct SpecArgs {
    /// Print a complete example specification with every default filled in.
    #[arg(long)]
    example: bool,
    /// Validate this specification and print it normalised (defaults filled in).
    file: Option<std::path::PathBuf>,
}

fn run_spec(args: &SpecArgs) -> ExitCode {
    let spec = match (&args.file, args.example) {
        (Some(path), _) => match read_job(path) {
            Ok(s) => s.spec,
            Err(code) => return code,
        },
        (None, true) => JobSpec::default(),
        (None, false) => return usage_error("give --example or a FILE to validate"),
    };
    let mut stdout = std::io::stdout().lock();
    finish(
        serde_json::to_writer_pretty(&mut stdout, &spec)
            .map_err(std::io::Error::other)
            .and_then(|_| writeln!(stdout)),
    )
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if !e.use_stderr() => {
            // --help and --version.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            // One line: the error and the allowed values, without the usage block.
            let rendered = e.render().to_string();
            let line: Vec<&str> = rendered
                .lines()
                .map(str::trim)
                .filter(|l| {
                    !l.is_empty()
                        && !l.starts_with("For more information")
                        && !l.starts_with("Usage:")
                })
                .collect();
            eprintln!("railwear: {}", line.join(" "));
            return ExitCode::from(2);
        }
    };
    match cli.command {
        Command::Receptance(args) => run_receptance(&args),
        Command::Decay(args) => run_decay(&args),
        Command::Noise(args) => run_noise(&args),
        Command::Damper(args) => run_damper(&args),
        Command::Contact(args) => run_contact(&args),
        Command::Forces(args) => run_forces(&args),
        Command::Roughness(args) => run_roughness(&args),
        Command::Calibrate(args) => run_calibrate(&args),
        Command::Run(args) => run_job(&args),
        Command::Spec(args) => run_spec(&args),
        Command::Study(args) => run_study(&args),
        Command::Optimise(args) => run_optimise(&args),
        Command::Tradeoff(args) => run_tradeoff(&args),
        Command::Paper(args) => crate::report::run(args),
        Command::Serve(args) => crate::service::run(args),
        Command::Worker(args) => crate::service::run_worker(args),
        Command::Backup(args) => {
            run_backup_or_restore(crate::service::store::backup::backup(&args.db, &args.out))
        }
        Command::Restore(args) => run_backup_or_restore(crate::service::store::backup::restore(
            &args.backup,
            &args.db,
            args.force,
        )),
    }
}

#[derive(clap::Args, Debug)]
struct StudyArgs {
    /// Study specification (JSON; see `examples/studies/`).
    study: std::path::PathBuf,
    /// Write results.json, results.csv, results.md and the SVG charts of every metric (its
    /// line chart, its paired difference from the baseline, its heat map) here (created if
    /// missing); without it the results JSON goes to standard output.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
    #[command(flatten)]
    threads: ThreadsArg,
    #[command(flatten)]
    context_cache: ContextCacheArg,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// The progress bar of a long command: `total` steps drawn with `template` (indicatif's), or
/// none with `--quiet`.
fn progress_bar(quiet: bool, total: u64, template: &str) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    let style = ProgressStyle::with_template(template)
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
    bar.set_style(style);
    bar
}

/// Reads the JSON document at `path` and parses it with `parse`; otherwise the usage error
/// (exit 2) that names the file, or the field and its allowed range.
fn read_spec<T>(
    path: &std::path::Path,
    parse: impl FnOnce(&str) -> Result<T, crate::engine::spec::SpecError>,
) -> Result<T, ExitCode> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| usage_error(&format!("cannot read {}: {e}", path.display())))?;
    parse(&text).map_err(|e| {
        let field = if e.field.is_empty() {
            "(document)"
        } else {
            &e.field
        };
        usage_error(&format!("{field}: {}", e.message))
    })
}

/// Runs a study through the engine's own route (`engine::study::run_local`) and aggregates
/// it with the function the service uses.
fn run_study(args: &StudyArgs) -> ExitCode {
    use crate::engine::study::{aggregate, facts_of, parse_study, run_local};
    let expanded = match read_spec(&args.study, |t| parse_study(t)?.expand(100_000)) {
        Ok(e) => e,
        Err(code) => return code,
    };
    let provenance = provenance("study", &expanded.spec, &expanded.spec.base);
    let start = Instant::now();
    let total: u64 = expanded
        .runs
        .iter()
        .map(|r| u64::from(r.scenario.spec.iterations))
        .sum();
    let bar = progress_bar(
        args.quiet,
        total,
        "{spinner} study iterations {pos}/{len} [{bar:30}] elapsed {elapsed_precise} eta {eta_precise}",
    );
    let contexts = args.context_cache.cache();
    let outcomes = run_local(&expanded, args.threads.get(), &contexts, &|| bar.inc(1));
    bar.finish_and_clear();
    let runs_s = start.elapsed().as_secs_f64();
    // Nothing sets this interrupt: the command line computes to the end.
    let facts = match facts_of(&expanded, &contexts, &Interrupt::new(), MAX_DECAY_THREADS) {
        Ok(Some(f)) => f,
        Ok(None) => return failure("track facts: interrupted"),
        Err(e) => return failure(&format!("track facts: {e}")),
    };
    let results = aggregate(&expanded, &facts, &outcomes);
    let total_s = start.elapsed().as_secs_f64();
    eprintln!(
        "{} runs of {} points in {total_s:.1} s (runs {runs_s:.1} s, track facts {:.1} s); {} track contexts built",
        expanded.runs.len(),
        expanded.points.len(),
        total_s - runs_s,
        contexts.builds()
    );
    write_results(
        args.out.as_deref(),
        &results,
        "results.json",
        &provenance,
        |write| {
            write("results.csv", results.to_csv().as_bytes())?;
            write("results.md", results.to_markdown().as_bytes())?;
            let group = (results.axes.len() > 1).then_some(1);
            for column in &results.columns {
                let name = &column.name;
                let fig = crate::chart::study::metric_figure(&results, name, 0, group)
                    .map_err(|e| e.to_string())?;
                let svg = crate::chart::render_svg(&fig, &[], 720, 440)?;
                write(&format!("{name}.svg"), svg.as_bytes())?;
                if column.kind() == crate::engine::study::Kind::Seeded {
                    let fig = crate::chart::study::difference_figure(&results, name, 0, group)
                        .map_err(|e| e.to_string())?;
                    let svg = crate::chart::render_svg(&fig, &[], 720, 440)?;
                    write(&format!("{name}.difference.svg"), svg.as_bytes())?;
                }
                if results.axes.len() > 1 {
                    let map = crate::chart::study::heatmap_svg(&results, name, 0, 1, 720, 440)
                        .map_err(|e| e.to_string())?;
                    write(&format!("{name}.heatmap.svg"), map.as_bytes())?;
                }
            }
            Ok(())
        },
    )
}

/// `provenance.json` of a study or an optimisation (`crate::provenance`): the spec as run,
/// its base job spec with every default, and the version and commit it is made with.
fn provenance(command: &'static str, spec: &impl Serialize, base: &serde_json::Value) -> Vec<u8> {
    let record = crate::provenance::Provenance {
        command,
        spec: serde_json::to_value(spec).unwrap_or_default(),
        base: crate::engine::spec::parse_spec(&base.to_string())
            .ok()
            .and_then(|b| serde_json::to_value(b).ok())
            .unwrap_or_default(),
        made_with: crate::provenance::MadeWith::here(),
    };
    let mut json = serde_json::to_vec_pretty(&record).unwrap_or_default();
    json.push(b'\n');
    json
}

/// The results of a study or an optimisation: as JSON on standard output without `--out`;
/// with it, into that directory as `name` (pretty JSON) and `provenance.json`, then the files
/// `more` writes (CSV, Markdown, charts).
fn write_results(
    out: Option<&std::path::Path>,
    value: &impl Serialize,
    name: &str,
    provenance: &[u8],
    more: impl FnOnce(&dyn Fn(&str, &[u8]) -> Result<(), String>) -> Result<(), String>,
) -> ExitCode {
    let Some(dir) = out else {
        return finish(write_json(&mut std::io::stdout().lock(), value));
    };
    write_outputs(dir, |write| {
        let json = serde_json::to_vec_pretty(value).map_err(|e| e.to_string())?;
        write(name, &json)?;
        write("provenance.json", provenance)?;
        more(write)
    })
}

/// Creates `dir` and runs `files` with a writer of one file in it (name, bytes); exit 0, or
/// a failure naming the file that could not be created or written.
fn write_outputs(
    dir: &std::path::Path,
    files: impl FnOnce(&dyn Fn(&str, &[u8]) -> Result<(), String>) -> Result<(), String>,
) -> ExitCode {
    let written = std::fs::create_dir_all(dir)
        .map_err(|e| format!("cannot create {}: {e}", dir.display()))
        .and_then(|()| {
            files(&|name: &str, bytes: &[u8]| {
                std::fs::write(dir.join(name), bytes)
                    .map_err(|e| format!("cannot write {}: {e}", dir.join(name).display()))
            })
        });
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => failure(&e),
    }
}

#[derive(clap::Args, Debug)]
struct OptimiseArgs {
    /// Optimisation specification (JSON; see `examples/optimisations/` and docs/optimise.md).
    spec: std::path::PathBuf,
    /// Write optimisation.json, evaluations.csv and the charts (convergence.svg, and
    /// variable-<i>.svg for each variable i, 0-based) here (created if missing); without it
    /// the result JSON goes to standard output.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
    #[command(flatten)]
    threads: ThreadsArg,
    #[command(flatten)]
    context_cache: ContextCacheArg,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// Runs an optimisation: argmin's particle swarm (`engine::optimise::optimise`), each
/// generation's points run as one study through the engine's own route.
fn run_optimise(args: &OptimiseArgs) -> ExitCode {
    use crate::engine::optimise::{EngineEvaluator, optimise, parse_optimisation};
    let problem = match read_spec(&args.spec, |t| parse_optimisation(t)?.check(100_000)) {
        Ok(p) => p,
        Err(code) => return code,
    };
    let mut spec = problem.spec.clone();
    spec.seeds = Some(crate::engine::study::Seeds::List(problem.seeds.clone()));
    let provenance = provenance("optimise", &spec, &spec.base);
    let start = Instant::now();
    // Iterations of every job the budget allows (a cached point costs none).
    let per_job = problem
        .spec
        .base
        .get("iterations")
        .and_then(serde_json::Value::as_u64)
        .unwrap_or_else(|| u64::from(JobSpec::default().iterations));
    let total = per_job * (problem.spec.budget * problem.seeds.len()) as u64;
    let bar = progress_bar(
        args.quiet,
        total,
        "{spinner} optimise iterations {pos}/{len} [{bar:30}] elapsed {elapsed_precise} {msg}",
    );
    let evaluator = EngineEvaluator {
        threads: args.threads.get(),
        contexts: args.context_cache.cache(),
        on_iteration: &|| bar.inc(1),
    };
    let evaluated = std::sync::atomic::AtomicUsize::new(0);
    let result = optimise(&problem, &evaluator, &|batch| {
        let n = evaluated.fetch_add(batch.len(), std::sync::atomic::Ordering::Relaxed);
        bar.set_message(format!("{} evaluations", n + batch.len()));
    });
    bar.finish_and_clear();
    let result = match result {
        Ok(r) => r,
        Err(e) => return failure(&e),
    };
    let n = result.evaluations.len().max(1);
    eprintln!(
        "{} evaluations ({} jobs) in {:.1} s ({:.2} s per evaluation); {} generations; {}; \
         best: {}",
        result.evaluations.len(),
        result.evaluations.len() * result.seeds.len(),
        start.elapsed().as_secs_f64(),
        start.elapsed().as_secs_f64() / n as f64,
        result.generations,
        result.stopped,
        match result.best_evaluation() {
            Some(b) => format!(
                "{:?} → {} = {:e} {}",
                b.variables,
                result.objective,
                b.objective.unwrap_or(f64::NAN),
                result.objective_unit
            ),
            None => "no feasible point".into(),
        }
    );
    if let Some(c) = &result.comparison {
        let paired = |p: Option<crate::engine::study::Paired>| match p {
            Some(p) => match p.interval {
                Some([lo, hi]) => format!(
                    "{:e} [{lo:e}, {hi:e}] {} (95 %, {} seeds paired)",
                    p.mean,
                    if p.called { "called" } else { "not called" },
                    p.pairs
                ),
                None => format!("{:e} (one seed: no interval)", p.mean),
            },
            None => "no paired seeds".into(),
        };
        if let Some(b) = &c.baseline {
            eprintln!("optimum − baseline: {}", paired(b.optimum_minus_baseline));
        }
        if let Some(g) = &c.grid {
            eprintln!(
                "optimum − best of the equal-budget grid ({} per variable, best {}): {}",
                g.points_per_variable,
                g.best.map_or("none feasible".into(), |i| format!(
                    "{:?}",
                    g.evaluations[i].variables
                )),
                paired(g.optimum_minus_best)
            );
        }
    }
    write_results(
        args.out.as_deref(),
        &result,
        "optimisation.json",
        &provenance,
        |write| {
            write("evaluations.csv", result.to_csv().as_bytes())?;
            let fig = crate::chart::optimise::convergence_figure(&result);
            let svg = crate::chart::render_svg(&fig, &[], 720, 440)?;
            write("convergence.svg", svg.as_bytes())?;
            for i in 0..result.variables.len() {
                let fig = crate::chart::optimise::variable_figure(&result, i)
                    .map_err(|e| e.to_string())?;
                let svg = crate::chart::render_svg(&fig, &[], 720, 440)?;
                write(&format!("variable-{i}.svg"), svg.as_bytes())?;
            }
            Ok(())
        },
    )
}

#[derive(clap::Args, Debug)]
struct TradeoffArgs {
    /// An optimisation's result (`optimisation.json` of `railwear optimise --out`, or the
    /// service's `GET /v1/optimisations/{id}/result`).
    result: std::path::PathBuf,
    /// The traded metric: one of the optimisation's metric constraints
    /// (`noise_passby_at_fitting_dba.freight`, `noise_day_at_fitting_dba`, …).
    #[arg(long)]
    metric: String,
    /// Write tradeoff.json, tradeoff.svg and tradeoff-provenance.json here (created if
    /// missing; the optimisation's own directory is fine); without it the JSON goes to
    /// standard output.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

/// The trade-off of a stored optimisation result ([`crate::engine::optimise::trade_off`]):
/// nothing is run.
fn run_tradeoff(args: &TradeoffArgs) -> ExitCode {
    use crate::engine::optimise::{OptimisationResult, TradeOffError, trade_off};
    let text = match std::fs::read_to_string(&args.result) {
        Ok(t) => t,
        Err(e) => return usage_error(&format!("cannot read {}: {e}", args.result.display())),
    };
    let result: OptimisationResult = match serde_json::from_str(&text) {
        Ok(r) => r,
        Err(e) => {
            return usage_error(&format!(
                "{}: not an optimisation result ({e})",
                args.result.display()
            ));
        }
    };
    let t = match trade_off(&result, &args.metric) {
        Ok(t) => t,
        Err(TradeOffError::UnknownMetric(why)) => return usage_error(&format!("--metric {why}")),
    };
    let spec = serde_json::json!({
        "result": args.result.display().to_string(),
        "metric": args.metric,
    });
    let Some(dir) = args.out.as_deref() else {
        return finish(write_json(&mut std::io::stdout().lock(), &t));
    };
    // Its own provenance file: the directory may be the optimisation's own, whose
    // provenance.json it must not replace.
    let provenance = provenance("tradeoff", &spec, &serde_json::Value::Null);
    write_outputs(dir, |write| {
        let json = serde_json::to_vec_pretty(&t).map_err(|e| e.to_string())?;
        write("tradeoff.json", &json)?;
        write("tradeoff-provenance.json", &provenance)?;
        let fig = crate::chart::optimise::tradeoff_figure(&t);
        let svg = crate::chart::render_svg(&fig, &[], 720, 440)?;
        write("tradeoff.svg", svg.as_bytes())
    })
}
