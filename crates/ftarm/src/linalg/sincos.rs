//! sin and cos of eight angles at once, so the DH chain's n `sin_cos` calls vectorise:
//! Cody–Waite reduction by π/2 (three 33-bit parts of π/2, exact products for |n| < 2²⁰)
//! and fdlibm's minimax kernels on [−π/4, π/4] (error below one ulp there). Angles beyond
//! [`REDUCTION_LIMIT`] go to the standard library instead.

use std::f64::consts::FRAC_2_PI as INV_PIO2;

use super::lanes::{F8, LANES};

/// |x| above this (rad) is left to `f64::sin_cos` (the three-part reduction needs |n| < 2²⁰).
pub const REDUCTION_LIMIT: f64 = 1.0e5;

const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_3: f64 = 2.022_266_248_711_166_5e-21;
/// 1.5·2⁵²: adding and subtracting it rounds to the nearest integer (|y| < 2⁵¹).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_007e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_55e-10;
const C1: f64 = 4.166_666_666_666_66e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// `(sin x, cos x)` lane by lane.
#[inline(always)]
pub fn sin_cos(x: F8) -> (F8, F8) {
    if x.0.iter().any(|v| v.is_nan() || v.abs() > REDUCTION_LIMIT) {
        let mut s = [0.0; LANES];
        let mut c = [0.0; LANES];
        for i in 0..LANES {
            (s[i], c[i]) = x.0[i].sin_cos();
        }
        return (F8(s), F8(c));
    }
    let mut s = [0.0; LANES];
    let mut c = [0.0; LANES];
    for i in 0..LANES {
        let v = x.0[i];
        let n = (v * INV_PIO2 + ROUNDER) - ROUNDER;
        let r = ((v - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
        let z = r * r;
        let sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
        let hz = 0.5 * z;
        let w = 1.0 - hz;
        let cr = w
            + (((1.0 - w) - hz)
                + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))));
        // Quadrant q = n mod 4 in {−2, −1, 0, 1, 2} (−1 ≡ 3, −2 ≡ 2).
        let n4 = (n * 0.25 + ROUNDER) - ROUNDER;
        let q = n - 4.0 * n4;
        let swap = q.abs() == 1.0;
        let (a, b) = if swap { (cr, sr) } else { (sr, cr) };
        s[i] = if (-0.5..=1.5).contains(&q) { a } else { -a };
        c[i] = if (-1.5..=0.5).contains(&q) { b } else { -b };
    }
    (F8(s), F8(c))
}

#[cfg(test)]
mod tests {
    use rand::rngs::SmallRng;
    use rand::{Rng as _, SeedableRng as _};

    use super::sin_cos;
    use crate::linalg::lanes::F8;

    #[test]
    fn lane_sin_cos_matches_the_standard_library() {
        let mut rng = SmallRng::seed_from_u64(8);
        let mut worst: f64 = 0.0;
        for i in 0..20_000 {
            let span = [1.0, 4.0, 50.0, 1e3, 9e4][i % 5];
            let x = F8(std::array::from_fn(|_| rng.random_range(-span..span)));
            let (s, c) = sin_cos(x);
            for l in 0..8 {
                let (es, ec) = x.0[l].sin_cos();
                worst = worst.max((s.0[l] - es).abs()).max((c.0[l] - ec).abs());
            }
        }
        assert!(worst < 1e-15 * 1e3_f64.max(1.0), "worst |Δ| = {worst:e}");
        let specials = F8([
            0.0,
            -0.0,
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
            -std::f64::consts::PI,
            1e6,
            f64::NAN,
            3.0,
        ]);
        let (s, c) = sin_cos(specials);
        assert_eq!(s.0[0], 0.0);
        assert!((c.0[3] + 1.0).abs() < 1e-16);
        assert!(s.0[6].is_nan() && c.0[6].is_nan());
        assert!((s.0[5] - 1e6_f64.sin()).abs() < 1e-15);
    }
}
