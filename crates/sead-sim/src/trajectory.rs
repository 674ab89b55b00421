//! The flown trajectory as time samples, and `trajectory.csv`.
//!
//! A flight along primitives with a speed profile is sampled at `t = k * step` (the last
//! sample clamped to the arrival time), the pose taken at the arc length the profile reaches
//! at `t` (`v * t` at constant speed): the same instants as the pipeline's flight simulation.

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

/// Samples a flight along `prims` at `speed_mps` from take-off to `arrival_s` every
/// `step_s` seconds; the last sample is at `arrival_s`. Empty when `step_s` is not positive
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
        arrival_s,
        step_s,
    )
}

/// Samples a flight along `prims` with `profile` from take-off to `arrival_s` every
/// `step_s` seconds, as [`sample_flight`] does at one speed.
pub fn sample_profiled_flight(
    prims: &[Primitive],
    profile: &SpeedProfile,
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
    let steps = (arrival_s.max(0.0) / step_s).ceil() as usize;
    let mut cursor = 0;
    (0..=steps)
        .map(|k| {
            let t_s = (k as f64 * step_s).min(arrival_s);
            let s_m = profile.distance_at_m(t_s);
            let speed_mps = profile.speed_at_mps(s_m);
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
