//! `hardpoint report`: one self-contained HTML page for design reviews — the hardpoints,
//! the characteristics at −T, 0 and +T, the curves as inline SVG, the design check (as
//! `hardpoint check`) and the member loads (as `hardpoint loads`, where the file gives what
//! they need) and, with `--baseline`, the other design beside it. No scripts, no external
//! files; prints to PDF from a browser.

use crate::error::CliError;
use crate::output::{self, fixed};
use crate::{plot, sweep};
use hardpoint_characteristics::curves::{Key, SweepSpec};
use hardpoint_characteristics::{Analyser, Characteristic, Position};
use hardpoint_kinematics::{Hardpoint, Suspension};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `hardpoint report`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Suspension file (TOML).
    pub file: PathBuf,
    /// Another design to compare with (its values beside this one's, its curves overlaid).
    #[arg(long)]
    pub baseline: Option<PathBuf>,
    /// The HTML file to write (atomically).
    #[arg(short, long, visible_alias = "out")]
    pub output: PathBuf,
}

/// The characteristics drawn as curves against travel.
const CURVES: [Characteristic; 6] = [
    Characteristic::Camber,
    Characteristic::Toe,
    Characteristic::Caster,
    Characteristic::Kingpin,
    Characteristic::RollCentreHeight,
    Characteristic::HalfTrackChange,
];

/// One design: its file, contents and three positions.
struct Design {
    file: String,
    susp: Suspension,
    analyser: Analyser,
    positions: [Position; 3],
}

fn design(path: &Path) -> Result<Design, CliError> {
    let file = path.display().to_string();
    let susp = Suspension::load(path)?;
    let analyser = Analyser::new(&susp).map_err(|e| CliError::input(format!("{file}: {e}")))?;
    let (t, mode, at) = (
        susp.analysis.travel,
        susp.analysis.mode,
        susp.analysis.travel_at,
    );
    let pos = |x: f64| {
        analyser
            .position(x, 0.0, mode, at)
            .map_err(|e| CliError::input(format!("{file}: {e}")))
    };
    let positions = [pos(-t)?, pos(0.0)?, pos(t)?];
    Ok(Design {
        file,
        susp,
        analyser,
        positions,
    })
}

/// Text for HTML: `&`, `<`, `>`, `"` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn title(d: &Design) -> String {
    d.susp.name.clone().unwrap_or_else(|| d.file.clone())
}

const STYLE: &str = "body{font-family:DejaVu Sans,Helvetica,Arial,sans-serif;margin:2em;color:#222;max-width:1100px}\
h1{font-size:1.6em;margin-bottom:0.2em}h2{font-size:1.2em;margin-top:1.6em;border-bottom:1px solid #bbb}\
table{border-collapse:collapse;font-size:0.9em}td,th{padding:2px 10px;text-align:right;border-bottom:1px solid #eee}\
td:first-child,th:first-child,.l{text-align:left}th{background:#f0f0f0}.meta{color:#555}\
.delta{color:#a33}svg{max-width:100%;height:auto}@media print{body{margin:0}h2{break-after:avoid}svg{break-inside:avoid}}";

pub fn run(args: Args) -> Result<(), CliError> {
    let main = design(&args.file)?;
    let base = args.baseline.as_deref().map(design).transpose()?;
    let html = page(&main, base.as_ref())?;
    output::write_file(&args.output, html.as_bytes())
}

