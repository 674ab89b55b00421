//! A span index of RON text: the byte range, line and column of every value, keyed by its
//! field path (`uavs[2].speed_range_mps`).
//!
//! serde drops positions once a value is deserialised, so semantic problems found later
//! (a reversed speed range, a start inside a threat) are mapped back to the text by this
//! small, forgiving scanner of the RON grammar. It never fails: on text it does not
//! understand it simply stops recording.

use std::collections::HashMap;

/// A place in a source text: 1-based line and column (in characters), and the byte range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Location {
    /// Line, 1-based.
    pub line: usize,
    /// Column, 1-based, counted in characters.
    pub col: usize,
    /// Byte offset of the start in the source text.
    pub offset: usize,
    /// Length in bytes (0 for a point).
    pub len: usize,
}

/// The location of every value of a RON document, by field path.
#[derive(Clone, Debug, Default)]
pub struct SpanIndex {
    text: String,
    line_starts: Vec<usize>,
    values: HashMap<String, (usize, usize)>,
}

impl SpanIndex {
    /// Scans `text` and records the byte range of every value it can reach.
    pub fn new(text: &str) -> Self {
        let mut line_starts = vec![0];
        line_starts.extend(text.match_indices('\n').map(|(i, _)| i + 1));
        let mut index = SpanIndex {
            text: text.to_owned(),
            line_starts,
            values: HashMap::new(),
        };
        let tokens = tokenize(text);
        let mut parser = Parser {
            tokens: &tokens,
            pos: 0,
            values: &mut index.values,
        };
        parser.document();
        index
    }

    /// The source text.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The location of the value at `field_path` (exactly that path), if recorded.
    pub fn get(&self, field_path: &str) -> Option<Location> {
        self.values
            .get(field_path)
            .map(|&(start, end)| self.location_of(start, end))
    }

    /// The location of the value at `field_path`, or of its nearest recorded ancestor
    /// (`uavs[2].start.heading_deg` falls back to `uavs[2].start`, then `uavs[2]`, ...).
    pub fn nearest(&self, field_path: &str) -> Option<Location> {
        let mut path = field_path;
        loop {
            if let Some(loc) = self.get(path) {
                return Some(loc);
            }
            if path.is_empty() {
                return None;
            }
            path = parent_path(path);
        }
    }

    /// The location for a byte range of the text.
    pub fn location_of(&self, start: usize, end: usize) -> Location {
        let start = start.min(self.text.len());
        let end = end.clamp(start, self.text.len());
        let line_index = match self.line_starts.binary_search(&start) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        };
        let line_start = self.line_starts.get(line_index).copied().unwrap_or(0);
        let col = self
            .text
            .get(line_start..start)
            .map_or(0, |s| s.chars().count())
            + 1;
        Location {
            line: line_index + 1,
            col,
            offset: start,
            len: end - start,
        }
    }

    /// The byte offset of a 1-based line and character column (clamped to the text).
    pub fn offset_at(&self, line: usize, col: usize) -> usize {
        let Some(&line_start) = self.line_starts.get(line.saturating_sub(1)) else {
            return self.text.len();
        };
        let rest = self.text.get(line_start..).unwrap_or("");
        let mut offset = line_start;
        for (i, (byte, c)) in rest.char_indices().enumerate() {
            if i + 1 >= col || c == '\n' {
                return line_start + byte;
            }
            offset = line_start + byte + c.len_utf8();
        }
        offset
    }

    /// The location between two 1-based (line, column) positions, as ron reports them.
    pub fn location_at(&self, start: (usize, usize), end: (usize, usize)) -> Location {
        let s = self.offset_at(start.0, start.1);
        let e = self.offset_at(end.0, end.1);
        let mut loc = self.location_of(s, e.max(s));
        // Report the position ron reports, even where it points past a line's end.
        loc.line = start.0.max(1);
        loc.col = start.1.max(1);
        loc
    }
}

