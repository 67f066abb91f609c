//! `ftarm volume --plot`: the multi-slice figure of a 3-D grid — its z-layers (all when there
//! are at most 16, else 16 evenly spaced) as small x–y heatmaps, each titled with its z in
//! metres, one row of tiles per quantity that ran (reachable, fault tolerant global and
//! local; Figs. 5, 6, 8 stacked), under one colour bar from 0 to 100 % of π².

use std::fmt::Write as _;

use ftarm::analysis::slice::SliceQuantity;
use ftarm::analysis::volume::VolumeResult;

use crate::svg::escape;

/// Most layers drawn.
pub const MAX_LAYERS: usize = 16;
/// Edge of a tile's square, px.
const TILE: f64 = 96.0;
/// Gap between tiles, px.
const GAP: f64 = 14.0;
/// Height of a tile's title, px.
const TITLE: f64 = 16.0;
/// Left margin (row labels), px.
const LEFT: f64 = 140.0;
/// Top margin (figure title), px.
const TOP: f64 = 44.0;
/// Width of the colour bar column, px.
const BAR: f64 = 90.0;

/// The layers drawn: every z index when there are at most [`MAX_LAYERS`], else
/// [`MAX_LAYERS`] evenly spaced from the bottom to the top layer.
pub fn layer_indices(n: usize) -> Vec<usize> {
    if n <= MAX_LAYERS {
        return (0..n).collect();
    }
    (0..MAX_LAYERS)
        .map(|i| ((i * (n - 1)) as f64 / (MAX_LAYERS - 1) as f64).round() as usize)
        .collect()
}

/// The colour of `pct` % (light grey at 0 to dark red at 100, as `svg::heat_scatter`).
fn colour(pct: f64) -> String {
    let f = (pct / 100.0).clamp(0.0, 1.0);
    format!(
        "rgb({},{},{})",
        (230.0 - 90.0 * f) as u8,
        (230.0 - 230.0 * f) as u8,
        (230.0 - 230.0 * f) as u8
    )
}

/// One tile: layer `k` of quantity `q` with its top-left corner at (`x`, `y`).
fn tile(s: &mut String, res: &VolumeResult, q: SliceQuantity, k: usize, (x, y): (f64, f64)) {
    let n = res.resolution as f64;
    let px = TILE / n;
    let _ = writeln!(
        s,
        r#"<g class="tile"><text x="{}" y="{}" text-anchor="middle">z = {:+.2} m</text>"#,
        x + TILE / 2.0,
        y + TITLE - 4.0,
        res.centre[2] + res.layer_z(k)
    );
    let y0 = y + TITLE;
    let filled = res.filled(q);
    for (c, v) in res.cells.iter().zip(filled) {
        if c.index[2] != k {
            continue;
        }
        let Some((pct, _)) = v else { continue };
        // x to the right, y up.
        let cx = x + c.index[0] as f64 * px;
        let cy = y0 + TILE - (c.index[1] as f64 + 1.0) * px;
        let _ = writeln!(
            s,
            r#"<rect x="{cx:.2}" y="{cy:.2}" width="{:.2}" height="{:.2}" fill="{}"/>"#,
            px + 0.05,
            px + 0.05,
            colour(pct)
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{x}" y="{y0}" width="{TILE}" height="{TILE}" fill="none" stroke="black"/></g>"#
    );
}

/// The colour bar, 0–100 % of π², with its top-left corner at (`x`, `y`) and `h` px tall.
fn colour_bar(s: &mut String, x: f64, y: f64, h: f64) {
    let steps = 20;
    for i in 0..steps {
        let f = f64::from(i) / f64::from(steps);
        let _ = writeln!(
            s,
            r#"<rect x="{x}" y="{:.2}" width="16" height="{:.2}" fill="{}"/>"#,
            y + h - (f + 0.05) * h,
            h / f64::from(steps) + 0.05,
            colour(100.0 * (f + 0.025))
        );
    }
    let _ = writeln!(
        s,
        r#"<rect x="{x}" y="{y}" width="16" height="{h}" fill="none" stroke="black"/>"#
    );
    for pct in [0, 50, 100] {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{:.1}">{pct} %</text>"#,
            x + 22.0,
            y + h - f64::from(pct) / 100.0 * h + 4.0
        );
    }
    let _ = writeln!(s, r#"<text x="{x}" y="{}">% of π²</text>"#, y + h + 16.0);
}

/// The figure: the layers of [`layer_indices`], one row per quantity of `quantities`.
pub fn layers(res: &VolumeResult, quantities: &[SliceQuantity]) -> String {
    let ks = layer_indices(res.resolution);
    let row_h = TITLE + TILE + GAP;
    let w = LEFT + ks.len() as f64 * (TILE + GAP) + BAR;
    let h = TOP + quantities.len().max(1) as f64 * row_h + 30.0;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11"><rect width="100%" height="100%" fill="white"/>"#
    );
    let n = res.resolution;
    let _ = writeln!(
        s,
        r#"<text x="{}" y="22" text-anchor="middle" font-size="14">{}</text>"#,
        w / 2.0,
        escape(&format!(
            "orientation volume, % of π², on the z-layers of a {n}×{n}×{n} grid (x right, y up, \
             R_max {:.2} m, M = {}, K > {})",
            res.radius, res.orientations, res.threshold
        ))
    );
    for (row, &q) in quantities.iter().enumerate() {
        let y = TOP + row as f64 * row_h;
        let _ = writeln!(
            s,
            r#"<text x="8" y="{}">{}</text>"#,
            y + TITLE + TILE / 2.0,
            escape(q.label())
        );
        for (col, &k) in ks.iter().enumerate() {
            tile(&mut s, res, q, k, (LEFT + col as f64 * (TILE + GAP), y));
        }
    }
    colour_bar(
        &mut s,
        w - BAR + 10.0,
        TOP + TITLE,
        (quantities.len().max(1) as f64 * row_h - GAP - TITLE).max(TILE),
    );
    s.push_str("</svg>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_are_all_or_sixteen_evenly_spaced() {
        assert_eq!(layer_indices(6), vec![0, 1, 2, 3, 4, 5]);
        assert_eq!(layer_indices(16).len(), 16);
        let l = layer_indices(64);
        assert_eq!(l.len(), 16);
        assert_eq!((l[0], l[15]), (0, 63));
        assert!(l.windows(2).all(|w| w[1] > w[0] && w[1] - w[0] <= 5));
    }
}
