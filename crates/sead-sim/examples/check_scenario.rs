//! Parse and validate a scenario, then print its summary and threat-free bounds.
//!
//! ```sh
//! cargo run -p sead-sim --example check_scenario                 # the embedded paper scenario
//! cargo run -p sead-sim --example check_scenario -- my-mission.ron
//! ```

use std::process::ExitCode;

use sead_sim::ScenarioError;
use sead_sim::bounds::dubins_bounds;
use sead_sim::scenario::{self, PAPER_SEAD_NAME, PAPER_SEAD_RON};

fn main() -> ExitCode {
    let parsed = match std::env::args().nth(1) {
        Some(path) => scenario::load_file(path),
        None => scenario::parse_str(PAPER_SEAD_RON, PAPER_SEAD_NAME),
    };
    match parsed.and_then(|s| s.validate().map_err(ScenarioError::from)) {
        Ok(valid) => match dubins_bounds(&valid) {
            Ok(p) => {
                print!("{p}");
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("planning failed: {e}");
                ExitCode::FAILURE
            }
        },
        Err(e) => {
            // Every problem on its own line: file:line:col: field.path: message
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
