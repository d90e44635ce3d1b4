//! What the commands share in how they report: a bad input's message and exit code.

use sphfsi::CaseError;
use std::process::ExitCode;

/// Prints a case's error and returns the exit code of bad input (2).
pub fn bad_input(e: &CaseError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(2)
}
