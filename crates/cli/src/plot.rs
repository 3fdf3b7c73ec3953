//! Plots of sweeps (`hardpoint sweep --plot`): the chosen characteristics against travel or
//! steer (a corner) or against the swept body motion (a car, [`crate::car::series`]), one chart
//! per key, to SVG or PNG.
//!
//! One line per curve (per steer value in a grid), the reference position marked by a dashed
//! line and a dot, the ends of curves that stop short (a pose that does not assemble) by a
//! cross, and compared suspensions overlaid in their own colours with a legend.

use crate::error::CliError;
use crate::output;
use hardpoint_car::CarKey;
use hardpoint_characteristics::curves::{Grid, Key, Variable};
use hardpoint_characteristics::display;
use hardpoint_kinematics::{Axle, TravelAt};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

/// One suspension to draw.
pub struct Input<'a> {
    /// Legend name.
    pub name: String,
    /// Its sweep.
    pub grid: &'a Grid,
}

/// What to draw.
pub struct Plot<'a> {
    /// One chart per key.
    pub keys: &'a [Key],
    /// For the labels of the anti-features.
    pub axle: Axle,
    /// For the travel axis label.
    pub travel_at: TravelAt,
    /// Pixels; default from [`default_size`].
    pub size: Option<(u32, u32)>,
    /// The main suspension first, then the compared ones.
    pub inputs: &'a [Input<'a>],
}

/// A key of `sweep --plot`: a corner key (for a car: one line per wheel) or a car key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotKey {
    /// A characteristic, derived quantity or ride characteristic (`camber`, `camber_gain`,
    /// `motion_ratio`, …).
    Corner(Key),
    /// A car-level value of a position (`ackermann`, `steering_ratio`, …).
    Car(CarKey),
    /// Both front road-wheel angles in one chart (`road_wheel_angle`).
    RoadWheelAngles,
}

/// The key of both road-wheel angles.
pub const ROAD_WHEEL_ANGLES: &str = "road_wheel_angle";

/// Parses a `--plot` key: a corner key, a car key or `road_wheel_angle`.
pub fn parse_plot_key(s: &str) -> Result<PlotKey, String> {
    match s.parse::<Key>() {
        Ok(k) => Ok(PlotKey::Corner(k)),
        Err(corner) => {
            if let Ok(k) = s.parse::<CarKey>() {
                Ok(PlotKey::Car(k))
            } else if s.trim() == ROAD_WHEEL_ANGLES {
                Ok(PlotKey::RoadWheelAngles)
            } else {
                Err(format!(
                    "{corner}; for a car also {ROAD_WHEEL_ANGLES} (both front wheels), {}",
                    CarKey::ALL.map(|k| k.key()).join(", ")
                ))
            }
        }
    }
}

impl std::fmt::Display for PlotKey {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlotKey::Corner(k) => write!(f, "{k}"),
            PlotKey::Car(k) => write!(f, "{k}"),
            PlotKey::RoadWheelAngles => f.write_str(ROAD_WHEEL_ANGLES),
        }
    }
}

/// The image formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics.
    Png,
}

/// The format of a plot file, from its extension.
pub fn format_of(path: &Path) -> Result<ImageFormat, CliError> {
    match path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .as_deref()
    {
        Some("svg") => Ok(ImageFormat::Svg),
        Some("png") => Ok(ImageFormat::Png),
        _ => Err(CliError::input(format!(
            "--plot-out {}: the plot file must end in .svg or .png",
            path.display()
        ))),
    }
}

/// Parses `--plot-size WIDTHxHEIGHT`.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .trim()
        .split_once(['x', 'X', '×'])
        .ok_or_else(|| format!("`{s}`: expected WIDTHxHEIGHT in pixels, e.g. 1200x800"))?;
    let px = |v: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: `{v}` is not a whole number of pixels"))?;
        if (200..=10_000).contains(&n) {
            Ok(n)
        } else {
            Err(format!("`{s}`: sizes must be 200 to 10000 pixels"))
        }
    };
    Ok((px(w)?, px(h)?))
}

/// Columns of the chart layout.
fn columns(charts: usize) -> usize {
    if charts <= 2 { 1 } else { 2 }
}

