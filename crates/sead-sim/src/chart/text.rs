//! Text drawn as vector strokes, so that a picture needs no font on the machine that shows
//! it and rasterises to the same pixels everywhere.
//!
//! The glyphs are the Hershey simplex Roman font (ASCII 32-126, plus `µ` and `°`), kept in
//! `romans.jhf` beside this file in the Hershey "JHF" text format, one glyph per line.
//!
//! The Hershey Fonts were originally created by Dr. A. V. Hershey while working at the
//! U. S. National Bureau of Standards. The format of the font data in this distribution was
//! originally created by James Hurt, Cognition, Inc., 900 Technology Park Drive,
//! Billerica, MA 01821. The font data may be used by anyone for any purpose, provided that
//! these acknowledgements are distributed with it (they are repeated in
//! `romans-LICENSE.txt` beside the data).

use std::fmt::Write as _;
use std::sync::OnceLock;

use super::fmt_num;

/// The font data: one JHF record per line, in the order of [`CODES`].
const ROMANS_JHF: &str = include_str!("romans.jhf");

/// The character of each line of [`ROMANS_JHF`]: ASCII 32-126, then `µ` and `°`.
fn code_of_line(line: usize) -> Option<char> {
    match line {
        0..=94 => char::from_u32(32 + line as u32),
        95 => Some('µ'),
        96 => Some('°'),
        _ => None,
    }
}

/// Height of a capital letter in font units (from the cap line at -12 to the baseline at 9).
const CAP_HEIGHT_UNITS: f64 = 21.0;
/// The baseline's y in font units (y grows downwards in the font, as in SVG).
const BASELINE_UNITS: f64 = 9.0;

/// One glyph: its horizontal extent and its strokes (pen-down polylines), font units.
#[derive(Clone, Debug, Default)]
struct Glyph {
    left: i32,
    right: i32,
    strokes: Vec<Vec<(i32, i32)>>,
}

impl Glyph {
    fn advance(&self) -> i32 {
        self.right - self.left
    }

    /// Parses one JHF record: 5 columns of glyph number, 3 of vertex count, then the
    /// vertices as pairs of characters offset from `R`, the first pair the left and right
    /// extent, `" R"` lifting the pen.
    fn parse(record: &str) -> Option<Glyph> {
        let count: usize = record.get(5..8)?.trim().parse().ok()?;
        let body = record.get(8..)?.as_bytes();
        if body.len() != 2 * count || count == 0 {
            return None;
        }
        let coord = |b: u8| i32::from(b) - i32::from(b'R');
        let mut glyph = Glyph {
            left: coord(body[0]),
            right: coord(body[1]),
            strokes: Vec::new(),
        };
        let mut stroke: Vec<(i32, i32)> = Vec::new();
        for pair in body[2..].chunks_exact(2) {
            if pair == b" R" {
                if !stroke.is_empty() {
                    glyph.strokes.push(std::mem::take(&mut stroke));
                }
            } else {
                stroke.push((coord(pair[0]), coord(pair[1])));
            }
        }
        if !stroke.is_empty() {
            glyph.strokes.push(stroke);
        }
        Some(glyph)
    }
}

/// The parsed font: `(character, glyph)` in [`ROMANS_JHF`] order.
fn font() -> &'static [(char, Glyph)] {
    static FONT: OnceLock<Vec<(char, Glyph)>> = OnceLock::new();
    FONT.get_or_init(|| {
        ROMANS_JHF
            .lines()
            .enumerate()
            .filter_map(|(i, line)| Some((code_of_line(i)?, Glyph::parse(line)?)))
            .collect()
    })
}

/// The glyph of `c`; characters outside the font are drawn as `?`.
fn glyph(c: char) -> Option<&'static Glyph> {
    let font = font();
    let find = |c: char| font.iter().find(|(k, _)| *k == c).map(|(_, g)| g);
    find(c).or_else(|| find('?'))
}

/// Where a label's anchor point lies along its baseline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The anchor is the start of the text.
    Start,
    /// The anchor is the middle of the text.
    Middle,
    /// The anchor is the end of the text.
    End,
}

/// Width of `text` drawn with capital height `size_px`, pixels.
pub fn text_width_px(text: &str, size_px: f64) -> f64 {
    let units: i32 = text.chars().filter_map(glyph).map(Glyph::advance).sum();
    f64::from(units) * size_px / CAP_HEIGHT_UNITS
}

