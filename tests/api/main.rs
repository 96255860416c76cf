//! API, reliability, dashboard (real browser) and container-file tests of `railwear serve`,
//! compiled as one binary around one harness (`helpers`).

mod admission;
mod auth;
mod backup;
mod conformance;
mod contract;
mod crash;
mod dashboard;
mod docker;
mod extract;
mod helpers;
mod input;
mod jobs;
mod noise;
mod ops;
mod optimisations;
mod pg;
mod ratelimit;
mod robust;
mod roughness;
mod routes_jobs;
mod routes_spectra;
mod scale;
mod store;
mod store_migrations;
mod store_postgres;
mod studies;
mod thread_time;
mod track_interface;
mod upgrade;