/// The parent of a field path: `a.b[3]` -> `a.b`, `a.b` -> `a`, `a` -> ``.
pub(crate) fn parent_path(path: &str) -> &str {
    match path.rfind(['.', '[']) {
        Some(i) => &path[..i],
        None => "",
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Tok<'a> {
    Punct(char),
    Ident(&'a str),
    /// A number, string or char literal; for strings the unquoted content.
    Scalar(&'a str),
}

#[derive(Clone, Copy, Debug)]
struct Token<'a> {
    tok: Tok<'a>,
    start: usize,
    end: usize,
}

fn tokenize(text: &str) -> Vec<Token<'_>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        match c {
            b' ' | b'\t' | b'\r' | b'\n' => i += 1,
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let mut depth = 0usize;
                while i < bytes.len() {
                    if bytes[i] == b'/' && bytes.get(i + 1) == Some(&b'*') {
                        depth += 1;
                        i += 2;
                    } else if bytes[i] == b'*' && bytes.get(i + 1) == Some(&b'/') {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
            }
            b'(' | b')' | b'[' | b']' | b'{' | b'}' | b',' | b':' | b'#' | b'!' => {
                i += 1;
                out.push(Token {
                    tok: Tok::Punct(c as char),
                    start,
                    end: i,
                });
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                let content_end = i.min(bytes.len());
                i = (i + 1).min(bytes.len());
                out.push(Token {
                    tok: Tok::Scalar(text.get(start + 1..content_end).unwrap_or("")),
                    start,
                    end: i,
                });
            }
            b'\'' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'\'' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
                i = (i + 1).min(bytes.len());
                out.push(Token {
                    tok: Tok::Scalar(text.get(start..i).unwrap_or("")),
                    start,
                    end: i,
                });
            }
            b'r' if matches!(bytes.get(i + 1), Some(b'"') | Some(b'#'))
                && !matches!(bytes.get(i + 2), Some(c) if c.is_ascii_alphabetic() || *c == b'_') =>
            {
                // Raw string r#"..."#.
                let mut j = i + 1;
                let mut hashes = 0;
                while bytes.get(j) == Some(&b'#') {
                    hashes += 1;
                    j += 1;
                }
                j += 1; // opening quote
                let content_start = j;
                let closing: Vec<u8> = std::iter::once(b'"')
                    .chain(std::iter::repeat_n(b'#', hashes))
                    .collect();
                while j < bytes.len() && !bytes[j..].starts_with(&closing) {
                    j += 1;
                }
                let content_end = j.min(bytes.len());
                i = (j + closing.len()).min(bytes.len());
                out.push(Token {
                    tok: Tok::Scalar(text.get(content_start..content_end).unwrap_or("")),
                    start,
                    end: i,
                });
            }
            c if c.is_ascii_alphabetic() || c == b'_' => {
                // Identifier, possibly raw (r#name); floats like `inf` and `NaN` too.
                if c == b'r' && bytes.get(i + 1) == Some(&b'#') {
                    i += 2;
                }
                while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                    i += 1;
                }
                let name = text.get(start..i).unwrap_or("");
                let name = name.strip_prefix("r#").unwrap_or(name);
                let tok = if matches!(name, "inf" | "NaN" | "true" | "false") {
                    Tok::Scalar(name)
                } else {
                    Tok::Ident(name)
                };
                out.push(Token { tok, start, end: i });
            }
            c if c.is_ascii_digit() || c == b'-' || c == b'+' || c == b'.' => {
                i += 1;
                while i < bytes.len()
                    && (bytes[i].is_ascii_alphanumeric()
                        || matches!(bytes[i], b'_' | b'.')
                        || (matches!(bytes[i], b'+' | b'-') && matches!(bytes[i - 1], b'e' | b'E')))
                {
                    i += 1;
                }
                out.push(Token {
                    tok: Tok::Scalar(text.get(start..i).unwrap_or("")),
                    start,
                    end: i,
                });
            }
            _ => {
                // Anything else (non-ASCII outside strings): skip the whole character.
                i += text
                    .get(i..)
                    .and_then(|s| s.chars().next())
                    .map_or(1, char::len_utf8);
            }
        }
    }
    out
}

const MAX_DEPTH: usize = 64;

struct Parser<'t, 'a> {
    tokens: &'t [Token<'a>],
    pos: usize,
    values: &'t mut HashMap<String, (usize, usize)>,
}

