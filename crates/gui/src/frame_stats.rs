//! Frame-time statistics: how long the UI took to build, last, on average and at worst.

use std::collections::VecDeque;

/// Frame-time statistics of [`HardpointApp::show`](crate::HardpointApp::show) (and of the
/// whole frame under eframe).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameStats {
    /// Last UI build time (ms).
    pub last_ms: f64,
    /// Exponential average of the UI build time (ms).
    pub avg_ms: f64,
    /// Largest UI build time of the last 120 frames (ms).
    pub peak_ms: f64,
    /// eframe's CPU time of the last whole frame (ms: UI, tessellation, submission).
    pub cpu_ms: Option<f64>,
    frames: u64,
    recent: VecDeque<f64>,
}

impl FrameStats {
    /// Adds the UI build time of one frame (ms).
    pub(crate) fn record(&mut self, ms: f64) {
        self.last_ms = ms;
        self.frames += 1;
        self.avg_ms = if self.frames == 1 {
            ms
        } else {
            0.9 * self.avg_ms + 0.1 * ms
        };
        if self.recent.len() == 120 {
            self.recent.pop_front();
        }
        self.recent.push_back(ms);
        self.peak_ms = self.recent.iter().copied().fold(0.0, f64::max);
    }

    /// Forgets the history (e.g. the slow first frames that build the font atlas).
    pub fn reset(&mut self) {
        *self = FrameStats::default();
    }
}
