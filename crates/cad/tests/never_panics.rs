//! Any text, any cells: a table or an error, never a panic; and a corner that imports
//! always loads (the checks before writing refuse the others).

mod support;

use hardpoint_cad::{CadFrame, ImportOptions, import, table};
use hardpoint_kinematics::{Axle, Suspension};
use proptest::prelude::*;

const NAMES: [&str; 12] = [
    "LCA1",
    "lower wishbone rear",
    "LBJ",
    "UCA front",
    "UCA2",
    "upper ball joint",
    "tie rod inner",
    "TR2",
    "wheel centre",
    "spin axis",
    "pushrod outer",
    "origin",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn any_text_parses_or_errs(text in "[ -~\t\n;,|\"#]{0,300}") {
        let _ = table::parse(&text);
        let _ = import(&text, None, &ImportOptions { axle: Some(Axle::Rear), ..Default::default() });
    }

    #[test]
    fn any_numbers_give_a_valid_corner_or_an_error(
        coords in proptest::collection::vec(prop_oneof![-3000.0..3000.0f64, Just(0.0), Just(1e300), Just(-1e-300)], 30),
        names in proptest::collection::vec(0..NAMES.len(), 10),
        frame in 0..4usize,
        mirror: bool,
    ) {
        let mut t = String::from("name;x;y;z\n");
        for (i, n) in names.iter().enumerate() {
            t.push_str(&format!("{};{};{};{}\n", NAMES[*n], coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]));
        }
        let opts = ImportOptions {
            frame: Some(CadFrame::ALL[frame]),
            units: Some(hardpoint_cad::Unit::Mm),
            mirror,
            axle: Some(Axle::Front),
            ..Default::default()
        };
        if let Ok(out) = import(&t, None, &opts) {
            // What would be written loads back to the same corner.
            let back = Suspension::from_toml_str(&out.toml, "x").unwrap();
            prop_assert_eq!(back.hardpoints, out.suspension.hardpoints);
        }
    }
}
