//! `sphfsi list`: the cases of a folder with their descriptions.

use sphfsi::case::Case;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

pub fn cmd_list(dir: &Path) -> ExitCode {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("error: cannot list {}: {e}", dir.display());
            return ExitCode::from(2);
        }
    };
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    for f in files {
        let line = match Case::load(&f, &[]) {
            Ok(l) => writeln!(out, "{:<28} {}", f.display(), l.case.description),
            Err(e) => writeln!(out, "{:<28} (invalid: {e})", f.display()),
        };
        // A reader that stops early (`sphfsi list | head`) is not an error.
        if line.is_err() {
            break;
        }
    }
    ExitCode::SUCCESS
}
