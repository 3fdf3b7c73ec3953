//! The chrome around the views: status messages, the modal dialog, closing and quitting, the
//! window title and the frame-time counter.

use crate::document::Document;
use crate::files::Dialog;
use crate::frame_stats::FrameStats;
use eframe::egui;

/// How serious a status message is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    /// Something happened.
    Info,
    /// Something needs attention.
    Warning,
    /// Something failed.
    Error,
}

/// A message in the status bar.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// Severity.
    pub level: Level,
    /// Text.
    pub text: String,
}

/// How many status messages are kept.
const MAX_MESSAGES: usize = 50;

/// Everything around the views: the status messages, the open dialog, whether the app may
/// close or has been asked to, the window title sent last and the frame-time counter.
#[derive(Debug)]
pub struct Chrome {
    messages: Vec<Message>,
    dialog: Option<Dialog>,
    allow_close: bool,
    quit_requested: bool,
    stats: FrameStats,
    show_frame_time: bool,
    title: String,
}

impl Default for Chrome {
    fn default() -> Self {
        Chrome {
            messages: vec![],
            dialog: None,
            allow_close: false,
            quit_requested: false,
            stats: FrameStats::default(),
            show_frame_time: true,
            title: String::new(),
        }
    }
}

impl Chrome {
    /// Shows a message in the status bar.
    pub fn message(&mut self, level: Level, text: impl Into<String>) {
        self.messages.push(Message {
            level,
            text: text.into(),
        });
        if self.messages.len() > MAX_MESSAGES {
            self.messages.remove(0);
        }
    }

    /// The last status message.
    pub fn last_message(&self) -> Option<&Message> {
        self.messages.last()
    }

    /// The open dialog, if any.
    pub fn dialog(&self) -> Option<&Dialog> {
        self.dialog.as_ref()
    }

    /// Opens `dialog`, replacing any open one.
    pub(crate) fn open_dialog(&mut self, dialog: Dialog) {
        self.dialog = Some(dialog);
    }

    /// Takes the open dialog out to draw it; [`Chrome::keep_dialog`] puts it back.
    pub(crate) fn take_dialog(&mut self) -> Option<Dialog> {
        self.dialog.take()
    }

    /// Keeps `dialog` open, unless another one was opened meanwhile.
    pub(crate) fn keep_dialog(&mut self, dialog: Option<Dialog>) {
        if self.dialog.is_none() {
            self.dialog = dialog;
        }
    }

    /// Whether the user chose to quit (changes saved or discarded).
    pub fn is_closing(&self) -> bool {
        self.allow_close
    }

    /// Lets the app close, closes the dialog and asks the window to close.
    pub(crate) fn quit(&mut self) {
        self.allow_close = true;
        self.dialog = None;
        self.quit_requested = true;
    }

    /// Whether the window should be closed now (asked once).
    pub(crate) fn take_quit_request(&mut self) -> bool {
        std::mem::take(&mut self.quit_requested)
    }

    /// The UI timings.
    pub fn stats(&self) -> &FrameStats {
        &self.stats
    }

    /// The UI timings, to reset them or add eframe's frame time.
    pub fn stats_mut(&mut self) -> &mut FrameStats {
        &mut self.stats
    }

    /// Whether the menu bar shows the frame-time counter.
    pub fn shows_frame_time(&self) -> bool {
        self.show_frame_time
    }

    /// Shows or hides the frame-time counter in the menu bar (hidden for reproducible
    /// snapshots).
    pub fn set_show_frame_time(&mut self, show: bool) {
        self.show_frame_time = show;
    }

    /// Sends the window title for `doc` (its title, and a dot while it has unsaved changes)
    /// when it differs from the one sent last.
    pub(crate) fn update_title(&mut self, ctx: &egui::Context, doc: &Document) {
        let title = format!(
            "{}{} — hardpoint",
            doc.title(),
            if doc.is_dirty() { " •" } else { "" }
        );
        if title != self.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
    }
}
