//! Curves and grids: values equal single positions, gradients equal finite differences of
//! single positions, curve ends, the outer-wheel camber check.

use hardpoint_characteristics::curves::{
    Curve, Derived, Key, Options, Quantity, Sample, SweepSpec, Variable, derive,
};
use hardpoint_characteristics::{Analyser, Characteristic, Position};
use hardpoint_kinematics::{Hardpoint, Joint, Mode, PoseError, Suspension, TravelAt};

fn vulpes() -> Suspension {
    Suspension::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/vulpes-r/suspension.toml"
    ))
    .unwrap()
}

fn range(start: f64, stop: f64, step: f64) -> Vec<f64> {
    let n = ((stop - start) / step).round() as i32;
    (0..=n).map(|i| start + step * f64::from(i)).collect()
}

/// The thesis GUI's default grid: 41 × 41.
fn grid_41(mode: Mode, at: TravelAt) -> SweepSpec {
    SweepSpec::new(range(-30.0, 30.0, 1.5), range(-20.0, 20.0, 1.0), mode, at)
}

#[track_caller]
fn close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol * (1.0 + want.abs()),
        "{what}: got {got}, want {want} (tolerance {tol})"
    );
}

fn same_position(got: &Position, want: &Position) {
    assert_eq!((got.travel, got.steer), (want.travel, want.steer));
    for (c, w) in want.characteristics.iter() {
        let g = got.characteristics.get(c);
        match (g, w) {
            (Some(g), Some(w)) => close(c.key(), g, w, 1e-10),
            (g, w) => assert_eq!(g, w, "{c} at {} / {}", got.travel, got.steer),
        }
    }
    for (g, w) in [
        (got.pose.lca3, want.pose.lca3),
        (got.pose.uca3, want.pose.uca3),
        (got.pose.tr2, want.pose.tr2),
        (got.pose.wcn, want.pose.wcn),
        (got.pose.cp, want.pose.cp),
        (got.other.cp, want.other.cp),
    ] {
        assert!((g - w).norm() < 1e-9, "{g} vs {w}");
    }
}

#[test]
fn grid_values_equal_single_positions() {
    let a = Analyser::new(&vulpes()).unwrap();
    for (mode, at) in [
        (Mode::Roll, TravelAt::Lca3),
        (Mode::Bump, TravelAt::WheelCentre),
    ] {
        let spec = grid_41(mode, at);
        let grid = spec.solve(&a);
        assert_eq!(grid.curves.len(), 41);
        assert_eq!(grid.solved(), 41 * 41);
        assert_eq!(grid.ends().count(), 0);
        for (curve, &steer) in grid.curves.iter().zip(&spec.steers) {
            assert_eq!(curve.along, Variable::Travel);
            assert_eq!(curve.fixed, steer);
            for (s, &travel) in curve.samples.iter().zip(&spec.travels) {
                let want = a.position(travel, steer, mode, at).unwrap();
                same_position(&s.position, &want);
            }
        }
    }
}

#[test]
fn a_steer_sweep_is_one_curve_along_the_rack() {
    let a = Analyser::new(&vulpes()).unwrap();
    let spec = SweepSpec::new(
        vec![12.0],
        range(-20.0, 20.0, 2.0),
        Mode::Roll,
        TravelAt::Lca3,
    );
    assert_eq!(spec.along(), Variable::Steer);
    let grid = spec.solve(&a);
    assert_eq!(grid.curves.len(), 1);
    let c = &grid.curves[0];
    assert_eq!(
        (c.along, c.fixed, c.samples.len()),
        (Variable::Steer, 12.0, 21)
    );
    for s in &c.samples {
        let want = a
            .position(12.0, s.position.steer, Mode::Roll, TravelAt::Lca3)
            .unwrap();
        same_position(&s.position, &want);
    }
    let xs: Vec<f64> = c.xs().collect();
    assert_eq!(xs, spec.steers);
}

/// The finite difference of `f` over positions at `x ± d` (a different, finer step than the
/// library's).
fn fd(pos: impl Fn(f64) -> Position, f: impl Fn(&Position) -> f64, x: f64, d: f64) -> f64 {
    (f(&pos(x + d)) - f(&pos(x - d))) / (2.0 * d)
}

