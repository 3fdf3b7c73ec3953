//! What the views show, computed from the document and the view state: the current pose
//! (solved once a frame) and the last one that assembled, the characteristics table, the roll
//! range, the sweeps and the load cases (each cached until what it depends on changes), and the
//! 3D scene with what the pointer was over.

use crate::analysis::{self, Column, Current, Motion, Ranges, XAxis};
use crate::document::{Document, Model};
use crate::loads::{self, LoadTable};
use crate::scene::{self, Marker, Scene, SceneOptions};
use crate::view_state::ViewState;
use crate::workspace::Baseline;
use eframe::egui;
use hardpoint_characteristics::curves::Curve;
use hardpoint_kinematics::{Point, PoseError};
use hardpoint_packaging::{Packaging, Report};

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

/// What the Loads view's scene depends on: the revision, the case and what the 3D view draws.
type LoadsSceneKey = (u64, usize, SceneOptions);

/// The results the views draw, and the 3D view's report of its last frame.
#[derive(Debug, Default)]
pub struct Computed {
    current: Option<Result<Current, PoseError>>,
    last_good: Option<Current>,
    table: Option<(TravelKey, [Column; 3])>,
    roll_range: Option<(TravelKey, (f64, f64))>,
    sweep: Option<(SweepKey, Curve)>,
    baseline_sweep: Option<(SweepKey, Curve)>,
    loads: Option<(u64, Result<LoadTable, String>)>,
    loads_scene: Option<(LoadsSceneKey, Option<String>)>,
    packaging: Option<(u64, Result<Packaging, String>)>,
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

    /// The load cases of `doc`, each solved, or why its loads cannot be computed (cached per
    /// revision).
    pub fn loads(&mut self, doc: &Document) -> &Result<LoadTable, String> {
        if self.loads.as_ref().is_none_or(|(k, _)| *k != doc.revision) {
            self.loads = Some((doc.revision, loads::solve(&doc.model)));
        }
        &self.loads.as_ref().expect("just filled").1
    }

    /// Builds the Loads view's scene of `doc`: the model at the pose of its load case `case`
    /// (dimmed), its members drawn over it by their forces and framed by "Fit". Where the case has no result the
    /// scene is the last pose that assembled, without forces. Returns why the pose or the
    /// forces are missing, if they are (cached per revision, case and options).
    pub(crate) fn build_loads_scene(
        &mut self,
        doc: &Document,
        case: usize,
        options: &SceneOptions,
    ) -> Option<String> {
        let key = (doc.revision, case, *options);
        if let Some((k, problem)) = &self.loads_scene
            && *k == key
        {
            return problem.clone();
        }
        let found = match self.loads(doc) {
            Err(_) => Err(()),
            Ok(t) => Ok(t.cases.get(case).cloned().zip(t.results.get(case).cloned())),
        };
        let (built, problem) = match found {
            Err(()) => (
                None,
                Some("no member forces: the panel says why".to_string()),
            ),
            Ok(None) => (None, None),
            Ok(Some((c, Err(e)))) => (None, Some(format!("{}: {e}", c.name))),
            Ok(Some((c, Ok(r)))) => {
                // The case's travel, or the one its roll angle gives.
                let motion = Motion {
                    travel: r.travel,
                    steer: c.steer,
                };
                match analysis::current(&doc.model, motion) {
                    Ok(cur) => {
                        let mut s = scene::build(&doc.model, &cur, options);
                        s.dim(0.4);
                        s.overlay = loads::force_prims(&doc.model, &r);
                        // "Fit" frames every member drawn, the actuation's too.
                        for p in &s.overlay {
                            if let scene::Prim::Segment { a, b, .. } = p {
                                s.focus.extend([*a, *b]);
                            }
                        }
                        (Some(s), None)
                    }
                    Err(e) => (None, Some(format!("{}: {e}", c.name))),
                }
            }
        };
        match built {
            Some(s) => self.scene = s,
            None => match self.last_good {
                Some(cur) => self.scene = scene::build(&doc.model, &cur, options),
                None => self.scene = Scene::default(),
            },
        }
        self.loads_scene = Some((key, problem.clone()));
        problem
    }

    /// Builds the 3D scene of `model` at the last pose that assembled (if any).
    pub(crate) fn build_scene(&mut self, model: &Model, options: &SceneOptions) {
        if let Some(cur) = self.last_good {
            self.scene = scene::build(model, &cur, options);
        }
        // The Loads view's scene is built again when it is shown next.
        self.loads_scene = None;
    }

    /// `doc`'s corner prepared for its design check, or the library's message why it cannot
    /// be (cached per revision).
    pub fn packaging(&mut self, doc: &Document) -> &Result<Packaging, String> {
        if self
            .packaging
            .as_ref()
            .is_none_or(|(k, _)| *k != doc.revision)
        {
            self.packaging = Some((doc.revision, crate::packaging::prepare(&doc.model)));
        }
        &self.packaging.as_ref().expect("just filled").1
    }

    /// Adds the packaging parts of `doc` at the position `motion` to the scene (tubes at
    /// their diameters, joints' housings, keep-out volumes and chassis-side planes, the
    /// parts of `report`'s failing items red); returns why they cannot be drawn, if they
    /// cannot.
    pub(crate) fn add_packaging(
        &mut self,
        doc: &Document,
        motion: Motion,
        report: Option<&Report>,
    ) -> Option<String> {
        let side = doc.model.side;
        let p = match self.packaging(doc) {
            Ok(p) => p,
            Err(e) => return Some(format!("no packaging parts: {e}")),
        };
        let placed = match p.place(motion.travel, motion.steer) {
            Ok(placed) => placed,
            Err(e) => return Some(format!("no packaging parts here: {e}")),
        };
        let present: Vec<Point> = (0..placed.at.len())
            .filter(|&s| p.layout().present[s])
            .map(|s| placed.at[s])
            .collect();
        let centre = present.iter().sum::<Point>() / present.len().max(1) as f64;
        let prims = crate::packaging::prims(p, &placed, report, side, &centre);
        self.scene.prims.extend(prims);
        None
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
