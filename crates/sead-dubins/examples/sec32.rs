//! Paper Sec. 3.2, Fig. 6: the Dubins chain through four waypoints.
#![allow(clippy::print_stdout)]

use sead_dubins::{DubinsChain, DubinsError, PointAtNext, paper};

fn main() -> Result<(), DubinsError> {
    let (start, wps, goal) = paper::sec32_chain();
    let chain = DubinsChain::through(start, &wps, goal, paper::RADIUS_M, &PointAtNext)?;
    for (i, leg) in chain.legs().iter().enumerate() {
        let [a, b, c] = leg.segment_lengths_m();
        println!(
            "leg {} {} {:.9} km  [{:.6} {:.6} {:.6}] km",
            i + 1,
            leg.word(),
            leg.length_m() / 1000.0,
            a / 1000.0,
            b / 1000.0,
            c / 1000.0
        );
    }
    println!("total {:.9} km", chain.length_m() / 1000.0);
    Ok(())
}
