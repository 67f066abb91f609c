//! Failure chart: a bar of fσm (the smallest singular value of J with column f removed,
//! eq. 2) for every joint f = 1..n, the worst failure F highlighted, a line at
//! K = min_f fσm (eq. 3) and a line at the optimal bound σ·√((n−m)/n) of eq. 4. Each bar is
//! labelled with its joint: the joint number, or the joint's name (a URDF joint name) when the
//! robot has names and they fit under the bars.

use egui::Ui;
use egui_plot::{AxisHints, Bar, BarChart, GridMark, HLine, Legend, Plot};

use crate::style::palette;
use ftarm::model::robot::Robot;
use ftarm::report::ConfigReport;

/// The longest prefix that every name shares, cut back to end at a separator (`_`, `-`, `/`,
/// `.`, ` `) so that `left_s0`, `left_e1` give `left_`, and `panda_joint1` … `panda_joint7`
/// give `panda_`.
fn common_prefix(names: &[String]) -> &str {
    let Some(first) = names.first() else {
        return "";
    };
    let mut len = first.len();
    for n in &names[1..] {
        len = len.min(
            first
                .bytes()
                .zip(n.bytes())
                .take_while(|(a, b)| a == b)
                .count(),
        );
    }
    while !first.is_char_boundary(len) {
        len -= 1;
    }
    let prefix = &first[..len];
    match prefix.rfind(['_', '-', '/', '.', ' ']) {
        Some(i) => &prefix[..=i],
        None => "",
    }
}

/// The bar labels of `robot`: its joint names when every joint has one (the shared prefix
/// dropped when the full names do not `fit`), else the joint numbers 1…n.
pub fn bar_labels(robot: &Robot, fits: impl Fn(&str) -> bool) -> Vec<String> {
    let n = robot.dof();
    let numbers = || (1..=n).map(|i| i.to_string()).collect();
    let named = robot.spec().joints.iter().all(|j| j.name.is_some());
    if !named {
        return numbers();
    }
    let names: Vec<String> = (0..n).map(|i| robot.joint_name(i)).collect();
    if names.iter().all(|s| fits(s)) {
        return names;
    }
    let prefix = common_prefix(&names);
    let short: Vec<String> = names.iter().map(|s| s[prefix.len()..].to_owned()).collect();
    if short.iter().all(|s| !s.is_empty() && fits(s)) {
        short
    } else {
        numbers()
    }
}

/// What the pointer did on the chart this frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ChartResponse {
    /// The failure (0-based) whose bar the pointer is over.
    pub hovered: Option<usize>,
    /// The failure whose bar was clicked.
    pub clicked: Option<usize>,
    /// Each bar's column on screen (its width, the plot's height), for tests and the status.
    pub bars: Vec<egui::Rect>,
}

/// Half the drawn width of a bar, in joint indices.
const HALF_BAR: f64 = 0.35;

/// The bars of `m`, coloured from the worst (`m.k`) to the best failure (`max`), the worst
/// outlined.
fn bars(ui: &Ui, m: &ConfigReport, robot: &Robot, max: f64) -> Vec<Bar> {
    m.sigma_fail
        .iter()
        .enumerate()
        .map(|(f, &s)| {
            let s = if s.is_finite() { s } else { 0.0 };
            let t = palette::rank(s, m.k, max);
            let name = if robot.spec().joints.get(f).is_some_and(|j| j.name.is_some()) {
                let joint = crate::style::shown_text::shown(ui, &robot.joint_name(f));
                format!("joint {} ({joint})", f + 1)
            } else {
                format!("joint {}", f + 1)
            };
            let mut bar = Bar::new((f + 1) as f64, s)
                .width(2.0 * HALF_BAR)
                .name(name)
                .fill(palette::gradient32(t).gamma_multiply(0.85));
            if f == m.worst() {
                bar = bar.stroke(egui::Stroke::new(2.5, egui::Color32::WHITE));
            }
            bar
        })
        .collect()
}

/// Draws the bar chart of fσm, the bars labelled by [`bar_labels`]; says which bar is under
/// the pointer or was clicked.
pub fn show(ui: &mut Ui, m: &ConfigReport, robot: &Robot, height: f32) -> ChartResponse {
    let n = m.sigma_fail.len();
    // Bars sit at 1…n in a range of n + 0.2: each has about this much width (the y axis takes
    // some 50 points).
    let per_bar = (ui.available_width() - 50.0) / (n as f32 + 0.2);
    let font = egui::TextStyle::Body.resolve(ui.style());
    let fits = |s: &str| {
        let w = ui
            .painter()
            .layout_no_wrap(s.to_owned(), font.clone(), egui::Color32::WHITE)
            .size()
            .x;
        w + 6.0 <= per_bar
    };
    let ticks: Vec<String> = bar_labels(robot, fits)
        .iter()
        .map(|l| crate::style::shown_text::shown(ui, l))
        .collect();
    let max = palette::best_failure(m);
    let bars = bars(ui, m, robot, max);
    let chart = BarChart::new("fσm", bars).element_formatter(Box::new(|bar, _| {
        format!("{}: fσm = {:.4}", bar.name, bar.value)
    }));
    let top = max.max(m.bound).max(1e-3) * 1.15;
    let plot = Plot::new("failure_chart")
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
        .custom_x_axes(vec![
            AxisHints::new_x()
                .label("failed joint f")
                // One tick per bar, labelled even when the bars are narrow.
                .label_spacing(1.0..=2.0)
                .formatter(move |mark, _| {
                    let i = mark.value.round();
                    if (mark.value - i).abs() < 1e-9 && i >= 1.0 {
                        ticks.get(i as usize - 1).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                }),
        ])
        .x_grid_spacer(move |_| {
            (1..=n)
                .map(|i| GridMark {
                    value: i as f64,
                    step_size: 1.0,
                })
                .collect()
        })
        .y_axis_label("fσm")
        .show(ui, |plot_ui| {
            let pointer = plot_ui.pointer_coordinate();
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
            pointer
        });
    response(&plot, n)
}

/// Which of the `n` bars of `plot` the pointer is over or clicked, and where they are.
fn response(
    plot: &egui_plot::PlotResponse<Option<egui_plot::PlotPoint>>,
    n: usize,
) -> ChartResponse {
    let bar_at = |x: f64| {
        let i = x.round();
        ((x - i).abs() <= HALF_BAR && i >= 1.0 && i <= n as f64).then(|| i as usize - 1)
    };
    let hovered = plot
        .inner
        .filter(|_| plot.response.hovered())
        .and_then(|p| bar_at(p.x));
    let frame = plot.transform.frame();
    let bars = (1..=n)
        .map(|i| {
            let x0 = plot.transform.position_from_point_x(i as f64 - HALF_BAR);
            let x1 = plot.transform.position_from_point_x(i as f64 + HALF_BAR);
            egui::Rect::from_x_y_ranges(x0..=x1, frame.y_range())
        })
        .collect();
    ChartResponse {
        hovered,
        clicked: hovered.filter(|_| plot.response.clicked()),
        bars,
    }
}
