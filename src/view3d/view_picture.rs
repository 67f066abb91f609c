//! A picture of the 3D view (the volume view's PNG export): the part of a screenshot of the window
//! (egui's `ViewportCommand::Screenshot`, natively and in the browser) under the view,
//! encoded as PNG.

use egui::{ColorImage, Rect};

/// The pixels of `image` (a screenshot at `pixels_per_point`) inside `rect` (points), as an
/// 8-bit RGBA PNG.
pub fn png_of(image: &ColorImage, rect: Rect, pixels_per_point: f32) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let clamp = |x: f32, max: usize| (x * pixels_per_point).round().clamp(0.0, max as f32) as usize;
    let (x0, x1) = (clamp(rect.left(), w), clamp(rect.right(), w));
    let (y0, y1) = (clamp(rect.top(), h), clamp(rect.bottom(), h));
    if x1 <= x0 || y1 <= y0 {
        return Err("the 3D view is not on the screenshot".to_owned());
    }
    let (cw, ch) = (x1 - x0, y1 - y0);
    let mut rgba = Vec::with_capacity(cw * ch * 4);
    for y in y0..y1 {
        for p in &image.pixels[y * w + x0..y * w + x1] {
            rgba.extend_from_slice(&p.to_srgba_unmultiplied());
        }
    }
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, cw as u32, ch as u32);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(&rgba).map_err(|e| e.to_string())?;
    }
    Ok(out)
}

/// A PNG of the view asked for and not yet saved: the view's rectangle last frame (what the
/// PNG crops) and the screenshot, once it arrives in a later frame's events.
#[derive(Debug, Default)]
pub struct PendingPicture {
    /// The 3D view's rectangle last frame.
    pub view_rect: Option<Rect>,
    shot: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<ColorImage>>>>,
}

impl PendingPicture {
    /// Asks egui for a screenshot of the window; it arrives in a later frame.
    pub fn request(&self, ctx: &egui::Context) {
        let slot = self.shot.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
    }

    /// The PNG of the view, once the screenshot has arrived (or why there is none).
    pub fn take_png(&self, pixels_per_point: f32) -> Option<Result<Vec<u8>, String>> {
        let image = self.shot.lock().ok().and_then(|mut s| s.take())?;
        let rect = self.view_rect.unwrap_or(Rect::NOTHING);
        Some(png_of(&image, rect, pixels_per_point))
    }
}
