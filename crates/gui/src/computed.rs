//! What the views show, computed from the document and the view state: the current pose
//! (solved once a frame) and the last one that assembled, the characteristics table, the roll
//! range and the sweeps (each cached until what it depends on changes), and the 3D scene with
//! what the pointer was over.

use crate::analysis::{self, Column, Current, Motion, Ranges, XAxis};
use crate::document::{Document, Model};
use crate::scene::{self, Marker, Scene, SceneOptions};
use crate::view_state::ViewState;
use crate::workspace::Baseline;
use eframe::egui;
use hardpoint_characteristics::curves::Curve;
use hardpoint_kinematics::PoseError;

/// What a sweep depends on: the design (revision or baseline id), the axis, the fixed
/// coordinate, the range, whose design it is (0 current, 1 baseline) and the gradients.
type SweepKey = (u64, XAxis, u64, u64, u64, (bool, bool));

fn sweep_key(
    design: u64,
    axis: XAxis,
    motion: Motion,
    ranges: Ranges,
    whose: u64,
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
        design,
        axis,
        fixed.to_bits(),
        range.to_bits(),
        whose,
        gradients,
    )
}

/// Key of what depends on the design and its travel only: revision and travel.
type TravelKey = (u64, u64);

fn travel_key(doc: &Document) -> TravelKey {
    (doc.revision, doc.model.susp.analysis.travel.to_bits())
}

/// The results the views draw, and the 3D view's report of its last frame.
#[derive(Debug, Default)]
pub struct Computed {
    current: Option<Result<Current, PoseError>>,
    last_good: Option<Current>,
    table: Option<(TravelKey, [Column; 3])>,
    roll_range: Option<(TravelKey, (f64, f64))>,
    sweep: Option<(SweepKey, Curve)>,
    baseline_sweep: Option<(SweepKey, Curve)>,
    scene: Scene,
    hovered: Option<Marker>,
    view_rect: Option<egui::Rect>,
}

impl Computed {
    /// Solves the position `motion` of `doc`'s model; everything drawn this frame reads it.
    pub(crate) fn solve_current(&mut self, doc: &Document, motion: Motion) {
        let cur = analysis::current(&doc.model, motion);
        if let Ok(c) = &cur {
            self.last_good = Some(*c);
        }
        self.current = Some(cur);
    }

    /// Forgets the last pose that assembled (another document was opened).
    pub(crate) fn forget_last_good(&mut self) {
        self.last_good = None;
    }

    /// The current position as last solved, or why it does not assemble.
    pub fn current(&self) -> Option<&Result<Current, PoseError>> {
        self.current.as_ref()
    }

    /// The current position as a table column, if it assembles.
    pub(crate) fn current_column(&self) -> Option<Column> {
        match self.current() {
            Some(Ok(c)) => Some(c.column()),
            _ => None,
        }
    }

    /// The characteristics at down, reference and up travel of `doc` (cached).
    pub(crate) fn table(&mut self, doc: &Document) -> [Column; 3] {
        let key = travel_key(doc);
        if let Some((k, t)) = &self.table
            && *k == key
        {
            return *t;
        }
        let t = analysis::table(&doc.model, doc.model.susp.analysis.travel);
        self.table = Some((key, t));
        t
    }

    /// Roll angles at the ends of `doc`'s travel range (roll mode), for the roll slider
    /// (cached).
    pub(crate) fn roll_range(&mut self, doc: &Document) -> (f64, f64) {
        let key = travel_key(doc);
        if let Some((k, r)) = &self.roll_range
            && *k == key
        {
            return *r;
        }
        let r = analysis::roll_range(&doc.model, doc.model.susp.analysis.travel);
        self.roll_range = Some((key, r));
        r
    }

    /// The sweep of `doc`'s design along the curves' x-axis of `view` (cached).
    pub(crate) fn sweep(&mut self, doc: &Document, view: &ViewState) -> &Curve {
        let g = analysis::gradients_needed(&view.plotted);
        let ranges = view.ranges(doc);
        let key = sweep_key(doc.revision, view.x_axis, view.motion, ranges, 0, g);
        if self.sweep.as_ref().is_none_or(|(k, _)| *k != key) {
            let s = analysis::sweep(&doc.model, view.x_axis, view.motion, ranges, g);
            self.sweep = Some((key, s));
        }
        &self.sweep.as_ref().expect("just filled").1
    }

    /// The sweep of `baseline` along the same axis and over the same ranges (cached).
    pub(crate) fn baseline_sweep(
        &mut self,
        baseline: Option<&Baseline>,
        doc: &Document,
        view: &ViewState,
    ) -> Option<&Curve> {
        let b = baseline?;
        let g = analysis::gradients_needed(&view.plotted);
        let ranges = view.ranges(doc);
        let key = sweep_key(b.id, view.x_axis, view.motion, ranges, 1, g);
        if self.baseline_sweep.as_ref().is_none_or(|(k, _)| *k != key) {
            let s = analysis::sweep(&b.model, view.x_axis, view.motion, ranges, g);
            self.baseline_sweep = Some((key, s));
        }
        self.baseline_sweep.as_ref().map(|(_, s)| s)
    }

    /// Builds the 3D scene of `model` at the last pose that assembled (if any).
    pub(crate) fn build_scene(&mut self, model: &Model, options: &SceneOptions) {
        if let Some(cur) = self.last_good {
            self.scene = scene::build(model, &cur, options);
        }
    }

    /// The 3D scene as last drawn.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// Keeps what the 3D view reported: the point under the pointer and where it was drawn.
    pub(crate) fn set_drawn(&mut self, hovered: Option<Marker>, rect: egui::Rect) {
        self.hovered = hovered;
        self.view_rect = Some(rect);
    }

    /// The point under the pointer in the 3D view (its name and file-frame coordinates are
    /// shown next to it).
    pub fn hovered(&self) -> Option<&Marker> {
        self.hovered.as_ref()
    }

    /// Where the 3D view was drawn last frame (screen points).
    pub fn view_rect(&self) -> Option<egui::Rect> {
        self.view_rect
    }
}
