//! SIGINT and SIGTERM for the commands that run: the first sets a flag to the signal's
//! number (the run ends after its step, with a checkpoint and its summary); one more, a
//! second or longer after it, exits at once with 128 + its number, keeping what is written.
//!
//! Signals within a second of the first count as the same request: on a terminal Ctrl-C
//! reaches a sweep and its runs together, the sweep passes it on to its runs, and Slurm
//! sends SIGTERM to every process of a job; none of these may cut a run's checkpoint short.
//! The signals are taken by a thread of their own (signal-hook's iterator), not in a
//! handler, so the logic is ordinary code.

use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// How long after the first signal others still count as the same request.
const SAME_REQUEST: Duration = Duration::from_secs(1);

/// Starts listening; the flag holds the first signal's number (0 until one comes).
pub fn listen() -> Arc<AtomicUsize> {
    let which = Arc::new(AtomicUsize::new(0));
    let Ok(mut signals) = Signals::new([SIGINT, SIGTERM]) else {
        // Without handlers the signals keep their default action: the run stops at once
        // with everything written so far, as after a kill.
        return which;
    };
    let flag = which.clone();
    std::thread::Builder::new()
        .name("sphfsi-signals".into())
        .spawn(move || {
            let mut first: Option<Instant> = None;
            for sig in signals.forever() {
                match first {
                    None => {
                        flag.store(sig as usize, Ordering::Relaxed);
                        first = Some(Instant::now());
                    }
                    Some(t) if t.elapsed() >= SAME_REQUEST => std::process::exit(128 + sig),
                    Some(_) => {}
                }
            }
        })
        .expect("the signal thread starts");
    which
}
