//! Pure numerics of the model: no I/O, no async, no parsing of user input.
//!
//! One file per concept, in pipeline order: the beam [`element`], the [`track`] assembly and its
//! [`damper`]s, the first-order [`modal`] basis, the rail's own loss in it ([`rail_loss`]) and the loss
//! factor a harmonic response shows ([`loss_factor`]), the [`receptance`] and the track [`decay`]
//! rate; the independent [`analytic`] receptance used to check them; one-third-octave
//! [`bands`] (with the corrugation range), the rail [`profile`], rail [`roughness`] synthesis
//! and the band [`spectrum`] estimator; the EN 15610 processing of a [`measured`] record; the
//! trains ([`vehicle`]), the wheel–rail [`contact`] (Hertz geometry, contact filter, normal and
//! tangential laws), the time-domain wheel–rail [`interaction`], the frictional-work
//! [`wear`] and its non-steady tangential contact ([`transient`]), the wear of a wheel
//! [`passage`] by either, and the [`wear_response`] to a harmonic load that compares the two;
//! the rolling [`noise`] the roughness radiates (TWINS-type); the cooperative stop flag of long computations ([`interrupt`]).

pub mod analytic;
pub mod bands;
pub mod contact;
pub mod damper;
pub mod decay;
pub mod element;
pub mod fft;
pub mod interaction;
pub mod interrupt;
pub mod kalker3d;
pub mod loss_factor;
pub mod measured;
pub mod modal;
pub mod modal_step;
pub mod noise;
pub mod parallel;
pub mod passage;
pub mod profile;
pub mod rail_loss;
pub mod receptance;
pub mod roughness;
pub mod spectrum;
pub mod temperature;
pub mod track;
pub mod transient;
pub mod vehicle;
pub mod wear;
pub mod wear_filter;
pub mod wear_response;