/// The default image size: 1000 px wide per column, 560 px per chart row.
pub fn default_size(charts: usize) -> (u32, u32) {
    let cols = columns(charts);
    let rows = charts.max(1).div_ceil(cols);
    (1000 * cols as u32, 560 * rows as u32)
}

const FONT: &str = "sans-serif";

fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are valid TrueType fonts: registering cannot fail.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FONT, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// Renders the plot as an SVG document (for pages that inline it).
pub fn svg(plot: &Plot) -> Result<String, CliError> {
    svg_of(&corner_charts(plot), plot.size)
}

/// Renders the plot to `path` (atomically), as SVG or PNG by its extension.
pub fn render(plot: &Plot, path: &Path) -> Result<(), CliError> {
    render_charts(&corner_charts(plot), plot.size, path)
}

/// Renders charts as an SVG document, `size` pixels (default from [`default_size`]).
pub fn svg_of(charts: &[Chart], size: Option<(u32, u32)>) -> Result<String, CliError> {
    register_fonts();
    let size = size.unwrap_or_else(|| default_size(charts.len()));
    let fail = |e: String| CliError::Internal(format!("drawing a plot: {e}"));
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        draw(&root, charts).map_err(fail)?;
        root.present().map_err(|e| fail(e.to_string()))?;
    }
    Ok(svg)
}

/// Renders charts to `path` (atomically), as SVG or PNG by its extension, `size` pixels
/// (default from [`default_size`]).
pub fn render_charts(
    charts: &[Chart],
    size: Option<(u32, u32)>,
    path: &Path,
) -> Result<(), CliError> {
    let format = format_of(path)?;
    register_fonts();
    let size = size.unwrap_or_else(|| default_size(charts.len()));
    let fail = |e: String| CliError::Internal(format!("drawing {}: {e}", path.display()));
    let bytes = match format {
        ImageFormat::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
                draw(&root, charts).map_err(fail)?;
                root.present().map_err(|e| fail(e.to_string()))?;
            }
            svg.into_bytes()
        }
        ImageFormat::Png => {
            let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                draw(&root, charts).map_err(fail)?;
                root.present().map_err(|e| fail(e.to_string()))?;
            }
            encode_png(&rgb, size).map_err(fail)?
        }
    };
    output::write_file(path, &bytes)
}

fn encode_png(rgb: &[u8], (w, h): (u32, u32)) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(rgb).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// Base colours of the suspensions (main first).
const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 100, 180),
    RGBColor(214, 60, 30),
    RGBColor(30, 140, 60),
    RGBColor(140, 80, 180),
    RGBColor(150, 100, 40),
    RGBColor(0, 150, 160),
];

/// Colour of curve `j` of `n` of suspension `i` (of `inputs`).
pub fn colour(i: usize, inputs: usize, j: usize, n: usize) -> RGBColor {
    let t = if n > 1 {
        j as f64 / (n - 1) as f64
    } else {
        0.5
    };
    if inputs == 1 && n > 1 {
        // One suspension, a grid: blue (most negative) through purple to red (most positive).
        let stops = [
            (40.0, 70.0, 200.0),
            (130.0, 50.0, 150.0),
            (215.0, 45.0, 30.0),
        ];
        let (a, b, u) = if t < 0.5 {
            (stops[0], stops[1], t * 2.0)
        } else {
            (stops[1], stops[2], (t - 0.5) * 2.0)
        };
        let mix = |x: f64, y: f64| (x + (y - x) * u).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    } else {
        let RGBColor(r, g, b) = PALETTE[i % PALETTE.len()];
        // Grids of compared suspensions: the suspension's hue, darker to lighter with steer.
        let light = if n > 1 { 0.55 * t } else { 0.0 };
        let mix = |c: u8| (f64::from(c) + (255.0 - f64::from(c)) * light).round() as u8;
        RGBColor(mix(r), mix(g), mix(b))
    }
}

