//! The source snippet shown under a problem: a window of its line, so that showing a
//! problem costs the same whatever the size of the file or the length of the line.
//!
//! miette renders the whole of every line it shows and numbers columns in a formatting
//! width that cannot exceed 65 535; a long line with many problems made the output
//! quadratic and a problem beyond that column panicked. Each problem's snippet is therefore
//! cut from its line: at most [`CONTEXT_BEFORE`] characters before the problem and
//! [`CONTEXT_AFTER`] after, an ellipsis marking a cut, and the true line and column shown.

use miette::{MietteError, MietteSpanContents, SourceCode, SourceSpan, SpanContents};

/// Characters of the line kept before the problem.
pub const CONTEXT_BEFORE: usize = 60;
/// Characters of the line kept from the problem on.
pub const CONTEXT_AFTER: usize = 100;

/// A cut of one line, with where it stands in the file.
#[derive(Debug)]
pub struct Excerpt {
    /// The file's name.
    name: String,
    /// The cut, with an ellipsis at each cut end.
    text: String,
    /// The problem's line, 0-based.
    line0: usize,
    /// The problem's column, 0-based, in characters.
    col0: usize,
}

impl Excerpt {
    /// The excerpt of `text` around the byte range `offset..offset + len` (clamped to its
    /// line and to the text), at 1-based `line` and `col`, and the range within the excerpt.
    pub fn around(
        name: &str,
        text: &str,
        (offset, len): (usize, usize),
        (line, col): (usize, usize),
    ) -> (Excerpt, std::ops::Range<usize>) {
        let offset = floor_char_boundary(text, offset);
        let before = text.get(..offset).unwrap_or("");
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let after = text.get(offset..).unwrap_or("");
        let line_end = offset + after.find(['\n', '\r']).unwrap_or(after.len());
        let head = text.get(line_start..offset).unwrap_or("");
        let window_start = head
            .char_indices()
            .rev()
            .nth(CONTEXT_BEFORE.saturating_sub(1))
            .map_or(line_start, |(i, _)| line_start + i);
        let tail = text.get(offset..line_end).unwrap_or("");
        let window_end = tail
            .char_indices()
            .nth(CONTEXT_AFTER)
            .map_or(line_end, |(i, _)| offset + i);
        let prefix = if window_start > line_start { "…" } else { "" };
        let suffix = if window_end < line_end { "…" } else { "" };
        let body = text.get(window_start..window_end).unwrap_or("");
        let excerpt_text = format!("{prefix}{body}{suffix}");
        let span_start = prefix.len() + (offset - window_start);
        let span_end_in_text = offset.saturating_add(len.max(1)).min(window_end);
        let span_end = prefix.len() + span_end_in_text.max(offset) - window_start;
        (
            Excerpt {
                name: name.to_owned(),
                text: excerpt_text,
                line0: line.saturating_sub(1),
                col0: col.saturating_sub(1),
            },
            span_start..span_end,
        )
    }
}

impl SourceCode for Excerpt {
    fn read_span<'a>(
        &'a self,
        _span: &SourceSpan,
        _context_lines_before: usize,
        _context_lines_after: usize,
    ) -> Result<Box<dyn SpanContents<'a> + 'a>, MietteError> {
        // The excerpt is one line: every read is all of it, at the problem's line and
        // column (which the header shows).
        Ok(Box::new(MietteSpanContents::new_named(
            self.name.clone(),
            self.text.as_bytes(),
            (0, self.text.len()).into(),
            self.line0,
            self.col0,
            1,
        )))
    }
}

/// The largest char boundary of `text` at or before `offset`.
fn floor_char_boundary(text: &str, offset: usize) -> usize {
    let mut i = offset.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_line_is_kept_whole() {
        let text = "first\n  speed: (80.0, 60.0),\nlast";
        let offset = text.find("(80").unwrap();
        let (e, range) = Excerpt::around("f.ron", text, (offset, 12), (2, 10));
        assert_eq!(e.text, "  speed: (80.0, 60.0),");
        assert_eq!(&e.text[range], "(80.0, 60.0)");
        assert_eq!((e.line0, e.col0), (1, 9));
    }

    #[test]
    fn a_long_line_is_cut_around_the_problem() {
        let text = format!("{}bad{}", "é".repeat(70_000), "x".repeat(500));
        let offset = text.find("bad").unwrap();
        let (e, range) = Excerpt::around("f.ron", &text, (offset, 3), (1, 70_001));
        assert_eq!(&e.text[range], "bad");
        assert!(e.text.starts_with('…') && e.text.ends_with('…'));
        assert_eq!(
            e.text.chars().count(),
            CONTEXT_BEFORE + CONTEXT_AFTER + 2,
            "{}",
            e.text
        );
    }

    #[test]
    fn a_span_past_the_end_stays_inside() {
        let text = "abc";
        let (e, range) = Excerpt::around("f.ron", text, (10, 5), (1, 4));
        assert_eq!(e.text, "abc");
        assert_eq!(range, 3..3);
    }
}
