//! `cargo xtask reproduce-table8`: the cooperative rendezvous strategy (paper Algorithm 3)
//! on the paper's Table 8 Dubins path lengths.
//!
//! The UAV attributes are the team's reconstruction of the lost Table 5
//! (the reconstructed Table 5, also used by `crates/sead-sim/scenarios/paper-sead.ron`); Table 8 has no geometry, so each UAV flies a synthetic
//! straight-ish path of exactly its DPL (`sead_rendezvous::paper::synthetic_path`: a left
//! arc of 0.25 rad at r_max, a straight, a right arc of 0.25 rad), on which the loops and the
//! detour are real geometry. No threats.

use sead_geom::ThreatField;
use sead_rendezvous::{ArrivalMode, Maneuver, coordinate, eta_s, paper, rng_from_seed};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Master seed of the loop-point and detour searches.
    #[arg(long, default_value_t = 2024)]
    pub seed: u64,
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let legs = paper::table8_legs()?;
    let eta = eta_s(&legs).ok_or_else(|| anyhow::anyhow!("no legs"))?;
    let field = ThreatField::new(vec![]);
    let schedule = coordinate(
        &legs,
        &ArrivalMode::Simultaneous,
        &field,
        &mut rng_from_seed(args.seed),
    )?;
    let setter = legs
        .iter()
        .max_by(|a, b| a.min_time_s().total_cmp(&b.min_time_s()))
        .ok_or_else(|| anyhow::anyhow!("no legs"))?;
    println!(
        "Table 8 (paper Sec. 6.2.4): cooperative rendezvous on the paper's DPLs, seed {}",
        args.seed
    );
    println!(
        "UAV attributes: the reconstructed Table 5 (as in paper-sead.ron); paths: synthetic, exactly the DPL long"
    );
    println!(
        "ETA = {:.3} s (paper: 279.101 s), set by {} ({:.3} km at {} m/s)\n",
        eta,
        setter.uav_id(),
        setter.length_m() / 1000.0,
        setter.airframe().max_speed_mps()
    );
    println!(
        "| UAV | DPL km | v range m/s | r_max km | T_min s | T_max s | control | maneuver | dD km | sigma km | times | added km | final DPL km | speed m/s | arrival s | abs ETA error s | tries |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (leg, u) in legs.iter().zip(&schedule.uavs) {
        let path_control = !matches!(u.maneuver, Maneuver::SpeedControl { .. });
        let (dd, sigma) = if path_control {
            (
                format!(
                    "{:.3}",
                    (eta * leg.airframe().min_speed_mps() - leg.length_m()) / 1000.0
                ),
                format!("{:.2}", leg.maneuver_threshold_m() / 1000.0),
            )
        } else {
            ("-".to_owned(), "-".to_owned())
        };
        let (name, times) = match u.maneuver {
            Maneuver::SpeedControl { .. } => ("-", "-".to_owned()),
            Maneuver::Circling { loops, .. } => ("circling", loops.to_string()),
            Maneuver::Detour { .. } => ("detouring", "1".to_owned()),
        };
        println!(
            "| {} | {:.3} | [{}, {}] | {:.3} | {:.2} | {:.2} | {} | {name} | {dd} | {sigma} | {times} | {:.3} | {:.3} | {:.2} | {:.6} | {:.2e} | {} |",
            u.uav_id,
            leg.length_m() / 1000.0,
            leg.airframe().min_speed_mps(),
            leg.airframe().max_speed_mps(),
            leg.airframe().r_max_m() / 1000.0,
            leg.min_time_s(),
            leg.max_time_s(),
            if path_control { "path" } else { "speed" },
            u.added_length_m() / 1000.0,
            u.path.length_m() / 1000.0,
            u.speed_mps,
            u.arrival_s,
            u.eta_error_s,
            u.tries,
        );
    }
    println!(
        "\nlargest absolute ETA error: {:.2e} s (paper: 0.0025 s)",
        schedule.max_eta_error_s()
    );
    println!(
        "paper: U1 detour 1.340 km; U3 one loop adding 5.341 km at 76.05 m/s; U2, U4-U8 speed control"
    );
    Ok(())
}
