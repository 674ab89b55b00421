//! `cargo xtask reproduce-table2`: the paper's Table 2 (the six Dubins words of the Sec. 3.2
//! case, with the LSL / RSR misprint corrected) and the Sec. 3.2 chain example (Fig. 6).
//!
//! The numbers are pinned by sead-dubins' tests (`tests/it/table2.rs`, `tests/it/chain.rs`).
//! Also writes `target/reproduce/table2/report.txt` under the workspace root.

use std::fmt::Write as _;

use anyhow::Context;
use sead_dubins::{DubinsChain, DubinsPath, PointAtNext, paper};

/// Arguments.
#[derive(clap::Args)]
pub struct Args {
    /// Do not write the report file, only print it.
    #[arg(long)]
    pub no_write: bool,
}

/// Builds the report text.
fn report() -> anyhow::Result<String> {
    let mut out = String::new();
    let r = paper::RADIUS_M;
    let (start, goal) = paper::table2_query();
    let best = DubinsPath::shortest(start, goal, r)?;
    writeln!(
        out,
        "Table 2 (paper Sec. 3.2): r = 0.4 km, start (0, 1) km heading pi/2, end (0.5, 1.5) km heading pi/4"
    )?;
    writeln!(out)?;
    writeln!(out, "  word   length/km   paper/km")?;
    for (word, path) in sead_dubins::Word::ALL
        .iter()
        .zip(DubinsPath::all_words(start, goal, r)?)
    {
        let printed = paper::TABLE2_PRINTED_KM
            .iter()
            .find(|(w, _)| w == word)
            .map_or_else(|| "-".to_owned(), |(_, km)| km.to_string());
        let (len, mark) = match path {
            Some(p) => (
                format!("{:9.5}", p.length_m() / 1000.0),
                if p.word() == best.word() {
                    "  <- shortest"
                } else {
                    ""
                },
            ),
            None => ("     none".to_owned(), ""),
        };
        let note = match word {
            sead_dubins::Word::RSR | sead_dubins::Word::LSL => " (misprint)",
            _ => "",
        };
        writeln!(out, "  {word}   {len}   {printed:<8}{note}{mark}")?;
    }
    writeln!(out)?;
    writeln!(
        out,
        "Shortest: {} {:.5} km (the paper's choice, Fig. 5).",
        best.word(),
        best.length_m() / 1000.0
    )?;
    writeln!(
        out,
        "Paper misprint: it prints RSR 5.7092 and LSL 5.7902; 5.7092 is LSL's length (labels swapped)"
    )?;
    writeln!(
        out,
        "and 5.7902 is a typo of no valid word: RSR is 3.26758 km. The other four rows agree."
    )?;
    writeln!(out)?;

    let (start, wps, goal) = paper::sec32_chain();
    let chain = DubinsChain::through(start, &wps, goal, r, &PointAtNext)?;
    writeln!(
        out,
        "Sec. 3.2 chain (Fig. 6): r = 0.4 km, (1, 1, pi/2) through (3, 1), (2, 5), (8, 7), (12, 14) to (15, 15, -pi/2)"
    )?;
    writeln!(
        out,
        "middle headings point at the next point (paper Sec. 3.1)"
    )?;
    writeln!(out)?;
    writeln!(
        out,
        "  leg  from -> to (km)              heading/rad   word   segments/km                  length/km"
    )?;
    for (i, leg) in chain.legs().iter().enumerate() {
        let a = leg.start();
        let b = leg.end_pose();
        let [s0, s1, s2] = leg.segment_lengths_m();
        writeln!(
            out,
            "  {}    ({:5.2}, {:5.2}) -> ({:5.2}, {:5.2})   {:7.4}       {}    {:.5} {:.5} {:.5}   {:9.5}",
            i + 1,
            a.position.x / 1000.0,
            a.position.y / 1000.0,
            b.position.x / 1000.0,
            b.position.y / 1000.0,
            sead_geom::angle::wrap_to_pi(a.heading_rad),
            leg.word(),
            s0 / 1000.0,
            s1 / 1000.0,
            s2 / 1000.0,
            leg.length_m() / 1000.0
        )?;
    }
    let polyline_m: f64 = std::iter::once(start.position)
        .chain(wps.iter().copied())
        .chain(std::iter::once(goal.position))
        .collect::<Vec<_>>()
        .windows(2)
        .map(|w| w[0].distance(w[1]))
        .sum();
    writeln!(out)?;
    writeln!(
        out,
        "  total {:.5} km (waypoint polyline {:.5} km); the paper prints no lengths for this example.",
        chain.length_m() / 1000.0,
        polyline_m / 1000.0
    )?;
    Ok(out)
}

/// Runs the task.
pub fn run(args: Args) -> anyhow::Result<()> {
    let text = report()?;
    print!("{text}");
    if !args.no_write {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        let root = root.canonicalize().unwrap_or(root);
        let dir = root.join("target/reproduce/table2");
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let file = dir.join("report.txt");
        std::fs::write(&file, &text).with_context(|| format!("writing {}", file.display()))?;
        println!("\nwrote {}", file.display());
    }
    Ok(())
}
