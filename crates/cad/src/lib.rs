//! # hardpoint-cad
//!
//! CAD and spreadsheet exchange for [hardpoint](https://docs.rs/hardpoint-kinematics):
//! read a named point table as CAD tools and spreadsheets export it ([`import()`]), write a
//! corner's named points and members in its poses as CSV ([`export::csv`]), as a STEP
//! AP214 wireframe ([`step::write`]) or in a workbook with its characteristics
//! ([`xlsx::write`]), and its tubes and tyre as STL solids ([`stl`]); spreadsheets are read
//! by [`xlsx::read`].
//!
//! The functions take text and return values; the `hardpoint` command line reads and writes
//! the files.
//!
//! ```
//! use hardpoint_cad::{import, ImportOptions, CadFrame, Unit};
//! use hardpoint_kinematics::{Axle, Hardpoint};
//! // A SolidWorks table (x forward, y up, z right) in inches, without a base file.
//! let table = "\
//! Point\tX\tY\tZ
//! LCA1\t-80.2626\t5.2094\t16.2091
//! LCA2\t-88.2343\t4.9689\t16.0709
//! LCA3\t-84.0551\t5.5118\t23.622
//! UCA1\t-80.337\t10.8346\t16.3878
//! UCA2\t-88.2472\t10.6591\t16.4295
//! UCA3\t-84.7638\t12.4016\t22.7559
//! TR1\t-87.9843\t7.6614\t16.1988
//! TR2\t-87.5984\t8.6614\t22.9134
//! WCN\t-84.3937\t8.6642\t24.4291
//! SPN\t-84.3937\t8.6354\t23.4449
//! ";
//! let opts = ImportOptions {
//!     frame: Some(CadFrame::Solidworks),
//!     axle: Some(Axle::Rear),
//!     ..Default::default()
//! };
//! let out = import(table, None, &opts)?;
//! assert_eq!(out.unit.0, Unit::In); // guessed from the link lengths, and said so
//! // Written in ISO 8855 (x forward, y left, z up), mm: the right-hand corner.
//! let wcn = out.suspension.hardpoints[Hardpoint::Wcn];
//! assert!((wcn.y - -24.4291 * 25.4).abs() < 1e-9 && (wcn.z - 8.6642 * 25.4).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Names
//!
//! Rows are matched to hardpoint's points by their own names (`LCA1`, any case) or by
//! aliases ([`names`]); the aliases accepted for each point, also in the README:
//!
//! | point | examples of names matched |
//! |---|---|
//! | LCA1 | lower wishbone front, LCA front, lower A-arm fore, bottom arm front inner, LCA_F |
//! | LCA2 | lower wishbone rear, LCA rear, lower control arm aft, LWB rear inner |
//! | LCA3 | lower ball joint, LCA outer, lower wishbone outboard, LBJ, lower upright |
//! | UCA1 | upper wishbone front, UCA front, upper A-arm fore, top arm front inner |
//! | UCA2 | upper wishbone rear, UCA rear, upper control arm aft, UWB rear inner |
//! | UCA3 | upper ball joint, UCA outer, upper wishbone outboard, UBJ, upper upright |
//! | TR1 | tie rod inner, toe link inboard, track rod rack end, steering link chassis |
//! | TR2 | tie rod outer, toe link outboard, track rod upright end, steering link outer |
//! | WCN | wheel centre, wheel center, hub centre, WC |
//! | SPN | spin axis, spindle, axle point, hub axis |
//! | PR1 | pushrod outer, pullrod outboard, pushrod arm end, push rod wishbone |
//! | PR2 | pushrod inner, pullrod inboard, pushrod rocker end |
//! | RKP | rocker pivot, bellcrank pivot, rocker centre, rocker bearing |
//! | RKA | rocker axis, bellcrank axis, rocker axis 2 |
//! | DM1 | damper rocker end, shock outer, spring damper outboard, coilover rocker |
//! | DM2 | damper chassis end, shock inner, spring damper inboard, coilover chassis |
//! | AR1 | drop link rocker end, ARB link lower, anti roll bar link body |
//! | AR2 | drop link lever end, ARB lever, anti roll bar blade |
//! | ARP | ARB pivot, anti roll bar bearing, sway bar pivot |
//! | ARA | ARB axis, anti roll bar axis, sway bar axis |
//!
//! Frames are in [`axes`], units in [`units`], the table format in [`table`].
#![warn(missing_docs)]

pub mod axes;
pub mod checks;
pub mod export;
mod import;
pub mod names;
pub mod step;
pub mod stl;
pub mod table;
pub mod units;
pub mod xlsx;

pub use axes::{AxisMap, CadFrame};
pub use import::{
    How, ImportError, ImportOptions, Imported, Match, defaults, import, import_table,
};
pub use names::PointId;
pub use units::Unit;

// The README's example is compiled as a doctest, so it keeps up with the API.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExample;
