//! How the user looks at the design: the central view, the current position and its
//! animation, the 3D camera and what it draws, the selected hardpoint and the choices of the
//! characteristics table and the curves.

use crate::analysis::{Motion, Ranges, XAxis};
use crate::document::Document;
use crate::scene::SceneOptions;
use crate::view3d::{Camera, Preset};
use eframe::egui;
use hardpoint_characteristics::Characteristic;
use hardpoint_characteristics::curves::Key;
use hardpoint_kinematics::{Hardpoint, Side};

/// The views of the central area.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum View {
    /// 3D view, motion and the characteristics table.
    #[default]
    Analysis,
    /// Characteristic curves against travel or steer.
    Curves,
    /// The optimiser (phase 2).
    Optimise,
    /// Member forces and safety factors under the load cases, drawn over the 3D view.
    Loads,
    /// A car file: its four corners in 3D, the body motion, the car table and the Ackermann
    /// curve.
    Car,
}

impl View {
    /// All views, in tab order.
    pub const ALL: [View; 5] = [
        View::Analysis,
        View::Curves,
        View::Optimise,
        View::Loads,
        View::Car,
    ];

    /// Tab label.
    pub fn label(self) -> &'static str {
        match self {
            View::Analysis => "Analysis",
            View::Curves => "Curves",
            View::Optimise => "Optimise",
            View::Loads => "Loads",
            View::Car => "Car",
        }
    }

    /// The name used on the command line (`analysis`, `curves`, `optimise`, `loads`, `car`).
    pub fn key(self) -> &'static str {
        match self {
            View::Analysis => "analysis",
            View::Curves => "curves",
            View::Optimise => "optimise",
            View::Loads => "loads",
            View::Car => "car",
        }
    }

    /// Parses a command-line name (also `optimize`).
    pub fn from_key(s: &str) -> Option<View> {
        match s.to_ascii_lowercase().as_str() {
            "analysis" => Some(View::Analysis),
            "curves" => Some(View::Curves),
            "optimise" | "optimize" => Some(View::Optimise),
            "loads" => Some(View::Loads),
            "car" => Some(View::Car),
            _ => None,
        }
    }
}

/// What the Analysis view's right panel shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum AnalysisTab {
    /// The characteristics table and the 3D view's options.
    #[default]
    Characteristics,
    /// The design check: every packaging item over the grid.
    Packaging,
}

/// Animation of the motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Play {
    /// Time (s) the animation started.
    pub start: f64,
    /// Which coordinate moves.
    pub axis: XAxis,
}

/// The user's choices of what to look at and how; the panels bind their widgets to it.
#[derive(Clone, Debug)]
pub struct ViewState {
    /// The central view.
    pub(crate) view: View,
    /// Travel and steer of the current position.
    pub(crate) motion: Motion,
    /// ± steer range (mm of rack) of the slider and the curves.
    pub(crate) steer_range: f64,
    /// Animation, while playing.
    pub(crate) play: Option<Play>,
    /// What the play button animates.
    pub(crate) play_axis: XAxis,
    /// 3D camera.
    pub(crate) camera: Camera,
    /// What the 3D view draws.
    pub(crate) scene_options: SceneOptions,
    /// The selected hardpoint (highlighted in the table and the view).
    pub(crate) selected: Option<Hardpoint>,
    /// X-axis of the curves.
    pub(crate) x_axis: XAxis,
    /// Characteristics and derived quantities plotted in the curves view.
    pub(crate) plotted: Vec<Key>,
    /// Show all 26 characteristics in the table (else the thesis's 17).
    pub(crate) all_characteristics: bool,
    /// The load case the Loads view shows (index into the document's cases).
    pub(crate) load_case: usize,
    /// What the Analysis view's right panel shows.
    pub(crate) analysis_tab: AnalysisTab,
    /// The design check's item last clicked (index into the report's items).
    pub(crate) packaging_item: Option<usize>,
}

impl ViewState {
    /// The analysis view at the reference position, the camera looking at a corner on `side`.
    pub fn new(side: Side) -> Self {
        let mut camera = Camera::default();
        camera.preset(Preset::Iso, side);
        ViewState {
            view: View::Analysis,
            motion: Motion::default(),
            steer_range: 20.0,
            play: None,
            play_axis: XAxis::Travel,
            camera,
            scene_options: SceneOptions::default(),
            selected: None,
            x_axis: XAxis::Travel,
            plotted: vec![
                Key::Characteristic(Characteristic::Camber),
                Key::Characteristic(Characteristic::Toe),
                Key::Characteristic(Characteristic::RollCentreHeight),
                Key::Characteristic(Characteristic::HalfTrackChange),
            ],
            all_characteristics: false,
            load_case: 0,
            analysis_tab: AnalysisTab::Characteristics,
            packaging_item: None,
        }
    }

