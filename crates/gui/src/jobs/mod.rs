//! Work off the UI thread: the generic [`Worker`] and the app's jobs, the roll+steer camber
//! check of the curves view, the design check of the Analysis view's Packaging tab and the Optimise view's optimisation and guidance (what moves a
//! term, the fix, the tolerance study).

mod worker;

pub use worker::{Cancel, Worker};

use crate::analysis::{self, CamberCheck, Ranges};
use crate::chrome::Chrome;
use crate::document::Document;
use crate::optimise::OptimiseState;
use eframe::egui;
use hardpoint_kinematics::Mode;
use hardpoint_packaging::Report;

/// Key of the camber grid: model revision and the two ranges.
type CamberKey = (u64, u64, u64);

fn camber_key(doc: &Document, ranges: Ranges) -> CamberKey {
    (
        doc.revision,
        ranges.travel.to_bits(),
        ranges.steer.to_bits(),
    )
}

/// The background jobs: the camber check, and the optimisation and guidance (with the
/// Optimise view's problem, settings and results).
#[derive(Default)]
pub struct Jobs {
    camber: Worker<CamberKey, CamberCheck>,
    /// The design check, keyed by the revision it checked.
    packaging: Worker<u64, Result<Report, String>>,
    optimise: OptimiseState,
}

impl Jobs {
    /// Collects finished work and progress. Call once a frame.
    pub(crate) fn poll(&mut self, ctx: &egui::Context, chrome: &mut Chrome) {
        self.camber.poll(ctx);
        self.packaging.poll(ctx);
        self.optimise.poll(ctx, chrome);
    }

    /// Whether background work is running or about to start: a camber check, a design
    /// check, an optimisation, the optimisation asked for on start-up, or a guidance
    /// computation.
    pub fn is_busy(&self) -> bool {
        self.camber.is_busy()
            || self.packaging.is_busy()
            || self.optimise.is_running()
            || self.optimise.run_on_start
            || self.optimise.is_guiding()
    }

    /// Asks for the roll+steer camber check of `doc` over `ranges` (roll mode only).
    pub(crate) fn request_camber_check(
        &mut self,
        ctx: &egui::Context,
        doc: &Document,
        ranges: Ranges,
    ) {
        if doc.model.susp.analysis.mode != Mode::Roll {
            return;
        }
        let model = doc.model.clone();
        self.camber.request(camber_key(doc, ranges), ctx, move |_| {
            analysis::camber_check(&model, ranges)
        });
    }

    /// The camber check of `doc` over `ranges`, once it has been computed.
    pub fn camber_check(&self, doc: &Document, ranges: Ranges) -> Option<&CamberCheck> {
        self.camber.result_for(&camber_key(doc, ranges))
    }

    /// Asks for the design check of `doc` ([`crate::packaging::check`]: its `[packaging]`
    /// section or the library's defaults, over its grid).
    pub(crate) fn request_packaging(&mut self, ctx: &egui::Context, doc: &Document) {
        let model = doc.model.clone();
        self.packaging
            .request(doc.revision, ctx, move |_| crate::packaging::check(&model));
    }

    /// The latest design check, or the library's message why there is none, and whether it
    /// is of `doc`'s current revision (else of an earlier one, while the current one is
    /// checked).
    pub fn packaging_check(&self, doc: &Document) -> Option<(&Result<Report, String>, bool)> {
        self.packaging
            .result()
            .map(|(k, r)| (r, *k == doc.revision))
    }

    /// Whether the design check of `doc`'s current revision has finished.
    pub fn packaging_done(&self, doc: &Document) -> bool {
        self.packaging.result_for(&doc.revision).is_some()
    }

    /// Why the design check stopped without a result, if it did.
    pub fn packaging_failure(&self) -> Option<&str> {
        self.packaging.failure()
    }

    /// The optimisation and its view's state.
    pub fn optimise(&self) -> &OptimiseState {
        &self.optimise
    }

    /// The optimisation and its view's state, to change its problem or settings.
    pub fn optimise_mut(&mut self) -> &mut OptimiseState {
        &mut self.optimise
    }
}
