//! `viewer.html`: one self-contained page to look at a planned mission in a browser.
//!
//! The page holds the whole [`Report`] as JSON in a `<script type="application/json"
//! id="sead-report">` block, the UAV colours of the other pictures in a second block
//! (`id="sead-viewer-style"`), and its own script and style inline; it loads nothing (a
//! Content-Security-Policy forbids every network request), so it opens from a USB stick or
//! an e-mail attachment as well as from the output directory.
//!
//! What it shows, drawn on three stacked canvases (threats, paths, moving markers; only the
//! markers are redrawn while the mission plays): the mission area with a km grid, every
//! threat as its true shape, the flown paths from the report's primitives (segments and
//! arcs, loops and detours included), targets with their attack radius, rendezvous points
//! with their attack arrows, the start poses, a time slider with a play button moving each
//! UAV along its path at its scheduled speed, hover and click details for a UAV or a threat,
//! and the per-UAV table. Wheel zooms, dragging pans, a double click fits the area again.
//!
//! Positions at a time are computed in the page as [`crate::trajectory::sample_flight`]
//! does: the distance flown is the integral of the speed profile up to the time (clamped to
//! the arrival), the piece is the last one whose start (cumulative length) is not past it,
//! and the pose inside it is a segment's linear interpolation or an arc's polar angle.
//!
//! The page exposes a small hook for tests, `window.seadViewer` (documented at the top of
//! `assets/viewer/viewer.js`): the number of paths and threats drawn, `setTime(t)`, the
//! world-to-screen transform and each marker's screen position.

use serde::Serialize;

use crate::chart::uav_colour_list;
use crate::outputs::OutputFile;
use crate::report::Report;

/// The file name of the viewer in an output directory.
pub const VIEWER_FILE_NAME: &str = "viewer.html";

const PAGE_TEMPLATE: &str = include_str!("../../assets/viewer/page.html");
const STYLE: &str = include_str!("../../assets/viewer/viewer.css");
const SCRIPT: &str = include_str!("../../assets/viewer/viewer.js");

/// What the page needs besides the report: the colour of each UAV (scenario order), the
/// same as in `map.svg` and the charts.
#[derive(Serialize)]
struct ViewerStyle {
    uav_colours: Vec<&'static str>,
}

/// The viewer of `report` as `viewer.html` (see the module documentation).
pub fn viewer_file(report: &Report) -> OutputFile {
    OutputFile {
        name: VIEWER_FILE_NAME.to_owned(),
        contents: viewer_html(report),
    }
}

/// The text of `viewer.html` for `report`: deterministic, the same report gives the same
/// bytes.
pub fn viewer_html(report: &Report) -> String {
    let style = ViewerStyle {
        uav_colours: uav_colour_list(report.uavs.len()),
    };
    let title = format!("{}: sead mission viewer", report.scenario.scenario.name);
    fill_template(
        PAGE_TEMPLATE,
        &[
            ("title", html_text(&title)),
            ("style", STYLE.to_owned()),
            ("script", SCRIPT.to_owned()),
            ("viewer_style_json", script_json(&style)),
            ("report_json", script_json(report)),
        ],
    )
}

/// `template` with every `{{name}}` replaced by its value in `values`, in one pass (a value
/// that contains `{{...}}`, such as a scenario name, is never expanded); an unknown name is
/// kept as written.
fn fill_template(template: &str, values: &[(&str, String)]) -> String {
    let mut out =
        String::with_capacity(template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>());
    let mut rest = template;
    while let Some(open) = rest.find("{{") {
        out.push_str(&rest[..open]);
        let after = &rest[open + 2..];
        let value = after.find("}}").and_then(|close| {
            let name = &after[..close];
            values
                .iter()
                .find(|(k, _)| *k == name)
                .map(|(_, v)| (v, close))
        });
        match value {
            Some((v, close)) => {
                out.push_str(v);
                rest = &after[close + 2..];
            }
            None => {
                out.push_str("{{");
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `value` as compact JSON that is safe inside a `<script>` element: every `<`, `>` and `&`
/// (which JSON allows only inside strings) is written as a `\u` escape, so no `</script>`
/// or `<!--` can end or change the block, and U+2028/U+2029 are escaped as well.
fn script_json<T: Serialize>(value: &T) -> String {
    // These types hold only strings, numbers, booleans and sequences: serialising them
    // cannot fail (non-finite numbers are written as null).
    let json = serde_json::to_string(value).unwrap_or_default();
    let mut out = String::with_capacity(json.len() + 64);
    for c in json.chars() {
        match c {
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            '\u{2028}' => out.push_str("\\u2028"),
            '\u{2029}' => out.push_str("\\u2029"),
            c => out.push(c),
        }
    }
    out
}

/// `text` escaped for HTML element content.
fn html_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests;
