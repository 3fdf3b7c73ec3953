//! `hardpoint-gui [FILE] [--screenshot OUT.png] [--view analysis|curves|optimise|loads|car]
//! [--size WxH] [--optimise SECONDS]`: the desktop app, or with `--screenshot` a headless picture
//! of it. The arguments are [`hardpoint_gui::args::Args`]. A car file opens in the Car view,
//! with the bundled example in the corner views.

use clap::Parser;
use eframe::egui;
use hardpoint_gui::args::Args;
use hardpoint_gui::car::is_car_path;
use hardpoint_gui::chrome::Level;
use hardpoint_gui::document::{Document, RecentFiles};
use hardpoint_gui::{HardpointApp, View};
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = match Args::try_parse() {
        Ok(a) => a,
        Err(e) => {
            // Help and version go to stdout with exit 0; usage errors exit 2.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let headless = args.screenshot.is_some();
    let recent = if headless {
        RecentFiles::default()
    } else {
        RecentFiles::load_default()
    };
    let mut startup_error = None;
    let car = args.file.as_deref().filter(|f| is_car_path(f));
    let doc = match &args.file {
        None => Document::example(),
        Some(_) if car.is_some() => Document::example(),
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
    if let Some(f) = car {
        match app.open_car(f) {
            Ok(()) => {}
            Err(e) if headless => {
                eprintln!("hardpoint-gui: {e}");
                return ExitCode::from(2);
            }
            Err(e) => startup_error = Some(e),
        }
    }
    let first = if car.is_some() {
        View::Car
    } else {
        View::Analysis
    };
    app.view_state_mut().set_view(args.view.unwrap_or(first));
    if let Some(t) = args.optimise {
        let o = app.jobs_mut().optimise_mut();
        o.time_s = t;
        o.run_on_start = true;
        app.view_state_mut().set_view(View::Optimise);
    }
    if let (Some(f), None) = (&args.file, &startup_error)
        && !headless
        && let Err(e) = app.workspace_mut().remember(f)
    {
        app.chrome_mut().message(Level::Warning, e);
    }
    if let Some(e) = startup_error {
        app.chrome_mut().message(
            Level::Error,
            format!("{e} — showing the bundled example instead"),
        );
    }

    if let Some(out) = args.screenshot {
        return match hardpoint_gui::screenshot::write(app, args.size.points().into(), &out) {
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
            .with_inner_size(args.size.points())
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
