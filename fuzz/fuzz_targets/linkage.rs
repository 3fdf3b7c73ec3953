//! The actuation and the anti-roll bar: the VulpesR suspension with its `[actuation]` and
//! `[anti_roll_bar]` replaced by arbitrary ones (a push- or pullrod on the lower arm, the upper
//! arm or the upright and a rocker, or a direct-acting damper on any of the three, or none; a
//! bar whose drop link hangs from the rocker or an arm, with or without ARA; with or without
//! damper lengths, tyre rate and masses, each near the example's or any value), points near
//! the example's (offsets from 1/1024 mm up to ±1e6 mm), any values, or on another point (a
//! hardpoint or a link point) to within a few 2⁻²⁰ mm; optionally the hardpoints nudged, the
//! corner mirrored to the right side, and the file's text edited (lines of the two tables
//! dropped or added).
//!
//! The suspension is written with `to_toml_string` and read back with
//! `Suspension::from_toml_str`: it loads or gives an error (whose message builds), never
//! panics. One that loads reads back to the suspension that was written (without text
//! edits), and writes a file that reads back to itself. Then `Analyser::new` (it must
//! succeed), and at the reference, ±30 mm and an arbitrary travel and steer, both travel
//! references and both modes: `Analyser::position` and `Analyser::ride`, whose values must
//! be finite (`None` allowed) and whose errors `PoseError::Linkage` or
//! `PoseError::Degenerate` naming the position; `RideModel::roll3` must be finite too.
#![no_main]

use arbitrary::Arbitrary;
use hardpoint_characteristics::Analyser;
use hardpoint_fuzz::{check_analyser_ride, check_position, check_ride_values};
use hardpoint_kinematics::{
    Actuation, Actuator, AntiRollBar, Body, Hardpoint, LinkOn, Mode, Point, Suspension, TravelAt,
};
use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

const VULPES_FILE: &str = include_str!("../../examples/vulpes-r/suspension.toml");

fn vulpes() -> &'static Suspension {
    static S: OnceLock<Suspension> = OnceLock::new();
    S.get_or_init(|| Suspension::from_toml_str(VULPES_FILE, "vulpes.toml").unwrap())
}

/// Where a point goes.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Place {
    /// The layout's example point plus `d · 2^(scale − 8) / 1024` mm.
    Near([i16; 3]),
    /// Any coordinates.
    Raw([f64; 3]),
    /// On another point (0..10: PR1, PR2, RKP, RKA, DM1, DM2, AR1, AR2, ARP, ARA as placed by
    /// `Near`/`Raw`; 10..20: the hardpoints) plus `d · 2⁻²⁰` mm.
    At(u8, [i8; 3]),
}

/// A positive number near the example's, or any.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Num {
    Example,
    /// The example's × 2^(k/8).
    Scaled(i8),
    Raw(f64),
}

