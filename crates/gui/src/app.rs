//! The application: state, layout and the panels that are not big enough for their own module.

use crate::analysis::{self, CamberCheck, Column, Current, Motion, Ranges, XAxis};
use crate::document::{Document, Model, RecentFiles};
use crate::files::{Dialog, PendingAction};
use crate::jobs::Worker;
use crate::scene::{self, Scene, SceneOptions};
use crate::view3d::{self, Camera, Preset};
use eframe::egui::{self, Color32, RichText, Ui};
use hardpoint_characteristics::Characteristic;
use hardpoint_characteristics::curves::{Curve, Key, Quantity};
use hardpoint_kinematics::{Hardpoint, Mode, PoseError};
use std::time::Instant;

/// The three views of the central area.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum View {
    /// 3D view, motion and the characteristics table.
    #[default]
    Analysis,
    /// Characteristic curves against travel or steer.
    Curves,
    /// The optimiser (phase 2).
    Optimise,
}

impl View {
    /// All views, in tab order.
    pub const ALL: [View; 3] = [View::Analysis, View::Curves, View::Optimise];

    /// Tab label.
    pub fn label(self) -> &'static str {
        match self {
            View::Analysis => "Analysis",
            View::Curves => "Curves",
            View::Optimise => "Optimise",
        }
    }

    /// The name used on the command line (`analysis`, `curves`, `optimise`).
    pub fn key(self) -> &'static str {
        match self {
            View::Analysis => "analysis",
            View::Curves => "curves",
            View::Optimise => "optimise",
        }
    }

    /// Parses a command-line name (also `optimize`).
    pub fn from_key(s: &str) -> Option<View> {
        match s.to_ascii_lowercase().as_str() {
            "analysis" => Some(View::Analysis),
            "curves" => Some(View::Curves),
            "optimise" | "optimize" => Some(View::Optimise),
            _ => None,
        }
    }
}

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

/// Animation of the motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Play {
    /// Time (s) the animation started.
    pub start: f64,
    /// Which coordinate moves.
    pub axis: XAxis,
}

/// Frame-time statistics of [`HardpointApp::show`] (and of the whole frame under eframe).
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
    recent: std::collections::VecDeque<f64>,
}

