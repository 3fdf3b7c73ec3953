//! Export of the result: every run as CSV and JSON (the formats of `hardpoint optimize
//! --out` and `--json`) and the best design as a suspension TOML.

use super::OptimiseState;
use crate::chrome::{Chrome, Level};
use hardpoint_optim::{SuspensionProblem, report};
use std::path::PathBuf;

impl OptimiseState {
    /// Writes `what` (`csv`, `json`, or else the best design's TOML) next to the export
    /// path, and says where or why not.
    pub(super) fn export(&self, what: &str, chrome: &mut Chrome) {
        let Some(f) = &self.finished else {
            return;
        };
        let Ok(sp) = SuspensionProblem::new(&f.problem) else {
            return;
        };
        let base = PathBuf::from(self.export_path.trim());
        let (path, bytes) = match what {
            "csv" => (
                base.with_extension("csv"),
                report::csv(&sp, &f.outcome, &f.backend).into_bytes(),
            ),
            "json" => (
                base.with_extension("json"),
                serde_json::to_string_pretty(&report::json(
                    &f.problem.name,
                    &sp,
                    &f.outcome,
                    &f.backend,
                    self.seed,
                ))
                .unwrap_or_default()
                .into_bytes(),
            ),
            _ => {
                let Some(best) = f.outcome.best() else {
                    return;
                };
                (
                    PathBuf::from(format!("{}-best.toml", base.display())),
                    report::design_suspension(&sp, best)
                        .to_toml_string()
                        .into_bytes(),
                )
            }
        };
        if let Some(d) = path.parent()
            && !d.as_os_str().is_empty()
        {
            let _ = std::fs::create_dir_all(d);
        }
        match hardpoint_kinematics::write_atomic(&path, &bytes) {
            Ok(()) => chrome.message(Level::Info, format!("wrote {}", path.display())),
            Err(e) => chrome.message(
                Level::Error,
                format!("cannot write {}: {e}", path.display()),
            ),
        }
    }
}