fn roll_angle(p: &Position) -> f64 {
    let dz = p.pose.cp.z - p.other.cp.z;
    let dy = p.pose.cp.y + p.other.cp.y;
    dz.atan2(dy).to_degrees()
}

fn check_gradients(a: &Analyser, s: &Sample, mode: Mode, at: TravelAt) {
    let (t, st) = (s.position.travel, s.position.steer);
    let d = 5e-4;
    let by_travel = |x: f64| a.position(x, st, mode, at).unwrap();
    let by_steer = |x: f64| a.position(t, x, mode, at).unwrap();
    let g = &s.derived;
    let tol = 2e-6;
    let cp0 = a.corner().reference_pose().cp.y;
    let what = |q: &str| format!("{q} at travel {t}, steer {st}, {mode}, {at}");
    close(
        &what("camber gain"),
        g.camber_gain.unwrap(),
        fd(by_travel, |p| p.characteristics.camber, t, d),
        tol,
    );
    close(
        &what("bump steer"),
        g.bump_steer.unwrap(),
        fd(by_travel, |p| p.characteristics.toe, t, d),
        tol,
    );
    close(
        &what("roll-centre migration"),
        g.roll_centre_migration.unwrap(),
        fd(
            by_travel,
            |p| p.characteristics.roll_centre_height.unwrap(),
            t,
            d,
        ),
        tol,
    );
    close(
        &what("roll-centre lateral migration"),
        g.roll_centre_lateral_migration.unwrap(),
        fd(
            by_travel,
            |p| p.characteristics.roll_centre_lateral.unwrap(),
            t,
            d,
        ),
        1e-5,
    );
    close(
        &what("half-track rate"),
        g.half_track_rate.unwrap(),
        fd(by_travel, |p| p.characteristics.half_track_change, t, d),
        tol,
    );
    close(
        &what("track rate"),
        g.track_rate.unwrap(),
        fd(
            by_travel,
            |p| (p.pose.cp.y - cp0) + (p.other.cp.y - cp0),
            t,
            d,
        ),
        tol,
    );
    match mode {
        Mode::Roll => {
            let roll_rate = fd(by_travel, roll_angle, t, d);
            close(
                &what("roll camber"),
                g.roll_camber.unwrap(),
                fd(by_travel, |p| p.characteristics.camber, t, d) / roll_rate,
                tol,
            );
            close(
                &what("roll angle"),
                g.roll_angle,
                roll_angle(&s.position),
                1e-12,
            );
        }
        Mode::Bump => {
            assert_eq!(g.roll_camber, None);
            assert_eq!(g.roll_angle, 0.0);
        }
    }
    let toe_rate = fd(by_steer, |p| p.characteristics.toe, st, d);
    close(
        &what("toe per rack"),
        g.toe_per_rack.unwrap(),
        toe_rate,
        tol,
    );
    // Left corner: δ = toe − toe₀.
    close(
        &what("steer angle per rack"),
        g.steer_angle_per_rack.unwrap(),
        toe_rate,
        tol,
    );
    close(
        &what("steering ratio"),
        g.steering_ratio.unwrap(),
        1.0 / toe_rate,
        tol,
    );
}

#[test]
fn gradients_match_a_fine_finite_difference_of_single_positions() {
    let a = Analyser::new(&vulpes()).unwrap();
    for (mode, at) in [
        (Mode::Roll, TravelAt::Lca3),
        (Mode::Roll, TravelAt::WheelCentre),
        (Mode::Bump, TravelAt::Lca3),
        (Mode::Bump, TravelAt::WheelCentre),
    ] {
        let spec = SweepSpec::new(
            range(-30.0, 30.0, 7.5),
            vec![-15.0, -4.0, 0.0, 9.0],
            mode,
            at,
        );
        let grid = spec.solve(&a);
        assert_eq!(grid.solved(), 9 * 4);
        for s in grid.samples() {
            if mode == Mode::Roll && s.position.travel == 0.0 && s.position.steer == 0.0 {
                // The roll centre height has a maximum here: its migration is 0.
                assert!(s.derived.roll_centre_migration.unwrap().abs() < 1e-9);
            }
            check_gradients(&a, s, mode, at);
        }
    }
}

