//! Piecewise-constant speed profiles along a flown path.

use sead_dubins::Airframe;

/// One section of a [`SpeedProfile`]: `length_m` of path flown at `speed_mps`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedSection {
    /// Path length of the section, metres (> 0).
    pub length_m: f64,
    /// Constant speed over the section, m/s (> 0).
    pub speed_mps: f64,
}

impl SpeedSection {
    /// Time to fly the section, seconds.
    pub fn duration_s(&self) -> f64 {
        self.length_m / self.speed_mps
    }
}

/// How fast a UAV flies along its path: consecutive constant-speed sections, in flight
/// order, covering the whole path.
///
/// Every rendezvous maneuver flies one constant speed ([`SpeedProfile::constant`]); the
/// separation stage ([`crate::separate`]) may give a UAV two speeds that keep its arrival
/// time ([`SpeedProfile::two_speeds`]).
///
/// ```
/// use sead_rendezvous::SpeedProfile;
/// let p = SpeedProfile::two_speeds(1000.0, 400.0, 40.0, 60.0);
/// assert_eq!(p.duration_s(), 10.0 + 10.0);
/// assert_eq!(p.time_at_s(400.0), 10.0);
/// assert_eq!(p.distance_at_m(15.0), 700.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedProfile {
    sections: Vec<SpeedSection>,
}

impl SpeedProfile {
    /// The whole path (`length_m`) at one speed.
    pub fn constant(length_m: f64, speed_mps: f64) -> Self {
        Self {
            sections: vec![SpeedSection {
                length_m,
                speed_mps,
            }],
        }
    }

    /// The first `split_m` of a path of `length_m` at `first_mps`, the rest at `second_mps`
    /// (one section when either part is empty).
    pub fn two_speeds(length_m: f64, split_m: f64, first_mps: f64, second_mps: f64) -> Self {
        let split = split_m.clamp(0.0, length_m);
        let mut sections = Vec::with_capacity(2);
        if split > 0.0 {
            sections.push(SpeedSection {
                length_m: split,
                speed_mps: first_mps,
            });
        }
        if length_m - split > 0.0 || sections.is_empty() {
            sections.push(SpeedSection {
                length_m: length_m - split,
                speed_mps: second_mps,
            });
        }
        Self { sections }
    }

    /// The sections, in flight order.
    pub fn sections(&self) -> &[SpeedSection] {
        &self.sections
    }

    /// Path length covered, metres.
    pub fn length_m(&self) -> f64 {
        self.sections.iter().map(|s| s.length_m).sum()
    }

    /// Time to fly the whole profile, seconds.
    pub fn duration_s(&self) -> f64 {
        self.sections.iter().map(SpeedSection::duration_s).sum()
    }

    /// Slowest speed of any section, m/s.
    pub fn min_speed_mps(&self) -> f64 {
        self.sections
            .iter()
            .map(|s| s.speed_mps)
            .fold(f64::INFINITY, f64::min)
    }

    /// Fastest speed of any section, m/s.
    pub fn max_speed_mps(&self) -> f64 {
        self.sections
            .iter()
            .map(|s| s.speed_mps)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Every section's speed lies in the airframe's range.
    pub fn within(&self, airframe: &Airframe) -> bool {
        self.sections
            .iter()
            .all(|s| airframe.allows_speed(s.speed_mps))
    }

    /// The time at which arc length `s_m` is reached, seconds after the start (clamped to
    /// the profile).
    pub fn time_at_s(&self, s_m: f64) -> f64 {
        let mut walked_m = 0.0;
        let mut t = 0.0;
        for sec in &self.sections {
            if s_m <= walked_m + sec.length_m {
                return t + (s_m - walked_m).max(0.0) / sec.speed_mps;
            }
            walked_m += sec.length_m;
            t += sec.duration_s();
        }
        t
    }

    /// The arc length reached at time `t_s` after the start, metres (clamped to the path).
    pub fn distance_at_m(&self, t_s: f64) -> f64 {
        let mut walked_m = 0.0;
        let mut t = 0.0;
        for sec in &self.sections {
            let d = sec.duration_s();
            if t_s <= t + d {
                return walked_m + (t_s - t).max(0.0) * sec.speed_mps;
            }
            walked_m += sec.length_m;
            t += d;
        }
        walked_m
    }

    /// The speed flown at arc length `s_m`, m/s.
    pub fn speed_at_mps(&self, s_m: f64) -> f64 {
        let mut walked_m = 0.0;
        for sec in &self.sections {
            walked_m += sec.length_m;
            if s_m < walked_m {
                return sec.speed_mps;
            }
        }
        self.sections.last().map_or(0.0, |s| s.speed_mps)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_and_distance_are_inverse() {
        let p = SpeedProfile::two_speeds(3000.0, 1000.0, 50.0, 80.0);
        assert_eq!(p.sections().len(), 2);
        assert!((p.duration_s() - (20.0 + 25.0)).abs() < 1e-12);
        for s in [0.0, 10.0, 999.0, 1000.0, 1500.0, 3000.0] {
            let t = p.time_at_s(s);
            assert!((p.distance_at_m(t) - s).abs() < 1e-9, "{s}");
        }
        assert_eq!(p.speed_at_mps(10.0), 50.0);
        assert_eq!(p.speed_at_mps(2000.0), 80.0);
        assert_eq!(p.distance_at_m(1e9), 3000.0);
    }

    #[test]
    fn degenerate_splits_give_one_section() {
        assert_eq!(
            SpeedProfile::two_speeds(100.0, 0.0, 1.0, 2.0).sections(),
            &[SpeedSection {
                length_m: 100.0,
                speed_mps: 2.0
            }]
        );
        assert_eq!(
            SpeedProfile::two_speeds(100.0, 100.0, 1.0, 2.0).sections(),
            &[SpeedSection {
                length_m: 100.0,
                speed_mps: 1.0
            }]
        );
    }
}
