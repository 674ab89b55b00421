//! Paper Table 2: the six Dubins words for r = 0.4 km from (0, 1) heading pi/2 to
//! (0.5, 1.5) heading pi/4. Run with `cargo run -p sead-dubins --example table2`.
#![allow(clippy::print_stdout)]

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4};

use sead_dubins::{DubinsError, DubinsPath};
use sead_geom::Pose2;

fn main() -> Result<(), DubinsError> {
    let start = Pose2::new(0.0, 1000.0, FRAC_PI_2);
    let goal = Pose2::new(500.0, 1500.0, FRAC_PI_4);
    let best = DubinsPath::shortest(start, goal, 400.0)?;
    for path in DubinsPath::all_words(start, goal, 400.0)?
        .into_iter()
        .flatten()
    {
        let mark = if path.word() == best.word() {
            "  <- shortest"
        } else {
            ""
        };
        println!("{}  {:.5} km{mark}", path.word(), path.length_m() / 1000.0);
    }
    Ok(())
}
