//! `sead export`: mission files for ground stations and maps from a report.

use std::path::{Path, PathBuf};

use sead_sim::export::{ExportError, ExportFormat, export_files};

use super::{Failure, error, write_outputs, wrote_line};

/// A `--format` value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ExportFormatArg {
    /// QGroundControl `.plan`, one per UAV.
    Plan,
    /// `QGC WPL 110` waypoints (`.waypoints`), one per UAV.
    Wpl,
    /// GeoJSON (`mission.geojson`).
    Geojson,
    /// KML (`mission.kml`).
    Kml,
    /// Every format.
    All,
}

/// The formats `args` name (every format when none is given).
fn formats(args: &[ExportFormatArg]) -> Vec<ExportFormat> {
    if args.is_empty() || args.contains(&ExportFormatArg::All) {
        return ExportFormat::ALL.to_vec();
    }
    args.iter()
        .filter_map(|a| match a {
            ExportFormatArg::Plan => Some(ExportFormat::Plan),
            ExportFormatArg::Wpl => Some(ExportFormat::Wpl),
            ExportFormatArg::Geojson => Some(ExportFormat::GeoJson),
            ExportFormatArg::Kml => Some(ExportFormat::Kml),
            ExportFormatArg::All => None,
        })
        .collect()
}

/// Writes the exports of the report at `report_path` in `format` into `out` (default: the
/// report's directory).
pub fn export(
    report_path: &Path,
    format: &[ExportFormatArg],
    out: Option<&Path>,
    quiet: bool,
) -> Result<(), Failure> {
    let (name, report) = super::read_report(report_path)?;
    let files = export_files(&report, &formats(format)).map_err(|e| {
        match &e {
            ExportError::NoOrigin => error(&format!("{name}: nothing to export: {e}")),
            _ => error(&format!("{name}: {e}")),
        }
        Failure::Invalid
    })?;
    let dir = out.map_or_else(
        || {
            report_path
                .parent()
                .filter(|p| !p.as_os_str().is_empty())
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
        },
        Path::to_path_buf,
    );
    write_outputs(&dir, &files)?;
    if !quiet {
        println!("{}", wrote_line(&dir, &files));
    }
    Ok(())
}
