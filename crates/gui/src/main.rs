//! `hardpoint-gui [FILE] [--screenshot OUT.png] [--view analysis|curves|optimise]
//! [--size WxH] [--optimise SECONDS]`: the desktop app, or with `--screenshot` a headless picture of it.

use eframe::egui;
use hardpoint_gui::app::Level;
use hardpoint_gui::document::{Document, RecentFiles};
use hardpoint_gui::{HardpointApp, View};
use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "\
usage: hardpoint-gui [FILE] [--screenshot OUT.png] [--view analysis|curves|optimise] [--size WxH] [--optimise SECONDS]

  FILE              a suspension file (TOML, as read by `hardpoint analyze`); without it the
                    bundled VulpesR example is shown
  --screenshot OUT  render the app headless (no window) after a few frames and write a PNG
  --view V          the view to show first: analysis (default), curves or optimise
  --optimise S      open the Optimise view and run the bundled wide problem for S seconds
  --size WxH        window / picture size in pixels (default 1600x1000)
  -h, --help        this help";

struct Args {
    file: Option<PathBuf>,
    screenshot: Option<PathBuf>,
    view: View,
    size: [f32; 2],
    optimise: Option<f64>,
}

fn parse_args() -> Result<Option<Args>, String> {
    let mut args = Args {
        file: None,
        screenshot: None,
        view: View::Analysis,
        size: [1600.0, 1000.0],
        optimise: None,
    };
    let mut it = std::env::args_os().skip(1);
    while let Some(a) = it.next() {
        let s = a.to_string_lossy().into_owned();
        let mut value = |name: &str| {
            it.next()
                .ok_or_else(|| format!("{name} needs a value"))
                .map(|v| v.to_string_lossy().into_owned())
        };
        match s.as_str() {
            "-h" | "--help" => return Ok(None),
            "--screenshot" => args.screenshot = Some(PathBuf::from(value("--screenshot")?)),
            "--view" => {
                let v = value("--view")?;
                args.view = View::from_key(&v).ok_or_else(|| {
                    format!("unknown view `{v}` (expected analysis, curves or optimise)")
                })?;
            }
            "--optimise" => {
                let v = value("--optimise")?;
                let t: f64 = v
                    .parse()
                    .ok()
                    .filter(|t: &f64| t.is_finite() && *t > 0.0)
                    .ok_or_else(|| format!("--optimise needs seconds > 0, got `{v}`"))?;
                args.optimise = Some(t);
            }
            "--size" => {
                let v = value("--size")?;
                let parsed = v
                    .split_once(['x', 'X'])
                    .and_then(|(w, h)| {
                        Some((w.trim().parse::<u32>().ok()?, h.trim().parse::<u32>().ok()?))
                    })
                    .filter(|&(w, h)| (200..=8192).contains(&w) && (200..=8192).contains(&h));
                let (w, h) = parsed.ok_or_else(|| {
                    format!("--size wants WIDTHxHEIGHT in pixels, 200..8192 each, got `{v}`")
                })?;
                args.size = [w as f32, h as f32];
            }
            flag if flag.starts_with('-') && flag.len() > 1 => {
                return Err(format!("unknown option `{flag}`"));
            }
            _ => {
                if args.file.is_some() {
                    return Err(format!("more than one file given (`{s}`)"));
                }
                args.file = Some(PathBuf::from(a));
            }
        }
    }
    Ok(Some(args))
}

fn main() -> ExitCode {
    let args = match parse_args() {
        Ok(Some(a)) => a,
        Ok(None) => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("hardpoint-gui: {e}\n\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    let headless = args.screenshot.is_some();
    let recent = if headless {
        RecentFiles::default()
    } else {
        RecentFiles::load_default()
    };
    let mut startup_error = None;
    let doc = match &args.file {
        None => Document::example(),
        Some(f) => match Document::open(f) {
            Ok(d) => d,
            Err(e) if headless => {
                eprintln!("hardpoint-gui: {e}");
                return ExitCode::from(2);
            }
            Err(e) => {
                startup_error = Some(e.to_string());
                Document::example()
            }
        },
    };
    let mut app = HardpointApp::new(doc, recent);
    app.view = args.view;
    if let Some(t) = args.optimise {
        app.optim.time_s = t;
        app.optim.run_on_start = true;
        app.view = View::Optimise;
    }
    if let (Some(f), None) = (&args.file, &startup_error)
        && !headless
        && let Err(e) = app.recent.add(f)
    {
        app.message(Level::Warning, e);
    }
    if let Some(e) = startup_error {
        app.message(
            Level::Error,
            format!("{e} — showing the bundled example instead"),
        );
    }

    if let Some(out) = args.screenshot {
        return match hardpoint_gui::screenshot::write(app, args.size.into(), &out) {
            Ok(()) => {
                println!("wrote {}", out.display());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("hardpoint-gui: {e}");
                ExitCode::from(1)
            }
        };
    }

    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size(args.size)
            .with_min_inner_size([900.0, 600.0])
            .with_title("hardpoint"),
        ..Default::default()
    };
    match eframe::run_native("hardpoint", options, Box::new(move |_cc| Ok(Box::new(app)))) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!(
                "hardpoint-gui: cannot open a window: {e}\n(no display? `--screenshot OUT.png` renders without one)"
            );
            ExitCode::from(1)
        }
    }
}
