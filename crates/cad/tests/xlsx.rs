//! The export workbook read back with calamine, and imported back.

mod support;

use calamine::{Data, Reader};
use hardpoint_cad::export::{ExportOptions, PoseKind, geometry};
use hardpoint_cad::{CadFrame, ImportOptions, Unit, import_table, xlsx};
use hardpoint_characteristics::{Analyser, Characteristic};
use hardpoint_kinematics::Suspension;
use support::example;

fn workbook(s: &Suspension, opts: &ExportOptions, poses: &[PoseKind]) -> Vec<u8> {
    xlsx::write(s, &geometry(s, poses, opts).unwrap(), opts).unwrap()
}

fn sheet(bytes: &[u8], name: &str) -> calamine::Range<Data> {
    let mut wb =
        calamine::open_workbook_auto_from_rs(std::io::Cursor::new(bytes.to_vec())).unwrap();
    wb.worksheet_range(name).unwrap()
}

fn num(d: &Data) -> Option<f64> {
    match d {
        Data::Float(x) => Some(*x),
        Data::Int(i) => Some(*i as f64),
        Data::Empty => None,
        other => panic!("not a number: {other:?}"),
    }
}

#[test]
fn the_workbook_holds_the_points_characteristics_and_sweep() {
    let s = Suspension::load(example("suspension.toml")).unwrap();
    let opts = ExportOptions {
        frame: CadFrame::Solidworks,
        unit: Unit::In,
        steer: 20.0,
    };
    let bytes = workbook(&s, &opts, &PoseKind::ALL);
    let sets = geometry(&s, &PoseKind::ALL, &opts).unwrap();

    let points = sheet(&bytes, "points");
    let rows: Vec<&[Data]> = points.rows().collect();
    assert_eq!(
        rows[0],
        [
            Data::String("name".into()),
            Data::String("x (in)".into()),
            Data::String("y (in)".into()),
            Data::String("z (in)".into())
        ]
    );
    let all: Vec<_> = sets.iter().flat_map(|s| &s.points).collect();
    assert_eq!(rows.len(), 1 + all.len());
    for (row, p) in rows[1..].iter().zip(all) {
        assert_eq!(row[0], Data::String(p.name.clone()));
        for k in 0..3 {
            assert_eq!(num(&row[k + 1]), Some(p.at[k]), "{} stored exactly", p.name);
        }
    }

    let a = Analyser::new(&s).unwrap();
    let t = s.analysis.travel;
    let (mode, at) = (s.analysis.mode, s.analysis.travel_at);
    let ch = sheet(&bytes, "characteristics");
    let rows: Vec<&[Data]> = ch.rows().collect();
    assert_eq!(rows.len(), 1 + Characteristic::ALL.len());
    for (k, travel) in [-t, 0.0, t].into_iter().enumerate() {
        let p = a.position(travel, 0.0, mode, at).unwrap();
        for (row, c) in rows[1..].iter().zip(Characteristic::ALL) {
            assert_eq!(row[0], Data::String(c.key().into()));
            assert_eq!(row[1], Data::String(c.unit().into()));
            assert_eq!(
                num(&row[k + 2]),
                p.characteristics.get(c),
                "{c:?} at {travel}"
            );
        }
    }

    let sw = sheet(&bytes, "sweep");
    let rows: Vec<&[Data]> = sw.rows().collect();
    assert_eq!(rows.len(), 22);
    let camber = 1 + Characteristic::ALL
        .iter()
        .position(|c| *c == Characteristic::Camber)
        .unwrap();
    for row in &rows[1..] {
        let travel = num(&row[0]).unwrap();
        let p = a.position(travel, 0.0, mode, at).unwrap();
        assert_eq!(
            num(&row[camber]),
            Some(p.characteristics.camber),
            "camber at {travel}"
        );
    }
    assert_eq!(num(&rows[1][0]), Some(-t));
    assert_eq!(num(&rows[21][0]), Some(t));

    // The loads sheet: each case's member forces as hardpoint-loads gives them.
    let loads = hardpoint_loads::Loads::new(&s).unwrap();
    let results = loads.solve_all(loads.cases()).unwrap();
    let ls = sheet(&bytes, "loads");
    let rows: Vec<&[Data]> = ls.rows().collect();
    assert_eq!(rows.len(), 1 + loads.cases().len());
    assert_eq!(rows[0][1], Data::String("LCA_front (N)".into()));
    for ((row, case), res) in rows[1..].iter().zip(loads.cases()).zip(&results) {
        assert_eq!(row[0], Data::String(case.name.clone()));
        for (c, m) in hardpoint_loads::Member::ALL.iter().enumerate() {
            assert_eq!(
                num(&row[c + 1]),
                res.forces.get(*m).map(|f| f.axial),
                "{} {m:?}",
                case.name
            );
        }
    }
}

#[test]
fn the_points_sheet_imports_back_to_the_same_corner() {
    let s = Suspension::load(example("suspension.toml")).unwrap();
    for (frame, unit) in [(CadFrame::Sae, Unit::Mm), (CadFrame::Lotus, Unit::In)] {
        let opts = ExportOptions {
            frame,
            unit,
            steer: 20.0,
        };
        let table = xlsx::read(&workbook(&s, &opts, &[PoseKind::Ride]), None).unwrap();
        assert_eq!(table.unit.unwrap().unit, unit);
        let back = import_table(
            table,
            Some(&s),
            &ImportOptions {
                frame: Some(frame),
                ..Default::default()
            },
        )
        .unwrap();
        for (h, p) in s.hardpoints.iter() {
            assert!((back.suspension.hardpoints[h] - p).norm() <= 1e-9, "{h}");
        }
    }
    // A sheet that is not there is named with the sheets that are.
    let opts = ExportOptions {
        frame: CadFrame::Sae,
        unit: Unit::Mm,
        steer: 20.0,
    };
    let e = xlsx::read(&workbook(&s, &opts, &[PoseKind::Ride]), Some("Hardpoints")).unwrap_err();
    assert_eq!(
        e.to_string(),
        "no sheet named `Hardpoints` (the sheets: points, characteristics, sweep, loads)"
    );
    assert!(
        xlsx::read(b"not a workbook", None)
            .unwrap_err()
            .to_string()
            .starts_with("cannot read the workbook: ")
    );
}