    /// The central view.
    pub fn view(&self) -> View {
        self.view
    }

    /// Shows `view` in the central area.
    pub fn set_view(&mut self, view: View) {
        self.view = view;
    }

    /// Travel and steer of the current position.
    pub fn motion(&self) -> Motion {
        self.motion
    }

    /// Moves the suspension to `motion`.
    pub fn set_motion(&mut self, motion: Motion) {
        self.motion = motion;
    }

    /// The ranges of the sliders and the curves: the document's travel and the steer range.
    pub fn ranges(&self, doc: &Document) -> Ranges {
        Ranges {
            travel: doc.model.susp.analysis.travel,
            steer: self.steer_range,
        }
    }

    /// The 3D camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// What the 3D view draws.
    pub fn scene_options_mut(&mut self) -> &mut SceneOptions {
        &mut self.scene_options
    }

    /// The selected hardpoint.
    pub fn selected(&self) -> Option<Hardpoint> {
        self.selected
    }

    /// Selects `h`, or clears the selection if `h` was selected.
    pub(crate) fn toggle_selected(&mut self, h: Hardpoint) {
        self.selected = if self.selected == Some(h) {
            None
        } else {
            Some(h)
        };
    }

    /// What the curves view plots.
    pub fn plotted(&self) -> &[Key] {
        &self.plotted
    }

    /// Chooses what the curves view plots.
    pub fn set_plotted(&mut self, keys: Vec<Key>) {
        self.plotted = keys;
    }

    /// The x-axis of the curves.
    pub fn x_axis(&self) -> XAxis {
        self.x_axis
    }

    /// Plots the curves against `axis`.
    pub fn set_x_axis(&mut self, axis: XAxis) {
        self.x_axis = axis;
    }

    /// The index of the load case the Loads view shows (in the document's cases).
    pub fn load_case(&self) -> usize {
        self.load_case
    }

    /// Shows the load case of index `i` in the Loads view.
    pub fn set_load_case(&mut self, i: usize) {
        self.load_case = i;
    }

    /// What the Analysis view's right panel shows.
    pub fn analysis_tab(&self) -> AnalysisTab {
        self.analysis_tab
    }

    /// Shows `tab` in the Analysis view's right panel; the Packaging tab also draws the
    /// packaging parts in the 3D view.
    pub fn set_analysis_tab(&mut self, tab: AnalysisTab) {
        if tab == AnalysisTab::Packaging && self.analysis_tab != tab {
            self.scene_options.packaging = true;
        }
        self.analysis_tab = tab;
    }

    /// The design check's item last clicked (index into the report's items).
    pub fn packaging_item(&self) -> Option<usize> {
        self.packaging_item
    }

    /// Moves to the pose `(travel, steer)` of a design check's item (its worst value),
    /// stopping any animation; widens the steer range to reach it.
    pub(crate) fn go_to(&mut self, travel: f64, steer: f64) {
        self.play = None;
        self.motion = Motion { travel, steer };
        if steer.abs() > self.steer_range {
            self.steer_range = steer.abs();
        }
    }

    /// Moves the playing animation on to the time of `ctx`, within `ranges`.
    pub(crate) fn animate(&mut self, ctx: &egui::Context, ranges: Ranges) {
        let Some(play) = self.play else { return };
        let t = ctx.input(|i| i.time) - play.start;
        let phase = (t / 4.0 * std::f64::consts::TAU).sin();
        match play.axis {
            XAxis::Travel => self.motion.travel = phase * ranges.travel,
            XAxis::Steer => self.motion.steer = phase * ranges.steer,
        }
        ctx.request_repaint();
    }

    /// Starts again at the reference position for a newly opened document with its corner
    /// on `side` (`side_changed` if the previous one was on the other side).
    pub(crate) fn document_replaced(&mut self, side: Side, side_changed: bool) {
        self.motion = Motion::default();
        self.play = None;
        self.selected = None;
        self.load_case = 0;
        self.packaging_item = None;
        if side_changed {
            self.camera.preset(Preset::Iso, side);
        }
        self.camera.needs_fit = true;
    }
}
