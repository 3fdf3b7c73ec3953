//! The VulpesR rear corner (thesis Table 8) in roll mode with travel at LCA3, against values
//! reproduced by an independent numerical solver (FS-BMK's single-precision code agrees to
//! ~4e-4).

use hardpoint_characteristics::{Analyser, Characteristics};
use hardpoint_kinematics::{Mode, Suspension, TravelAt};

fn vulpes() -> Suspension {
    Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    ))
    .unwrap()
}

fn positions() -> [Characteristics; 3] {
    let a = Analyser::new(&vulpes()).unwrap();
    [-30.0, 0.0, 30.0].map(|t| {
        a.position(t, 0.0, Mode::Roll, TravelAt::Lca3)
            .unwrap()
            .characteristics
    })
}

#[track_caller]
fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (tolerance {tol})"
    );
}

#[test]
fn travel_dependent_characteristics() {
    let [down, reference, up] = positions();
    type Get = fn(&Characteristics) -> f64;
    let rows: [(&str, Get, [f64; 3]); 4] = [
        (
            "camber",
            |c: &Characteristics| c.camber,
            [-2.6529, -1.6726, -0.9786],
        ),
        ("toe", |c: &Characteristics| c.toe, [-0.0758, 0.0, 0.0469]),
        (
            "half_track_change",
            |c: &Characteristics| c.half_track_change,
            [-4.9331, 0.0, 0.7567],
        ),
        (
            "wheelbase_change",
            |c: &Characteristics| c.wheelbase_change,
            [-0.7701, 0.0, 0.7378],
        ),
    ];
    for (name, get, want) in rows {
        for (c, w) in [down, reference, up].iter().zip(want) {
            close(name, get(c), w, 1e-4);
        }
    }
}

#[test]
fn reference_characteristics() {
    let [_, r, _] = positions();
    close("caster", r.caster, 5.8726, 1e-4);
    close("kingpin", r.kingpin, 7.1653, 1e-4);
    close("caster_trail", r.caster_trail, 21.955, 1e-3);
    close("scrub_radius", r.scrub_radius, 10.3066, 1e-4);
    close(
        "roll_centre_height",
        r.roll_centre_height.unwrap(),
        55.9934,
        1e-4,
    );
    close("anti_drive", r.anti_drive.unwrap(), 13.685, 1e-3);
    close("anti_brake", r.anti_brake.unwrap(), 6.7645, 1e-4);
    close("lca3_free_radius", r.lca3_free_radius, 79.902, 1e-3);
    close("uca3_free_radius", r.uca3_free_radius, 96.589, 1e-3);
    close("tr2_free_radius", r.tr2_free_radius, 81.407, 1e-3);
    close("lca3_wcn_distance", r.lca3_wcn_distance, -22.828, 1e-3);
    close("uca3_wcn_distance", r.uca3_wcn_distance, -39.711, 1e-3);
    close("tr2_wcn_distance", r.tr2_wcn_distance, -38.486, 1e-3);
}
