//! Errors and exit codes.

use std::fmt;

/// An error that ends the command.
#[derive(Debug)]
pub enum CliError {
    /// Bad input or an impossible request: exit code 2.
    Input(String),
    /// A bug or an unexpected failure of the machine (I/O): exit code 1.
    Internal(String),
    /// A check that failed where the user asked for failures to count (`check --strict`):
    /// exit code 3.
    Failed(String),
}

impl CliError {
    /// Bad input.
    pub fn input(msg: impl fmt::Display) -> Self {
        CliError::Input(msg.to_string())
    }

    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Internal(_) => 1,
            CliError::Failed(_) => 3,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Input(m) | CliError::Internal(m) | CliError::Failed(m) => f.write_str(m),
        }
    }
}

impl From<hardpoint_kinematics::FileError> for CliError {
    fn from(e: hardpoint_kinematics::FileError) -> Self {
        CliError::Input(e.to_string())
    }
}

/// Replaces Rust's panic message by a request to report the bug; exit code 1 follows.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        eprintln!(
            "hardpoint: internal error: {info}\nThis is a bug in hardpoint; please report it with the command and input files that caused it."
        );
    }));
}
