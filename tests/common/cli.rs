//! Running the real `sphfsi` binary from the tests.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

/// Runs `sphfsi args...` from the crate's folder.
pub fn sphfsi(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphfsi"))
        .args(args)
        .current_dir(super::crate_path(""))
        .output()
        .unwrap()
}

/// A fresh (removed) path in the temporary folder, of this test process.
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sphfsi-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::remove_file(&d);
    d
}

/// Runs `case` with the `--set` overrides `set` once per test binary into the folder
/// `tmp(name)`.
pub fn run_once(
    cell: &'static OnceLock<PathBuf>,
    name: &str,
    case: &str,
    set: &[&str],
) -> &'static Path {
    cell.get_or_init(|| {
        let out = tmp(name);
        let o = run_case(case, &out, set);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out
    })
}

/// `sphfsi run case --out out --quiet` with `--set` for each of `set`.
pub fn run_case(case: &str, out: &Path, set: &[&str]) -> Output {
    let mut args = vec!["run", case, "--out", out.to_str().unwrap(), "--quiet"];
    for s in set {
        args.extend(["--set", s]);
    }
    sphfsi(&args)
}

/// Runs `sphfsi args...`, which must fail with exit code 2 and a message containing
/// `says`, without a panic.
pub fn fails_with_2(args: &[&str], says: &str) {
    let o = sphfsi(args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(err.contains(says), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// Decodes the PNG at `path`.
pub fn png(path: &Path) -> tiny_skia::Pixmap {
    tiny_skia::Pixmap::load_png(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}
