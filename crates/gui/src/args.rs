//! The command line of `hardpoint-gui`, with the conventions of the `hardpoint` CLI:
//! `--help`, `--version`, `--name value` or `--name=value`, a positional FILE, and usage
//! errors that name the argument (clap exits with 2 for them).

use crate::View;
use clap::Parser;
use hardpoint_optim::MultiStart;
use std::ops::RangeInclusive;
use std::path::PathBuf;

/// The window or picture sizes `--size` accepts, in pixels, for each of width and height.
pub const SIZE_PIXELS: RangeInclusive<u32> = 200..=8192;

/// hardpoint-gui — edit, see, move and optimise a double-wishbone suspension corner.
#[derive(Parser, Debug, Clone, PartialEq)]
#[command(
    name = "hardpoint-gui",
    version,
    about,
    long_about = None,
    after_help = "Exit codes: 0 success; 2 bad input or usage (the message names the file or argument); 1 no window could be opened or the picture could not be rendered."
)]
pub struct Args {
    /// A suspension file or a car file (TOML, as read by `hardpoint analyze`); without it the
    /// bundled VulpesR example is shown.
    #[arg(value_name = "FILE")]
    pub file: Option<PathBuf>,

    /// Render the app headless (no window) after a few frames and write a PNG.
    #[arg(long, value_name = "OUT.png")]
    pub screenshot: Option<PathBuf>,

    /// The view to show first: analysis, curves, optimise, loads or car [default: car for a
    /// car file, else analysis].
    #[arg(long, value_name = "VIEW", value_parser = parse_view)]
    pub view: Option<View>,

    /// Window or picture size in pixels, WIDTHxHEIGHT, 200 to 8192 each.
    #[arg(long, value_name = "WxH", default_value = "1600x1000", value_parser = parse_size)]
    pub size: Size,

    /// Open the Optimise view and run the bundled wide problem for SECONDS (more than 0, as
    /// `hardpoint optimize --time`).
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub optimise: Option<f64>,
}

/// A window or picture size in pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Size {
    /// The size in egui points (one pixel per point).
    pub fn points(self) -> [f32; 2] {
        [self.width as f32, self.height as f32]
    }
}

/// Parses `--view`: `analysis`, `curves`, `optimise` (also `optimize`), `loads` or `car`, any
/// case.
pub fn parse_view(s: &str) -> Result<View, String> {
    View::from_key(s.trim())
        .ok_or_else(|| "expected analysis, curves, optimise, loads or car".to_string())
}

/// Parses `--size WIDTHxHEIGHT` (`x`, `X` or `×` between the numbers).
pub fn parse_size(s: &str) -> Result<Size, String> {
    let (w, h) = s
        .trim()
        .split_once(['x', 'X', '×'])
        .ok_or_else(|| "expected WIDTHxHEIGHT in pixels, e.g. 1600x1000".to_string())?;
    let px = |v: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{}` is not a whole number of pixels", v.trim()))?;
        if SIZE_PIXELS.contains(&n) {
            Ok(n)
        } else {
            Err(format!(
                "width and height must be {} to {} pixels",
                SIZE_PIXELS.start(),
                SIZE_PIXELS.end()
            ))
        }
    };
    Ok(Size {
        width: px(w)?,
        height: px(h)?,
    })
}

/// Parses `--optimise SECONDS`: a time limit by the rule of the Optimise view and of
/// `hardpoint optimize --time` ([`MultiStart::time_limit_secs`]), with its message.
pub fn parse_seconds(s: &str) -> Result<f64, String> {
    let t: f64 = s
        .trim()
        .parse()
        .map_err(|_| "not a number of seconds".to_string())?;
    MultiStart::time_limit_secs(t).map_err(|e| e.to_string())?;
    Ok(t)
}
