//! Comparing two runs' output folders: every file byte for byte, and `summary.json` field
//! for field but for what depends on the wall clock.

use std::collections::BTreeMap;
use std::path::Path;

/// The fields of `summary.json` that depend on the wall clock or name the thread count.
pub const SUMMARY_CLOCK: [&str; 4] = [
    "wall_time_s",
    "particle_steps_per_second",
    "threads",
    "phases",
];

/// The fields of `summary.json` every run has: a renamed one would drop out of the
/// comparison.
const SUMMARY_RUN: [&str; 12] = [
    "status",
    "steps",
    "end_time",
    "frames",
    "fluid_particles",
    "boundary_particles",
    "removed_particles",
    "escaped_particles",
    "escaped_mass",
    "max_wall_penetration",
    "time_of_max_wall_penetration",
    "warnings",
];

/// The files under `dir` (none if it does not exist), by their paths relative to it
/// (`/`-separated), with their bytes.
pub fn files(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, d: &Path, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    if dir.exists() {
        walk(dir, dir, &mut out);
    }
    out
}

/// `summary.json` of the run in `dir`.
pub fn summary(dir: &Path) -> serde_json::Map<String, serde_json::Value> {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The runs in `a` and `b` wrote the same files with the same bytes (but `summary.json`
/// and the files `skip` names), and the same `summary.json` but for its clock fields
/// ([`SUMMARY_CLOCK`]) and the fields `skip` names as `summary.json:<field>`. `label` names the comparison in a
/// failure. Returns `a`'s summary.
pub fn assert_same_outputs(
    label: &str,
    a: &Path,
    b: &Path,
    skip: impl Fn(&str) -> bool,
) -> serde_json::Map<String, serde_json::Value> {
    let keep = |f: &String| f != "summary.json" && !skip(f);
    let (fa, fb) = (files(a), files(b));
    let names = |m: &BTreeMap<String, Vec<u8>>| -> Vec<String> {
        m.keys().filter(|f| keep(f)).cloned().collect()
    };
    let (na, nb) = (names(&fa), names(&fb));
    let only = |x: &[String], y: &[String]| -> Vec<String> {
        x.iter().filter(|f| !y.contains(f)).cloned().collect()
    };
    assert!(
        na == nb,
        "{label}: files only in {}: {:?}; only in {}: {:?}",
        a.display(),
        only(&na, &nb),
        b.display(),
        only(&nb, &na)
    );
    for f in &na {
        let (x, y) = (&fa[f], &fb[f]);
        if x != y {
            let at = x
                .iter()
                .zip(y)
                .position(|(p, q)| p != q)
                .unwrap_or(x.len().min(y.len()));
            panic!(
                "{label}: {f} differs at byte {at} (sizes {} and {})",
                x.len(),
                y.len()
            );
        }
    }
    let (mut sa, mut sb) = (summary(a), summary(b));
    for k in SUMMARY_RUN {
        assert!(sa.contains_key(k), "{label}: summary.json has no {k}");
    }
    let out = sa.clone();
    let skipped: Vec<String> = sa
        .keys()
        .filter(|k| skip(&format!("summary.json:{k}")))
        .cloned()
        .collect();
    for k in SUMMARY_CLOCK.iter().map(|s| s.to_string()).chain(skipped) {
        sa.remove(&k);
        sb.remove(&k);
    }
    assert_eq!(sa, sb, "{label}: summary.json differs");
    out
}
