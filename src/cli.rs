//! The command line: thin wrappers that parse options, call the library, print JSON or CSV.

use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use serde::Serialize;

use crate::physics::damper::DamperDesign;
use crate::physics::modal::{ModalBasis, ModalParams};
use crate::physics::receptance::{
    DirectSolver, Method, Route, find_pinned_pinned, log_frequencies, pinned_pinned_grid,
    point_receptances,
};
use crate::physics::track::{Pads, TrackModel, TrackParams};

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
        }
    }
}

#[derive(clap::Args, Debug)]
struct ReceptanceArgs {
    /// Rail pads: soft (2e8 N/m) or stiff (8e8 N/m).
    #[arg(long, value_enum, default_value = "soft")]
    pads: PadsArg,
    /// Rail damper design.
    #[arg(long, value_enum, default_value = "none")]
    damper: DamperArg,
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

#[derive(Serialize)]
struct Curve {
    x_m: f64,
    magnitude_m_per_n: Vec<f64>,
    phase_rad: Vec<f64>,
}

#[derive(Serialize)]
struct ReceptanceOutput {
    method: &'static str,
    pads: &'static str,
    damper: &'static str,
    frequency_hz: Vec<f64>,
    above_sleeper: Curve,
    mid_span: Curve,
    pinned_pinned_hz: f64,
    pinned_pinned_level_db: f64,
    modes: usize,
    elapsed_s: f64,
}

/// A one-line usage error: printed to stderr, exit status 2.
fn usage_error(message: &str) -> ExitCode {
    eprintln!("railwear: error: {message}");
    ExitCode::from(2)
}

fn run_receptance(args: &ReceptanceArgs) -> ExitCode {
    if !(args.from.is_finite() && args.from > 0.0) {
        return usage_error(&format!(
            "--from must be a finite frequency > 0 Hz (got {})",
            args.from
        ));
    }
    if !(args.to.is_finite() && args.to > args.from) {
        return usage_error(&format!(
            "--to must be finite and greater than --from = {} Hz (got {})",
            args.from, args.to
        ));
    }
    if !(1..=100_000).contains(&args.points) {
        return usage_error(&format!(
            "--points must be between 1 and 100000 (got {})",
            args.points
        ));
    }
    let start = Instant::now();
    let pads: Pads = args.pads.into();
    let design: DamperDesign = args.damper.into();
    let params = TrackParams::canonical(pads, design);
    let result = (|| -> Result<ReceptanceOutput, String> {
        let model = TrackModel::new(&params).map_err(|e| e.to_string())?;
        let above = model.nearest_node(15.0);
        let mid = model.nearest_node(15.3);
        let freqs = log_frequencies(args.from, args.to, args.points as usize);
        let grid = pinned_pinned_grid();
        let (curves, pp, modes, method) = match args.method {
            MethodArg::Direct => {
                let solver = DirectSolver::new(&model).map_err(|e| e.to_string())?;
                let c = point_receptances(&model, Route::Direct(&solver), &[above, mid], &freqs)
                    .map_err(|e| e.to_string())?;
                let g = point_receptances(&model, Route::Direct(&solver), &[above], &grid)
                    .map_err(|e| e.to_string())?;
                (c, g, 0, Method::Direct)
            }
            MethodArg::Modal => {
                let basis =
                    ModalBasis::new(&model, &ModalParams::default()).map_err(|e| e.to_string())?;
                let c = point_receptances(&model, Route::Modal(&basis), &[above, mid], &freqs)
                    .map_err(|e| e.to_string())?;
                let g = point_receptances(&model, Route::Modal(&basis), &[above], &grid)
                    .map_err(|e| e.to_string())?;
                (c, g, basis.modes(), Method::Modal)
            }
        };
        let pinned = find_pinned_pinned(&pp.frequency_hz, &pp.curves[0])
            .ok_or_else(|| "no antiresonance found between 500 and 1400 Hz".to_string())?;
        let curve = |node: usize, h: &[faer::c64]| Curve {
            x_m: model.node_x_m(node),
            magnitude_m_per_n: h.iter().map(|v| v.norm()).collect(),
            phase_rad: h.iter().map(|v| v.arg()).collect(),
        };
        Ok(ReceptanceOutput {
            method: method.name(),
            pads: pads.name(),
            damper: design.name(),
            frequency_hz: freqs,
            above_sleeper: curve(above, &curves.curves[0]),
            mid_span: curve(mid, &curves.curves[1]),
            pinned_pinned_hz: pinned.frequency_hz,
            pinned_pinned_level_db: pinned.level_db,
            modes,
            elapsed_s: start.elapsed().as_secs_f64(),
        })
    })();
    let out = match result {
        Ok(o) => o,
        Err(e) => {
            eprintln!("railwear: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut stdout = std::io::stdout().lock();
    let written = match args.format {
        FormatArg::Json => serde_json::to_writer(&mut stdout, &out)
            .map_err(std::io::Error::other)
            .and_then(|_| writeln!(stdout)),
        FormatArg::Csv => write_receptance_csv(&mut stdout, &out),
    };
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("railwear: cannot write output: {e}");
            ExitCode::FAILURE
        }
    }
}

fn write_receptance_csv(w: &mut impl Write, o: &ReceptanceOutput) -> std::io::Result<()> {
    writeln!(
        w,
        "frequency_hz,above_sleeper_magnitude_m_per_n,above_sleeper_phase_rad,mid_span_magnitude_m_per_n,mid_span_phase_rad"
    )?;
    for i in 0..o.frequency_hz.len() {
        writeln!(
            w,
            "{},{:e},{},{:e},{}",
            o.frequency_hz[i],
            o.above_sleeper.magnitude_m_per_n[i],
            o.above_sleeper.phase_rad[i],
            o.mid_span.magnitude_m_per_n[i],
            o.mid_span.phase_rad[i]
        )?;
    }
    Ok(())
}

/// Entry point of the binary.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli.command {
        Command::Receptance(args) => run_receptance(&args),
    }
}
