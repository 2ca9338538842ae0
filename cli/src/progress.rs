//! A progress bar that stays hidden unless the work takes longer than a
//! second: short runs print nothing but their results.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::time::{Duration, Instant};

pub struct Progress {
    bar: ProgressBar,
    started: Instant,
    visible: bool,
    /// Never drawn: one run among many that share another bar.
    silent: bool,
}

impl Progress {
    pub fn new(what: &str) -> Progress {
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
        let style = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} steps, {eta} left")
            .expect("static template")
            .progress_chars("=> ");
        bar.set_style(style);
        bar.set_message(what.to_string());
        Progress { bar, started: Instant::now(), visible: false, silent: false }
    }

    /// A bar that is never drawn.
    pub fn silent() -> Progress {
        let mut p = Progress::new("");
        p.silent = true;
        p
    }

    /// Adds `steps` to the total (several runs can share one bar).
    pub fn start(&mut self, steps: u64) {
        self.bar.inc_length(steps);
    }

    pub fn set_message(&self, what: &str) {
        self.bar.set_message(what.to_string());
    }

    pub fn inc(&mut self, steps: u64) {
        self.bar.inc(steps);
        if !self.visible
            && !self.silent
            && self.bar.position().is_multiple_of(512)
            && self.started.elapsed() > Duration::from_secs(1)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.visible = true;
        }
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
