//! The memory a case may take: the machine's, or less where the process is held to less
//! (a cluster job's cgroup, `SPHFSI_MAX_MEMORY`, or a budget the caller sets). Every
//! refusal of a case too large ([`super::limits`]) measures against it.

use std::sync::atomic::{AtomicU64, Ordering};

/// The environment variable that holds a run to less memory than the machine's.
pub const MAX_MEMORY_VAR: &str = "SPHFSI_MAX_MEMORY";

/// A budget set by [`set_memory_budget`]; 0 while none is.
static SET: AtomicU64 = AtomicU64::new(0);

/// The memory the cases of this process may take, and where that figure comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MemoryBudget {
    /// Bytes.
    pub bytes: u64,
    /// What sets it, for messages: "this machine has", "this job's cgroup allows", ...
    pub source: &'static str,
}

impl MemoryBudget {
    /// The budget in GiB.
    pub fn gib(&self) -> f64 {
        self.bytes as f64 / (1u64 << 30) as f64
    }
}

/// Holds every later case of this process to `bytes` (at most the machine's memory): a
/// job's own limit, or a test's. `SPHFSI_MAX_MEMORY` reaches the command line's cases
/// through it.
pub fn set_memory_budget(bytes: u64) {
    SET.store(bytes.max(1), Ordering::Relaxed);
}

/// The budget now: the smallest of the set one, the cgroup's limit and the machine's
/// physical memory.
pub fn memory_budget() -> MemoryBudget {
    let machine = MemoryBudget {
        bytes: machine_memory(),
        source: "this machine has",
    };
    let cgroup = cgroup_limit().map(|bytes| MemoryBudget {
        bytes,
        source: "this process's cgroup (a cluster job's allocation) allows",
    });
    let set = match SET.load(Ordering::Relaxed) {
        0 => None,
        bytes => Some(MemoryBudget {
            bytes,
            source: "the memory budget (SPHFSI_MAX_MEMORY) is",
        }),
    };
    [Some(machine), cgroup, set]
        .into_iter()
        .flatten()
        .min_by_key(|b| b.bytes)
        .unwrap_or(machine)
}

/// Parses a byte count as `SPHFSI_MAX_MEMORY` takes it: a number of bytes, or of KiB, MiB,
/// GiB or TiB with the suffix `K`, `M`, `G` or `T` (a trailing `iB` or `B` allowed).
pub fn parse_bytes(text: &str) -> Result<u64, String> {
    let t = text.trim();
    let t = t
        .strip_suffix("iB")
        .or_else(|| t.strip_suffix('B'))
        .unwrap_or(t);
    let (digits, unit) = match t.char_indices().last() {
        Some((i, c)) if c.is_ascii_alphabetic() => (&t[..i], c.to_ascii_uppercase()),
        _ => (t, ' '),
    };
    let shift = match unit {
        ' ' => 0,
        'K' => 10,
        'M' => 20,
        'G' => 30,
        'T' => 40,
        other => return Err(format!("unknown unit `{other}` in `{text}` (K, M, G or T)")),
    };
    let value: f64 = digits
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a byte count (e.g. 4096, 512M, 8G)"))?;
    let bytes = value * (1u64 << shift) as f64;
    if !(bytes.is_finite() && bytes >= 1.0) {
        return Err(format!("`{text}` must be at least one byte"));
    }
    Ok(bytes.min(u64::MAX as f64) as u64)
}

/// Physical memory of the machine (bytes), from /proc/meminfo; 24 GiB if unknown.
fn machine_memory() -> u64 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map(|kb| kb * 1024)
        .unwrap_or(24 << 30)
}

/// The memory limit of this process's cgroup, if it has one: Slurm and container
/// runtimes hold a job to its allocation there, while /proc/meminfo still shows the
/// whole node. cgroup v2 (`memory.max` of the process's own group) or v1
/// (`memory.limit_in_bytes`).
fn cgroup_limit() -> Option<u64> {
    let own = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let read = |path: String| {
        std::fs::read_to_string(path)
            .ok()
            .and_then(|s| s.trim().parse::<u64>().ok())
    };
    own.lines().find_map(|line| {
        let mut parts = line.splitn(3, ':');
        let (_, controllers, group) = (parts.next()?, parts.next()?, parts.next()?);
        if controllers.is_empty() {
            // v2: "max" (no limit) does not parse, which is None.
            read(format!("/sys/fs/cgroup{group}/memory.max"))
        } else if controllers.split(',').any(|c| c == "memory") {
            // v1 reports "no limit" as a number near 2⁶³.
            read(format!(
                "/sys/fs/cgroup/memory{group}/memory.limit_in_bytes"
            ))
            .filter(|&b| b < 1 << 60)
        } else {
            None
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn byte_counts_parse_with_binary_units() {
        assert_eq!(parse_bytes("4096"), Ok(4096));
        assert_eq!(parse_bytes("512M"), Ok(512 << 20));
        assert_eq!(parse_bytes("8G"), Ok(8 << 30));
        assert_eq!(parse_bytes("8GiB"), Ok(8 << 30));
        assert_eq!(parse_bytes("1.5g"), Ok(3 << 29));
        assert!(parse_bytes("8X").is_err());
        assert!(parse_bytes("lots").is_err());
        assert!(parse_bytes("0").is_err());
        assert!(parse_bytes("-1G").is_err());
    }

    #[test]
    fn the_budget_is_at_most_the_machine() {
        let b = memory_budget();
        assert!(b.bytes >= 1 && b.bytes <= machine_memory());
    }
}
