//! Joint panel: one slider per joint in degrees (with numeric entry, inside the joint's limits
//! or ±360° for joints without limits), labelled θi and the joint's name when it has one (a
//! URDF joint name), and a lock toggle per joint; locked joints are frozen and excluded from
//! the self-motion of eq. 8.

use egui::{RichText, Slider, Ui};

use crate::state::model::ArmModel;
use crate::style::palette;

/// What the user did in the joint panel this frame.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct JointEdits {
    /// The joint whose angle the user changed, if any (0-based).
    pub moved: Option<usize>,
    /// Whether a lock toggle changed.
    pub locks_changed: bool,
    /// Whether a slider is being dragged right now.
    pub dragging: bool,
    /// Where each joint's slider is on screen.
    pub slider_rects: Vec<egui::Rect>,
    /// Where each joint's lock toggle is on screen.
    pub lock_rects: Vec<egui::Rect>,
}

/// Accessible name of joint `i`'s (0-based) slider.
pub fn slider_name(i: usize) -> String {
    format!("joint {} angle", i + 1)
}

/// Accessible name of joint `i`'s (0-based) lock toggle.
pub fn lock_name(i: usize) -> String {
    format!("lock joint {}", i + 1)
}

/// Longest joint name shown beside a slider, in characters (longer ones are cut, with the
/// whole name on hover).
pub const MAX_NAME_CHARS: usize = 18;

/// The label of joint `i`'s (0-based) slider: `θi`, followed by the joint's name when it has one.
pub fn slider_label(robot: &ftarm::model::robot::Robot, i: usize) -> String {
    match robot.spec().joints.get(i).and_then(|j| j.name.as_deref()) {
        Some(name) if name.chars().count() > MAX_NAME_CHARS => {
            let cut: String = name.chars().take(MAX_NAME_CHARS - 1).collect();
            format!("θ{} {cut}…", i + 1)
        }
        Some(name) => format!("θ{} {name}", i + 1),
        None => format!("θ{}", i + 1),
    }
}

/// A slider value `deg` snapped to the range's end when it is within the display's rounding
/// (0.05°) of it: the slider rounds to 0.1°, so its end would otherwise be 166.0° for a limit
/// of 166.0031° (or even outside the range, −4.0° for −3.9992°).
pub fn snap_to_range(deg: f64, [lo, hi]: [f64; 2]) -> f64 {
    const HALF_STEP: f64 = 0.05 + 1e-9;
    if (deg - hi).abs() <= HALF_STEP {
        hi
    } else if (deg - lo).abs() <= HALF_STEP {
        lo
    } else {
        deg
    }
}

/// Draws the joint sliders and lock toggles; returns what changed.
pub fn show(ui: &mut Ui, model: &mut ArmModel, running: bool) -> JointEdits {
    let mut edits = JointEdits::default();
    let n = model.robot().dof();
    let worst = model.report().worst();
    // Leave room for the lock toggle, the label and the value box so the row never grows
    // the panel (which would widen the slider again on the next frame).
    let mono = egui::TextStyle::Monospace.resolve(ui.style());
    let labels: Vec<String> = (0..n)
        .map(|i| crate::style::shown_text::shown_as(ui, &slider_label(model.robot(), i), &mono))
        .collect();
    let label_chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(2);
    // About 8 points per monospace character beyond the "θi" that the 200 points include.
    let width = (ui.available_width() - 200.0 - 8.0 * label_chars.saturating_sub(3) as f32)
        .clamp(80.0, 600.0);
    let previous = ui.spacing().slider_width;
    ui.spacing_mut().slider_width = width;
    for (i, text) in labels.iter().enumerate() {
        let [lo, hi] = model.range_deg(i);
        let locked = model.locked()[i];
        let shown = model.theta()[i].to_degrees();
        let mut deg = shown;
        ui.horizontal(|ui| {
            let mut lock = locked;
            let icon = if locked { "locked" } else { "free" };
            let lock_resp = ui
                .toggle_value(&mut lock, icon)
                .on_hover_text(if locked {
                    "locked: frozen and excluded from self-motion (click to unlock)"
                } else {
                    "free (click to lock this joint)"
                })
                .accessible_name(lock_name(i));
            edits.lock_rects.push(lock_resp.rect);
            if lock_resp.changed() {
                model.set_locked(i, lock);
                edits.locks_changed = true;
            }
            let mut label = RichText::new(text.as_str()).monospace();
            if i == worst {
                label = label.color(palette::WORST);
            }
            if locked {
                label = label.color(palette::LOCKED_TEXT);
            }
            let name = crate::style::shown_text::shown(ui, &model.robot().joint_name(i));
            // A column as wide as the longest label keeps the sliders aligned.
            let size = egui::vec2(8.0 * label_chars as f32, ui.spacing().interact_size.y);
            ui.allocate_ui_with_layout(
                size,
                egui::Layout::left_to_right(egui::Align::Center),
                |ui| ui.label(label).on_hover_text(name),
            );
            let resp = ui
                .add_enabled(
                    !locked,
                    Slider::new(&mut deg, lo..=hi)
                        .suffix("°")
                        .fixed_decimals(1)
                        .drag_value_speed(0.5)
                        .smart_aim(false)
                        .clamping(egui::SliderClamping::Edits),
                )
                .accessible_name(slider_name(i));
            edits.slider_rects.push(resp.rect);
            if resp.dragged() {
                edits.dragging = true;
            }
            // The slider may round-trip θ through degrees (250° ↦ 250.00000000000003°):
            // only a real change counts as the user moving the joint.
            let deg = snap_to_range(deg, [lo, hi]);
            if resp.changed() && deg.is_finite() && (deg - shown).abs() > 1e-9 {
                model.set_joint_deg(i, deg);
                edits.moved = Some(i);
            }
        });
    }
    ui.spacing_mut().slider_width = previous;
    if running && edits.dragging {
        ui.label(RichText::new("Dragging a slider takes over from the self-motion.").italics());
    }
    edits
}
