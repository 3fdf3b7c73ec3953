//! A worker runs one job at a time on its own thread and keeps the latest request pending,
//! so dragging a value never queues a backlog and the UI never waits.
//!
//! A job gets a [`Cancel`] flag it should poll (the optimiser stops through its own flag
//! instead, so that the runs finished before Stop are kept), and the UI is woken with
//! [`egui::Context::request_repaint`] when a result arrives.

use eframe::egui;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};

/// A flag a running job polls to stop early.
#[derive(Clone, Debug, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    /// Whether the job was asked to stop.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// The flag itself, for APIs that take an `&AtomicBool` stop flag (the optimiser's
    /// `multistart`).
    pub fn as_atomic(&self) -> &AtomicBool {
        &self.0
    }

    fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

type JobFn<T> = Box<dyn FnOnce(&Cancel) -> T + Send>;

struct Running<K, T> {
    key: K,
    rx: Receiver<T>,
    cancel: Cancel,
}

/// Runs jobs identified by a key `K` producing `T`, one at a time, newest request wins.
pub struct Worker<K, T> {
    running: Option<Running<K, T>>,
    pending: Option<(K, JobFn<T>)>,
    result: Option<(K, T)>,
    failed: Option<String>,
    /// The key of a job that stopped without a result (it panicked): not run again.
    failed_key: Option<K>,
}

impl<K, T> Default for Worker<K, T> {
    fn default() -> Self {
        Worker {
            running: None,
            pending: None,
            result: None,
            failed: None,
            failed_key: None,
        }
    }
}

impl<K: Clone + PartialEq + Send + 'static, T: Send + 'static> Worker<K, T> {
    /// Asks for the result of `key`; does nothing if it is already there or on its way, or
    /// if its job stopped without a result before. A newer request replaces a pending one
    /// and cancels a running one.
    pub fn request(
        &mut self,
        key: K,
        ctx: &egui::Context,
        job: impl FnOnce(&Cancel) -> T + Send + 'static,
    ) {
        if self.result.as_ref().is_some_and(|(k, _)| *k == key)
            || self.failed_key.as_ref() == Some(&key)
        {
            return;
        }
        if let Some(r) = &self.running {
            if r.key == key {
                return;
            }
            r.cancel.cancel();
            self.pending = Some((key, Box::new(job)));
            return;
        }
        self.spawn(key, ctx, Box::new(job));
    }

    fn spawn(&mut self, key: K, ctx: &egui::Context, job: JobFn<T>) {
        let (tx, rx) = channel();
        let cancel = Cancel::default();
        let c = cancel.clone();
        let ctx = ctx.clone();
        let spawned = std::thread::Builder::new()
            .name("hardpoint-gui-worker".into())
            .spawn(move || {
                let out = job(&c);
                let _ = tx.send(out);
                ctx.request_repaint();
            });
        match spawned {
            Ok(_) => self.running = Some(Running { key, rx, cancel }),
            Err(e) => self.failed = Some(format!("cannot start a worker thread: {e}")),
        }
    }

    /// Collects a finished job and starts the pending one. Call once a frame.
    pub fn poll(&mut self, ctx: &egui::Context) {
        if let Some(r) = &self.running {
            match r.rx.try_recv() {
                Ok(out) => {
                    let key = r.key.clone();
                    let cancelled = r.cancel.is_cancelled();
                    self.running = None;
                    self.failed = None;
                    if !cancelled {
                        self.result = Some((key, out));
                    }
                }
                Err(TryRecvError::Empty) => {}
                Err(TryRecvError::Disconnected) => {
                    self.failed_key = Some(r.key.clone());
                    self.running = None;
                    self.failed = Some("a background job stopped without a result".into());
                }
            }
        }
        if self.running.is_none()
            && let Some((key, job)) = self.pending.take()
        {
            self.spawn(key, ctx, job);
        }
    }

    /// The latest finished result, with its key.
    pub fn result(&self) -> Option<&(K, T)> {
        self.result.as_ref()
    }

    /// The result if it is for `key`.
    pub fn result_for(&self, key: &K) -> Option<&T> {
        self.result
            .as_ref()
            .filter(|(k, _)| k == key)
            .map(|(_, t)| t)
    }

    /// Whether a job is running or waiting.
    pub fn is_busy(&self) -> bool {
        self.running.is_some() || self.pending.is_some()
    }

    /// Why the last job could not run, if it could not.
    pub fn failure(&self) -> Option<&str> {
        self.failed.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::{Duration, Instant};

    #[test]
    fn newest_request_wins() {
        let ctx = egui::Context::default();
        let mut w: Worker<u32, u32> = Worker::default();
        w.request(1, &ctx, |c| {
            let t = Instant::now();
            while !c.is_cancelled() && t.elapsed() < Duration::from_secs(5) {
                std::thread::sleep(Duration::from_millis(1));
            }
            1
        });
        w.request(2, &ctx, |_| 2);
        w.request(3, &ctx, |_| 3);
        let t = Instant::now();
        while w.result_for(&3).is_none() && t.elapsed() < Duration::from_secs(10) {
            w.poll(&ctx);
            std::thread::sleep(Duration::from_millis(1));
        }
        assert_eq!(w.result_for(&3), Some(&3));
        assert!(!w.is_busy());
    }

    #[test]
    fn a_job_that_panics_is_reported_and_not_run_again() {
        let ctx = egui::Context::default();
        let mut w: Worker<u32, u32> = Worker::default();
        let wait = |w: &mut Worker<u32, u32>| {
            let t = Instant::now();
            while w.is_busy() && t.elapsed() < Duration::from_secs(10) {
                w.poll(&ctx);
                std::thread::sleep(Duration::from_millis(1));
            }
        };
        w.request(1, &ctx, |_| panic!("a bug in a job"));
        wait(&mut w);
        assert_eq!(
            w.failure(),
            Some("a background job stopped without a result")
        );
        w.request(1, &ctx, |_| 1);
        assert!(!w.is_busy(), "the same request is not run again");
        w.request(2, &ctx, |_| 2);
        wait(&mut w);
        assert_eq!(w.result_for(&2), Some(&2));
        assert_eq!(w.failure(), None, "the last job ran");
    }
}