impl<'a> Parser<'_, 'a> {
    fn peek(&self, ahead: usize) -> Option<Tok<'a>> {
        self.tokens.get(self.pos + ahead).map(|t| t.tok)
    }

    fn bump(&mut self) -> Option<Token<'a>> {
        let t = self.tokens.get(self.pos).copied();
        if t.is_some() {
            self.pos += 1;
        }
        t
    }

    fn last_end(&self) -> usize {
        self.pos
            .checked_sub(1)
            .and_then(|i| self.tokens.get(i))
            .map_or(0, |t| t.end)
    }

    fn document(&mut self) {
        // Inner attributes: #![enable(...)].
        while self.peek(0) == Some(Tok::Punct('#')) {
            let mut depth = 0usize;
            while let Some(t) = self.bump() {
                match t.tok {
                    Tok::Punct('[') => depth += 1,
                    Tok::Punct(']') => {
                        depth = depth.saturating_sub(1);
                        if depth == 0 {
                            break;
                        }
                    }
                    _ => {}
                }
            }
        }
        self.value(String::new(), 0);
    }

    /// Parses one value; returns false when the text stops making sense.
    fn value(&mut self, path: String, depth: usize) -> bool {
        if depth > MAX_DEPTH {
            return false;
        }
        let Some(first) = self.bump() else {
            return false;
        };
        let ok = match first.tok {
            Tok::Ident(name) => {
                if self.peek(0) == Some(Tok::Punct('(')) {
                    self.pos += 1;
                    if name == "Some" {
                        let inner_ok = self.value(path.clone(), depth + 1);
                        inner_ok && self.expect(')')
                    } else {
                        self.paren_body(&path, depth)
                    }
                } else {
                    true
                }
            }
            Tok::Scalar(_) => true,
            Tok::Punct('(') => self.paren_body(&path, depth),
            Tok::Punct('[') => self.seq_body(&path, depth),
            Tok::Punct('{') => self.map_body(&path, depth),
            Tok::Punct(_) => false,
        };
        if ok {
            self.values.insert(path, (first.start, self.last_end()));
        }
        ok
    }

    fn expect(&mut self, c: char) -> bool {
        if self.peek(0) == Some(Tok::Punct(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    /// After `(`: struct fields `name: value, ...` or tuple elements `value, ...`, then `)`.
    fn paren_body(&mut self, path: &str, depth: usize) -> bool {
        let is_struct = matches!(
            (self.peek(0), self.peek(1)),
            (Some(Tok::Ident(_)), Some(Tok::Punct(':')))
        );
        let mut index = 0;
        loop {
            if self.expect(')') {
                return true;
            }
            let child = if is_struct {
                let Some(Tok::Ident(name)) = self.peek(0) else {
                    return false;
                };
                self.pos += 1;
                if !self.expect(':') {
                    return false;
                }
                join_field(path, name)
            } else {
                format!("{path}[{index}]")
            };
            index += 1;
            if !self.value(child, depth + 1) {
                return false;
            }
            if !self.expect(',') {
                return self.expect(')');
            }
        }
    }

    /// After `[`: elements, then `]`.
    fn seq_body(&mut self, path: &str, depth: usize) -> bool {
        let mut index = 0;
        loop {
            if self.expect(']') {
                return true;
            }
            if !self.value(format!("{path}[{index}]"), depth + 1) {
                return false;
            }
            index += 1;
            if !self.expect(',') {
                return self.expect(']');
            }
        }
    }

    /// After `{`: `key: value` pairs, then `}`.
    ///
    /// A key that names an enum variant (it starts with a capital letter, and every field
    /// name of a scenario is lower case) holding an object is serde's JSON spelling of a
    /// variant, `{"Ellipse": {"axis_ratio": ..}}`: its fields are recorded under the
    /// enclosing path, as RON's `Ellipse(axis_ratio: ..)` are, so `threats[2].axis_ratio`
    /// points at the number in both formats.
    fn map_body(&mut self, path: &str, depth: usize) -> bool {
        loop {
            if self.expect('}') {
                return true;
            }
            let key = match self.bump().map(|t| t.tok) {
                Some(Tok::Scalar(k)) | Some(Tok::Ident(k)) => k,
                _ => return false,
            };
            if !self.expect(':') {
                return false;
            }
            let is_variant = key.starts_with(|c: char| c.is_ascii_uppercase())
                && self.peek(0) == Some(Tok::Punct('{'));
            let child = if is_variant {
                path.to_owned()
            } else {
                join_field(path, key)
            };
            if !self.value(child, depth + 1) {
                return false;
            }
            if !self.expect(',') {
                return self.expect('}');
            }
        }
    }
}

/// `path.name`, or `name` at the root.
pub(crate) fn join_field(path: &str, name: &str) -> String {
    if path.is_empty() {
        name.to_owned()
    } else {
        format!("{path}.{name}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = r#"#![enable(implicit_some)]
// comment ( [ {
(
    name: "a(b)",
    /* block /* nested */ */
    uavs: [
        (uav_id: "U1", speed_range_mps: (50, 70.5e0)),
        (uav_id: "U2", speed_range_mps: (-inf, NaN)),
    ],
    threats: [Circle(center_m: (1, 2), radius_m: 3)],
    origin: Some((lat_deg: 1.0)),
    arrival: Offsets(offsets_s: {"U1": 2.5}),
)
"#;

    #[test]
    fn records_nested_paths_with_lines_and_columns() {
        let index = SpanIndex::new(TEXT);
        let loc = index.get("uavs[1].speed_range_mps").unwrap();
        assert_eq!(loc.line, 8);
        assert_eq!(loc.col, 41);
        assert_eq!(&TEXT[loc.offset..loc.offset + loc.len], "(-inf, NaN)");
        assert_eq!(index.get("uavs[1].speed_range_mps[1]").unwrap().col, 48);
        assert_eq!(index.get("threats[0].radius_m").unwrap().line, 10);
        assert_eq!(index.get("origin.lat_deg").unwrap().line, 11);
        assert_eq!(index.get("arrival.offsets_s.U1").unwrap().line, 12);
        assert_eq!(index.get("name").unwrap().len, "\"a(b)\"".len());
    }

    #[test]
    fn nearest_falls_back_to_ancestors() {
        let index = SpanIndex::new(TEXT);
        let loc = index.nearest("uavs[0].start.heading_deg").unwrap();
        assert_eq!(loc, index.get("uavs[0]").unwrap());
        assert_eq!(parent_path("a.b[3]"), "a.b");
        assert_eq!(parent_path("a.b"), "a");
        assert_eq!(parent_path("a"), "");
    }

    #[test]
    fn offsets_round_trip_through_line_and_column() {
        let index = SpanIndex::new(TEXT);
        for path in ["uavs[1].speed_range_mps", "threats[0]", "name"] {
            let loc = index.get(path).unwrap();
            assert_eq!(index.offset_at(loc.line, loc.col), loc.offset);
        }
    }

    #[test]
    fn json_variant_fields_have_the_ron_paths() {
        let json = "{\"threats\": [{\"Circle\": {\"radius_m\": 1.0}},\n {\"Ellipse\": {\"axis_ratio\": 1.0}}],\n \"offsets_s\": {\"U1\": 2.0, \"U2\": 3.0}}";
        let index = SpanIndex::new(json);
        let ratio = index.get("threats[1].axis_ratio").unwrap();
        assert_eq!((ratio.line, ratio.col), (2, 29));
        assert_eq!(index.get("threats[1]").unwrap().line, 2);
        assert!(index.get("threats[1].Ellipse").is_none());
        // A map keyed by ids keeps its keys (only objects under a capitalised key are variants).
        assert!(index.get("offsets_s.U2").is_some());
    }

    #[test]
    fn garbage_never_panics() {
        for text in [
            "",
            "(",
            "((((",
            "[1, 2",
            "{\"a\"",
            "r#\"x",
            "\"abc",
            "(a: b: c)",
            "é(ü: 1)",
        ] {
            let index = SpanIndex::new(text);
            let _ = index.nearest("a.b");
        }
    }
}
