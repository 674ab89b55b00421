//! # sead-dubins
//!
//! SKELETON: the public API below is the contract other crates code against; bodies marked
//! `todo!()` are being implemented (issue 4). Metres and radians throughout.
#![allow(missing_docs)]

use sead_geom::{Point2, Pose2, Primitive};

/// One of the three pieces of a Dubins word.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum SegmentKind {
    Left,
    Straight,
    Right,
}

/// The six Dubins words.
#[allow(clippy::upper_case_acronyms)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Word {
    LSL,
    LSR,
    RSL,
    RSR,
    RLR,
    LRL,
}

impl Word {
    pub const ALL: [Word; 6] = [Word::LSL, Word::LSR, Word::RSL, Word::RSR, Word::RLR, Word::LRL];
}

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DubinsError {
    #[error("turn radius must be positive and finite, got {radius_m} m")]
    BadRadius { radius_m: f64 },
    #[error("{what} pose is not finite")]
    NotFinite { what: &'static str },
}

/// A Dubins path: start pose, radius, word, three segment lengths (metres).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DubinsPath {
    _private: (),
}

impl DubinsPath {
    /// The path of `word` from `start` to `goal`, or `None` when that word has none.
    pub fn with_word(start: Pose2, goal: Pose2, radius_m: f64, word: Word) -> Result<Option<Self>, DubinsError> {
        let _ = (start, goal, radius_m, word);
        todo!()
    }
    /// The shortest of the six words (paper Eq. 3).
    pub fn shortest(start: Pose2, goal: Pose2, radius_m: f64) -> Result<Self, DubinsError> {
        let _ = (start, goal, radius_m);
        todo!()
    }
    pub fn length_m(&self) -> f64 {
        todo!()
    }
    pub fn start(&self) -> Pose2 {
        todo!()
    }
    pub fn end_pose(&self) -> Pose2 {
        todo!()
    }
    pub fn radius_m(&self) -> f64 {
        todo!()
    }
    pub fn word(&self) -> Word {
        todo!()
    }
    pub fn segment_lengths_m(&self) -> [f64; 3] {
        todo!()
    }
    /// Pose at arc length `s_m` (clamped to [0, length]).
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        let _ = s_m;
        todo!()
    }
    /// The three pieces as primitives (zero-length pieces included or skipped: documented).
    pub fn primitives(&self) -> Vec<Primitive> {
        todo!()
    }
}

/// Rule for the heading at each middle waypoint of a chain.
pub trait HeadingRule {
    fn headings(&self, start: Pose2, waypoints: &[Point2], goal: Pose2) -> Vec<f64>;
}

/// The paper's rule (Sec. 3.1): the heading at a waypoint points at the next point.
#[derive(Clone, Copy, Debug, Default)]
pub struct PointAtNext;

/// Shortest Dubins legs from start through waypoints to goal.
#[derive(Clone, Debug, PartialEq)]
pub struct DubinsChain {
    _private: (),
}

impl DubinsChain {
    pub fn through(
        start: Pose2,
        waypoints: &[Point2],
        goal: Pose2,
        radius_m: f64,
        rule: &dyn HeadingRule,
    ) -> Result<Self, DubinsError> {
        let _ = (start, waypoints, goal, radius_m, rule);
        todo!()
    }
    pub fn legs(&self) -> &[DubinsPath] {
        todo!()
    }
    pub fn length_m(&self) -> f64 {
        todo!()
    }
    pub fn pose_at(&self, s_m: f64) -> Pose2 {
        let _ = s_m;
        todo!()
    }
    pub fn primitives(&self) -> Vec<Primitive> {
        todo!()
    }
}
