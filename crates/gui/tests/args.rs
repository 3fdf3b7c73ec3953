//! The command line of `hardpoint-gui`: `--name value` and `--name=value` alike, as in the
//! `hardpoint` CLI; usage errors name the argument and exit with 2; help and version exit 0.

use clap::Parser;
use clap::error::ErrorKind;
use hardpoint_gui::View;
use hardpoint_gui::args::{Args, Size};
use std::path::PathBuf;
use std::process::{Command, Output};

fn parse(args: &[&str]) -> Result<Args, clap::Error> {
    Args::try_parse_from(std::iter::once("hardpoint-gui").chain(args.iter().copied()))
}

#[test]
fn equals_and_space_forms_give_the_same_arguments() {
    let expected = Args {
        file: Some(PathBuf::from("car.toml")),
        screenshot: Some(PathBuf::from("OUT.png")),
        view: Some(View::Curves),
        size: Size {
            width: 1600,
            height: 1000,
        },
        optimise: Some(4.0),
    };
    let equals = parse(&[
        "--size=1600x1000",
        "--screenshot=OUT.png",
        "--view=curves",
        "--optimise=4",
        "car.toml",
    ])
    .unwrap();
    let spaced = parse(&[
        "car.toml",
        "--size",
        "1600x1000",
        "--screenshot",
        "OUT.png",
        "--view",
        "curves",
        "--optimise",
        "4",
    ])
    .unwrap();
    assert_eq!(equals, expected);
    assert_eq!(spaced, expected);
}

#[test]
fn defaults_without_arguments() {
    let a = parse(&[]).unwrap();
    assert_eq!(a.file, None);
    assert_eq!(a.screenshot, None);
    assert_eq!(a.view, None);
    assert_eq!(a.size.points(), [1600.0, 1000.0]);
    assert_eq!(a.optimise, None);
}

#[test]
fn views_and_sizes_in_the_accepted_spellings() {
    for (s, v) in [
        ("analysis", View::Analysis),
        ("Curves", View::Curves),
        ("optimise", View::Optimise),
        ("optimize", View::Optimise),
        ("Loads", View::Loads),
        ("car", View::Car),
    ] {
        assert_eq!(parse(&["--view", s]).unwrap().view, Some(v), "{s}");
    }
    for s in ["800x600", "800X600", "800×600", " 800 x 600 "] {
        let size = parse(&["--size", s]).unwrap().size;
        assert_eq!((size.width, size.height), (800, 600), "{s}");
    }
    assert_eq!(parse(&["--optimise=0.5"]).unwrap().optimise, Some(0.5));
    // Any time `hardpoint optimize --time` takes.
    for t in [0.01, 7200.0, 1e9] {
        let arg = format!("--optimise={t}");
        assert_eq!(parse(&[&arg]).unwrap().optimise, Some(t));
    }
}

/// `--optimise` takes a time by the rule of `hardpoint optimize --time` and the Optimise view,
/// and refuses one with the library's message.
#[test]
fn the_optimise_time_has_the_library_rule() {
    for t in [0.0, -3.0, f64::NAN] {
        let rule = hardpoint_optim::MultiStart::time_limit_secs(t)
            .unwrap_err()
            .to_string();
        let e = parse(&[&format!("--optimise={t}")]).unwrap_err();
        assert!(e.to_string().contains(&rule), "{t}: {e}");
    }
}

#[test]
fn bad_values_are_refused_with_a_message_naming_the_argument() {
    for (args, says) in [
        (
            &["--size=10x10"][..],
            "width and height must be 200 to 8192 pixels",
        ),
        (&["--size", "1600"], "expected WIDTHxHEIGHT"),
        (
            &["--size=wide x 9"],
            "`wide` is not a whole number of pixels",
        ),
        (
            &["--view=nowhere"],
            "expected analysis, curves, optimise, loads or car",
        ),
        (
            &["--optimise=0"],
            "time must be a positive number of seconds, got 0",
        ),
        (
            &["--optimise=-3"],
            "time must be a positive number of seconds, got -3",
        ),
        (
            &["--optimise=inf"],
            "time must be a positive number of seconds, got inf",
        ),
        (
            &["--optimise", "NaN"],
            "time must be a positive number of seconds, got NaN",
        ),
        (
            &["--optimise=1e-12"],
            "time must be a positive number of seconds, got 0.000000000001",
        ),
        (&["--optimise=soon"], "not a number of seconds"),
    ] {
        let e = parse(args).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::ValueValidation, "{args:?}: {e}");
        let text = e.to_string();
        let name = args[0].split('=').next().unwrap();
        assert!(
            text.contains(says) && text.contains(name),
            "{args:?}: {text}"
        );
    }
}

