//! Arbitrary bytes as a suspension file: `Suspension::from_toml_str` must return a value or an
//! error, never panic. A file that loads must analyse (it was validated), every number of its
//! poses and characteristics at −T, 0, +T must be finite, and so must its ride
//! (`Analyser::ride`, with an `[actuation]` or `[anti_roll_bar]`) at those positions, or be
//! an error (`PoseError::Linkage` or `Degenerate`); writing it back must read back to the same
//! suspension.
#![no_main]

use hardpoint_characteristics::Analyser;
use hardpoint_fuzz::{check_analyser_ride, check_characteristics, check_position};
use hardpoint_kinematics::{Mode, Suspension};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let susp = match Suspension::from_toml_str(text, "fuzz.toml") {
        Ok(s) => s,
        Err(e) => {
            // The message is built (and so its location computed) without panicking.
            let _ = e.to_string();
            return;
        }
    };
    let analyser = Analyser::new(&susp).expect("a suspension that loaded has a corner");
    let a = susp.analysis;
    for mode in [Mode::Roll, Mode::Bump] {
        for t in [-a.travel, 0.0, a.travel] {
            for steer in [0.0, 5.0] {
                if let Ok(p) = analyser.position(t, steer, mode, a.travel_at) {
                    let what = format!("{t} mm, steer {steer}, {mode}");
                    check_position(&what, &p);
                    check_analyser_ride(&what, &analyser, &p);
                }
            }
        }
    }
    if let Ok(r3) = analyser.roll3(a.travel, a.travel_at) {
        for (i, c) in r3.iter().enumerate() {
            check_characteristics(&format!("roll3[{i}]"), c);
        }
    }
    let written = susp.to_toml_string();
    let back = Suspension::from_toml_str(&written, "written.toml")
        .unwrap_or_else(|e| panic!("the written file does not load: {e}\n{written}"));
    assert_eq!(
        back, susp,
        "the written file reads back differently:\n{written}"
    );
});
