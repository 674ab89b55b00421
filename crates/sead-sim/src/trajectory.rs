//! The flown trajectory as time samples, and `trajectory.csv`.
//!
//! A flight along primitives with a speed profile is sampled at `t = k * step` (the last
//! sample clamped to the arrival time), the pose taken at the arc length the profile reaches
//! at `t` (`v * t` at constant speed): the same instants as the pipeline's flight simulation.
//!
//! Samples are bounded whatever the schedule: [`bounded_step_s`] coarsens the step so that
//! no UAV has more than [`MAX_SAMPLES_PER_UAV`] samples and the team no more than
//! [`MAX_SAMPLES_TEAM`] (a long arrival offset or a tiny step cannot allocate gigabytes;
//! `trajectory.csv` stays below about 60 MB).

use std::fmt::Write as _;

use sead_geom::{Point2, Primitive};
use sead_rendezvous::SpeedProfile;

/// One sample of a flight.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightSample {
    /// Time since take-off, seconds.
    pub t_s: f64,
    /// Position, metres.
    pub position: Point2,
    /// Heading, radians counter-clockwise from +x.
    pub heading_rad: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// Most samples of one UAV's flight (simulation and `trajectory.csv`).
pub const MAX_SAMPLES_PER_UAV: usize = 100_000;

/// Most samples of the whole team's flights together.
pub const MAX_SAMPLES_TEAM: usize = 1_000_000;

/// The time step actually used for a team of `uavs` UAVs whose last arrival is
/// `longest_arrival_s`: the requested `step_s`, or the smallest coarser step that keeps
/// every flight within [`MAX_SAMPLES_PER_UAV`] samples and the team within
/// [`MAX_SAMPLES_TEAM`]. Every UAV uses the same step, so samples of equal index are
/// simultaneous.
pub fn bounded_step_s(step_s: f64, longest_arrival_s: f64, uavs: usize) -> f64 {
    let per_uav = MAX_SAMPLES_PER_UAV.min(MAX_SAMPLES_TEAM / uavs.max(1));
    // Steps k = 0..=ceil(arrival / step): two samples of slack for the rounding of ceil.
    let intervals = per_uav.saturating_sub(2).max(1) as f64;
    let coarsest_needed_s = longest_arrival_s.max(0.0) / intervals;
    if coarsest_needed_s.is_finite() && coarsest_needed_s > step_s {
        coarsest_needed_s
    } else {
        step_s
    }
}

/// The number of steps after take-off of a flight of `arrival_s` at `step_s` (samples are
/// this plus one), never more than [`MAX_SAMPLES_PER_UAV`] - 1.
pub fn step_count(arrival_s: f64, step_s: f64) -> usize {
    let steps = (arrival_s.max(0.0) / step_s).ceil();
    if steps.is_finite() {
        // `as` saturates; the cap holds even for a step not from `bounded_step_s`.
        (steps as usize).min(MAX_SAMPLES_PER_UAV - 1)
    } else {
        0
    }
}

/// Samples a flight along `prims` at `speed_mps` from take-off to `arrival_s` every
/// `step_s` seconds; the last sample is at `arrival_s` (at most [`MAX_SAMPLES_PER_UAV`]
/// samples: pass a step from [`bounded_step_s`]). Empty when `step_s` is not positive
/// or there is no primitive.
pub fn sample_flight(
    prims: &[Primitive],
    speed_mps: f64,
    arrival_s: f64,
    step_s: f64,
) -> Vec<FlightSample> {
    let length_m: f64 = prims.iter().map(Primitive::length_m).sum();
    sample_profiled_flight(
        prims,
        &SpeedProfile::constant(length_m, speed_mps),
        0.0,
        arrival_s,
        step_s,
    )
}

/// Samples a flight along `prims` with `profile`, launched at `launch_s`, every `step_s`
/// seconds from time 0 to `arrival_s`, as [`sample_flight`] does at one speed: at the start
/// (speed 0) until the launch, then along `prims` at the profile's speeds.
pub fn sample_profiled_flight(
    prims: &[Primitive],
    profile: &SpeedProfile,
    launch_s: f64,
    arrival_s: f64,
    step_s: f64,
) -> Vec<FlightSample> {
    if !(step_s > 0.0 && step_s.is_finite() && arrival_s.is_finite()) || prims.is_empty() {
        return Vec::new();
    }
    let mut starts_m = Vec::with_capacity(prims.len());
    let mut total_m = 0.0;
    for p in prims {
        starts_m.push(total_m);
        total_m += p.length_m();
    }
    let steps = step_count(arrival_s, step_s);
    let mut cursor = 0;
    (0..=steps)
        .map(|k| {
            let t_s = (k as f64 * step_s).min(arrival_s);
            let flown_s = t_s - launch_s;
            let s_m = profile.distance_at_m(flown_s.max(0.0));
            let speed_mps = if flown_s < 0.0 {
                0.0
            } else {
                profile.speed_at_mps(s_m)
            };
            // Arc lengths only grow: walk the pieces forward (amortised O(1)).
            while cursor + 1 < prims.len() && starts_m[cursor + 1] <= s_m {
                cursor += 1;
            }
            let pose = prims[cursor].pose_at(s_m - starts_m[cursor]);
            FlightSample {
                t_s,
                position: pose.position,
                heading_rad: pose.heading_rad,
                speed_mps,
            }
        })
        .collect()
}

