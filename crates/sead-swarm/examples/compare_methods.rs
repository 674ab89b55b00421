//! Runs the five methods of sead-swarm once each and prints the best cost found.
//!
//! `cargo run -p sead-swarm --example compare_methods`

use sead_swarm::functions::{TestFunction, rosenbrock};
use sead_swarm::{
    BatParams, ImprovedBatParams, ImprovedPsoParams, NelderMeadParams, PsoParams, Runner,
    StopRules, SwarmError, derive_rng, minimize,
};

fn main() -> Result<(), SwarmError> {
    let problem = TestFunction::Rastrigin.problem(8)?;
    let stop = StopRules::iterations(200);
    let master_seed = 7;

    println!("Rastrigin, dimension 8, 40 individuals, 200 iterations (optimum 0):");
    let pso = minimize(
        &problem,
        &PsoParams::default().check()?,
        &stop,
        &mut derive_rng(master_seed, 0),
    )?;
    println!(
        "  PSO  {:10.4}  ({} evaluations)",
        pso.best_cost, pso.evaluations
    );
    // The runner with an observer: a text progress bar every 50 iterations.
    let ipso = ImprovedPsoParams::default().check()?;
    let result = Runner::new(&problem, &ipso)
        .stop(stop.clone())
        .observe(|o| {
            if o.iteration % 50 == 0 {
                let bar = "#".repeat((o.fraction * 20.0) as usize);
                println!(
                    "       [{bar:<20}] iteration {:3}: best {:.4}",
                    o.iteration, o.best_cost
                );
            }
        })
        .run(&mut derive_rng(master_seed, 1))?;
    println!(
        "  IPSO {:10.4}  ({} evaluations)",
        result.best_cost, result.evaluations
    );
    let bat = minimize(
        &problem,
        &BatParams::default().check()?,
        &stop,
        &mut derive_rng(master_seed, 2),
    )?;
    println!(
        "  Bat  {:10.4}  ({} evaluations)",
        bat.best_cost, bat.evaluations
    );
    let ibat = minimize(
        &problem,
        &ImprovedBatParams::default().check()?,
        &stop,
        &mut derive_rng(master_seed, 3),
    )?;
    println!(
        "  IBat {:10.4}  ({} evaluations)",
        ibat.best_cost, ibat.evaluations
    );

    let nm = NelderMeadParams {
        tolerance: 1e-10,
        ..Default::default()
    }
    .check()?;
    let r = nm.minimize(rosenbrock, &[-1.2, 1.0], &[0.1, 0.1], &StopRules::default())?;
    println!(
        "Nelder-Mead on Rosenbrock from (-1.2, 1): x = ({:.6}, {:.6}), f = {:.2e}, {:?} after {} evaluations",
        r.best_x[0], r.best_x[1], r.best_cost, r.stop_reason, r.evaluations
    );
    Ok(())
}
