//! Placement of point labels (a target's id, a UAV's id, a loop's note) so that they do not
//! cover each other or the markers they name.
//!
//! A greedy placer, as map makers do it by hand: labels are placed in a fixed order, each at
//! the first of a few candidate positions around its anchor whose box is free and inside the
//! picture; when none is free, the candidate that covers the least already-placed area wins.
//! The first candidate is the label's preferred offset, so a picture without crowding looks
//! exactly as it did without the placer. Deterministic: the same labels in the same order
//! give the same positions.

use super::text::text_width_px;

/// An axis-aligned box in picture pixels (y grows downwards).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelBox {
    /// Left edge, pixels.
    pub x0: f64,
    /// Top edge, pixels.
    pub y0: f64,
    /// Right edge, pixels.
    pub x1: f64,
    /// Bottom edge, pixels.
    pub y1: f64,
}

impl PixelBox {
    /// The square of half side `half_px` centred on `(x, y)`: a marker's footprint.
    pub fn around(x: f64, y: f64, half_px: f64) -> Self {
        Self {
            x0: x - half_px,
            y0: y - half_px,
            x1: x + half_px,
            y1: y + half_px,
        }
    }

    /// Area of the overlap of two boxes, square pixels (0 when they only touch).
    pub fn overlap_px2(&self, other: &PixelBox) -> f64 {
        let w = self.x1.min(other.x1) - self.x0.max(other.x0);
        let h = self.y1.min(other.y1) - self.y0.max(other.y0);
        if w > 0.0 && h > 0.0 { w * h } else { 0.0 }
    }

    fn contains(&self, inner: &PixelBox) -> bool {
        inner.x0 >= self.x0 && inner.x1 <= self.x1 && inner.y0 >= self.y0 && inner.y1 <= self.y1
    }
}

/// The box of one line of text whose baseline starts at `(x_px, y_px)`: from the cap line
/// to the descenders (a third of the cap height below the baseline).
pub fn text_box(text: &str, size_px: f64, x_px: f64, y_px: f64) -> PixelBox {
    PixelBox {
        x0: x_px,
        y0: y_px - size_px,
        x1: x_px + text_width_px(text, size_px),
        y1: y_px + size_px / 3.0,
    }
}

/// Places point labels one after another; see the module docs.
#[derive(Clone, Debug)]
pub struct LabelPlacer {
    bounds: PixelBox,
    taken: Vec<PixelBox>,
}

impl LabelPlacer {
    /// A placer for labels that must stay inside `bounds`.
    pub fn new(bounds: PixelBox) -> Self {
        Self {
            bounds,
            taken: Vec::new(),
        }
    }

    /// Marks `area` (a marker, or a label placed otherwise) as covered.
    pub fn block(&mut self, area: PixelBox) {
        self.taken.push(area);
    }

    /// Where the baseline of `text` (capital height `size_px`) starts, for a label that names
    /// the point `(anchor_x, anchor_y)` and would rather start at `preferred` (pixels); the
    /// label's box is then marked as covered.
    pub fn place(
        &mut self,
        text: &str,
        size_px: f64,
        (anchor_x, anchor_y): (f64, f64),
        preferred: (f64, f64),
    ) -> (f64, f64) {
        let width = text_width_px(text, size_px);
        let gap = 0.8 * size_px;
        // Right, left, above and below the anchor, then the same twice as far out.
        let mut candidates = vec![preferred];
        for reach in [1.0, 2.5] {
            let (dx, dy) = (gap * reach, gap * reach);
            candidates.extend([
                (anchor_x + dx, anchor_y - dy),
                (anchor_x + dx, anchor_y + dy + size_px),
                (anchor_x - dx - width, anchor_y - dy),
                (anchor_x - dx - width, anchor_y + dy + size_px),
                (anchor_x - width / 2.0, anchor_y - dy - size_px / 3.0),
                (anchor_x - width / 2.0, anchor_y + dy + size_px),
                (anchor_x + dx, anchor_y + size_px / 2.0),
                (anchor_x - dx - width, anchor_y + size_px / 2.0),
            ]);
        }
        let covered = |b: &PixelBox| -> f64 { self.taken.iter().map(|t| t.overlap_px2(b)).sum() };
        let mut best: Option<((f64, f64), PixelBox, f64)> = None;
        for &(x, y) in &candidates {
            let b = text_box(text, size_px, x, y);
            if !self.bounds.contains(&b) {
                continue;
            }
            let cover = covered(&b);
            if cover == 0.0 {
                best = Some(((x, y), b, 0.0));
                break;
            }
            if best.as_ref().is_none_or(|(_, _, c)| cover < *c) {
                best = Some(((x, y), b, cover));
            }
        }
        let (at, b) = match best {
            Some((at, b, _)) => (at, b),
            // Nothing fits inside the picture (a tiny picture): keep the preferred place.
            None => (preferred, text_box(text, size_px, preferred.0, preferred.1)),
        };
        self.taken.push(b);
        at
    }

    /// The boxes covered so far: markers, then labels in the order placed.
    pub fn covered(&self) -> &[PixelBox] {
        &self.taken
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn picture() -> PixelBox {
        PixelBox {
            x0: 0.0,
            y0: 0.0,
            x1: 800.0,
            y1: 600.0,
        }
    }

    #[test]
    fn a_free_label_keeps_its_preferred_place() {
        let mut p = LabelPlacer::new(picture());
        assert_eq!(
            p.place("T1", 9.0, (100.0, 100.0), (108.0, 116.0)),
            (108.0, 116.0)
        );
    }

    #[test]
    fn labels_of_the_same_point_do_not_overlap() {
        let mut p = LabelPlacer::new(picture());
        p.block(PixelBox::around(300.0, 300.0, 9.0));
        let texts = [
            "T1",
            "U3: detour (+1.20 km)",
            "U4",
            "U5: 2 loops (+3.10 km)",
        ];
        let mut boxes = Vec::new();
        for t in texts {
            let (x, y) = p.place(t, 9.0, (300.0, 300.0), (308.0, 316.0));
            boxes.push(text_box(t, 9.0, x, y));
        }
        let marker = PixelBox::around(300.0, 300.0, 9.0);
        for (i, a) in boxes.iter().enumerate() {
            assert_eq!(
                a.overlap_px2(&marker),
                0.0,
                "{} covers the marker",
                texts[i]
            );
            for (j, b) in boxes.iter().enumerate().skip(i + 1) {
                assert_eq!(a.overlap_px2(b), 0.0, "{} and {}", texts[i], texts[j]);
            }
        }
    }

    #[test]
    fn labels_stay_inside_the_picture() {
        let mut p = LabelPlacer::new(picture());
        let (x, y) = p.place(
            "a long label at the right edge",
            9.0,
            (795.0, 10.0),
            (803.0, 26.0),
        );
        assert!(picture().contains(&text_box("a long label at the right edge", 9.0, x, y)));
    }

    #[test]
    fn a_crowded_label_takes_the_least_covered_place() {
        let mut p = LabelPlacer::new(picture());
        // Everything around the anchor is covered but one region far to the left.
        p.block(PixelBox {
            x0: 200.0,
            y0: 0.0,
            x1: 800.0,
            y1: 600.0,
        });
        let (x, y) = p.place("U1", 9.0, (210.0, 300.0), (218.0, 316.0));
        assert_eq!(text_box("U1", 9.0, x, y).overlap_px2(&p.covered()[0]), 0.0);
    }
}
