//! Text that comes from files (robot and joint names, a robot's source, the messages that quote
//! a file) as the UI shows it: every character the app's built-in font cannot draw is replaced,
//! the core's arrow `→` by `->` and anything else by `?`, so a URDF with, say, CJK link names
//! shows readable text instead of boxes.

use egui::{FontId, Ui};

/// `text` with each character that `drawable` rejects replaced (`→` by `->`, others by `?`);
/// control characters are kept (fonts have no glyphs for them).
pub fn replace_undrawable(text: &str, mut drawable: impl FnMut(char) -> bool) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() || drawable(c) {
            out.push(c);
        } else if c == '→' {
            out.push_str("->");
        } else {
            out.push('?');
        }
    }
    out
}

/// `text` as `ui` can draw it in its proportional font (see [`replace_undrawable`]).
pub fn shown(ui: &Ui, text: &str) -> String {
    shown_as(ui, text, &FontId::proportional(14.0))
}

/// `text` as `ui` can draw it in `font`'s family (see [`replace_undrawable`]).
pub fn shown_as(ui: &Ui, text: &str, font: &FontId) -> String {
    if text.is_ascii() {
        return text.to_owned();
    }
    ui.ctx()
        .fonts_mut(|f| replace_undrawable(text, |c| f.has_glyph(font, c)))
}