impl FrameStats {
    fn record(&mut self, ms: f64) {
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

type SweepKey = (u64, XAxis, u64, u64, u64, (bool, bool));

fn sweep_key(
    revision: u64,
    axis: XAxis,
    motion: Motion,
    ranges: Ranges,
    gradients: (bool, bool),
) -> SweepKey {
    let fixed = match axis {
        XAxis::Travel => motion.steer,
        XAxis::Steer => motion.travel,
    };
    let range = match axis {
        XAxis::Travel => ranges.travel,
        XAxis::Steer => ranges.steer,
    };
    (
        revision,
        axis,
        fixed.to_bits(),
        range.to_bits(),
        0,
        gradients,
    )
}

/// Key of the camber grid: model revision and the two ranges.
pub(crate) type CamberKey = (u64, u64, u64);

/// The app. [`HardpointApp::show`] draws it into any [`egui::Ui`] (eframe's window, or
/// egui_kittest's headless harness in tests and `--screenshot`).
pub struct HardpointApp {
    /// The open suspension.
    pub doc: Document,
    /// Travel and steer of the current position.
    pub motion: Motion,
    /// ± steer range (mm of rack) of the slider and the curves.
    pub steer_range: f64,
    /// The central view.
    pub view: View,
    /// 3D camera.
    pub camera: Camera,
    /// What the 3D view draws.
    pub scene_options: SceneOptions,
    /// The selected hardpoint (highlighted in the table and the view).
    pub selected: Option<Hardpoint>,
    /// Animation, while playing.
    pub play: Option<Play>,
    /// What the play button animates.
    pub play_axis: XAxis,
    /// X-axis of the curves.
    pub x_axis: XAxis,
    /// Characteristics and derived quantities plotted in the curves view.
    pub plotted: Vec<Key>,
    /// Show all 26 characteristics in the table (else the thesis's 17).
    pub all_characteristics: bool,
    /// The pinned design.
    pub baseline: Option<Baseline>,
    /// Recent files.
    pub recent: RecentFiles,
    /// UI timings.
    pub stats: FrameStats,
    /// Show the frame-time counter in the menu bar (off for reproducible snapshots).
    pub show_frame_time: bool,
    pub(crate) dialog: Option<Dialog>,
    pub(crate) messages: Vec<Message>,
    pub(crate) allow_close: bool,
    pub(crate) quit_requested: bool,
    pub(crate) baseline_counter: u64,
    current: Option<Result<Current, PoseError>>,
    hovered: Option<scene::Marker>,
    view_rect: Option<egui::Rect>,
    last_good: Option<Current>,
    scene: Scene,
    table_cache: Option<((u64, u64), [Column; 3])>,
    roll_range_cache: Option<((u64, u64), (f64, f64))>,
    sweep_cache: Option<(SweepKey, Curve)>,
    baseline_sweep_cache: Option<(SweepKey, Curve)>,
    pub(crate) camber: Worker<CamberKey, CamberCheck>,
    /// The Optimise view.
    pub optim: crate::optimise::OptimiseState,
    title: String,
}

impl HardpointApp {
    /// An app showing `doc`, with the recent-files list `recent`.
    pub fn new(doc: Document, recent: RecentFiles) -> Self {
        let mut camera = Camera::default();
        camera.preset(Preset::Iso, doc.model.side);
        HardpointApp {
            doc,
            motion: Motion::default(),
            steer_range: 20.0,
            view: View::Analysis,
            camera,
            scene_options: SceneOptions::default(),
            selected: None,
            play: None,
            play_axis: XAxis::Travel,
            x_axis: XAxis::Travel,
            plotted: vec![
                Key::Characteristic(Characteristic::Camber),
                Key::Characteristic(Characteristic::Toe),
                Key::Characteristic(Characteristic::RollCentreHeight),
                Key::Characteristic(Characteristic::HalfTrackChange),
            ],
            all_characteristics: false,
            baseline: None,
            recent,
            stats: FrameStats::default(),
            show_frame_time: true,
            dialog: None,
            messages: vec![],
            allow_close: false,
            quit_requested: false,
            baseline_counter: 0,
            current: None,
            hovered: None,
            view_rect: None,
            last_good: None,
            scene: Scene::default(),
            table_cache: None,
            roll_range_cache: None,
            sweep_cache: None,
            baseline_sweep_cache: None,
            camber: Worker::default(),
            optim: Default::default(),
            title: String::new(),
        }
    }

    /// The example, with an in-memory recent list (tests, screenshots).
    pub fn example() -> Self {
        HardpointApp::new(Document::example(), RecentFiles::default())
    }

    /// Shows a message in the status bar.
    pub fn message(&mut self, level: Level, text: impl Into<String>) {
        self.messages.push(Message {
            level,
            text: text.into(),
        });
        if self.messages.len() > 50 {
            self.messages.remove(0);
        }
    }

    /// The last status message.
    pub fn last_message(&self) -> Option<&Message> {
        self.messages.last()
    }

    /// Whether the user chose to quit (changes saved or discarded).
    pub fn is_closing(&self) -> bool {
        self.allow_close
    }

    /// The open dialog, if any.
    pub fn dialog(&self) -> Option<&Dialog> {
        self.dialog.as_ref()
    }

    /// The current position as last drawn, or why it does not assemble.
    pub fn current(&self) -> Option<&Result<Current, PoseError>> {
        self.current.as_ref()
    }

    /// The point under the pointer in the 3D view (its name and file-frame coordinates are
    /// shown next to it).
    pub fn hovered(&self) -> Option<&scene::Marker> {
        self.hovered.as_ref()
    }

    /// Where the 3D view was drawn last frame (screen points).
    pub fn view_rect(&self) -> Option<egui::Rect> {
        self.view_rect
    }

    /// The 3D scene as last drawn.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The ranges of the sliders and the curves.
    pub fn ranges(&self) -> Ranges {
        Ranges {
            travel: self.doc.model.susp.analysis.travel,
            steer: self.steer_range,
        }
    }

    /// The roll+steer camber check for the current design, once it has been computed.
    pub fn camber_check(&self) -> Option<&CamberCheck> {
        let r = self.ranges();
        self.camber
            .result_for(&(self.doc.revision, r.travel.to_bits(), r.steer.to_bits()))
    }

    /// A new document replaces the current one (after any unsaved-changes prompt).
    pub(crate) fn set_document(&mut self, doc: Document) {
        let side_changed = doc.model.side != self.doc.model.side;
        // Revisions must not repeat across documents: caches are keyed by them.
        let mut doc = doc;
        doc.revision = self.doc.revision + 1;
        self.doc = doc;
        self.motion = Motion::default();
        self.play = None;
        self.selected = None;
        self.last_good = None;
        if side_changed {
            self.camera.preset(Preset::Iso, self.doc.model.side);
        }
        self.camera.needs_fit = true;
    }

    fn table(&mut self) -> [Column; 3] {
        let key = (
            self.doc.revision,
            self.doc.model.susp.analysis.travel.to_bits(),
        );
        if let Some((k, t)) = &self.table_cache
            && *k == key
        {
            return *t;
        }
        let t = analysis::table(&self.doc.model, self.doc.model.susp.analysis.travel);
        self.table_cache = Some((key, t));
        t
    }

    /// Roll angles at the ends of the travel range (roll mode), for the roll slider.
    fn roll_range(&mut self) -> (f64, f64) {
        let key = (
            self.doc.revision,
            self.doc.model.susp.analysis.travel.to_bits(),
        );
        if let Some((k, r)) = &self.roll_range_cache
            && *k == key
        {
            return *r;
        }
        let r = analysis::roll_range(&self.doc.model, self.doc.model.susp.analysis.travel);
        self.roll_range_cache = Some((key, r));
        r
    }

    /// The sweep of the current design along the curves' x-axis (cached).
    pub fn sweep(&mut self) -> &Curve {
        let g = analysis::gradients_needed(&self.plotted);
        let key = sweep_key(
            self.doc.revision,
            self.x_axis,
            self.motion,
            self.ranges(),
            g,
        );
        if self.sweep_cache.as_ref().is_none_or(|(k, _)| *k != key) {
            let s = analysis::sweep(&self.doc.model, self.x_axis, self.motion, self.ranges(), g);
            self.sweep_cache = Some((key, s));
        }
        &self.sweep_cache.as_ref().expect("just filled").1
    }

    /// The sweep of the baseline along the same axis (cached).
    pub fn baseline_sweep(&mut self) -> Option<&Curve> {
        let b = self.baseline.as_ref()?;
        let g = analysis::gradients_needed(&self.plotted);
        let mut key = sweep_key(b.id, self.x_axis, self.motion, self.ranges(), g);
        key.4 = 1;
        if self
            .baseline_sweep_cache
            .as_ref()
            .is_none_or(|(k, _)| *k != key)
        {
            let s = analysis::sweep(&b.model, self.x_axis, self.motion, self.ranges(), g);
            self.baseline_sweep_cache = Some((key, s));
        }
        self.baseline_sweep_cache.as_ref().map(|(_, s)| s)
    }

    /// Pins the current valid design as the baseline.
    pub fn pin_baseline(&mut self) {
        self.baseline_counter += 1;
        let name = format!(
            "baseline: {}",
            self.doc
                .model
                .susp
                .name
                .clone()
                .unwrap_or_else(|| self.doc.title())
        );
        self.baseline = Some(Baseline {
            name,
            model: self.doc.model.clone(),
            id: self.baseline_counter,
        });
        self.message(Level::Info, "pinned the current design as the baseline");
    }

    /// Draws the whole app into `ui`.
    pub fn show(&mut self, ui: &mut Ui) {
        let t0 = Instant::now();
        let ctx = ui.ctx().clone();
        self.camber.poll(&ctx);
        self.poll_optimisation(&ctx);
        self.handle_close(&ctx);
        self.shortcuts(&ctx);
        self.animate(&ctx);
        self.update_title(&ctx);

        // Solve the current position once per frame; everything below reads it.
        let cur = analysis::current(&self.doc.model, self.motion);
        if let Ok(c) = &cur {
            self.last_good = Some(*c);
        }
        self.current = Some(cur);

        egui::Panel::top("menu").show(ui, |ui| self.menu_bar(ui));
        egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui));
        egui::Panel::left("editor")
            .resizable(true)
            .default_size(440.0)
            .min_size(300.0)
            .show(ui, |ui| self.editor(ui));
        if self.view != View::Optimise {
            egui::Panel::bottom("motion").show(ui, |ui| self.motion_bar(ui));
        }
        match self.view {
            View::Analysis => {
                egui::Panel::right("characteristics")
                    .resizable(true)
                    .default_size(470.0)
                    .min_size(330.0)
                    .show(ui, |ui| self.characteristics_panel(ui));
                egui::CentralPanel::default().show(ui, |ui| self.view_3d(ui));
            }
            View::Curves => {
                egui::CentralPanel::default().show(ui, |ui| self.curves(ui));
            }
            View::Optimise => {
                egui::CentralPanel::default().show(ui, |ui| self.optimise(ui));
            }
        }
        self.dialogs(&ctx);
        if self.quit_requested {
            self.quit_requested = false;
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        self.stats.record(t0.elapsed().as_secs_f64() * 1e3);
    }

    fn update_title(&mut self, ctx: &egui::Context) {
        let title = format!(
            "{}{} — hardpoint",
            self.doc.title(),
            if self.doc.is_dirty() { " •" } else { "" }
        );
        if title != self.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
    }

    fn handle_close(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested()) && !self.allow_close && self.doc.is_dirty()
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.request(PendingAction::Quit);
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        use egui::{Key, KeyboardShortcut, Modifiers};
        let open = KeyboardShortcut::new(Modifiers::COMMAND, Key::O);
        let save = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
        let save_as = KeyboardShortcut::new(Modifiers::COMMAND | Modifiers::SHIFT, Key::S);
        if ctx.input_mut(|i| i.consume_shortcut(&save_as)) {
            self.save_as_dialog(None);
        } else if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.save(None);
        } else if ctx.input_mut(|i| i.consume_shortcut(&open)) {
            self.request(PendingAction::OpenDialog);
        }
    }

    fn animate(&mut self, ctx: &egui::Context) {
        let Some(play) = self.play else { return };
        let t = ctx.input(|i| i.time) - play.start;
        let phase = (t / 4.0 * std::f64::consts::TAU).sin();
        match play.axis {
            XAxis::Travel => self.motion.travel = phase * self.ranges().travel,
            XAxis::Steer => self.motion.steer = phase * self.ranges().steer,
        }
        ctx.request_repaint();
    }

    fn menu_bar(&mut self, ui: &mut Ui) {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open…  (Ctrl+O)").clicked() {
                    self.request(PendingAction::OpenDialog);
                }
                ui.menu_button("Open recent", |ui| {
                    if self.recent.files.is_empty() {
                        ui.label("no recent files yet");
                    }
                    for p in self.recent.files.clone() {
                        if ui.button(p.display().to_string()).clicked() {
                            self.request(PendingAction::OpenPath(p));
                        }
                    }
                });
                if ui.button("New from the VulpesR example").clicked() {
                    self.request(PendingAction::Example);
                }
                ui.separator();
                if ui.button("Save  (Ctrl+S)").clicked() {
                    self.save(None);
                }
                if ui.button("Save as…  (Ctrl+Shift+S)").clicked() {
                    self.save_as_dialog(None);
                }
                ui.separator();
                if ui.button("Quit").clicked() {
                    self.request(PendingAction::Quit);
                }
            });
            ui.separator();
            for v in View::ALL {
                ui.selectable_value(&mut self.view, v, RichText::new(v.label()).strong());
            }
            ui.separator();
            ui.label(RichText::new(self.doc.title()).strong());
            if self.doc.is_dirty() {
                ui.label(RichText::new("• unsaved changes").color(Color32::from_rgb(255, 200, 90)))
                    .on_hover_text("the editor differs from the file; Ctrl+S saves");
            }
            if !self.show_frame_time {
                return;
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let s = &self.stats;
                let text = match s.cpu_ms {
                    Some(cpu) => format!(
                        "frame {cpu:.1} ms · ui {:.1} ms (peak {:.1})",
                        s.avg_ms, s.peak_ms
                    ),
                    None => format!("ui {:.1} ms (peak {:.1})", s.avg_ms, s.peak_ms),
                };
                ui.label(RichText::new(text).monospace().small())
                    .on_hover_text(
                        "time to build this frame's UI (pose, characteristics, curves, 3D); \
                         'frame' adds tessellation and GPU submission (eframe's CPU time)",
                    );
            });
        });
    }

    fn status_bar(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            match self.messages.last() {
                Some(m) => {
                    let (icon, color) = match m.level {
                        Level::Info => ("ℹ", Color32::from_gray(200)),
                        Level::Warning => ("⚠", Color32::from_rgb(255, 200, 90)),
                        Level::Error => ("✖", Color32::from_rgb(255, 110, 100)),
                    };
                    ui.label(RichText::new(format!("{icon} {}", m.text)).color(color));
                }
                None => {
                    ui.label(
                        RichText::new(
                            "Edit hardpoints on the left; move the suspension with the sliders below.",
                        )
                        .color(Color32::from_gray(170)),
                    );
                }
            }
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                let file = match &self.doc.path {
                    Some(p) => p.display().to_string(),
                    None => "bundled example (not saved)".into(),
                };
                ui.label(RichText::new(file).small().color(Color32::from_gray(160)));
            });
        });
    }

    fn motion_bar(&mut self, ui: &mut Ui) {
        let ranges = self.ranges();
        let mode = self.doc.model.susp.analysis.mode;
        let at = self.doc.model.susp.analysis.travel_at;
        ui.add_space(4.0);
        // Wrapped, with sliders that shrink first: at 1280 px the steer slider and its range
        // ran off the right edge.
        ui.horizontal_wrapped(|ui| {
            let slider = ((ui.available_width() - 760.0) / 3.0).clamp(60.0, 160.0);
            let playing = self.play.is_some();
            let label = if playing { "⏸ Pause" } else { "▶ Play" };
            if ui
                .button(RichText::new(label).strong())
                .on_hover_text("animate through the range")
                .clicked()
            {
                self.play = if playing {
                    None
                } else {
                    Some(Play {
                        start: ui.input(|i| i.time),
                        axis: self.play_axis,
                    })
                };
            }
            egui::ComboBox::from_id_salt("play-axis")
                .selected_text(match self.play_axis {
                    XAxis::Travel => "travel",
                    XAxis::Steer => "steer",
                })
                .width(70.0)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut self.play_axis, XAxis::Travel, "travel");
                    ui.selectable_value(&mut self.play_axis, XAxis::Steer, "steer");
                })
                .response
                .accessible_name("animate");
            if ui
                .button("⟲ Reference")
                .on_hover_text("travel 0, steer 0")
                .clicked()
            {
                self.play = None;
                self.motion = Motion::default();
            }
            ui.separator();
            let r = ranges.travel;
            ui.spacing_mut().slider_width = slider;
            ui.label(RichText::new("Travel").strong());
            let travel = ui
                .add(
                    egui::Slider::new(&mut self.motion.travel, -r..=r)
                        .clamping(egui::SliderClamping::Edits)
                        .suffix(" mm")
                        .fixed_decimals(1),
                )
                .accessible_name("travel")
                .on_hover_text(format!(
                    "bump positive, measured at the {} (analysis.travel_at); ±analysis.travel",
                    analysis::travel_at_label(at)
                ));
            if (travel.dragged() || travel.changed())
                && self.play.is_some_and(|p| p.axis == XAxis::Travel)
            {
                self.play = None;
            }
            if mode == Mode::Roll {
                let (lo, hi) = self.roll_range();
                let mut roll = match self.current() {
                    Some(Ok(c)) => c.derived.roll_angle,
                    _ => 0.0,
                };
                ui.separator();
                ui.label(RichText::new("Roll").strong());
                let resp = ui
                    .add(
                        egui::Slider::new(&mut roll, lo..=hi)
                            .clamping(egui::SliderClamping::Never)
                            .suffix("°")
                            .fixed_decimals(2),
                    )
                    .accessible_name("roll")
                    .on_hover_text(
                        "body roll: the angle of the ground line through both contact patches; \
                         sets the travel that gives it",
                    );
                if resp.changed()
                    && let Some(t) = analysis::travel_for_roll(
                        &self.doc.model,
                        roll,
                        self.motion.steer,
                        ranges.travel,
                    )
                {
                    self.motion.travel = t;
                    self.play = None;
                }
            }
            let s = ranges.steer;
            ui.separator();
            ui.label(RichText::new("Steer").strong());
            let steer = ui
                .add(
                    egui::Slider::new(&mut self.motion.steer, -s..=s)
                        .clamping(egui::SliderClamping::Edits)
                        .suffix(" mm")
                        .fixed_decimals(1),
                )
                .accessible_name("steer")
                .on_hover_text("rack displacement, positive towards the vehicle's right");
            if steer.changed() && self.play.is_some_and(|p| p.axis == XAxis::Steer) {
                self.play = None;
            }
            // One widget, so that the label wraps with its value.
            ui.add(
                egui::DragValue::new(&mut self.steer_range)
                    .range(0.5..=200.0)
                    .speed(0.5)
                    .prefix("range ±")
                    .suffix(" mm"),
            )
            .accessible_name("steer range")
            .on_hover_text("steer range of the slider and the curves");
        });
        if let Some(Err(e)) = self.current() {
            ui.label(
                RichText::new(format!("✖ this position does not assemble: {e}"))
                    .color(Color32::from_rgb(255, 110, 100)),
            );
        }
        ui.add_space(2.0);
    }

    fn characteristics_panel(&mut self, ui: &mut Ui) {
        let table = self.table();
        let axle = self.doc.model.susp.axle;
        let travel = self.doc.model.susp.analysis.travel;
        let current: Option<Column> = match self.current() {
            Some(Ok(c)) => Some(Ok((c.position.characteristics, c.derived))),
            _ => None,
        };
        let baseline_now: Option<Column> = self.baseline.as_ref().map(|b| {
            analysis::current(&b.model, self.motion)
                .map(|c| (c.position.characteristics, c.derived))
        });
        ui.horizontal(|ui| {
            ui.heading("Characteristics");
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                ui.checkbox(&mut self.all_characteristics, "all")
                    .on_hover_text(
                        "all 26 characteristics and the derived quantities (else the thesis's 17)",
                    );
            });
        });
        let m = &self.doc.model.susp.analysis;
        ui.label(
            RichText::new(format!(
                "{} mode · travel at {} · down/up = −/+{} mm, rack centred",
                m.mode,
                analysis::travel_at_label(m.travel_at),
                travel
            ))
            .small()
            .color(Color32::from_gray(170)),
        );
        let mut keys: Vec<Key> = if self.all_characteristics {
            Characteristic::ALL.map(Key::Characteristic).to_vec()
        } else {
            Characteristic::thesis()
                .iter()
                .map(|c| Key::Characteristic(*c))
                .collect()
        };
        let derived_from = keys.len();
        if self.all_characteristics {
            keys.extend(Quantity::ALL.map(Key::Derived));
        } else {
            keys.extend(
                [
                    Quantity::RollAngle,
                    Quantity::CamberGain,
                    Quantity::BumpSteer,
                    Quantity::RollCamber,
                ]
                .map(Key::Derived),
            );
        }
        let cell = |ui: &mut Ui, key: Key, col: &Column, color: Option<Color32>, strong: bool| {
            let mut t = RichText::new(analysis::fmt_value(key, analysis::column_value(col, key)))
                .monospace();
            if let Some(c) = color {
                t = t.color(c);
            }
            if strong {
                t = t.strong();
            }
            ui.label(t);
        };
        egui::ScrollArea::vertical()
            .id_salt("characteristics-scroll")
            .max_height((ui.available_height() - 190.0).max(120.0))
            .show(ui, |ui| {
                egui::Grid::new("characteristics-grid")
                    .striped(true)
                    .num_columns(7)
                    .spacing([10.0, 3.0])
                    .show(ui, |ui| {
                        ui.label(RichText::new("characteristic").strong());
                        ui.label(RichText::new("unit").strong());
                        ui.label(RichText::new("down").strong());
                        ui.label(RichText::new("ref").strong());
                        ui.label(RichText::new("up").strong());
                        ui.label(RichText::new("now").strong().color(scene::colors::SELECTED))
                            .on_hover_text(format!(
                                "travel {:.1} mm, steer {:.1} mm",
                                self.motion.travel, self.motion.steer
                            ));
                        if baseline_now.is_some() {
                            ui.label(RichText::new("baseline").strong());
                        }
                        ui.end_row();
                        for (i, &k) in keys.iter().enumerate() {
                            if i == derived_from {
                                ui.label(RichText::new("derived (curves)").strong().small());
                                ui.end_row();
                            }
                            ui.label(k.label(axle)).on_hover_text(k.key());
                            ui.label(RichText::new(k.unit()).color(Color32::from_gray(160)));
                            for t in &table {
                                cell(ui, k, t, None, false);
                            }
                            match &current {
                                Some(c) => cell(ui, k, c, Some(scene::colors::SELECTED), true),
                                None => {
                                    ui.label("—");
                                }
                            }
                            if let Some(b) = &baseline_now {
                                cell(ui, k, b, Some(Color32::from_gray(170)), false);
                            }
                            ui.end_row();
                        }
                    });
                for (name, t) in ["down", "ref", "up"].iter().zip(&table) {
                    if let Err(e) = t {
                        ui.label(
                            RichText::new(format!("✖ {name}: {e}"))
                                .color(Color32::from_rgb(255, 110, 100)),
                        );
                    }
                }
            });
        ui.separator();
        ui.label(RichText::new("3D view").strong());
        let o = &mut self.scene_options;
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut o.opposite, "opposite corner");
            ui.checkbox(&mut o.instant_centres, "instant & roll centres");
            ui.checkbox(&mut o.kingpin, "kingpin axis");
            ui.checkbox(&mut o.ground, "ground");
            ui.checkbox(&mut o.wheel, "wheel");
            ui.checkbox(&mut o.labels, "labels");
        });
        ui.horizontal_wrapped(|ui| {
            legend(ui, scene::colors::LOWER, "lower arm");
            legend(ui, scene::colors::UPPER, "upper arm");
            legend(ui, scene::colors::TIE_ROD, "tie rod");
            legend(ui, scene::colors::UPRIGHT, "upright");
            legend(ui, scene::colors::KINGPIN, "kingpin axis");
            legend(ui, scene::colors::TYRE, "tyre");
            legend(ui, scene::colors::RIM, "rim inner radius");
            if self.scene_options.instant_centres {
                legend(ui, scene::colors::IC, "instant centres");
                legend(ui, scene::colors::RC, "roll centre");
            }
        });
        if let Some(Ok(c)) = self.current() {
            let ch = &c.position.characteristics;
            let mut readout = format!(
                "wheel-centre travel {:.2} mm · LCA3 travel {:.2} mm",
                ch.wheel_centre_travel, ch.lca3_travel
            );
            if self.doc.model.susp.analysis.mode == Mode::Roll {
                readout.push_str(&format!(" · roll {:.2}°", c.derived.roll_angle));
            }
            ui.label(RichText::new(readout).small());
        }
    }

    fn view_3d(&mut self, ui: &mut Ui) {
        let side = self.doc.model.side;
        ui.horizontal(|ui| {
            ui.label("View:");
            for p in Preset::ALL {
                if ui.button(p.label()).clicked() {
                    self.camera.preset(p, side);
                }
            }
            ui.separator();
            if ui
                .button("Fit")
                .on_hover_text("fit the modelled corner (double-click the view)")
                .clicked()
            {
                self.camera.fit_all = false;
                self.camera.needs_fit = true;
            }
            if ui
                .button("Fit axle")
                .on_hover_text("fit both corners")
                .clicked()
            {
                self.camera.fit_all = true;
                self.camera.needs_fit = true;
            }
            if let Some(h) = self.selected {
                ui.separator();
                ui.label(
                    RichText::new(format!("selected: {} ({})", h.name(), h.description()))
                        .color(scene::colors::SELECTED),
                );
            }
        });
        let overlay =
            match self.current() {
                Some(Err(e)) => Some(format!(
                    "does not assemble here — showing the last pose\n{e}"
                )),
                _ => self.doc.error.as_ref().map(|_| {
                    "the editor's geometry is invalid — showing the last valid one".into()
                }),
            };
        if let Some(cur) = self.last_good {
            self.scene = scene::build(&self.doc.model, &cur, &self.scene_options);
        }
        let frame = (
            self.doc.model.susp.frame,
            self.doc.model.signs,
            self.doc.model.side,
        );
        let r = view3d::show(
            ui,
            &mut self.camera,
            &self.scene,
            self.selected,
            frame,
            overlay.as_deref(),
            self.scene_options.labels,
        );
        self.hovered = r.hovered;
        self.view_rect = Some(r.rect);
        if let Some(h) = r.clicked {
            self.selected = if self.selected == Some(h) {
                None
            } else {
                Some(h)
            };
        }
    }
}

fn legend(ui: &mut Ui, color: Color32, text: &str) {
    ui.label(RichText::new("■").color(color));
    ui.label(RichText::new(text).small());
}

impl eframe::App for HardpointApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        self.stats.cpu_ms = frame.info().cpu_usage.map(|s| f64::from(s) * 1e3);
        self.show(ui);
    }
}
