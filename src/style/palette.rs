//! Colours shared by the 3D view, the failure chart and the panels: a joint's colour runs
//! from red at the worst failure F (fσm = K, eq. 3) to green at the best one.

use egui::Color32;

use ftarm::report::ConfigReport;

/// The worst joint F.
pub const WORST: Color32 = Color32::from_rgb(230, 60, 50);
/// The best joint.
pub const BEST: Color32 = Color32::from_rgb(60, 190, 90);
/// Text of a locked joint.
pub const LOCKED_TEXT: Color32 = Color32::from_rgb(120, 150, 220);
/// A locked joint in the 3D view.
pub const LOCKED: [f32; 3] = [0.42, 0.48, 0.62];
/// Links.
pub const LINK: [f32; 3] = [0.78, 0.78, 0.80];
/// The base.
pub const BASE: [f32; 3] = [0.30, 0.31, 0.34];
/// The design point of the volume view (white).
pub const DESIGN_POINT: [f32; 3] = [0.96, 0.96, 0.98];
/// A ghost arm (a pose along the traced self-motion manifold).
pub const GHOST: [f32; 3] = [0.62, 0.70, 0.86];
/// The ghost arm at the manifold's best K.
pub const GHOST_BEST: [f32; 3] = [0.35, 0.85, 0.45];
/// The K line of the chart.
pub const K_LINE: Color32 = Color32::from_rgb(240, 170, 40);
/// The eq. 4 bound line of the chart.
pub const BOUND_LINE: Color32 = Color32::from_rgb(120, 170, 255);

/// The largest finite fσm (the best failure), 0 when there is none: the green end of
/// [`rank`].
pub fn best_failure(m: &ConfigReport) -> f64 {
    m.sigma_fail
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(0.0_f64, f64::max)
}

/// Position of `value` between the worst (`min`) and best (`max`) failure, in 0..=1.
/// When every failure is alike, all are bad (0) if they are ≈ 0 (a singular arm, K = 0)
/// and all good (1) otherwise.
pub fn rank(value: f64, min: f64, max: f64) -> f32 {
    let span = max - min;
    if !(span.is_finite() && value.is_finite()) {
        return 0.0;
    }
    if span <= 1e-9 {
        return if max.abs() < 1e-9 { 0.0 } else { 1.0 };
    }
    (((value - min) / span).clamp(0.0, 1.0)) as f32
}

/// Red (t = 0) through yellow to green (t = 1), linear RGB in 0..=1.
pub fn gradient(t: f32) -> [f32; 3] {
    let t = t.clamp(0.0, 1.0);
    let (a, b, u) = if t < 0.5 {
        (WORST, Color32::from_rgb(235, 200, 60), t * 2.0)
    } else {
        (Color32::from_rgb(235, 200, 60), BEST, (t - 0.5) * 2.0)
    };
    let mix = |x: u8, y: u8| (f32::from(x) + (f32::from(y) - f32::from(x)) * u) / 255.0;
    [mix(a.r(), b.r()), mix(a.g(), b.g()), mix(a.b(), b.b())]
}

/// [`gradient`] as an egui colour.
pub fn gradient32(t: f32) -> Color32 {
    let [r, g, b] = gradient(t);
    rgb32([r, g, b])
}

/// A 0..=1 RGB triple as an egui colour.
pub fn rgb32(c: [f32; 3]) -> Color32 {
    let q = |x: f32| (x.clamp(0.0, 1.0) * 255.0).round() as u8;
    Color32::from_rgb(q(c[0]), q(c[1]), q(c[2]))
}