#[test]
fn gradients_are_known_for_vulpes_at_the_reference() {
    let a = Analyser::new(&vulpes()).unwrap();
    let (_, d) = derive(&a, 0.0, 0.0, &Options::new(Mode::Roll, TravelAt::Lca3)).unwrap();
    // Camber −2.6529 / −1.6726 / −0.9786 deg at −30 / 0 / +30 mm: about 0.028 deg/mm.
    close("camber gain", d.camber_gain.unwrap(), 0.028508, 1e-4);
    // Roll camber = 1 + body-camber change per degree of roll.
    let rate = d.camber_gain.unwrap() / d.roll_camber.unwrap();
    assert!(rate > 0.09 && rate < 0.1, "roll rate {rate} deg/mm");
    let (_, db) = derive(&a, 0.0, 0.0, &Options::new(Mode::Bump, TravelAt::Lca3)).unwrap();
    assert_eq!(db.roll_camber, None);
    // The same corner: the camber gain relative to the body is the same in both modes, the
    // ground-frame gain differs by the roll rate.
    close(
        "ground vs body gain",
        db.camber_gain.unwrap() - d.camber_gain.unwrap(),
        -rate,
        1e-6,
    );
}

#[test]
fn gradients_at_the_end_of_the_reach_are_one_sided() {
    let a = Analyser::new(&vulpes()).unwrap();
    let (_, hi) = a.corner().lca3_travel_range();
    let o = Options::new(Mode::Bump, TravelAt::Lca3);
    let h = o.step;
    // Bump mode so that only this wheel limits; just inside the lower arm's reach the pose
    // at +h does not assemble.
    let t = hi - 0.4 * h;
    assert!(a.position(t + h, 0.0, Mode::Bump, TravelAt::Lca3).is_err());
    let (p, d) = derive(&a, t, 0.0, &o).unwrap();
    assert_eq!(p.travel, t);
    let c = |x: f64| {
        a.position(x, 0.0, Mode::Bump, TravelAt::Lca3)
            .unwrap()
            .characteristics
            .camber
    };
    // The documented backward second-order difference.
    let want = (-3.0 * c(t) + 4.0 * c(t - h) - c(t - 2.0 * h)) / (-2.0 * h);
    let gain = d.camber_gain.unwrap();
    close("one-sided camber gain", gain, want, 1e-12);
    // The camber gain grows without bound at the top of the lower arm's arc.
    let (_, mid) = derive(&a, 30.0, 0.0, &o).unwrap();
    assert!(gain.abs() > 10.0 * mid.camber_gain.unwrap().abs(), "{gain}");
    // Past the end, no position and so no gradient.
    assert!(derive(&a, hi + 1.0, 0.0, &o).is_err());
}

fn mod_hardpoints(s: &Suspension, f: impl Fn(&mut [[f64; 3]; 10])) -> Suspension {
    let mut hp = s.hardpoints.to_arrays();
    f(&mut hp);
    let out = s.with_hardpoints(hardpoint_kinematics::Hardpoints::from_arrays(hp));
    Suspension::from_toml_str(&out.to_toml_string(), "modified.toml").unwrap()
}