/// A line of text to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Label<'a> {
    /// The text (one line).
    pub text: &'a str,
    /// Anchor x, pixels.
    pub x_px: f64,
    /// Baseline y, pixels.
    pub y_px: f64,
    /// Height of a capital letter, pixels.
    pub size_px: f64,
    /// Which point of the text lies at `(x_px, y_px)`.
    pub anchor: Anchor,
    /// Rotation about the anchor, degrees clockwise on screen (`-90` for a y-axis title).
    pub rotate_deg: f64,
    /// Stroke colour (SVG colour).
    pub colour: &'a str,
}

impl<'a> Label<'a> {
    /// Black, horizontal text anchored at its start.
    pub fn new(text: &'a str, x_px: f64, y_px: f64, size_px: f64) -> Self {
        Self {
            text,
            x_px,
            y_px,
            size_px,
            anchor: Anchor::Start,
            rotate_deg: 0.0,
            colour: "#222",
        }
    }

    /// The same label with another anchor.
    pub fn anchor(mut self, anchor: Anchor) -> Self {
        self.anchor = anchor;
        self
    }

    /// The same label rotated by `degrees` (clockwise on screen).
    pub fn rotate(mut self, degrees: f64) -> Self {
        self.rotate_deg = degrees;
        self
    }

    /// The same label in another colour.
    pub fn colour(mut self, colour: &'a str) -> Self {
        self.colour = colour;
        self
    }

    /// The label as one SVG `<path>` element (with a newline), its text kept in a
    /// `data-text` attribute and an `aria-label` for search and accessibility.
    pub fn to_svg(&self) -> String {
        let scale = self.size_px / CAP_HEIGHT_UNITS;
        let width = text_width_px(self.text, self.size_px);
        let x0 = match self.anchor {
            Anchor::Start => self.x_px,
            Anchor::Middle => self.x_px - width / 2.0,
            Anchor::End => self.x_px - width,
        };
        let mut d = String::new();
        let mut pen_units = 0i32;
        for g in self.text.chars().filter_map(glyph) {
            for stroke in &g.strokes {
                for (k, &(gx, gy)) in stroke.iter().enumerate() {
                    let x = x0 + f64::from(pen_units + gx - g.left) * scale;
                    let y = self.y_px + (f64::from(gy) - BASELINE_UNITS) * scale;
                    let op = if k == 0 { 'M' } else { 'L' };
                    let _ = write!(d, "{op}{} {}", fmt_num(x), fmt_num(y));
                }
            }
            pen_units += g.advance();
        }
        let transform = if self.rotate_deg == 0.0 {
            String::new()
        } else {
            format!(
                " transform=\"rotate({} {} {})\"",
                fmt_num(self.rotate_deg),
                fmt_num(self.x_px),
                fmt_num(self.y_px)
            )
        };
        let text = escape_attr(self.text);
        format!(
            "<path class=\"label\" data-text=\"{text}\" aria-label=\"{text}\" d=\"{d}\" \
             fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" stroke-linecap=\"round\" \
             stroke-linejoin=\"round\"{transform}/>\n",
            self.colour,
            fmt_num((self.size_px * 0.1).max(0.6)),
        )
    }
}

/// `text` escaped for an XML attribute value.
pub fn escape_attr(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_line_of_the_font_parses() {
        assert_eq!(ROMANS_JHF.lines().count(), 97);
        assert_eq!(font().len(), 97);
        for c in (' '..='~').chain(['µ', '°']) {
            assert!(font().iter().any(|(k, _)| *k == c), "{c:?} missing");
        }
    }

    #[test]
    fn capital_letters_span_the_cap_height() {
        let a = glyph('A').unwrap_or_else(|| panic!("no A"));
        let ys: Vec<i32> = a.strokes.iter().flatten().map(|p| p.1).collect();
        assert_eq!(ys.iter().min(), Some(&-12));
        assert_eq!(ys.iter().max(), Some(&9));
    }

    #[test]
    fn width_is_additive_and_anchors_move_the_text() {
        let w = text_width_px("AB", 21.0);
        assert!((w - text_width_px("A", 21.0) - text_width_px("B", 21.0)).abs() < 1e-12);
        assert!(w > 0.0);
        let start = Label::new("AB", 100.0, 50.0, 21.0).to_svg();
        let end = Label::new("AB", 100.0, 50.0, 21.0)
            .anchor(Anchor::End)
            .to_svg();
        assert_ne!(start, end);
        assert!(start.contains("data-text=\"AB\""));
    }

    #[test]
    fn unknown_characters_are_drawn_as_question_marks() {
        assert_eq!(text_width_px("Ж", 10.0), text_width_px("?", 10.0));
    }

    #[test]
    fn attributes_are_escaped() {
        assert_eq!(escape_attr("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
