//! The designs the app works on: the open document, the design pinned to compare against and
//! the recently used files.

use crate::chrome::{Chrome, Level};
use crate::document::{Document, Model, RecentFiles};
use std::path::Path;

/// A pinned design to compare against.
#[derive(Clone, Debug)]
pub struct Baseline {
    /// Shown in legends.
    pub name: String,
    /// The design.
    pub model: Model,
    /// Distinguishes baselines in caches.
    pub id: u64,
}

/// The open document, the pinned baseline and the recent-files list.
#[derive(Debug)]
pub struct Workspace {
    doc: Document,
    baseline: Option<Baseline>,
    baselines_pinned: u64,
    recent: RecentFiles,
}

impl Workspace {
    /// A workspace with `doc` open, no baseline and the recent-files list `recent`.
    pub fn new(doc: Document, recent: RecentFiles) -> Self {
        Workspace {
            doc,
            baseline: None,
            baselines_pinned: 0,
            recent,
        }
    }

    /// The open document.
    pub fn doc(&self) -> &Document {
        &self.doc
    }

    /// The open document, to edit its draft.
    pub(crate) fn doc_mut(&mut self) -> &mut Document {
        &mut self.doc
    }

    /// Opens `doc` in place of the current document; returns whether the corner is on the
    /// other side of the vehicle.
    pub(crate) fn replace_document(&mut self, mut doc: Document) -> bool {
        let side_changed = doc.model.side != self.doc.model.side;
        // Revisions must not repeat across documents: caches are keyed by them.
        doc.revision = self.doc.revision + 1;
        self.doc = doc;
        side_changed
    }

    /// The pinned design, if any.
    pub fn baseline(&self) -> Option<&Baseline> {
        self.baseline.as_ref()
    }

    /// Pins the current valid design as the baseline, and says so.
    pub(crate) fn pin_current(&mut self, chrome: &mut Chrome) {
        let name = format!(
            "baseline: {}",
            self.doc
                .model
                .susp
                .name
                .clone()
                .unwrap_or_else(|| self.doc.title())
        );
        self.set_baseline(name, self.doc.model.clone());
        chrome.message(Level::Info, "pinned the current design as the baseline");
    }

    /// Loads a suspension file as the baseline, and says so.
    pub(crate) fn load_baseline(&mut self, path: &Path, chrome: &mut Chrome) -> Result<(), String> {
        let doc = Document::open(path).map_err(|e| e.to_string())?;
        let name = format!(
            "baseline: {}",
            doc.draft
                .name
                .clone()
                .unwrap_or_else(|| path.display().to_string())
        );
        self.set_baseline(name, doc.model);
        chrome.message(
            Level::Info,
            format!("loaded the baseline {}", path.display()),
        );
        Ok(())
    }

    fn set_baseline(&mut self, name: String, model: Model) {
        self.baselines_pinned += 1;
        self.baseline = Some(Baseline {
            name,
            model,
            id: self.baselines_pinned,
        });
    }

    /// Unpins the baseline.
    pub(crate) fn clear_baseline(&mut self) {
        self.baseline = None;
    }

    /// The recently used files.
    pub fn recent(&self) -> &RecentFiles {
        &self.recent
    }

    /// Puts `path` at the top of the recent files and stores the list; a failure to store is
    /// returned as a message.
    pub fn remember(&mut self, path: &Path) -> Result<(), String> {
        self.recent.add(path)
    }

    /// Drops `path` from the recent files (e.g. one that no longer exists).
    pub(crate) fn forget(&mut self, path: &Path) -> Result<(), String> {
        self.recent.remove(path)
    }
}
