//! The paper's Table 8 rendezvous on its Dubins path lengths; prints one line per UAV.

use sead_geom::ThreatField;
use sead_rendezvous::{ArrivalMode, coordinate, paper, rng_from_seed};

fn main() -> Result<(), sead_rendezvous::RendezvousError> {
    let legs = paper::table8_legs()?;
    let schedule = coordinate(
        &legs,
        &ArrivalMode::Simultaneous,
        &ThreatField::new(vec![]),
        &mut rng_from_seed(7),
    )?;
    println!("ETA {:.3} s", schedule.reference_s);
    for u in &schedule.uavs {
        println!(
            "{} {:>8} added {:>7.1} m at {:6.2} m/s, arrives {:.6} s (error {:.1e} s)",
            u.uav_id,
            u.maneuver.name(),
            u.added_length_m(),
            u.speed_mps,
            u.arrival_s,
            u.eta_error_s
        );
    }
    assert!(schedule.max_eta_error_s() < 1e-6);
    Ok(())
}