/// The CSV header of `trajectory.csv`.
pub const CSV_HEADER: &str = "uav_id,t_s,x_m,y_m,heading_rad,speed_mps";

/// `trajectory.csv`: one line per sample, UAVs in the order given, with the header
/// [`CSV_HEADER`]. Times with 3 decimals, positions with 3 (millimetres), headings with 6,
/// speeds with 4.
pub fn trajectory_csv<'a>(
    flights: impl IntoIterator<Item = (&'a str, &'a [FlightSample])>,
) -> String {
    let mut out = String::new();
    out.push_str(CSV_HEADER);
    out.push('\n');
    for (uav_id, samples) in flights {
        for s in samples {
            let _ = writeln!(
                out,
                "{uav_id},{:.3},{:.3},{:.3},{:.6},{:.4}",
                s.t_s, s.position.x, s.position.y, s.heading_rad, s.speed_mps
            );
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use sead_geom::{Arc, Segment};

    use super::*;

    #[test]
    fn samples_cover_the_flight_and_end_at_the_arrival() {
        let prims = [
            Primitive::Segment(Segment::new(Point2::new(0.0, 0.0), Point2::new(100.0, 0.0))),
            Primitive::Arc(Arc {
                center: Point2::new(100.0, 50.0),
                radius_m: 50.0,
                start_angle_rad: -std::f64::consts::FRAC_PI_2,
                sweep_rad: std::f64::consts::FRAC_PI_2,
            }),
        ];
        let length_m = 100.0 + 50.0 * std::f64::consts::FRAC_PI_2;
        let speed = 10.0;
        let arrival = length_m / speed;
        let samples = sample_flight(&prims, speed, arrival, 1.0);
        assert_eq!(samples.len(), arrival.ceil() as usize + 1);
        assert_eq!(samples[0].position, Point2::new(0.0, 0.0));
        let last = samples[samples.len() - 1];
        assert_eq!(last.t_s, arrival);
        assert!(last.position.distance(Point2::new(150.0, 50.0)) < 1e-9);
        assert!((last.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
        // Consecutive samples are one step of flight apart at most.
        for w in samples.windows(2) {
            assert!(w[0].position.distance(w[1].position) <= speed * 1.0 + 1e-9);
        }
        assert!(sample_flight(&prims, speed, arrival, 0.0).is_empty());
    }

    #[test]
    fn the_step_is_coarsened_only_when_the_samples_would_exceed_their_cap() {
        // The paper's missions at 0.5 s: the step as asked.
        assert_eq!(bounded_step_s(0.5, 900.0, 8), 0.5);
        // A day at 1 ms for one UAV: at most MAX_SAMPLES_PER_UAV samples.
        let step = bounded_step_s(1e-3, 86_400.0, 1);
        assert!(step > 1e-3);
        assert!(step_count(86_400.0, step) < MAX_SAMPLES_PER_UAV);
        // 256 UAVs share the team's cap.
        let step = bounded_step_s(1e-3, 86_400.0, 256);
        assert!(256 * (step_count(86_400.0, step) + 1) <= MAX_SAMPLES_TEAM);
        // Whatever the step, no more samples than the cap, and none for nonsense.
        assert_eq!(step_count(1e12, 1e-9), MAX_SAMPLES_PER_UAV - 1);
        assert_eq!(step_count(f64::NAN, 1.0), 0);
        let prims = [Primitive::Segment(Segment::new(
            Point2::new(0.0, 0.0),
            Point2::new(100.0, 0.0),
        ))];
        assert_eq!(
            sample_flight(&prims, 1e-6, 1e8, 1e-3).len(),
            MAX_SAMPLES_PER_UAV
        );
    }

    #[test]
    fn the_csv_has_a_header_and_one_line_per_sample() {
        let s = FlightSample {
            t_s: 0.5,
            position: Point2::new(1.0, -2.0),
            heading_rad: 0.25,
            speed_mps: 60.0,
        };
        let csv = trajectory_csv([("U1", &[s, s][..])]);
        assert_eq!(
            csv,
            "uav_id,t_s,x_m,y_m,heading_rad,speed_mps\n\
             U1,0.500,1.000,-2.000,0.250000,60.0000\n\
             U1,0.500,1.000,-2.000,0.250000,60.0000\n"
        );
    }
}
