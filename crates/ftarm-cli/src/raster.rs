//! `--plot FILE.png`: rasterises the very SVG document that `svg.rs` writes for `FILE.svg`
//! (resvg), so the figure has one source. Text uses fonts embedded in the binary (egui's
//! Ubuntu Light, with Hack as the fallback for glyphs it lacks): no system fonts are read, so
//! the PNG is the same on every machine.

use resvg::{tiny_skia, usvg};

/// Device pixels per SVG pixel: a 720 × 420 panel becomes 1440 × 840.
pub const SCALE: f32 = 2.0;

/// Loads `data` into `db` and returns the family name of the face it added.
fn load_font(db: &mut usvg::fontdb::Database, data: &'static [u8]) -> Option<String> {
    let before = db.len();
    db.load_font_data(data.to_vec());
    db.faces()
        .nth(before)
        .and_then(|f| f.families.first())
        .map(|(name, _)| name.clone())
}

/// Options whose font database holds only the embedded fonts, with every generic family
/// (`sans-serif`, which the SVG asks for, `serif`, usvg's last resort, and so on) mapped to them.
fn options() -> Result<usvg::Options<'static>, String> {
    let mut opt = usvg::Options::default();
    let db = opt.fontdb_mut();
    let text = load_font(db, epaint_default_fonts::UBUNTU_LIGHT)
        .ok_or("the embedded text font (Ubuntu Light) could not be loaded")?;
    let mono = load_font(db, epaint_default_fonts::HACK_REGULAR).unwrap_or_else(|| text.clone());
    db.set_sans_serif_family(text.as_str());
    db.set_serif_family(text.as_str());
    db.set_cursive_family(text.as_str());
    db.set_fantasy_family(text.as_str());
    db.set_monospace_family(mono);
    opt.font_family = text;
    Ok(opt)
}

/// Renders `svg` at [`SCALE`] times its size and encodes it as PNG.
pub fn svg_to_png(svg: &str) -> Result<Vec<u8>, String> {
    let opt = options()?;
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| format!("the figure's SVG: {e}"))?;
    let size = tree
        .size()
        .to_int_size()
        .scale_by(SCALE)
        .ok_or("the figure has no size")?;
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| format!("cannot allocate {}×{} pixels", size.width(), size.height()))?;
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(SCALE, SCALE),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| format!("PNG encoding failed: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_text_with_the_embedded_font_at_twice_the_size() {
        let svg = crate::svg::line_chart(
            "title",
            "x",
            "y",
            &[crate::svg::Series {
                name: "a".to_owned(),
                points: vec![(0.0, 0.0), (1.0, 1.0)],
            }],
        );
        let png = svg_to_png(&svg).expect("renders");
        let pixmap = tiny_skia::Pixmap::decode_png(&png).expect("decodes");
        assert_eq!((pixmap.width(), pixmap.height()), (1440, 840));
        // The title "title" is centred at x = 310, baseline y = 22 (SVG pixels, font size 14).
        let dark = (16..48)
            .flat_map(|y| (560..680).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                pixmap
                    .pixel(x, y)
                    .is_some_and(|p| u16::from(p.red()) + u16::from(p.green()) < 200)
            })
            .count();
        assert!(dark > 10, "no title text rendered ({dark} dark pixels)");
    }
}