fn axis_label(along: Variable, at: TravelAt) -> String {
    match (along, at) {
        (Variable::Travel, TravelAt::WheelCentre) => "wheel-centre travel (mm, bump +)".into(),
        (Variable::Travel, TravelAt::Lca3) => "travel at LCA3 (mm, bump +)".into(),
        (Variable::Steer, _) => "rack displacement (mm, + towards the right)".into(),
    }
}

/// The number of labels plotters aims for on each axis (its default, set explicitly on the
/// mesh so that [`tick_step`] finds the ticks the mesh draws).
const LABELS: usize = 11;

/// The step between the labelled ticks plotters draws on an axis from `lo` to `hi`.
fn tick_step(lo: f64, hi: f64) -> f64 {
    let ticks = RangedCoordf64::from(lo..hi).key_points(LABELS);
    match ticks[..] {
        [a, b, ..] => b - a,
        _ => (hi - lo).abs(),
    }
}

/// The index of the curve whose fixed value is nearest 0.
fn central(grid: &Grid) -> usize {
    (0..grid.curves.len())
        .min_by(|&a, &b| {
            grid.curves[a]
                .fixed
                .abs()
                .total_cmp(&grid.curves[b].fixed.abs())
        })
        .unwrap_or(0)
}

/// Whether a curve gets its own legend entry (one suspension: a few steer values of a grid).
fn labelled(j: usize, n: usize, centre: usize) -> bool {
    n <= 7 || j == 0 || j + 1 == n || j == centre
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, charts: &[Chart]) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let n = charts.len().max(1);
    let cols = columns(n);
    let rows = n.div_ceil(cols);
    let areas = root.split_evenly((rows, cols));
    for (area, chart) in areas.iter().zip(charts) {
        draw_chart(area, chart)?;
    }
    Ok(())
}

/// The legend text of every curve (`None`: no entry of its own).
fn legend_texts(plot: &Plot, along: Variable) -> Vec<Vec<Option<String>>> {
    let inputs = plot.inputs.len();
    plot.inputs
        .iter()
        .map(|inp| {
            let n = inp.grid.curves.len();
            let centre = central(inp.grid);
            inp.grid
                .curves
                .iter()
                .enumerate()
                .map(|(j, curve)| {
                    if inputs > 1 {
                        (j == centre).then(|| {
                            if n > 1 {
                                format!(
                                    "{} ({} {} … {} mm)",
                                    inp.name,
                                    along.other(),
                                    fixed_mm(inp.grid.curves[0].fixed),
                                    fixed_mm(inp.grid.curves[n - 1].fixed)
                                )
                            } else {
                                inp.name.clone()
                            }
                        })
                    } else if n > 1 {
                        labelled(j, n, centre)
                            .then(|| format!("{} {} mm", along.other(), fixed_mm(curve.fixed)))
                    } else {
                        Some(inp.name.clone())
                    }
                })
                .collect()
        })
        .collect()
}

/// The axis title of a key: `camber (deg)`, `toe (+ in, deg)`.
pub fn value_label(label: &str, unit: &str) -> String {
    match label.strip_suffix(')') {
        Some(head) if head.contains('(') => format!("{head}, {unit})"),
        _ => format!("{label} ({unit})"),
    }
}

const END_LABEL: &str = "curve ends: pose does not assemble";

/// One line of a chart.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// The points `(x, y)` in order.
    pub points: Vec<(f64, f64)>,
    /// Its colour.
    pub colour: RGBColor,
    /// Stroke width (px).
    pub width: u32,
    /// Its legend entry (`None`: none of its own).
    pub label: Option<String>,
}

/// A dot on a chart: a line's reference position.
#[derive(Clone, Debug, PartialEq)]
pub struct Mark {
    /// Where.
    pub at: (f64, f64),
    /// The colour of its line.
    pub colour: RGBColor,
    /// Whether it carries the chart's [`Chart::mark_label`] in the legend.
    pub labelled: bool,
}

/// One chart of a plot: the data and labels [`draw_chart`] draws, built from a corner's sweep
/// by [`corner_chart`] or from a car's positions by `crate::car`'s `chart`.
#[derive(Clone, Debug, PartialEq)]
pub struct Chart {
    /// The caption.
    pub title: String,
    /// The x axis title.
    pub x_label: String,
    /// The y axis title.
    pub y_label: String,
    /// The lines, drawn in order.
    pub lines: Vec<Line>,
    /// Ends of lines that stop short (a pose that does not assemble): a cross each.
    pub ends: Vec<(f64, f64)>,
    /// Dots at the lines' reference positions.
    pub marks: Vec<Mark>,
    /// The legend text of the labelled mark.
    pub mark_label: Option<String>,
}