#[test]
fn unknown_options_missing_values_and_a_second_file_are_usage_errors() {
    for (args, kind) in [
        (&["--colour=red"][..], ErrorKind::UnknownArgument),
        (&["--view"], ErrorKind::InvalidValue),
        (&["a.toml", "b.toml"], ErrorKind::UnknownArgument),
    ] {
        let e = parse(args).unwrap_err();
        assert_eq!(e.kind(), kind, "{args:?}: {e}");
        assert!(e.use_stderr(), "{args:?}");
    }
    for (args, kind) in [
        (&["--help"][..], ErrorKind::DisplayHelp),
        (&["-h"], ErrorKind::DisplayHelp),
        (&["--version"], ErrorKind::DisplayVersion),
    ] {
        let e = parse(args).unwrap_err();
        assert_eq!(e.kind(), kind, "{args:?}");
        assert!(!e.use_stderr(), "{args:?}");
    }
}

fn gui(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hardpoint-gui"))
        .args(args)
        .output()
        .expect("run hardpoint-gui")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The binary: none of these needs a display or a graphics adapter.
#[test]
fn the_binary_exits_0_for_help_and_2_for_usage_errors_in_either_form() {
    for args in [&["--help"][..], &["--version"]] {
        let o = gui(args);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", text(&o.stderr));
        assert!(!o.stdout.is_empty(), "{args:?} printed nothing");
    }
    let help = text(&gui(&["--help"]).stdout);
    for option in ["--screenshot", "--view", "--size", "--optimise", "[FILE]"] {
        assert!(help.contains(option), "{option} missing from\n{help}");
    }
    for (args, says) in [
        (
            &["--size=10x10"][..],
            "width and height must be 200 to 8192 pixels",
        ),
        (
            &["--size", "10x10"],
            "width and height must be 200 to 8192 pixels",
        ),
        (
            &["--view=nowhere"],
            "expected analysis, curves, optimise, loads or car",
        ),
        (
            &["--optimise=0"],
            "time must be a positive number of seconds, got 0",
        ),
        (&["--frobnicate"], "--frobnicate"),
    ] {
        let o = gui(args);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    // A file that does not exist, headless, with `=` forms: the file's error, exit 2.
    let missing = std::env::temp_dir().join("hardpoint-gui-args-test-missing.toml");
    let out = std::env::temp_dir().join("hardpoint-gui-args-test.png");
    let o = gui(&[
        missing.to_str().unwrap(),
        &format!("--screenshot={}", out.display()),
        "--view=curves",
        "--size=640x480",
    ]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("hardpoint-gui-args-test-missing.toml"),
        "{err}"
    );
    assert!(!out.exists(), "{} was written", out.display());
}

/// A car file on the command line is read as a car: headless, a broken one exits 2 with the
/// library's message naming the key (a corner file's reader would name `front` instead).
#[test]
fn a_car_file_on_the_command_line_is_read_as_a_car() {
    let examples = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vulpes-r");
    let dir = std::env::temp_dir().join(format!("hardpoint-gui-args-car-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["front.toml", "suspension.toml"] {
        std::fs::copy(examples.join(f), dir.join(f)).unwrap();
    }
    let car = dir.join("car.toml");
    let broken = std::fs::read_to_string(examples.join("car.toml"))
        .unwrap()
        .replace("rack_ratio = 90.0", "rack_ratio = 0.0");
    std::fs::write(&car, broken).unwrap();
    let out = dir.join("car.png");
    let o = gui(&[
        car.to_str().unwrap(),
        &format!("--screenshot={}", out.display()),
    ]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("steering.rack_ratio"), "{err}");
    assert!(!out.exists(), "{} was written", out.display());
    std::fs::remove_dir_all(&dir).ok();
}
