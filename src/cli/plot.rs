//! `sphfsi plot`: columns of a run's CSV output as a line plot.

use std::path::Path;
use std::process::ExitCode;

pub fn cmd_plot(
    dir: &Path,
    opts: Result<sphfsi::plot::Options, sphfsi::plot::PlotError>,
) -> ExitCode {
    match opts.and_then(|o| sphfsi::plot::plot(dir, &o)) {
        Ok(p) => {
            let refs: Vec<&str> = p
                .series
                .iter()
                .filter(|s| s.kind == "reference")
                .map(|s| s.label.as_str())
                .collect();
            let with = if refs.is_empty() {
                String::new()
            } else {
                format!(" with {}", refs.join(", "))
            };
            println!(
                "{} against {}{with} in {}",
                p.y.columns.join(", "),
                p.x.columns.join(", "),
                p.png.display()
            );
            if let Some(note) = &p.reference_note {
                eprintln!("note: no reference drawn: {note}");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
