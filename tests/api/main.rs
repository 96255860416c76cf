//! API and reliability tests of `railwear serve`, compiled as one binary.

mod contract;
mod crash;
mod helpers;
mod input;
mod jobs;
mod ops;
mod queue;