/// The charts of a corner plot: one per key.
pub fn corner_charts(plot: &Plot) -> Vec<Chart> {
    plot.keys.iter().map(|k| corner_chart(plot, *k)).collect()
}

/// The chart of `key` in a corner plot: one line per curve of each suspension.
pub fn corner_chart(plot: &Plot, key: Key) -> Chart {
    let label = key.label(plot.axle);
    let (along, title) = match plot.inputs.first() {
        Some(first) => {
            let along = first.grid.spec.along();
            let mode = first.grid.spec.options.mode;
            (along, format!("{label} vs {along} ({mode} mode)"))
        }
        None => (Variable::Travel, label.to_string()),
    };
    let mut chart = Chart {
        title,
        x_label: axis_label(along, plot.travel_at),
        y_label: value_label(label, key.unit()),
        lines: vec![],
        ends: vec![],
        marks: vec![],
        mark_label: None,
    };
    let Some(first) = plot.inputs.first() else {
        return chart;
    };
    let texts = legend_texts(plot, along);
    let inputs = plot.inputs.len();
    let mut series: Vec<Vec<Vec<(f64, f64)>>> = vec![];
    for (i, inp) in plot.inputs.iter().enumerate() {
        let n = inp.grid.curves.len();
        let centre = central(inp.grid);
        let ser: Vec<Vec<(f64, f64)>> = inp.grid.curves.iter().map(|c| c.series(key)).collect();
        for (j, pts) in ser.iter().enumerate() {
            if pts.is_empty() {
                continue;
            }
            chart.lines.push(Line {
                points: pts.clone(),
                colour: colour(i, inputs, j, n),
                width: if j == centre { 3 } else { 2 },
                label: texts[i][j].clone(),
            });
        }
        series.push(ser);
    }
    // Ends of curves that stop short.
    for (inp, ser) in plot.inputs.iter().zip(&series) {
        for (curve, pts) in inp.grid.curves.iter().zip(ser) {
            for end in &curve.ends {
                let Some(last) = end.last else { continue };
                if let Some(&p) = pts.iter().find(|(x, _)| *x == last) {
                    chart.ends.push(p);
                }
            }
        }
    }
    chart.mark_label = first.grid.reference().map(|r| {
        format!(
            "reference (travel {} mm, steer {} mm)",
            fixed_mm(r.position.travel),
            fixed_mm(r.position.steer)
        )
    });
    for (i, inp) in plot.inputs.iter().enumerate() {
        let Some(r) = inp.grid.reference() else {
            continue;
        };
        let Some(v) = key.of(r) else { continue };
        chart.marks.push(Mark {
            at: (along.of(&r.position), v),
            colour: colour(i, inputs, central(inp.grid), inp.grid.curves.len()),
            labelled: i == 0,
        });
    }
    chart
}