fn page(d: &Design, base: Option<&Design>) -> Result<String, CliError> {
    let s = &d.susp;
    let a = &s.analysis;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title><style>{STYLE}</style></head><body>\n",
        esc(&title(d))
    );
    let _ = writeln!(h, "<h1>{}</h1>", esc(&title(d)));
    let _ = writeln!(
        h,
        "<p class=\"meta\">{} — {} axle, frame {}, travel ±{} mm at {}, {} mode; hardpoint {}</p>",
        esc(&d.file),
        s.axle,
        s.frame,
        fixed(a.travel, 1),
        a.travel_at,
        a.mode,
        env!("CARGO_PKG_VERSION")
    );
    if let Some(b) = base {
        let _ = writeln!(
            h,
            "<p class=\"meta\">Baseline: {} ({})</p>",
            esc(&title(b)),
            esc(&b.file)
        );
    }

    let _ = writeln!(
        h,
        "<h2>Hardpoints</h2>\n<table><tr><th>point</th><th class=\"l\">what</th><th>x (mm)</th><th>y (mm)</th><th>z (mm)</th>{}</tr>",
        if base.is_some() {
            "<th>moved from baseline (mm)</th>"
        } else {
            ""
        }
    );
    for h_ in Hardpoint::ALL {
        let p = s.hardpoints[h_];
        let _ = write!(
            h,
            "<tr><td>{h_}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td>{}</td>",
            h_.description(),
            fixed(p.x, 2),
            fixed(p.y, 2),
            fixed(p.z, 2)
        );
        if let Some(b) = base {
            let moved = (p - b.susp.hardpoints[h_]).norm();
            let class = if moved > 0.005 {
                " class=\"delta\""
            } else {
                ""
            };
            let _ = write!(h, "<td{class}>{}</td>", fixed(moved, 2));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");

    let t = a.travel;
    let _ = write!(
        h,
        "<h2>Characteristics</h2>\n<table><tr><th>characteristic</th><th>unit</th><th>{} mm</th><th>reference</th><th>+{} mm</th>",
        fixed(-t, 1),
        fixed(t, 1)
    );
    if base.is_some() {
        h.push_str("<th>baseline reference</th><th>change</th>");
    }
    h.push_str("</tr>\n");
    let cell = |x: Option<f64>| x.map_or("—".to_string(), |v| fixed(v, 3));
    for c in Characteristic::ALL {
        let v: Vec<Option<f64>> = d
            .positions
            .iter()
            .map(|p| p.characteristics.get(c))
            .collect();
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>",
            esc(c.label(s.axle)),
            esc(c.unit()),
            cell(v[0]),
            cell(v[1]),
            cell(v[2])
        );
        if let Some(b) = base {
            let bv = b.positions[1].characteristics.get(c);
            let change = v[1].zip(bv).map(|(x, y)| x - y);
            let class = if change.is_some_and(|c| c.abs() >= 0.0005) {
                " class=\"delta\""
            } else {
                ""
            };
            let _ = write!(h, "<td>{}</td><td{class}>{}</td>", cell(bv), cell(change));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");

    let travels: Vec<f64> = (0..=40).map(|i| -t + t / 20.0 * f64::from(i)).collect();
    let spec = SweepSpec::new(travels, vec![0.0], a.mode, a.travel_at);
    let grids: Vec<_> = std::iter::once(d)
        .chain(base)
        .map(|x| (title(x), sweep::solve(&x.analyser, &spec)))
        .collect();
    let inputs: Vec<plot::Input> = grids
        .iter()
        .map(|(name, grid)| plot::Input {
            name: name.clone(),
            grid,
        })
        .collect();
    let keys: Vec<Key> = CURVES.iter().map(|c| Key::Characteristic(*c)).collect();
    let svg = plot::svg(&plot::Plot {
        keys: &keys,
        axle: s.axle,
        travel_at: a.travel_at,
        size: None,
        inputs: &inputs,
    })?;
    let _ = writeln!(
        h,
        "<h2>Curves over ±{} mm of travel</h2>\n{}",
        fixed(t, 1),
        strip_xml_declaration(&svg)
    );
    design_check(&mut h, s);
    loads(&mut h, s);
    h.push_str("</body></html>\n");
    Ok(h)
}

/// The packaging check's items, failing ones first, as `hardpoint check` gives them.
fn design_check(h: &mut String, s: &Suspension) {
    let _ = writeln!(h, "<h2>Design check</h2>");
    let report = match hardpoint_packaging::Packaging::new(s).and_then(|p| p.check()) {
        Ok(r) => r,
        Err(e) => {
            let _ = writeln!(
                h,
                "<p>The check cannot be made: {}</p>",
                esc(&e.to_string())
            );
            return;
        }
    };
    let failing = report.items.iter().filter(|i| !i.pass).count();
    let _ = writeln!(
        h,
        "<p class=\"meta\">{} items over the travel × rack grid, {failing} failing (deg for misalignment, mm otherwise; clearances pass at or above their limit, the rest at or below).</p>",
        report.items.len()
    );
    let _ = writeln!(
        h,
        "<table><tr><th>check</th><th class=\"l\">parts</th><th>worst</th><th>limit</th><th>result</th><th>travel (mm)</th><th>steer (mm)</th></tr>"
    );
    let mut items: Vec<_> = report.items.iter().collect();
    items.sort_by_key(|i| i.pass);
    for i in items {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td class=\"l\">{}</td><td>{}</td><td>{}</td><td{}>{}</td><td>{}</td><td>{}</td></tr>",
            i.check.key(),
            esc(&i.parts.join(" – ")),
            fixed(i.worst, 2),
            fixed(i.limit, 1),
            if i.pass { "" } else { " class=\"delta\"" },
            if i.pass { "pass" } else { "FAIL" },
            fixed(i.at.travel, 1),
            fixed(i.at.steer, 1)
        );
    }
    h.push_str("</table>\n");
}

/// The member forces of every load case and the smallest safety factor per member, where the
/// file gives the load cases or the sprung mass the default cases need.
fn loads(h: &mut String, s: &Suspension) {
    use hardpoint_loads::{Loads, Member, TARGET_FACTOR};
    let _ = writeln!(h, "<h2>Loads</h2>");
    let solved = Loads::new(s).and_then(|l| {
        let cases = l.cases().to_vec();
        l.solve_all(&cases).map(|r| (cases, r))
    });
    let (cases, results) = match solved {
        Ok(c) => c,
        Err(e) => {
            let _ = writeln!(h, "<p>No loads: {}</p>", esc(&e.to_string()));
            return;
        }
    };
    let _ = writeln!(
        h,
        "<p class=\"meta\">Axial force of each member (N, + tension) per load case, and the smallest safety factor (yield, Euler buckling or a given rated load of the end bearing; target {}).</p>",
        fixed(TARGET_FACTOR, 1)
    );
    let _ = write!(h, "<table><tr><th>member</th>");
    for c in &cases {
        let _ = write!(h, "<th>{}</th>", esc(&c.name));
    }
    let _ = writeln!(h, "<th>least factor</th><th class=\"l\">in</th></tr>");
    for m in Member::ALL {
        if results.iter().all(|r| r.forces.get(m).is_none()) {
            continue;
        }
        let _ = write!(h, "<tr><td>{}</td>", m.key());
        for r in &results {
            let f = r.forces.get(m).map_or("—".into(), |f| fixed(f.axial, 0));
            let _ = write!(h, "<td>{f}</td>");
        }
        let worst = cases
            .iter()
            .zip(&results)
            .filter_map(|(c, r)| {
                let f = r.safety.iter().find(|(k, _)| *k == m)?.1.min()?;
                Some((f, c.name.as_str()))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match worst {
            Some((f, name)) => {
                let class = if f < TARGET_FACTOR {
                    " class=\"delta\""
                } else {
                    ""
                };
                let _ = writeln!(
                    h,
                    "<td{class}>{}</td><td class=\"l\">{}</td></tr>",
                    fixed(f, 2),
                    esc(name)
                );
            }
            None => {
                let _ = writeln!(h, "<td>—</td><td></td></tr>");
            }
        }
    }
    h.push_str("</table>\n");
}

/// An SVG document as an element to inline in HTML (without an `<?xml …?>` line).
fn strip_xml_declaration(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}
