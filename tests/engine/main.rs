//! The engine layer and what drives it directly: the evolution engine, the paper report's
//! route and its command, a study's paired statistics, the optimiser on the real engine, and
//! the command line through the real binary. One test binary per layer; run in release mode
//! (`cargo test --release --test engine`).

mod cli;
mod evolution;
mod optimise;
mod paper;
mod report_route;
mod study;
