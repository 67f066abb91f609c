//! The length-scale control under the readouts: L, the length by which the linear rows of J
//! are divided ([`ftarm::model::length_scale`]), so that K (eq. 3), the σ's, σave (eq. 6) and
//! the bound (eq. 4) of arms of different sizes compare. 1 m keeps the paper's numbers;
//! *auto* is the arm's characteristic length.

use egui::Ui;

use ftarm::model::length_scale::{MAX_LENGTH_SCALE, MIN_LENGTH_SCALE, auto_length_scale};
use ftarm::model::robot::Robot;

/// Accessible name of the L field (tests set it).
pub const FIELD: &str = "length scale L";
/// Accessible name of the *auto* button.
pub const AUTO: &str = "length scale auto";
/// Accessible name of the *1 m* button.
pub const ONE: &str = "length scale 1 m";

/// The readout text of `robot`'s length scale.
pub fn text(robot: &Robot) -> String {
    format!("L = {} m", fmt_length(robot.length_scale()))
}

fn fmt_length(l: f64) -> String {
    let s = format!("{l:.6}");
    s.trim_end_matches('0').trim_end_matches('.').to_owned()
}

/// Draws the control; returns a new L when the user changed it.
pub fn show(ui: &mut Ui, robot: &Robot) -> Option<f64> {
    let current = robot.length_scale();
    let auto = auto_length_scale(robot);
    let mut value = current;
    let mut chosen = None;
    ui.horizontal_wrapped(|ui| {
        ui.label(text(robot)).on_hover_text(
            "length scale: J's linear rows are divided by L, so K, σ1…σ6, σave and the bound \
             are in units of L (1 m: the paper's numbers; auto: the arm's characteristic length \
             Σ√(a² + d²) + |tool|, to compare arms of different sizes)",
        );
        let field = ui
            .add(
                egui::DragValue::new(&mut value)
                    .range(MIN_LENGTH_SCALE..=MAX_LENGTH_SCALE)
                    .speed(0.01)
                    .max_decimals(6)
                    .suffix(" m"),
            )
            .accessible_name(FIELD);
        if field.changed() && value.is_finite() && value != current {
            chosen = Some(value);
        }
        if ui
            .add_enabled(current != 1.0, egui::Button::new("1 m"))
            .accessible_name(ONE)
            .clicked()
        {
            chosen = Some(1.0);
        }
        if ui
            .add_enabled(
                current != auto,
                egui::Button::new(format!("auto ({} m)", fmt_length(auto))),
            )
            .accessible_name(AUTO)
            .clicked()
        {
            chosen = Some(auto);
        }
    });
    chosen
}
