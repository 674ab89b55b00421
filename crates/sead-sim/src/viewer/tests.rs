//! The HTML writer: the report is embedded whole and parses back, text from the scenario
//! cannot end a script block, and the page refers to nothing outside itself.

use std::sync::OnceLock;

use super::*;
use crate::run::{Overrides, RunOptions, plan_run};
use crate::scenario::{PAPER_SEAD_NAME, paper_sead};

/// The paper scenario planned with the small swarm of the integration tests (a few seconds).
fn report() -> &'static Report {
    static REPORT: OnceLock<Report> = OnceLock::new();
    REPORT.get_or_init(|| {
        let scenario = paper_sead().unwrap();
        let options = RunOptions {
            overrides: Overrides {
                population: Some(40),
                iterations: Some(40),
                ..Overrides::default()
            },
            ..RunOptions::default()
        };
        plan_run(&scenario, PAPER_SEAD_NAME, &options)
            .unwrap()
            .report
    })
}

/// The text of the `<script>` element whose id is `id`.
fn block<'a>(html: &'a str, id: &str) -> &'a str {
    let open = format!("<script type=\"application/json\" id=\"{id}\">");
    let start = html.find(&open).unwrap() + open.len();
    let len = html[start..].find("</script>").unwrap();
    &html[start..start + len]
}

#[test]
fn the_report_is_embedded_whole_and_parses_back() {
    let report = report();
    let html = viewer_html(report);
    let embedded: Report = serde_json::from_str(block(&html, "sead-report")).unwrap();
    assert_eq!(&embedded, report);
    let style: serde_json::Value = serde_json::from_str(block(&html, "sead-viewer-style")).unwrap();
    let colours = style["uav_colours"].as_array().unwrap();
    assert_eq!(colours.len(), report.uavs.len());
    assert_eq!(colours[0], crate::chart::uav_colour(0));
    // Every placeholder was filled, and the same report gives the same bytes.
    assert!(!html.contains("{{"), "a placeholder is left");
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<title>paper-sead: sead mission viewer</title>"));
    assert_eq!(viewer_html(report), html);
    let file = viewer_file(report);
    assert_eq!(file.name, "viewer.html");
    assert_eq!(file.contents, html);
}

#[test]
fn names_cannot_end_the_script_block() {
    let mut report = report().clone();
    let evil = "</script><script>alert(1)</script><!-- {{report_json}} & \u{2028}";
    report.scenario.scenario.name = evil.to_owned();
    report.uavs[0].uav_id = format!("U1{evil}");
    let html = viewer_html(&report);
    // Three script elements: the style data, the report, the program; nothing else closes.
    assert_eq!(html.matches("</script>").count(), 3);
    assert_eq!(html.matches("<script").count(), 3);
    assert!(!html.contains("alert(1)</script>"));
    assert!(!html.contains("<!-- {{"));
    let embedded: Report = serde_json::from_str(block(&html, "sead-report")).unwrap();
    assert_eq!(embedded.scenario.scenario.name, evil);
    assert_eq!(embedded.uavs[0].uav_id, format!("U1{evil}"));
    // The title is escaped text, and the placeholder in the name was not expanded.
    assert!(html.contains("<title>&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;&lt;!-- {{report_json}} &amp; \u{2028}: sead mission viewer</title>"));
    let version = format!("\"format_version\":{}", crate::report::FORMAT_VERSION);
    assert_eq!(html.matches(&version).count(), 1);
}

#[test]
fn the_page_refers_to_nothing_outside_itself() {
    let html = viewer_html(report());
    let lower = html.to_lowercase();
    for needle in [
        "http://",
        "https://",
        "src=",
        "href=",
        "url(",
        "@import",
        "fetch(",
        "xmlhttprequest",
        "websocket",
        "eventsource",
        "sendbeacon",
        "import(",
    ] {
        assert!(!lower.contains(needle), "the page holds `{needle}`");
    }
    // And the browser is told to refuse any request the page might make.
    assert!(html.contains("content=\"default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\""));
}

#[test]
fn the_assets_cannot_break_the_page() {
    // The program and the style are pasted into the page as they are.
    for (name, text) in [("viewer.js", SCRIPT), ("viewer.css", STYLE)] {
        assert!(!text.to_lowercase().contains("</script"), "{name}");
        assert!(!text.to_lowercase().contains("</style"), "{name}");
        assert!(!text.contains("{{"), "{name}");
    }
    for name in [
        "title",
        "style",
        "script",
        "viewer_style_json",
        "report_json",
    ] {
        let placeholder = format!("{{{{{name}}}}}");
        assert_eq!(PAGE_TEMPLATE.matches(&placeholder).count(), 1, "{name}");
    }
}

#[test]
fn script_json_escapes_markup_and_line_separators() {
    let text = script_json(&["</script>", "a&b", "<!--", "\u{2028}\u{2029}"]);
    assert_eq!(
        text,
        r#"["\u003c/script\u003e","a\u0026b","\u003c!--","\u2028\u2029"]"#
    );
    let back: Vec<String> = serde_json::from_str(&text).unwrap();
    assert_eq!(back, ["</script>", "a&b", "<!--", "\u{2028}\u{2029}"]);
}

#[test]
fn the_template_is_filled_in_one_pass() {
    let values = [("a", "{{b}}".to_owned()), ("b", "B".to_owned())];
    assert_eq!(
        fill_template("x{{a}}y{{b}}z{{c}}{{", &values),
        "x{{b}}yBz{{c}}{{"
    );
    assert_eq!(fill_template("", &values), "");
}