impl Num {
    fn value(self, example: f64) -> f64 {
        match self {
            Num::Example => example,
            Num::Scaled(k) => example * 2f64.powf(f64::from(k) / 8.0),
            Num::Raw(x) => x,
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum OnBody {
    Lca,
    Uca,
    Upright,
}

impl OnBody {
    fn body(self) -> Body {
        match self {
            OnBody::Lca => Body::Lca,
            OnBody::Uca => Body::Uca,
            OnBody::Upright => Body::Upright,
        }
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum Layout {
    None,
    Rocker(OnBody),
    Direct(OnBody),
}

#[derive(Arbitrary, Debug, Clone, Copy)]
enum BarOn {
    Rocker,
    Lca,
    Uca,
}

#[derive(Arbitrary, Debug, Clone, Copy)]
struct Bar {
    link_on: BarOn,
    ara: bool,
    rate: Num,
}

/// A line to add to the file's text.
#[derive(Arbitrary, Debug, Clone)]
enum Line {
    /// `[actuation]` or `[anti_roll_bar]`.
    Header(bool),
    /// `rod_on`, `damper_on` or `link_on` (by `key % 3`) = one of a few names.
    On(u8, u8),
    /// A point (by index, as in `Place::At`).
    Point(u8, [f64; 3]),
    /// `spring_rate` or `rate`.
    Rate(bool, f64),
    DamperLength(Vec<f64>),
}

#[derive(Arbitrary, Debug, Clone)]
enum Edit {
    /// Drops a line of the two tables.
    Drop(u8),
    /// Adds a line among them.
    Add(u8, Line),
}

#[derive(Arbitrary, Debug)]
struct Input {
    layout: Layout,
    bar: Option<Bar>,
    /// Of the `Near` offsets.
    scale: u8,
    points: [Place; 10],
    spring_rate: Num,
    /// Relative to 0.8 and 1.2 × the damper's length at the reference.
    damper_length: Option<(Num, Num)>,
    /// The tyre's vertical rate (the example's is 100 N/mm), if any.
    tyre_rate: Option<Num>,
    /// The sprung and unsprung masses (65 and 11 kg), if any.
    masses: Option<(Num, Num)>,
    /// The hardpoints plus `d · 2^(scale − 8) / 1024` mm.
    hardpoints: Option<[[i8; 3]; 10]>,
    /// The corner mirrored (y negated) to the right side.
    right: bool,
    /// `[analysis] travel`.
    travel_range: Num,
    travel: f64,
    steer: f64,
    edits: Vec<Edit>,
}

const NAMES: [&str; 10] = [
    "PR1", "PR2", "RKP", "RKA", "DM1", "DM2", "AR1", "AR2", "ARP", "ARA",
];

/// The example points (file frame, SAE, left corner) of the layout.
fn example_points(layout: Layout, bar: Option<Bar>) -> [[f64; 3]; 10] {
    // The example's pushrod and rocker.
    let mut p = [
        [-2140.0, -570.0, -150.0],
        [-2140.0, -300.0, -420.0],
        [-2140.0, -260.0, -380.0],
        [-2100.0, -260.0, -380.0],
        [-2140.0, -260.0, -460.0],
        [-2140.0, -70.0, -460.0],
        [-2120.0, -230.0, -380.0],
        [-2120.0, -230.0, -300.0],
        [-2060.0, -230.0, -300.0],
        [-2060.0, -330.0, -300.0],
    ];
    match layout {
        Layout::Rocker(OnBody::Uca) => p[0] = [-2150.0, -550.0, -300.0],
        Layout::Rocker(OnBody::Upright) => p[0] = [-2143.6, -590.0, -170.0],
        // A damper from the body up to the chassis.
        Layout::Direct(on) => {
            p[4] = match on {
                OnBody::Lca => [-2140.0, -550.0, -150.0],
                OnBody::Uca => [-2150.0, -540.0, -300.0],
                OnBody::Upright => [-2143.6, -590.0, -170.0],
            };
            p[5] = [-2140.0, -380.0, -480.0];
        }
        _ => {}
    }
    if let Some(b) = bar {
        // A vertical drop link from the arm to a lever on a lateral bar.
        let on_arm = |z: f64, p: &mut [[f64; 3]; 10]| {
            p[6] = [-2120.0, -480.0, z];
            p[7] = [-2120.0, -480.0, -420.0];
            p[8] = [-2060.0, -480.0, -420.0];
            p[9] = [-2060.0, -580.0, -420.0];
        };
        match b.link_on {
            BarOn::Rocker => {}
            BarOn::Lca => on_arm(-140.0, &mut p),
            BarOn::Uca => on_arm(-290.0, &mut p),
        }
    }
    p
}

fn build(input: &Input) -> Suspension {
    let base = vulpes();
    let unit = 2f64.powi(i32::from(input.scale % 24) - 8) / 1024.0;
    let mut hp = base.hardpoints;
    if let Some(d) = &input.hardpoints {
        for (p, di) in hp.0.iter_mut().zip(d) {
            *p += Point::new(f64::from(di[0]), f64::from(di[1]), f64::from(di[2])) * unit;
        }
    }
    let example = example_points(input.layout, input.bar);
    let mut pts = [Point::zeros(); 10];
    for (k, place) in input.points.iter().enumerate() {
        let e = Point::from(example[k]);
        pts[k] = match *place {
            Place::Near(d) => {
                e + Point::new(f64::from(d[0]), f64::from(d[1]), f64::from(d[2])) * unit
            }
            Place::Raw(c) => Point::from(c),
            Place::At(..) => e,
        };
    }
    let first = pts;
    for (k, place) in input.points.iter().enumerate() {
        if let Place::At(i, d) = *place {
            let i = usize::from(i) % 20;
            let target = if i < 10 {
                first[i]
            } else {
                hp[Hardpoint::ALL[i - 10]]
            };
            let tiny = 2f64.powi(-20);
            pts[k] = target + Point::new(f64::from(d[0]), f64::from(d[1]), f64::from(d[2])) * tiny;
        }
    }
    let [pr1, pr2, rkp, rka, dm1, dm2, ar1, ar2, arp, ara] = pts;
    let damper_length = input.damper_length.map(|(c, e)| {
        let l = (dm1 - dm2).norm();
        (c.value(0.8 * l), e.value(1.2 * l))
    });
    let actuation = match input.layout {
        Layout::None => None,
        Layout::Rocker(on) => Some(Actuator::Rocker {
            rod_on: on.body(),
            pr1,
            pr2,
            rkp,
            rka,
            dm1,
            dm2,
        }),
        Layout::Direct(on) => Some(Actuator::Direct {
            damper_on: on.body(),
            dm1,
            dm2,
        }),
    }
    .map(|layout| Actuation {
        layout,
        spring_rate: input.spring_rate.value(35.0),
        damper_length,
    });
    let anti_roll_bar = input.bar.map(|b| AntiRollBar {
        link_on: match b.link_on {
            BarOn::Rocker => LinkOn::Rocker,
            BarOn::Lca => LinkOn::Lca,
            BarOn::Uca => LinkOn::Uca,
        },
        ar1,
        ar2,
        arp,
        ara: b.ara.then_some(ara),
        rate: b.rate.value(3.0),
    });
    let mut s = base.clone();
    s.hardpoints = hp;
    s.wheel.vertical_rate = input.tyre_rate.map(|k| k.value(100.0));
    s.vehicle.sprung_mass = input.masses.map(|(m, _)| m.value(65.0));
    s.vehicle.unsprung_mass = input.masses.map(|(_, m)| m.value(11.0));
    s.analysis.travel = input.travel_range.value(30.0);
    s.actuation = actuation;
    s.anti_roll_bar = anti_roll_bar;
    if input.right {
        let m = |p: &Point| Point::new(p.x, -p.y, p.z);
        s.hardpoints = s.hardpoints.map(m);
        s.actuation = s.actuation.map(|a| a.map(m));
        s.anti_roll_bar = s.anti_roll_bar.map(|b| b.map(m));
    }
    s
}

/// A number as TOML writes it (`nan`, `inf`, `1.0`, `1e300`).
fn toml_num(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        let s = format!("{x:?}");
        if s.contains(['.', 'e']) {
            s
        } else {
            format!("{s}.0")
        }
    }
}

fn line_text(l: &Line) -> String {
    const ON: [&str; 6] = ["lca", "uca", "upright", "rocker", "LCA", ""];
    match l {
        Line::Header(a) => if *a { "[actuation]" } else { "[anti_roll_bar]" }.into(),
        Line::On(key, name) => format!(
            "{} = \"{}\"",
            ["rod_on", "damper_on", "link_on"][usize::from(*key) % 3],
            ON[usize::from(*name) % ON.len()]
        ),
        Line::Point(i, c) => format!(
            "{} = [{}, {}, {}]",
            NAMES[usize::from(*i) % 10],
            toml_num(c[0]),
            toml_num(c[1]),
            toml_num(c[2])
        ),
        Line::Rate(spring, x) => format!(
            "{} = {}",
            if *spring { "spring_rate" } else { "rate" },
            toml_num(*x)
        ),
        Line::DamperLength(v) => {
            let v: Vec<String> = v.iter().take(4).map(|&x| toml_num(x)).collect();
            format!("damper_length = [{}]", v.join(", "))
        }
    }
}

/// Applies the edits to the lines of the `[actuation]` and `[anti_roll_bar]` tables: from the
/// first of their headers to the next other table or the end. Without either, lines are added
/// where they would start, before any `[packaging…]` table (whose raw TOML the suspension
/// keeps as it is: a NaN there would make the read-back comparison fail without a defect).
fn edit(text: &str, edits: &[Edit]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let ours = |l: &str| l == "[actuation]" || l == "[anti_roll_bar]";
    let raw = |l: &str| l.starts_with("[packaging") || l.starts_with("[[packaging");
    let first_raw = lines.iter().position(|l| raw(l)).unwrap_or(lines.len());
    let start = lines.iter().position(|l| ours(l)).unwrap_or(first_raw);
    let mut end = if start < lines.len() && ours(&lines[start]) {
        lines[start..]
            .iter()
            .skip(1)
            .position(|l| l.starts_with('[') && !ours(l))
            .map_or(lines.len(), |i| start + 1 + i)
    } else {
        start
    };
    for e in edits.iter().take(8) {
        let region = end - start;
        match e {
            Edit::Drop(i) => {
                if region > 0 {
                    lines.remove(start + usize::from(*i) % region);
                    end -= 1;
                }
            }
            Edit::Add(i, l) => {
                let at = start + usize::from(*i) % (region + 1);
                lines.insert(at, line_text(l));
                end += 1;
            }
        }
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

fn analyse(susp: &Suspension, input: &Input) {
    let analyser = Analyser::new(susp).expect("a suspension that loaded has a corner");
    assert_eq!(
        analyser.ride_model().is_some(),
        susp.actuation.is_some() || susp.anti_roll_bar.is_some(),
        "a ride model without an actuation or bar, or none with one"
    );
    let range = susp.analysis.travel;
    let positions = [
        (0.0, 0.0),
        (-30.0, 0.0),
        (30.0, 0.0),
        (range, 5.0),
        (input.travel, input.steer),
    ];
    for at in [TravelAt::Lca3, TravelAt::WheelCentre] {
        for mode in [Mode::Roll, Mode::Bump] {
            for &(t, s) in &positions {
                if let Ok(p) = analyser.position(t, s, mode, at) {
                    let what = format!("{t} mm ({at}), steer {s}, {mode}");
                    check_position(&what, &p);
                    check_analyser_ride(&what, &analyser, &p);
                }
            }
        }
        if let Some(model) = analyser.ride_model()
            && let Ok(r3) = model.roll3(analyser.corner(), range, at)
        {
            for (i, r) in r3.iter().enumerate() {
                check_ride_values(&format!("ride roll3({range}, {at})[{i}]"), r);
            }
        }
    }
}

fuzz_target!(|input: Input| {
    let built = build(&input);
    let written = built.to_toml_string();
    let text = if input.edits.is_empty() {
        written.clone()
    } else {
        edit(&written, &input.edits)
    };
    let susp = match Suspension::from_toml_str(&text, "fuzz.toml") {
        Ok(s) => s,
        Err(e) => {
            let _ = e.to_string();
            return;
        }
    };
    if input.edits.is_empty() {
        assert_eq!(
            susp, built,
            "the written suspension reads back differently:\n{text}"
        );
    }
    let again = susp.to_toml_string();
    let back = Suspension::from_toml_str(&again, "written.toml")
        .unwrap_or_else(|e| panic!("the written file does not load: {e}\n{again}"));
    assert_eq!(
        back, susp,
        "the written file reads back differently:\n{again}"
    );
    analyse(&susp, &input);
});
