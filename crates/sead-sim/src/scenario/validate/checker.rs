//! The problem collector shared by every validation step, and its checks of single values.

use sead_geom::Point2;

use super::ValidArea;
use crate::error::{Problem, ProblemKind};
use crate::scenario::SpanIndex;
use crate::scenario::spans::join_field;

/// The fields a heading may be given in (at most one of them set).
#[derive(Clone, Copy, Debug)]
pub(super) struct HeadingFields {
    /// Degrees counter-clockwise from +x.
    pub(super) deg: Option<f64>,
    /// Radians counter-clockwise from +x.
    pub(super) rad: Option<f64>,
    /// Compass degrees, clockwise from north.
    pub(super) compass_deg: Option<f64>,
}

/// Collects the problems of one validation, each located by its field path.
pub(super) struct Checker<'a> {
    pub(super) origin_name: String,
    pub(super) spans: Option<&'a SpanIndex>,
    pub(super) problems: Vec<Problem>,
}

impl Checker<'_> {
    /// Records a problem at `field_path`, located in the text when it was parsed.
    pub(super) fn push(&mut self, field_path: String, kind: ProblemKind) {
        let location = self.spans.and_then(|s| s.nearest(&field_path));
        self.problems.push(Problem {
            origin_name: self.origin_name.clone(),
            field_path,
            location,
            kind,
        });
    }

    /// `value` when finite; otherwise a [`ProblemKind::NotFinite`].
    pub(super) fn finite(&mut self, path: String, value: f64) -> Option<f64> {
        if value.is_finite() {
            Some(value)
        } else {
            self.push(path, ProblemKind::NotFinite { value });
            None
        }
    }

    /// `value` when finite and > 0; otherwise a problem.
    pub(super) fn positive(&mut self, path: String, value: f64, unit: &'static str) -> Option<f64> {
        let value = self.finite(path.clone(), value)?;
        if value > 0.0 {
            Some(value)
        } else {
            self.push(path, ProblemKind::NotPositive { value, unit });
            None
        }
    }

    /// `value` when finite and >= 0; otherwise a problem.
    pub(super) fn non_negative(
        &mut self,
        path: String,
        value: f64,
        unit: &'static str,
    ) -> Option<f64> {
        let value = self.finite(path.clone(), value)?;
        if value >= 0.0 {
            Some(value)
        } else {
            self.push(path, ProblemKind::Negative { value, unit });
            None
        }
    }

    /// A point from `[x, y]` at `path`, each coordinate checked for finiteness.
    pub(super) fn point(&mut self, path: &str, xy: [f64; 2]) -> Option<Point2> {
        let x = self.finite(format!("{path}[0]"), xy[0]);
        let y = self.finite(format!("{path}[1]"), xy[1]);
        Some(Point2::new(x?, y?))
    }

    /// `p` lies in `area` (true when the area itself is unknown); otherwise a problem.
    pub(super) fn in_area(&mut self, path: &str, p: Point2, area: Option<ValidArea>) -> bool {
        match area {
            Some(a) if !a.contains(p) => {
                self.push(
                    path.to_owned(),
                    ProblemKind::OutsideArea {
                        x_m: p.x,
                        y_m: p.y,
                        min_x_m: a.min.x,
                        max_x_m: a.max.x,
                        min_y_m: a.min.y,
                        max_y_m: a.max.y,
                    },
                );
                false
            }
            _ => true,
        }
    }

    /// A heading given as `<name>_deg` or `<name>_rad` (counter-clockwise from +x) or
    /// `<name>_compass_deg` (clockwise from north), exactly one of them; in radians
    /// counter-clockwise from +x.
    pub(super) fn heading(
        &mut self,
        path: &str,
        name: &'static str,
        given: HeadingFields,
    ) -> Option<f64> {
        let mut fields = [
            ("deg", given.deg),
            ("rad", given.rad),
            ("compass_deg", given.compass_deg),
        ]
        .into_iter()
        .filter_map(|(unit, value)| value.map(|v| (unit, v)));
        let Some((unit, value)) = fields.next() else {
            self.push(path.to_owned(), ProblemKind::HeadingMissing { name });
            return None;
        };
        if let Some((second, _)) = fields.next() {
            self.push(
                join_field(path, &format!("{name}_{second}")),
                ProblemKind::HeadingTwice { name },
            );
            return None;
        }
        let value = self.finite(join_field(path, &format!("{name}_{unit}")), value)?;
        Some(match unit {
            "deg" => value.to_radians(),
            "rad" => value,
            // Compass: clockwise from north; 90 - c is counter-clockwise from east.
            _ => (90.0 - value).to_radians(),
        })
    }

    /// A count that must be at least `min`.
    pub(super) fn at_least(&mut self, path: &str, value: u64, min: u64) {
        if value < min {
            self.push(path.to_owned(), ProblemKind::TooSmall { value, min });
        }
    }
}
