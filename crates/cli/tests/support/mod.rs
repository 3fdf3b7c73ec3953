//! What the CLI's tests share: running the binary, reading its output, the shipped examples.
// Each test file uses the part it needs.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `hardpoint` with `args` and waits for it.
pub fn hardpoint(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .output()
        .expect("run hardpoint")
}

/// The output `b` as text (it must be UTF-8).
pub fn text(b: &[u8]) -> String {
    String::from_utf8(b.to_vec()).expect("the output is UTF-8")
}

/// The shipped file `name` of the VulpesR example.
pub fn example_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/vulpes-r")
        .join(name)
}

/// The example's rear corner, the thesis's benchmark (`suspension.toml`).
pub fn example() -> PathBuf {
    example_file("suspension.toml")
}
