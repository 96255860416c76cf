//! The track's response at the wheel–rail contact for the noise model (docs/noise.md §2): per
//! one-third-octave band and quadrature frequency, the rail's complex point receptance at the
//! contact and the sum over every sleeper of its squared receptance, from the exact FE dynamic
//! stiffness of the decay track ([`DirectSolver`], the direct route of docs/model.md §3).
//!
//! Contact positions (**choice**): mid-span of the bay just past the middle of the track (the
//! decay rate's excitation, [`summation_nodes`]) and the rail node above the sleeper before it;
//! the noise model averages the squared vibrations of the two, as a wheel rolling along a bay
//! sees both.

use faer::{Mat, c64};

use super::error::NoiseError;
use crate::physics::bands::FrequencyBand;
use crate::physics::decay::summation_nodes;
use crate::physics::interrupt::Interrupt;
use crate::physics::receptance::{DirectSolver, RailDamping, ReceptanceError};
use crate::physics::track::TrackModel;

/// The track at one contact position and one frequency, per newton of contact force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointResponse {
    /// Rail point receptance α_R at the contact, m/N (vertical, downward positive).
    pub rail_receptance: c64,
    /// Σₙ |u_s,n|² over every sleeper n for a unit force at the contact, m²/N².
    pub sleeper_receptance_sq: f64,
}

/// The track at one quadrature frequency of a band.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponse {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Quadrature weight, Hz (the weights of a band sum to its bandwidth).
    pub weight_hz: f64,
    /// One response per contact position.
    pub at: Vec<PointResponse>,
}

/// The track over one band.
#[derive(Clone, Debug, PartialEq)]
pub struct BandResponse {
    /// The band.
    pub band: FrequencyBand,
    /// Its quadrature frequencies.
    pub frequencies: Vec<FrequencyResponse>,
}

/// The track's contact response over a set of bands.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackResponse {
    /// Positions of the contact, m along the rail.
    pub contact_x_m: Vec<f64>,
    /// One entry per band, in the order asked for.
    pub bands: Vec<BandResponse>,
}

/// The contact positions of [`track_response`]: the mid-span node of the decay rate's
/// excitation and the node above the sleeper before it (rail node indices).
pub fn contact_nodes(model: &TrackModel) -> [usize; 2] {
    let (x0, _, _) = summation_nodes(model);
    [x0, x0 - model.params.elements_per_bay / 2]
}

/// The contact response of `model` over `bands`, `frequencies_per_band` quadrature
/// frequencies each ([`FrequencyBand::quadrature`]), with the rail's damping `rail_damping`.
/// Stops with [`NoiseError::Interrupted`] at the first frequency after `interrupt` is set;
/// the bands are spread over at most `max_threads` threads (bit-identical for any count).
pub fn track_response(
    model: &TrackModel,
    bands: &[FrequencyBand],
    frequencies_per_band: usize,
    rail_damping: RailDamping,
    interrupt: &Interrupt,
    max_threads: usize,
) -> Result<TrackResponse, NoiseError> {
    let solver = DirectSolver::with_rail_damping(model, rail_damping)?;
    let nodes = contact_nodes(model);
    let mut rhs = Mat::<c64>::zeros(solver.ndof(), nodes.len());
    let mut force_dofs = Vec::with_capacity(nodes.len());
    for (j, &node) in nodes.iter().enumerate() {
        let dof = model.rail_w[node].ok_or(ReceptanceError::NotOnRail {
            x_m: model.node_x_m(node),
        })?;
        rhs[(dof, j)] = c64::new(1.0, 0.0);
        force_dofs.push(dof);
    }
    let sleepers: Vec<usize> = model.sleeper.iter().flatten().copied().collect();
    let band_response = |band: &FrequencyBand| -> Result<BandResponse, NoiseError> {
        let mut frequencies = Vec::with_capacity(frequencies_per_band);
        for (f, w) in band.quadrature(frequencies_per_band) {
            if interrupt.is_set() {
                return Err(NoiseError::Interrupted);
            }
            let u = solver.solve(core::f64::consts::TAU * f, rhs.as_ref())?;
            let at = force_dofs
                .iter()
                .enumerate()
                .map(|(j, &dof)| PointResponse {
                    rail_receptance: u[(dof, j)],
                    sleeper_receptance_sq: sleepers.iter().map(|&s| u[(s, j)].norm_sqr()).sum(),
                })
                .collect();
            frequencies.push(FrequencyResponse {
                frequency_hz: f,
                weight_hz: w,
                at,
            });
        }
        Ok(BandResponse {
            band: *band,
            frequencies,
        })
    };
    // The bands are independent: spread over up to `max_threads` threads (never more than the
    // machine's cores); each band is the same arithmetic whatever the count, so bit-identical.
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, max_threads.max(1))
        .min(bands.len().max(1));
    let out =
        crate::physics::parallel::map_indexed(bands.len(), threads, |i| band_response(&bands[i]))
            .into_iter()
            .collect::<Result<Vec<_>, _>>()?;
    Ok(TrackResponse {
        contact_x_m: nodes.iter().map(|&n| model.node_x_m(n)).collect(),
        bands: out,
    })
}
