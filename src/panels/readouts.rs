//! Readouts of the fault measures: K and F (eq. 3), the isotropy I = σ₆/σ₁ (eq. 7), the
//! singular values σ₁…σ₆ of J, σ_ave (eq. 6) and the bound of eq. 4.

use egui::{RichText, Ui};

use crate::state::model::fmt_measure;
use crate::style::palette;
use ftarm::report::ConfigReport;

/// The text of the K readout (tests look for it).
pub fn k_text(m: &ConfigReport) -> String {
    format!("K = {}", fmt_measure(m.k))
}

/// Draws the readouts.
pub fn show(ui: &mut Ui, m: &ConfigReport) {
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new(k_text(m)).strong().color(palette::K_LINE))
            .on_hover_text("K = min over f of fσm: the worst-case fault tolerance (eq. 3)");
        ui.separator();
        ui.label(RichText::new(format!("F = joint {}", m.worst_joint)).color(palette::WORST))
            .on_hover_text("F: the joint whose failure is worst (argmin of fσm)");
        ui.separator();
        ui.label(format!("I = {}", fmt_measure(m.isotropy)))
            .on_hover_text("isotropy I = σ6/σ1 (eq. 7)");
        ui.separator();
        ui.label(format!("σave = {}", fmt_measure(m.sigma_ave)))
            .on_hover_text("mean singular value of J (eq. 6)");
        ui.separator();
        ui.label(
            RichText::new(format!("bound = {}", fmt_measure(m.bound))).color(palette::BOUND_LINE),
        )
        .on_hover_text("optimal K for this σ1: σ·√((n−m)/n) (eq. 4)");
    });
    ui.horizontal_wrapped(|ui| {
        for (i, s) in m.singular_values.iter().enumerate() {
            ui.label(RichText::new(format!("σ{} = {}", i + 1, fmt_measure(*s))).monospace());
        }
    });
}