#[test]
fn curves_end_at_the_first_pose_that_does_not_assemble() {
    let a = Analyser::new(&vulpes()).unwrap();
    let (_, hi) = a.corner().lca3_travel_range();
    let o = Options::new(Mode::Bump, TravelAt::Lca3);
    let travels: Vec<f64> = range(-60.0, 300.0, 20.0);
    let c = Curve::travel(&a, &travels, 0.0, &o);
    let last_ok = travels.iter().copied().rfind(|&t| t <= hi).unwrap();
    assert_eq!(c.samples.last().unwrap().position.travel, last_ok);
    assert_eq!(c.samples.first().unwrap().position.travel, -60.0);
    assert_eq!(c.ends.len(), 1);
    let end = &c.ends[0];
    assert_eq!(end.last, Some(last_ok));
    assert_eq!(end.at, last_ok + 20.0);
    assert!(matches!(
        end.error,
        PoseError::Unreachable {
            joint: Joint::Lca3,
            ..
        }
    ));
    let text = end.to_string();
    assert!(
        text.contains(&format!("the curve ends at travel {last_ok} mm"))
            && text.contains("LCA3 cannot be assembled at travel"),
        "{text}"
    );
    // Every sample is still a valid position.
    for s in &c.samples {
        same_position(
            &s.position,
            &a.position(s.position.travel, 0.0, Mode::Bump, TravelAt::Lca3)
                .unwrap(),
        );
    }

    // A steer range too large for the tie rod ends each curve of a grid on both sides
    // without touching the other values.
    let spec = SweepSpec::new(
        vec![-10.0, 0.0, 10.0],
        range(-200.0, 200.0, 10.0),
        Mode::Roll,
        TravelAt::Lca3,
    );
    let grid = spec.solve(&a);
    assert_eq!(grid.curves.len(), 41);
    let reach: Vec<&Curve> = grid.curves.iter().filter(|c| c.ends.is_empty()).collect();
    assert!(!reach.is_empty(), "small steer values assemble");
    let far = grid.curves.last().unwrap();
    assert_eq!(far.fixed, 200.0);
    assert!(far.samples.is_empty());
    assert_eq!(far.ends.len(), 1);
    assert_eq!(far.ends[0].last, None);
    assert!(
        far.ends[0]
            .to_string()
            .starts_with("no pose of the curve assembles")
    );
    for s in grid.samples() {
        let p = &s.position;
        same_position(
            p,
            &a.position(p.travel, p.steer, Mode::Roll, TravelAt::Lca3)
                .unwrap(),
        );
    }
}

#[test]
fn vulpes_outer_wheel_keeps_negative_camber_on_the_roll_steer_grid() {
    let a = Analyser::new(&vulpes()).unwrap();
    let grid = grid_41(Mode::Roll, TravelAt::Lca3).solve(&a);
    // A negative rack displacement turns the left rear wheel toe-in (into a right turn).
    assert_eq!(grid.into_turn_steer_sign, -1.0);
    let outer = grid.outer_wheel_camber().unwrap();
    assert!(!outer.is_positive());
    // 21 travels ≥ 0 × 21 steers ≤ 0.
    assert_eq!(outer.poses, 21 * 21);
    // The least negative camber is at full bump with the rack centred.
    assert_eq!((outer.max.travel, outer.max.steer), (30.0, 0.0));
    close("max camber", outer.max.camber, -0.9786, 1e-4);
    // Every outer-wheel pose of the grid is at or below it.
    for s in grid.samples() {
        let p = &s.position;
        if p.travel >= 0.0 && p.steer <= 0.0 {
            assert!(p.characteristics.camber <= outer.max.camber);
        }
    }
    // Steered out of the turn (countersteer, not flagged) the wheel leans out.
    assert!(outer.countersteer.unwrap().camber > 0.0);
    // Bump mode has no outer wheel.
    assert!(
        grid_41(Mode::Bump, TravelAt::Lca3)
            .solve(&a)
            .outer_wheel_camber()
            .is_none()
    );
}

#[test]
fn less_static_camber_and_more_roll_is_flagged() {
    // SPN level with WCN: no static camber (VulpesR has −1.67°).
    let s = mod_hardpoints(&vulpes(), |hp| {
        hp[Hardpoint::Spn.index()][2] = hp[Hardpoint::Wcn.index()][2];
    });
    let a = Analyser::new(&s).unwrap();
    let r = a.position(0.0, 0.0, Mode::Roll, TravelAt::Lca3).unwrap();
    assert!(r.characteristics.camber.abs() < 1e-9);
    // More roll: ±40 mm.
    let spec = SweepSpec::new(
        range(-40.0, 40.0, 2.0),
        range(-20.0, 20.0, 1.0),
        Mode::Roll,
        TravelAt::Lca3,
    );
    let grid = spec.solve(&a);
    let outer = grid.outer_wheel_camber().unwrap();
    assert!(outer.is_positive(), "{outer:?}");
    assert_eq!((outer.max.travel, outer.max.steer), (40.0, 0.0));
    assert!(outer.max.camber > 0.5, "{outer:?}");
}

