//! A progress bar with simulated time, step rate and ETA, shown only on a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;

/// The run's progress bar (hidden when quiet, in CI or without a terminal).
pub struct Progress {
    bar: ProgressBar,
    end: f64,
}

impl Progress {
    /// A bar over `[0, end]` seconds of simulated time.
    pub fn new(end: f64, quiet: bool) -> Self {
        let visible = !quiet && std::env::var_os("CI").is_none() && std::io::stderr().is_terminal();
        let bar = ProgressBar::with_draw_target(
            Some(1000),
            if visible {
                ProgressDrawTarget::stderr()
            } else {
                ProgressDrawTarget::hidden()
            },
        );
        bar.set_style(
            ProgressStyle::with_template("{bar:30} t = {msg} [{elapsed_precise}, ETA {eta}]")
                .expect("static template"),
        );
        Self { bar, end }
    }

    /// Updates the bar at simulated time `t`, step `step`, `rate` steps per second.
    pub fn update(&self, t: f64, step: u64, rate: f64) {
        self.bar
            .set_position(((t / self.end) * 1000.0).min(1000.0) as u64);
        self.bar.set_message(format!(
            "{t:.4} / {:.4} s, step {step}, {rate:.0} steps/s",
            self.end
        ));
    }

    /// Runs `f` (which prints) with the bar out of the way.
    pub fn suspend(&self, f: impl FnOnce()) {
        self.bar.suspend(f);
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
