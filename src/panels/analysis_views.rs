//! Drawings of the analyses' (partial) results: the K and |Δθ| plots of Figs. 4 and 7, the
//! workspace slice as a heatmap of the orientation-volume percentage (Figs. 5, 6 and 8) and
//! the σave table of §III.

use egui::{Color32, Rect, RichText, Sense, Stroke, Ui, pos2, vec2};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points, VLine};

use crate::style::palette;
use ftarm::analysis::design_search::SigmaAveTable;
use ftarm::analysis::slice::{Plane, SliceQuantity, SliceResult};
use ftarm::analysis::trajectory::{Mode, TrajectoryResult};

/// Figs. 4 / 7: K and |Δθ| against the offset from the design point.
pub fn trajectory(ui: &mut Ui, t: &TrajectoryResult) {
    let fig = match t.mode {
        Mode::Global => "Fig. 4 (global: all self-motion manifolds)",
        Mode::Local => "Fig. 7 (local: following the gradient of K from the design configuration)",
    };
    ui.label(format!(
        "{fig}, along {}: {} points; K at the design configuration {:.5}",
        t.axis,
        t.points.len(),
        t.design_k
    ));
    let reach: Vec<[f64; 2]> = t
        .points
        .iter()
        .filter(|p| p.reachable)
        .map(|p| [p.offset, p.k])
        .collect();
    let lost: Vec<[f64; 2]> = t
        .points
        .iter()
        .filter(|p| !p.reachable)
        .map(|p| [p.offset, 0.0])
        .collect();
    if let Some(best) = t.points.iter().max_by(|a, b| a.k.total_cmp(&b.k)) {
        ui.label(format!(
            "max K {:.5} at {:+.2} m along {}; {} of {} points unreachable",
            best.k,
            best.offset,
            t.axis,
            lost.len(),
            t.points.len()
        ));
    }
    let axis = t.axis;
    Plot::new("trajectory_k")
        .height(170.0)
        .legend(Legend::default())
        .include_y(0.0)
        .x_axis_label(format!("offset along {axis} from the design point [m]"))
        .y_axis_label("max K")
        .allow_scroll(false)
        .show(ui, |p| {
            p.line(
                Line::new("max K", PlotPoints::from(reach.clone()))
                    .color(palette::K_LINE)
                    .width(2.0),
            );
            p.points(
                Points::new("max K", PlotPoints::from(reach))
                    .color(palette::K_LINE)
                    .radius(2.0),
            );
            if !lost.is_empty() {
                p.points(
                    Points::new("unreachable", PlotPoints::from(lost))
                        .color(palette::WORST)
                        .radius(2.5),
                );
            }
            p.vline(VLine::new("design point", 0.0).color(Color32::GRAY));
        });
    let dtheta: Vec<[f64; 2]> = t
        .points
        .iter()
        .filter_map(|p| p.delta_theta.map(|d| [p.offset, d]))
        .collect();
    if dtheta.is_empty() {
        ui.label(RichText::new("|Δθ| appears when every point is computed.").small());
        return;
    }
    Plot::new("trajectory_dtheta")
        .height(130.0)
        .include_y(0.0)
        .x_axis_label(format!("offset along {axis} [m]"))
        .y_axis_label("|Δθ| [rad]")
        .allow_scroll(false)
        .show(ui, |p| {
            p.line(
                Line::new("|Δθ|", PlotPoints::from(dtheta))
                    .color(palette::BOUND_LINE)
                    .width(1.5),
            );
        });
}

/// Figs. 5, 6, 8: the slice as a heatmap of `quantity` (% of the orientation volume); cells
/// still estimated from a coarser level are drawn faded.
pub fn slice(ui: &mut Ui, s: &SliceResult, quantity: SliceQuantity) {
    let (_, _, normal) = s.plane.axes();
    let (mean, cells) = s.mean(quantity);
    ui.label(format!(
        "{} plane at {} = {:+.2} m, R_max = {:.2} m, γ = {}: mean over {} finished cells \
         {:.1} % ({})",
        s.plane.label(),
        Plane::axis_name(normal),
        s.offset,
        s.radius,
        s.threshold,
        cells,
        mean,
        quantity.label()
    ));
    let filled = s.filled(quantity);
    let side = ui.available_width().clamp(160.0, 400.0) - 40.0;
    let (rect, response) = ui.allocate_exact_size(vec2(side + 40.0, side + 28.0), Sense::hover());
    let plot = Rect::from_min_size(rect.min + vec2(36.0, 4.0), vec2(side, side));
    let painter = ui.painter_at(rect);
    painter.rect_filled(plot, 0.0, ui.visuals().extreme_bg_color);
    let n = s.resolution;
    let cell = side / n as f32;
    slice_cells(&painter, plot, cell, n, &filled);
    let circle_r = side / 2.0 * (1.0 - (s.offset / s.radius).powi(2)).max(0.0).sqrt() as f32;
    painter.circle_stroke(plot.center(), circle_r, Stroke::new(1.0, Color32::GRAY));
    slice_axes(&painter, plot, ui.visuals().text_color(), s);
    if let Some(pos) = response.hover_pos()
        && plot.contains(pos)
    {
        let c = (((pos.x - plot.min.x) / cell) as usize).min(n - 1);
        let row = (((plot.max.y - pos.y) / cell) as usize).min(n - 1);
        response.on_hover_text(cell_tip(s, &filled, row, c));
    }
    colour_bar(ui);
}

