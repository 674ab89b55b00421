//! Segment kinds and the six Dubins words.

use core::fmt;

/// One of the three pieces of a Dubins word.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum SegmentKind {
    /// A left (counter-clockwise) turn at the turn radius.
    Left,
    /// A straight segment.
    Straight,
    /// A right (clockwise) turn at the turn radius.
    Right,
}

impl SegmentKind {
    /// Signed curvature factor: `+1` for a left turn, `-1` for a right turn, `0` straight.
    #[inline]
    pub const fn turn_sign(self) -> f64 {
        match self {
            SegmentKind::Left => 1.0,
            SegmentKind::Straight => 0.0,
            SegmentKind::Right => -1.0,
        }
    }

    /// The letter of this piece in a word: `L`, `S` or `R`.
    #[inline]
    pub const fn letter(self) -> char {
        match self {
            SegmentKind::Left => 'L',
            SegmentKind::Straight => 'S',
            SegmentKind::Right => 'R',
        }
    }
}

/// The six Dubins words (Paper Sec. 3.1, Eq. (3); Shkel and Lumelsky's notation).
///
/// `L` turns left (counter-clockwise), `R` right (clockwise), `S` flies straight.
///
/// ```
/// use sead_dubins::{SegmentKind, Word};
/// assert_eq!(Word::ALL.len(), 6);
/// assert_eq!(Word::RSL.segments(), [SegmentKind::Right, SegmentKind::Straight, SegmentKind::Left]);
/// assert_eq!(Word::LRL.to_string(), "LRL");
/// ```
#[allow(clippy::upper_case_acronyms)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Word {
    /// Left, straight, left.
    LSL,
    /// Left, straight, right.
    LSR,
    /// Right, straight, left.
    RSL,
    /// Right, straight, right.
    RSR,
    /// Right, left, right.
    RLR,
    /// Left, right, left.
    LRL,
}

impl Word {
    /// All six words, in the order used to break ties (the first of equal lengths wins).
    pub const ALL: [Word; 6] = [
        Word::LSL,
        Word::LSR,
        Word::RSL,
        Word::RSR,
        Word::RLR,
        Word::LRL,
    ];
    /// The four turn-straight-turn words.
    pub const CSC: [Word; 4] = [Word::LSL, Word::LSR, Word::RSL, Word::RSR];
    /// The two turn-turn-turn words.
    pub const CCC: [Word; 2] = [Word::RLR, Word::LRL];

    /// The three pieces of this word, in flight order.
    #[inline]
    pub const fn segments(self) -> [SegmentKind; 3] {
        use SegmentKind::{Left as L, Right as R, Straight as S};
        match self {
            Word::LSL => [L, S, L],
            Word::LSR => [L, S, R],
            Word::RSL => [R, S, L],
            Word::RSR => [R, S, R],
            Word::RLR => [R, L, R],
            Word::LRL => [L, R, L],
        }
    }

    /// The middle piece is a turn (RLR, LRL).
    #[inline]
    pub const fn is_ccc(self) -> bool {
        matches!(self, Word::RLR | Word::LRL)
    }

    /// Position of this word in [`Word::ALL`].
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            Word::LSL => 0,
            Word::LSR => 1,
            Word::RSL => 2,
            Word::RSR => 3,
            Word::RLR => 4,
            Word::LRL => 5,
        }
    }

    /// The word's name, e.g. `"RSL"`.
    pub const fn name(self) -> &'static str {
        match self {
            Word::LSL => "LSL",
            Word::LSR => "LSR",
            Word::RSL => "RSL",
            Word::RSR => "RSR",
            Word::RLR => "RLR",
            Word::LRL => "LRL",
        }
    }
}

impl fmt::Display for Word {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn index_matches_position_in_all() {
        for (i, w) in Word::ALL.iter().enumerate() {
            assert_eq!(w.index(), i);
            let letters: String = w.segments().iter().map(|k| k.letter()).collect();
            assert_eq!(letters, w.name());
        }
    }

    #[test]
    fn csc_and_ccc_partition_all() {
        for w in Word::ALL {
            assert_eq!(Word::CCC.contains(&w), w.is_ccc());
            assert_eq!(Word::CSC.contains(&w), !w.is_ccc());
        }
    }
}
