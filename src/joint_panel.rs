//! Joint panel: one slider per joint in degrees (with numeric entry, inside the joint's limits
//! or ±360° for joints without limits) and a lock toggle per joint; locked joints are frozen
//! and excluded from the self-motion of eq. 8.

use egui::{RichText, Slider, Ui};

use super::model::ArmModel;
use super::palette;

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

/// Draws the joint sliders and lock toggles; returns what changed.
pub fn show(ui: &mut Ui, model: &mut ArmModel, running: bool) -> JointEdits {
    let mut edits = JointEdits::default();
    let n = model.robot().dof();
    let worst = model.measures().worst;
    // Leave room for the lock toggle, the label and the value box so the row never grows
    // the panel (which would widen the slider again on the next frame).
    let width = (ui.available_width() - 200.0).clamp(80.0, 600.0);
    let previous = ui.spacing().slider_width;
    ui.spacing_mut().slider_width = width;
    for i in 0..n {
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
            let mut label = RichText::new(format!("θ{}", i + 1)).monospace();
            if i == worst {
                label = label.color(palette::WORST);
            }
            if locked {
                label = label.color(palette::LOCKED_TEXT);
            }
            ui.label(label);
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
