//! The same bits on any x86-64-v3 CPU: the release binary holds no instruction whose result
//! the instruction set leaves to each processor, outside the renderer's pictures.
//!
//! The reciprocal and reciprocal-square-root estimates (`rcpps`, `rsqrtps` and their scalar,
//! AVX-512 `…14` and `…28` forms) give 12 to 28 correct bits, and which bits is up to the
//! implementation: Intel and AMD differ, and one Newton step does not make them agree. A
//! solver built on them gives another course on the next machine. Everything else the
//! compiler emits for `-C target-cpu=x86-64-v3` (AVX2, FMA) is exactly rounded IEEE-754.
//! tiny-skia's blend modes use `rcpps` on pixels only, which decide no number of a run.
//!
//! The test disassembles the binary with `objdump` (binutils, which Rust's linker needs on
//! Linux anyway) and lists each function that holds an estimate. See docs/determinism.md.

use std::process::Command;

/// Functions allowed to hold an estimate: by the prefix of their demangled name.
const PICTURES_ONLY: [&str; 1] = ["tiny_skia::"];

/// Whether `mnemonic` is an approximate reciprocal or reciprocal square root.
fn is_estimate(mnemonic: &str) -> bool {
    let m = mnemonic.strip_prefix('v').unwrap_or(mnemonic);
    m.starts_with("rsqrt") || m.starts_with("rcp")
}

/// `(function, mnemonic)` of every estimate instruction in the disassembly `text`.
fn estimates(text: &str) -> Vec<(String, String)> {
    let mut function = String::new();
    let mut found = Vec::new();
    for line in text.lines() {
        // A function's header: `0000000000680790 <name>:`.
        if let Some(rest) = line.split_once(" <").map(|(_, r)| r)
            && !line.starts_with(' ')
            && let Some(name) = rest.strip_suffix(">:")
        {
            function = name.to_string();
            continue;
        }
        // An instruction: `  680790:\tvrsqrtps %ymm1,%ymm8`.
        let mut fields = line.split('\t');
        if let (Some(_address), Some(instruction)) = (fields.next(), fields.next())
            && let Some(mnemonic) = instruction.split_whitespace().next()
            && is_estimate(mnemonic)
        {
            found.push((function.clone(), mnemonic.to_string()));
        }
    }
    found
}

#[test]
fn the_mnemonic_filter_knows_every_form() {
    for m in [
        "rsqrtps",
        "vrsqrtps",
        "vrsqrt14ps",
        "vrsqrt28sd",
        "rcpss",
        "vrcpps",
        "vrcp14pd",
    ] {
        assert!(is_estimate(m), "{m}");
    }
    for m in [
        "vsqrtps",
        "vdivps",
        "sqrtsd",
        "vfmadd231ps",
        "vrndscaleps",
        "vpcmpeqd",
    ] {
        assert!(!is_estimate(m), "{m}");
    }
    let text = "0000000000001000 <sphfsi::passes::mixed::pass>:\n  1000:\tvsqrtps %ymm1,%ymm2\n  \
                1004:\tvrsqrtps %ymm1,%ymm8\n\n0000000000002000 <tiny_skia::x>:\n  2000:\tvrcpps %ymm2,%ymm2\n";
    assert_eq!(
        estimates(text),
        [
            (
                "sphfsi::passes::mixed::pass".to_string(),
                "vrsqrtps".to_string()
            ),
            ("tiny_skia::x".to_string(), "vrcpps".to_string()),
        ]
    );
}

#[test]
#[cfg(target_arch = "x86_64")]
fn no_hardware_estimate_outside_the_renderer() {
    let binary = env!("CARGO_BIN_EXE_sphfsi");
    let out = Command::new("objdump")
        .args(["-d", "-C", "--no-show-raw-insn", binary])
        .output()
        .expect("objdump (Debian's binutils) disassembles the binary for this test");
    assert!(
        out.status.success(),
        "objdump failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("sphfsi::") && text.lines().count() > 10_000,
        "objdump printed no disassembly of the solver"
    );
    let offenders: Vec<_> = estimates(&text)
        .into_iter()
        .filter(|(f, _)| !PICTURES_ONLY.iter().any(|p| f.starts_with(p)))
        .collect();
    assert!(
        offenders.is_empty(),
        "{} hardware estimate instruction(s), whose bits differ between processors, in: {:#?}",
        offenders.len(),
        offenders
    );
}