/// Draws one chart: the lines, a dashed line at x = 0, the ends' crosses, the marks and a
/// legend in the corner with no data under it (or above the data, with headroom).
pub fn draw_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let series: Vec<Vec<Vec<(f64, f64)>>> =
        vec![chart.lines.iter().map(|l| l.points.clone()).collect()];
    let pts = || chart.lines.iter().flat_map(|l| &l.points);
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in pts() {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let title = &chart.title;
    if x0 > x1 {
        // Nothing to draw: say so in the chart.
        area.draw(&Text::new(
            format!("{title}: no values (undefined, or no pose assembles)"),
            (40, 40),
            (FONT, 20).into_font(),
        ))
        .map_err(err)?;
        return Ok(());
    }
    if x1 - x0 < 1e-9 {
        x0 -= 1.0;
        x1 += 1.0;
    }
    let span = y1 - y0;
    let pad = if span > 1e-9 * y1.abs().max(y0.abs()).max(1e-9) {
        0.06 * span
    } else {
        (0.05 * y1.abs()).max(1e-3)
    };
    let (y0, mut y1) = (y0 - pad, y1 + pad);

    // The legend entries, to find room for the legend.
    let mut entries: Vec<&str> = chart
        .lines
        .iter()
        .filter_map(|l| l.label.as_deref())
        .collect();
    if !chart.ends.is_empty() {
        entries.push(END_LABEL);
    }
    if let Some(t) = &chart.mark_label {
        entries.push(t);
    }
    let (aw, ah) = area.dim_in_pixel();
    let plot_w = f64::from(aw.saturating_sub(86 + 32).max(100));
    let plot_h = f64::from(ah.saturating_sub(56 + 40 + 32).max(100));
    let chars = entries.iter().map(|e| e.chars().count()).max().unwrap_or(0);
    let box_w = ((chars as f64 * 9.0 + 70.0) / plot_w).min(1.0);
    let box_h = ((entries.len() as f64 * 21.0 + 36.0) / plot_h).min(0.9);
    let (position, headroom) = legend_position(&series, (x0, x1), (y0, y1), (box_w, box_h));
    if headroom {
        // No corner is free: make room above the data.
        y1 = y0 + (y1 - y0) / (1.0 - box_h);
    }
    let (y_step, x_step) = (tick_step(y0, y1), tick_step(x0, x1));

    let mut ctx = ChartBuilder::on(area)
        .caption(title, (FONT, 22, FontStyle::Bold))
        .margin(16)
        .x_label_area_size(56)
        .y_label_area_size(86)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    ctx.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FONT, 16))
        .x_labels(LABELS)
        .y_labels(LABELS)
        .axis_desc_style((FONT, 18))
        .x_label_formatter(&|v| display::tick_label(*v, x_step))
        .y_label_formatter(&|v| display::tick_label(*v, y_step))
        .max_light_lines(1)
        .bold_line_style(RGBColor(205, 205, 205))
        .light_line_style(RGBColor(240, 240, 240))
        .draw()
        .map_err(err)?;

    // The reference position: a dashed line at 0 and a dot on each line that has one.
    let grey = RGBColor(110, 110, 110);
    if x0 <= 0.0 && 0.0 <= x1 {
        ctx.draw_series(DashedLineSeries::new(
            [(0.0, y0), (0.0, y1)],
            8,
            6,
            grey.stroke_width(1),
        ))
        .map_err(err)?;
    }
    for line in &chart.lines {
        let c = line.colour;
        let drawn = ctx
            .draw_series(LineSeries::new(
                line.points.iter().copied(),
                c.stroke_width(line.width),
            ))
            .map_err(err)?;
        if let Some(text) = &line.label {
            drawn
                .label(text)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], c.stroke_width(3)));
        }
    }
    // Ends of lines that stop short.
    let red = RGBColor(200, 0, 0);
    for (k, &p) in chart.ends.iter().enumerate() {
        let s = ctx
            .draw_series(std::iter::once(Cross::new(p, 7, red.stroke_width(3))))
            .map_err(err)?;
        if k == 0 {
            s.label(END_LABEL)
                .legend(move |(x, y)| Cross::new((x + 12, y), 6, red.stroke_width(3)));
        }
    }
    for m in &chart.marks {
        let s = ctx
            .draw_series([
                Circle::new(m.at, 6, BLACK.filled()),
                Circle::new(m.at, 4, m.colour.filled()),
            ])
            .map_err(err)?;
        if m.labelled
            && let Some(t) = &chart.mark_label
        {
            s.label(t)
                .legend(|(x, y)| Circle::new((x + 12, y), 5, BLACK.filled()));
        }
    }
    ctx.configure_series_labels()
        .position(position)
        .margin(10)
        .label_font((FONT, 16))
        .background_style(WHITE.mix(0.92))
        .border_style(RGBColor(150, 150, 150))
        .draw()
        .map_err(err)?;
    Ok(())
}

fn fixed_mm(v: f64) -> String {
    let s = display::fixed(v, 2);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".into()
    } else {
        s.to_string()
    }
}