/// The heatmap's cells (`n` × `n` of size `cell`), row r drawn upwards from the bottom.
fn slice_cells(
    painter: &egui::Painter,
    plot: Rect,
    cell: f32,
    n: usize,
    filled: &[Option<(f64, bool)>],
) {
    for (i, v) in filled.iter().enumerate() {
        let Some((p, exact)) = v else { continue };
        let (r, c) = (i / n, i % n);
        // Row r grows with v: drawn upwards.
        let min = pos2(
            plot.min.x + c as f32 * cell,
            plot.max.y - (r + 1) as f32 * cell,
        );
        let color = palette::gradient32((*p / 100.0) as f32);
        let color = if *exact {
            color
        } else {
            color.gamma_multiply(0.45)
        };
        painter.rect_filled(
            Rect::from_min_size(min, vec2(cell + 0.5, cell + 0.5)),
            0.0,
            color,
        );
    }
}

/// The heatmap's axis ticks (±R_max) and axis names.
fn slice_axes(painter: &egui::Painter, plot: Rect, text: Color32, s: &SliceResult) {
    let (a, b, _) = s.plane.axes();
    let font = egui::FontId::proportional(11.0);
    let r = s.radius;
    painter.text(
        pos2(plot.min.x, plot.max.y + 2.0),
        egui::Align2::LEFT_TOP,
        format!("{:.1}", -r),
        font.clone(),
        text,
    );
    painter.text(
        pos2(plot.max.x, plot.max.y + 2.0),
        egui::Align2::RIGHT_TOP,
        format!("{r:.1}"),
        font.clone(),
        text,
    );
    painter.text(
        pos2(plot.center().x, plot.max.y + 2.0),
        egui::Align2::CENTER_TOP,
        format!("{} [m]", Plane::axis_name(a)),
        font.clone(),
        text,
    );
    painter.text(
        pos2(plot.min.x - 4.0, plot.center().y),
        egui::Align2::RIGHT_CENTER,
        format!("{} [m]", Plane::axis_name(b)),
        font.clone(),
        text,
    );
    painter.text(
        pos2(plot.min.x - 4.0, plot.min.y),
        egui::Align2::RIGHT_TOP,
        format!("{r:.1}"),
        font,
        text,
    );
}

/// The hover text of the cell in `row`, column `c`.
fn cell_tip(s: &SliceResult, filled: &[Option<(f64, bool)>], row: usize, c: usize) -> String {
    let (a, b, _) = s.plane.axes();
    let n = s.resolution;
    let sc = &s.cells[row * n + c];
    match filled[row * n + c] {
        Some((p, true)) => format!(
            "{} = {:+.2}, {} = {:+.2} m: {p:.1} % ({} of {} orientations)",
            Plane::axis_name(a),
            sc.u,
            Plane::axis_name(b),
            sc.v,
            sc.evaluated,
            s.orientations
        ),
        Some((p, false)) => format!("estimated {p:.1} % (not computed yet)"),
        None => "outside the ball of radius R_max".to_owned(),
    }
}

fn colour_bar(ui: &mut Ui) {
    ui.horizontal(|ui| {
        ui.label("0 %");
        let (rect, _) = ui.allocate_exact_size(vec2(180.0, 10.0), Sense::hover());
        let steps = 36;
        let w = rect.width() / steps as f32;
        for i in 0..steps {
            let t = i as f32 / (steps - 1) as f32;
            ui.painter().rect_filled(
                Rect::from_min_size(
                    pos2(rect.min.x + i as f32 * w, rect.min.y),
                    vec2(w + 0.5, 10.0),
                ),
                0.0,
                palette::gradient32(t),
            );
        }
        ui.label("100 % of the orientation volume (faded: not computed yet)");
    });
}

/// §III step 1: mean σave ± its standard error for every (a, d7), the row closest to eq. 5
/// highlighted.
pub fn sigma_ave(ui: &mut Ui, t: &SigmaAveTable) {
    ui.label(format!(
        "mean σave (eq. 6) over {} uniform configurations per robot; eq. 5: {:.5}",
        t.configs, t.eq5
    ));
    if let Some(best) = t.rows.get(t.closest) {
        ui.label(
            RichText::new(format!(
                "closest to eq. 5: a = {}, d7 = {:.1} ({:.5} ± {:.5}; the paper chose a = 2, \
                 d7 = 1)",
                best.a, best.d7, best.mean, best.se
            ))
            .color(palette::BEST),
        );
    }
    let mut a_values: Vec<f64> = t.rows.iter().map(|r| r.a).collect();
    a_values.dedup();
    let mut fractions: Vec<f64> = t.rows.iter().map(|r| r.fraction).collect();
    fractions.sort_by(f64::total_cmp);
    fractions.dedup();
    egui::Grid::new("sigma_ave_table")
        .striped(true)
        .num_columns(a_values.len() + 1)
        .show(ui, |ui| {
            ui.strong("d7 / a");
            for a in &a_values {
                ui.strong(format!("a = {a}"));
            }
            ui.end_row();
            for f in &fractions {
                ui.label(format!("{f:.1}"));
                for a in &a_values {
                    if let Some((i, r)) = t
                        .rows
                        .iter()
                        .enumerate()
                        .find(|(_, r)| r.a == *a && r.fraction == *f)
                    {
                        let text = RichText::new(format!("{:.4} ± {:.4}", r.mean, r.se));
                        ui.label(if i == t.closest {
                            text.color(palette::BEST).strong()
                        } else {
                            text
                        });
                    } else {
                        ui.label("");
                    }
                }
                ui.end_row();
            }
        });
}