#[test]
fn a_mirrored_corner_gives_the_same_curves_with_the_rack_reversed() {
    let left = vulpes();
    // The right rear corner: SAE y negated.
    let right = {
        let mut hp = left.hardpoints.to_arrays();
        for p in &mut hp {
            p[1] = -p[1];
        }
        let s = left.with_hardpoints(hardpoint_kinematics::Hardpoints::from_arrays(hp));
        Suspension::from_toml_str(&s.to_toml_string(), "right.toml").unwrap()
    };
    let (al, ar) = (
        Analyser::new(&left).unwrap(),
        Analyser::new(&right).unwrap(),
    );
    let steers = range(-10.0, 10.0, 5.0);
    let mirrored: Vec<f64> = steers.iter().map(|s| -s).collect();
    let travels = range(-30.0, 30.0, 15.0);
    let gl = SweepSpec::new(travels.clone(), steers, Mode::Roll, TravelAt::Lca3).solve(&al);
    let gr = SweepSpec::new(travels, mirrored, Mode::Roll, TravelAt::Lca3).solve(&ar);
    assert_eq!(gl.into_turn_steer_sign, -gr.into_turn_steer_sign);
    for (sl, sr) in gl.samples().zip(gr.samples()) {
        let (dl, dr): (&Derived, &Derived) = (&sl.derived, &sr.derived);
        close(
            "camber",
            sr.position.characteristics.camber,
            sl.position.characteristics.camber,
            1e-9,
        );
        close("roll angle", dr.roll_angle, dl.roll_angle, 1e-9);
        close(
            "camber gain",
            dr.camber_gain.unwrap(),
            dl.camber_gain.unwrap(),
            1e-7,
        );
        // Toe is the same; the steer angle (positive to the right) changes sign ...
        close("steer angle", dr.steer_angle, -dl.steer_angle, 1e-9);
        // ... and so does the rack, so their ratio is the same.
        close(
            "steering ratio",
            dr.steering_ratio.unwrap(),
            dl.steering_ratio.unwrap(),
            1e-6,
        );
        close(
            "toe per rack",
            dr.toe_per_rack.unwrap(),
            -dl.toe_per_rack.unwrap(),
            1e-6,
        );
    }
    assert_eq!(
        gl.outer_wheel_camber().unwrap().max.camber,
        gr.outer_wheel_camber().unwrap().max.camber
    );
}

#[test]
fn keys_address_characteristics_and_derived_quantities() {
    let a = Analyser::new(&vulpes()).unwrap();
    let c = Curve::travel(
        &a,
        &[-30.0, 0.0, 30.0],
        0.0,
        &Options::new(Mode::Roll, TravelAt::Lca3),
    );
    let camber = c.series(Key::Characteristic(Characteristic::Camber));
    assert_eq!(camber.len(), 3);
    close("camber at -30", camber[0].1, -2.6529, 1e-4);
    let gain = c.series(Key::Derived(Quantity::CamberGain));
    assert!(
        gain[0].1 > gain[2].1,
        "camber gain falls with bump: {gain:?}"
    );
    for q in Quantity::ALL {
        assert_eq!(q.key().parse::<Quantity>().unwrap(), q);
        assert_eq!(q.key().parse::<Key>().unwrap(), Key::Derived(q));
    }
    assert!(c.reference().unwrap().position.travel == 0.0);
    // Gradients can be switched off.
    let o = Options {
        travel_gradients: false,
        steer_gradients: false,
        ..Options::new(Mode::Roll, TravelAt::Lca3)
    };
    let bare = Curve::travel(&a, &[-30.0, 0.0, 30.0], 0.0, &o);
    assert!(
        bare.samples
            .iter()
            .all(|s| s.derived.camber_gain.is_none() && s.derived.toe_per_rack.is_none())
    );
    assert_eq!(bare.samples[2].position, c.samples[2].position);
}
