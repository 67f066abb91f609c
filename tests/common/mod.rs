//! Pointer input shared by the app's headless tests (egui_kittest).

use egui_kittest::Harness;
use ftarm_app::FtApp;

/// A primary click at `pos` (move, press, release), then three frames.
pub fn click_at(h: &mut Harness<'static, FtApp>, pos: egui::Pos2) {
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::default(),
    };
    h.event(egui::Event::PointerMoved(pos));
    h.event(button(true));
    h.event(button(false));
    h.step();
    h.run_steps(2);
}