/// The chart corner for a legend box of `(w, h)` (fractions of the plot): the first corner
/// with no data point under the box, else an upper corner with headroom added above the data
/// (the `bool`).
fn legend_position(
    series: &[Vec<Vec<(f64, f64)>>],
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    (w, h): (f64, f64),
) -> (SeriesLabelPosition, bool) {
    let mut counts = [0usize; 4];
    for &(x, y) in series.iter().flatten().flatten() {
        let u = (x - x0) / (x1 - x0);
        let v = (y - y0) / (y1 - y0);
        let (left, right) = (u <= w + 0.02, u >= 1.0 - w - 0.02);
        let (upper, lower) = (v >= 1.0 - h - 0.03, v <= h + 0.03);
        counts[0] += usize::from(upper && left);
        counts[1] += usize::from(upper && right);
        counts[2] += usize::from(lower && left);
        counts[3] += usize::from(lower && right);
    }
    let corner = |k: usize| match k {
        0 => SeriesLabelPosition::UpperLeft,
        1 => SeriesLabelPosition::UpperRight,
        2 => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::LowerRight,
    };
    match (0..4).find(|&k| counts[k] == 0) {
        Some(k) => (corner(k), false),
        None => (corner(if counts[1] < counts[0] { 1 } else { 0 }), true),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tick labels of an axis from `lo` to `hi`, as the chart writes them.
    fn labels(lo: f64, hi: f64) -> Vec<String> {
        let step = tick_step(lo, hi);
        RangedCoordf64::from(lo..hi)
            .key_points(LABELS)
            .into_iter()
            .map(|v| display::tick_label(v, step))
            .collect()
    }

    /// Consecutive labels differ, none is `-0`, and there are no more decimals than the step
    /// needs (the last digit of some label is not 0).
    fn check(lo: f64, hi: f64) {
        let l = labels(lo, hi);
        assert!(l.len() >= 2, "{lo}..{hi}: {l:?}");
        for t in &l {
            let minus_zero = t
                .strip_prefix('-')
                .is_some_and(|rest| rest.trim_matches(['0', '.']).is_empty());
            assert!(!minus_zero, "{lo}..{hi}: `{t}` in {l:?}");
        }
        for pair in l.windows(2) {
            assert_ne!(pair[0], pair[1], "{lo}..{hi}: repeated label in {l:?}");
        }
        if l.iter().any(|t| t.contains('.')) {
            assert!(
                l.iter().any(|t| t.contains('.') && !t.ends_with('0')),
                "{lo}..{hi}: more decimals than the step needs in {l:?}"
            );
        }
    }

    #[test]
    fn tick_labels_carry_the_decimals_of_their_step() {
        assert_eq!(
            labels(0.0, 0.4),
            [
                "0", "0.05", "0.10", "0.15", "0.20", "0.25", "0.30", "0.35", "0.40"
            ]
        );
        assert_eq!(
            labels(-1.5, 1.5),
            ["-1.5", "-1.0", "-0.5", "0", "0.5", "1.0", "1.5"]
        );
        // An axis of whole steps has no decimals.
        assert_eq!(labels(-0.3, 7.9), ["0", "1", "2", "3", "4", "5", "6", "7"]);
        assert_eq!(
            labels(-33.0, 33.0),
            ["-30", "-20", "-10", "0", "10", "20", "30"]
        );
        // A travel axis of a few hundredths of a millimetre.
        assert_eq!(labels(-0.02, 0.02).len(), 9);
    }

    #[test]
    fn tick_labels_of_small_ranges_are_distinct_and_never_minus_zero() {
        for (lo, hi) in [
            (0.0, 0.4),
            (-1.5, 1.5),
            (-5.3, 1.3),
            (-0.083, 0.052),
            (-2.7, -0.9),
            (-0.02, 0.02),
            (8.0, 57.0),
            (-0.0004, 0.0003),
        ] {
            check(lo, hi);
            // Ranges around it, as padding and headroom change them.
            for k in 1..=40 {
                let f = 1.0 + f64::from(k) * 0.05;
                check(lo * f, hi * f);
                check(lo, hi + (hi - lo) * f64::from(k) * 0.03);
            }
        }
    }
}
