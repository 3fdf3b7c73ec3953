//! `hardpoint report`: a self-contained page with the file's values, checked in a headless
//! browser where one is installed.

mod support;

use std::path::Path;
use std::process::Command;
use support::*;

fn report(dir: &Path, baseline: bool) -> String {
    let out = dir.join("report.html");
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_hardpoint"));
    cmd.arg("report")
        .arg(example_file("suspension.toml"))
        .arg("-o")
        .arg(&out);
    if baseline {
        cmd.arg("--baseline").arg(example_file("front.toml"));
    }
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn the_page_holds_the_hardpoints_characteristics_and_curves_and_nothing_external() {
    let dir = tempfile::tempdir().unwrap();
    let html = report(dir.path(), false);
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.trim_end().ends_with("</body></html>"));
    assert_eq!(
        html.matches("<table>").count(),
        html.matches("</table>").count()
    );
    assert_eq!(
        html.matches("<svg").count(),
        1,
        "one inline SVG with the curves"
    );
    assert!(!html.contains("<?xml"), "the SVG is inlined as an element");
    for external in ["src=", "href=", "<script", "@import", "url("] {
        assert!(!html.contains(external), "self-contained: no {external}");
    }
    assert!(html.contains("<tr><td>LCA3</td><td class=\"l\">lower ball joint</td><td>-2135.00</td><td>-600.00</td><td>-140.00</td></tr>"));
    // The thesis values (crates/characteristics/tests/vulpes_known_answers.rs): camber
    // -2.6529, -1.6726, -0.9786 deg at -30, 0, +30 mm.
    assert!(
        html.contains(
            "<tr><td>camber</td><td>deg</td><td>-2.653</td><td>-1.673</td><td>-0.979</td></tr>"
        ),
        "{html}"
    );
    assert!(html.contains("<td>anti-squat</td>"));
}

#[test]
fn a_baseline_is_set_beside_the_design() {
    let dir = tempfile::tempdir().unwrap();
    let html = report(dir.path(), true);
    assert!(html.contains("Baseline: VulpesR front (example)"));
    // The front corner is the rear one moved forward by the wheelbase, 1530 mm.
    assert!(html.contains("<tr><td>LCA1</td><td class=\"l\">lower control arm, front inner pivot</td><td>-2038.67</td><td>-411.71</td><td>-132.32</td><td class=\"delta\">1530.00</td></tr>"), "{html}");
    assert!(html.contains("<th>baseline reference</th><th>change</th>"));
}

#[test]
fn the_page_renders_in_headless_chromium() {
    let Some(browser) = ["chromium", "chromium-browser"].into_iter().find(|b| {
        Command::new(b)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    }) else {
        println!("note: no chromium: the headless rendering check is skipped");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    report(dir.path(), true);
    let png = dir.path().join("page.png");
    let o = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1200,3000",
        ])
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!(
            "file://{}",
            dir.path().join("report.html").display()
        ))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.starts_with(b"\x89PNG"), "a PNG screenshot");
    assert!(
        bytes.len() > 50_000,
        "the page draws tables and curves ({} bytes)",
        bytes.len()
    );
}

#[test]
fn the_page_holds_the_design_check_and_the_loads_of_the_library() {
    let dir = tempfile::tempdir().unwrap();
    let html = report(dir.path(), false);
    let susp = hardpoint_kinematics::Suspension::load(example_file("suspension.toml")).unwrap();
    // The design check: every item, the failing ones first, with the library's worst values.
    let check = hardpoint_packaging::Packaging::new(&susp)
        .unwrap()
        .check()
        .unwrap();
    let section = &html[html.find("<h2>Design check</h2>").unwrap()..];
    let first_pass = section.find(">pass<").unwrap();
    assert!(section.find(">FAIL<").unwrap() < first_pass);
    for i in &check.items {
        let row = format!(
            "<td>{}</td><td class=\"l\">{}</td><td>{:.2}</td>",
            i.check.key(),
            i.parts.join(" – "),
            i.worst
        );
        assert!(section.contains(&row), "{row} missing");
    }
    // The loads: the bump case's rod force and the rod's least safety factor.
    let loads = hardpoint_loads::Loads::new(&susp).unwrap();
    let cases = loads.cases().to_vec();
    let results = loads.solve_all(&cases).unwrap();
    let section = &html[html.find("<h2>Loads</h2>").unwrap()..];
    let rod = hardpoint_loads::Member::ALL
        .into_iter()
        .find(|m| m.key() == "rod")
        .unwrap();
    let bump = results[0].forces.get(rod).unwrap().axial;
    assert!(section.contains(&format!("<tr><td>rod</td><td>{bump:.0}</td>")));
    let least = results
        .iter()
        .filter_map(|r| r.safety.iter().find(|(m, _)| *m == rod)?.1.min())
        .fold(f64::INFINITY, f64::min);
    assert!(section.contains(&format!("<td>{least:.2}</td>")), "{least}");
}
