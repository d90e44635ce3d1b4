//! Every file in `tests/bad_cases/` must be refused by `sphfsi check` with exit code 2, no
//! panic, and a message containing the text of its first line (`# expect: …`).

mod common;

use std::process::Command;

#[test]
fn every_bad_case_gives_its_error() {
    let dir = common::crate_path("tests/bad_cases");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(files.len() >= 10);
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let expect = text
            .lines()
            .next()
            .and_then(|l| l.strip_prefix("# expect: "))
            .unwrap_or_else(|| panic!("{} must start with '# expect: '", f.display()));
        for cmd in ["check", "run"] {
            let out = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
                .args([cmd, f.to_str().unwrap()])
                .current_dir(std::env::temp_dir())
                .output()
                .unwrap();
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert!(
                stderr.contains(expect),
                "{} ({cmd}): expected `{expect}` in: {stderr}",
                f.display()
            );
            assert_eq!(
                out.status.code(),
                Some(2),
                "{} ({cmd}): {stderr}",
                f.display()
            );
            assert!(!stderr.contains("panicked"), "{}: {stderr}", f.display());
        }
    }
}
