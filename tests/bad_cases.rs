//! Every file in `tests/bad_cases/` must be refused by `sphfsi check` and `sphfsi run` with
//! exit code 2, no panic, and a message containing the text of its first line
//! (`# expect: …`). A second header line `# line: N` asks the message to name line N (the
//! line of the key at fault). Files are read as bytes: some are not UTF-8 after their
//! header. Inputs that cannot carry a header (an empty file, bytes that are not text from
//! the first one) are written by the test itself.

mod common;

use std::path::Path;
use std::process::Command;

/// What a bad input must give: a text in the message and, where the input has the key, its
/// line.
struct Expect {
    text: String,
    line: Option<usize>,
}

/// Reads the `# expect:` and `# line:` header lines of a bad case.
fn header(f: &Path, bytes: &[u8]) -> Expect {
    let text = String::from_utf8_lossy(bytes);
    let mut lines = text.lines();
    let expect = lines
        .next()
        .and_then(|l| l.strip_prefix("# expect: "))
        .unwrap_or_else(|| panic!("{} must start with '# expect: '", f.display()));
    let line = lines
        .next()
        .and_then(|l| l.strip_prefix("# line: "))
        .map(|n| {
            n.trim()
                .parse()
                .unwrap_or_else(|_| panic!("{}: `# line: {n}` is not a number", f.display()))
        });
    Expect {
        text: expect.to_string(),
        line,
    }
}

/// Whether `message` names line `n` (not merely a line whose number starts with n's digits).
fn names_line(message: &str, n: usize) -> bool {
    let needle = format!("line {n}");
    message.match_indices(&needle).any(|(i, _)| {
        !message[i + needle.len()..]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit())
    })
}

/// Runs `check` and `run` on `f` and asserts exit 2, no panic and the expected message.
fn assert_refused(f: &Path, expect: &Expect) {
    for cmd in ["check", "run"] {
        let out = Command::new(env!("CARGO_BIN_EXE_sphfsi"))
            .args([cmd, f.to_str().unwrap()])
            .current_dir(std::env::temp_dir())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        let name = f.display();
        assert!(
            stderr.contains(&expect.text),
            "{name} ({cmd}): expected `{}` in: {stderr}",
            expect.text
        );
        if let Some(n) = expect.line {
            assert!(
                names_line(&stderr, n),
                "{name} ({cmd}): expected `line {n}` in: {stderr}"
            );
        }
        assert_eq!(out.status.code(), Some(2), "{name} ({cmd}): {stderr}");
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    }
}

#[test]
fn every_bad_case_gives_its_error() {
    let dir = common::crate_path("tests/bad_cases");
    // The cases; their motion files are in `signals/`.
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 72, "{} bad cases", files.len());
    for f in files {
        let bytes = std::fs::read(&f).unwrap();
        assert_refused(&f, &header(&f, &bytes));
    }
}

#[test]
fn inputs_without_a_header_are_refused() {
    let dir = std::env::temp_dir().join(format!("sphfsi-bad-inputs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let inputs: [(&str, &[u8], &str, Option<usize>); 5] = [
        ("empty", b"", "missing field `name`", None),
        ("blank", b"\n  \n\t\n", "missing field `name`", None),
        (
            "latin1",
            b"name = \"caf\xe9\"\n",
            "is not UTF-8 text",
            Some(1),
        ),
        (
            "utf16",
            b"\xff\xfen\x00a\x00m\x00e\x00",
            "is not UTF-8 text",
            Some(1),
        ),
        (
            "nul",
            b"name = \"bad\"\n\x00\x00\x00\n",
            "TOML parse error at line 2",
            Some(2),
        ),
    ];
    for (name, bytes, text, line) in inputs {
        let f = dir.join(format!("{name}.toml"));
        std::fs::write(&f, bytes).unwrap();
        let expect = Expect {
            text: text.to_string(),
            line,
        };
        assert_refused(&f, &expect);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
