//! Failure chart: a bar of fσm (the smallest singular value of J with column f removed,
//! eq. 2) for every joint f = 1..n, the worst failure F highlighted, a line at
//! K = min_f fσm (eq. 3) and a line at the optimal bound σ·√((n−m)/n) of eq. 4.

use egui::Ui;
use egui_plot::{Bar, BarChart, HLine, Legend, Plot};

use super::palette;
use ftarm::reference::measures::FaultMeasures;

/// Draws the bar chart of fσm.
pub fn show(ui: &mut Ui, m: &FaultMeasures, height: f32) {
    let n = m.sigma_fail.len();
    let max = palette::best_failure(m);
    let bars: Vec<Bar> = m
        .sigma_fail
        .iter()
        .enumerate()
        .map(|(f, &s)| {
            let s = if s.is_finite() { s } else { 0.0 };
            let t = palette::rank(s, m.k, max);
            let mut bar = Bar::new((f + 1) as f64, s)
                .width(0.7)
                .name(format!("joint {}", f + 1))
                .fill(palette::gradient32(t).gamma_multiply(0.85));
            if f == m.worst {
                bar = bar.stroke(egui::Stroke::new(2.5, egui::Color32::WHITE));
            }
            bar
        })
        .collect();
    let chart = BarChart::new("fσm", bars).element_formatter(Box::new(|bar, _| {
        format!("{}: fσm = {:.4}", bar.name, bar.value)
    }));
    let top = max.max(m.bound).max(1e-3) * 1.15;
    Plot::new("failure_chart")
        .height(height)
        .legend(Legend::default())
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show_x(false)
        .include_y(0.0)
        .include_y(top)
        .include_x(0.4)
        .include_x(n as f64 + 0.6)
        .x_axis_label("failed joint f")
        .y_axis_label("fσm")
        .x_axis_formatter(|mark, _| {
            if mark.value.fract().abs() < 1e-9 && mark.value >= 1.0 {
                format!("{}", mark.value as usize)
            } else {
                String::new()
            }
        })
        .show(ui, |plot_ui| {
            plot_ui.bar_chart(chart);
            if m.k.is_finite() {
                plot_ui.hline(
                    HLine::new("K (eq. 3)", m.k)
                        .color(palette::K_LINE)
                        .width(1.5),
                );
            }
            if m.bound.is_finite() && m.bound > 0.0 {
                plot_ui.hline(
                    HLine::new("optimal bound (eq. 4)", m.bound)
                        .color(palette::BOUND_LINE)
                        .style(egui_plot::LineStyle::dashed_loose())
                        .width(1.5),
                );
            }
        });
}
