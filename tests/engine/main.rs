//! The engine layer and what drives it directly: the evolution engine, the paper report's
//! route and its command, a study's paired statistics, the optimiser on the real engine, and
//! the command line through the real binary. One test binary per layer; run in release mode
//! (`cargo test --release --test engine`).

mod absorber;
mod chart;
mod chart_job;
mod chart_optimise;
mod chart_study;
mod cli;
mod cli_damper;
mod cli_noise;
mod codec;
mod contact_passage;
mod context;
mod docs;
mod evolution;
mod limit;
mod noise;
mod optimise;
mod optimise_robust;
mod optimise_rule;
mod optimise_tradeoff;
mod paper;
mod parallel;
mod record;
mod report_claims;
mod report_route;
mod spec;
mod stat;
mod study;
mod study_expand;
mod study_metrics;
mod study_paired;
mod study_robust;
mod study_traffic_share;
