//! Why a guidance computation cannot be done.

/// An error of the guidance computations: each names the term, coordinate or setting at fault.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GuidanceError {
    /// The suspension's corner cannot be built (its frame or side cannot be determined, or its
    /// points are degenerate).
    #[error("{0}")]
    Geometry(#[from] hardpoint_kinematics::GeometryError),
    /// The design does not evaluate at a position a characteristic needs.
    #[error("the design does not evaluate: {0}")]
    Design(String),
    /// A design a finite difference or a step needs does not evaluate.
    #[error("moving {coordinate} by {step} mm: {message}")]
    Moved {
        /// The coordinate or direction moved (`LCA3.z`).
        coordinate: String,
        /// The move (mm).
        step: f64,
        /// Why that design does not evaluate.
        message: String,
    },
    /// A setting is out of its range.
    #[error("{name}: {message}")]
    Setting {
        /// The setting (`tolerance`, `samples`, `weights`, …).
        name: String,
        /// What is wrong with it.
        message: String,
    },
    /// The quadratic program of a fix step could not be solved.
    #[error("the quadratic program of step {step} failed: {message}")]
    Solver {
        /// The step (1-based).
        step: usize,
        /// The solver's status.
        message: String,
    },
}

impl GuidanceError {
    /// A setting error.
    pub fn setting(name: &str, message: impl Into<String>) -> Self {
        GuidanceError::Setting {
            name: name.to_string(),
            message: message.into(),
        }
    }
}
