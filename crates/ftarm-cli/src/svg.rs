//! Minimal SVG charts for `--plot` (no plotting dependency): line charts for Figs. 4 and 7 and
//! the design search, and a coloured scatter for workspace slices (Figs. 5, 6, 8). The SVG is
//! the one source of every figure: `--plot FILE.png` rasterises it (see `raster.rs`).

use std::fmt::Write as _;

use ftarm::error::{Error, Result};

const W: f64 = 720.0;
const H: f64 = 420.0;
const L: f64 = 70.0;
const R: f64 = 170.0;
const T: f64 = 40.0;
const B: f64 = 50.0;
const COLOURS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
];

/// One named polyline; `NaN` y values break the line.
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
}

/// `s` with the characters that XML text cannot hold escaped.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Opens an SVG figure of `w` × `h` px on white, with `title` centred at `cx`.
pub fn open(s: &mut String, w: f64, h: f64, cx: f64, title: &str) {
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12"><rect width="100%" height="100%" fill="white"/>"#
    );
    let _ = writeln!(
        s,
        r#"<text x="{cx}" y="22" text-anchor="middle" font-size="14">{}</text>"#,
        escape(title)
    );
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        return (lo - 0.5, hi + 0.5);
    }
    (lo, hi)
}

fn frame(s: &mut String, title: &str, xlabel: &str, ylabel: &str, x: (f64, f64), y: (f64, f64)) {
    open(s, W, H, (L + W - R) / 2.0, title);
    for i in 0..=5 {
        let f = f64::from(i) / 5.0;
        let px = L + f * (W - L - R);
        let py = H - B - f * (H - T - B);
        let xv = x.0 + f * (x.1 - x.0);
        let yv = y.0 + f * (y.1 - y.0);
        let _ = writeln!(
            s,
            r#"<line x1="{px}" y1="{}" x2="{px}" y2="{}" stroke="black"/><text x="{px}" y="{}" text-anchor="middle">{xv:.3}</text>"#,
            H - B,
            H - B + 5.0,
            H - B + 18.0
        );
        let _ = writeln!(
            s,
            r##"<line x1="{}" y1="{py}" x2="{L}" y2="{py}" stroke="black"/><line x1="{L}" y1="{py}" x2="{}" y2="{py}" stroke="#ddd"/><text x="{}" y="{}" text-anchor="end">{yv:.3}</text>"##,
            L - 5.0,
            W - R,
            L - 8.0,
            py + 4.0
        );
    }
    // The frame after the grid, so the light grid lines at the ends do not cover its edges.
    let _ = writeln!(
        s,
        r#"<rect x="{L}" y="{T}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        W - L - R,
        H - T - B
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        (L + W - R) / 2.0,
        H - 12.0,
        escape(xlabel)
    );
    let _ = writeln!(
        s,
        r#"<text x="18" y="{}" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>"#,
        (T + H - B) / 2.0,
        (T + H - B) / 2.0,
        escape(ylabel)
    );
}

/// A line chart.
pub fn line_chart(title: &str, xlabel: &str, ylabel: &str, series: &[Series]) -> String {
    let x = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let y = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let mut s = String::new();
    frame(&mut s, title, xlabel, ylabel, x, y);
    let map = |p: (f64, f64)| {
        (
            L + (p.0 - x.0) / (x.1 - x.0) * (W - L - R),
            H - B - (p.1 - y.0) / (y.1 - y.0) * (H - T - B),
        )
    };
    for (i, ser) in series.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let mut d = String::new();
        let mut pen = false;
        for &p in &ser.points {
            if !p.1.is_finite() {
                pen = false;
                continue;
            }
            let (px, py) = map(p);
            let _ = write!(d, "{}{px:.1},{py:.1} ", if pen { "L" } else { "M" });
            pen = true;
        }
        let _ = writeln!(
            s,
            r#"<path d="{d}" fill="none" stroke="{c}" stroke-width="1.5"/>"#
        );
        let ly = T + 16.0 + 18.0 * i as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{}" y1="{ly}" x2="{}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
            W - R + 10.0,
            W - R + 30.0,
            W - R + 35.0,
            ly + 4.0,
            escape(&ser.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// A scatter of (x, y, value) with value in [0, 100] coloured from light grey to dark red.
pub fn heat_scatter(title: &str, xlabel: &str, ylabel: &str, points: &[(f64, f64, f64)]) -> String {
    let x = range(points.iter().map(|p| p.0));
    let y = range(points.iter().map(|p| p.1));
    let vmax = points.iter().map(|p| p.2).fold(0.0_f64, f64::max).max(1e-9);
    let mut s = String::new();
    frame(&mut s, title, xlabel, ylabel, x, y);
    for &(px, py, v) in points {
        let f = (v / vmax).clamp(0.0, 1.0);
        let (r, g, b) = (
            (230.0 - 90.0 * f) as u8,
            (230.0 - 230.0 * f) as u8,
            (230.0 - 230.0 * f) as u8,
        );
        let cx = L + (px - x.0) / (x.1 - x.0) * (W - L - R);
        let cy = H - B - (py - y.0) / (y.1 - y.0) * (H - T - B);
        let _ = writeln!(
            s,
            r#"<circle cx="{cx:.1}" cy="{cy:.1}" r="3" fill="rgb({r},{g},{b})"/>"#
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}">colour: 0 … {vmax:.1} %</text>"#,
        W - R + 10.0,
        T + 16.0
    );
    s.push_str("</svg>\n");
    s
}

/// Output formats of `--plot`, chosen by the file name's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Svg,
    Png,
}

fn format_of(path: &str) -> Result<Format> {
    let lower = path.to_ascii_lowercase();
    if lower.ends_with(".svg") {
        Ok(Format::Svg)
    } else if lower.ends_with(".png") {
        Ok(Format::Png)
    } else {
        Err(Error::invalid(
            "--plot",
            format!("'{path}': unknown plot format; use a file name ending in .svg or .png"),
        ))
    }
}

fn cannot_write(path: &str, why: impl std::fmt::Display) -> Error {
    Error::invalid("--plot", format!("cannot write '{path}': {why}"))
}

/// Writes the figure `svg` to `path`: as is for `.svg`, rasterised at twice its size for `.png`.
pub fn write_plot(path: &str, svg: &str) -> Result<()> {
    let bytes = match format_of(path)? {
        Format::Svg => svg.as_bytes().to_vec(),
        Format::Png => crate::raster::svg_to_png(svg).map_err(|e| cannot_write(path, e))?,
    };
    ftarm::file::write_atomic("--plot", path, &bytes)
}

/// Stacks SVG documents vertically into one.
pub fn stack(parts: &[String]) -> String {
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{}">"#,
        H * parts.len() as f64
    );
    for (i, p) in parts.iter().enumerate() {
        let inner = p.replacen("<svg ", &format!(r#"<svg y="{}" "#, H * i as f64), 1);
        s.push_str(&inner);
    }
    s.push_str("</svg>\n");
    s
}

/// Fails early (exit code 2, before any computation) when `--plot` names neither an SVG nor a
/// PNG file, or a file in a folder that does not exist.
pub fn check_plot_path(path: Option<&str>) -> Result<()> {
    let Some(p) = path else {
        return Ok(());
    };
    format_of(p)?;
    match std::path::Path::new(p).parent() {
        Some(dir) if !dir.as_os_str().is_empty() && !dir.is_dir() => Err(cannot_write(
            p,
            format!("'{}' is not an existing folder", dir.display()),
        )),
        _ => Ok(()),
    }
}
