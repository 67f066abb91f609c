//! ∇K (eqs. 11, 13, 14) and ∇I (eqs. 15–17) on the fast path: the singular triplets come from
//! the Gram matrix ([`super::smallest_singular`]) instead of n + 1 SVDs, and the contraction
//! `Σ_k w_k uᵀ ∂j_k/∂θ_i` is the O(n) prefix/suffix form of
//! [`crate::jacobian_derivative::contract`] on fixed-size arrays.

use super::chain::{ChainEval, Column};
use super::failure::{FailureValues, failure_values, failure_values_from_gram};
use super::fallback::{svd_without, triplet};
use super::lanes::LANES;
use super::smallest_singular::{NO_SKIP, Smallest, smallest_singular};
use super::sym6::{downdate, gram, pack, trace};
use crate::measures::TASK_DIM;
use crate::robot::MAX_JOINTS;

/// σ² below this · tr G: v = Mᵀu/σ would lose accuracy, so the vectors come from the SVD.
pub const VECTOR_RATIO: f64 = 1e-8;

/// The measures the stepper and design searches need, with their gradients (per radian).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FastAnalysis {
    /// fσm, K and F.
    pub failures: FailureValues,
    /// σ₁ = ‖J‖₂; 0 when n < 6 (not needed there).
    pub sigma_max: f64,
    /// σ₆ of J; 0 when n < 6.
    pub sigma_min: f64,
    /// I = σ₆/σ₁ (eq. 7); 0 for n < 6 or J = 0.
    pub isotropy: f64,
    /// ∂K/∂θ_i (eq. 11); zeros when n ≤ 6. Entries `n..` are zero.
    pub grad_k: [f64; MAX_JOINTS],
    /// ∂I/∂θ_i (eq. 17); zeros when n < 6 or J = 0.
    pub grad_i: [f64; MAX_JOINTS],
}

type Triplet = (f64, [f64; 6], [f64; MAX_JOINTS]);

/// `g_i = Σ_k w_k · uᵀ (∂j_k/∂θ_i)` for all i (eq. 13 contracted; see
/// [`crate::jacobian_derivative::contract`] for the derivation).
#[inline]
pub fn contract(eval: &ChainEval, u: &[f64; 6], w: &[f64], out: &mut [f64]) {
    let n = eval.n;
    let ul = [u[0], u[1], u[2]];
    let ua = [u[3], u[4], u[5]];
    let dot = |a: &[f64; 3], b: &[f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut suffix = [0.0; 3];
    for i in (0..n).rev() {
        let (z, p) = (&eval.axes[i], &eval.levers[i]);
        out[i] = dot(z, &suffix);
        let (uz, up) = (dot(&ul, z), dot(&ul, p));
        let zxu = [
            z[1] * ua[2] - z[2] * ua[1],
            z[2] * ua[0] - z[0] * ua[2],
            z[0] * ua[1] - z[1] * ua[0],
        ];
        for r in 0..3 {
            suffix[r] += (p[r] * uz - z[r] * up + zxu[r]) * w[i];
        }
    }
    let mut prefix = [0.0; 3];
    for i in 0..n {
        let (z, p) = (&eval.axes[i], &eval.levers[i]);
        for r in 0..3 {
            prefix[r] += z[r] * w[i];
        }
        out[i] += dot(&ul, z) * dot(p, &prefix) - dot(&ul, p) * dot(z, &prefix);
    }
}

/// v = Mᵀu/‖Mᵀu‖ expanded to n entries (0 at `skip`).
fn right_vector(columns: &[Column], skip: Option<usize>, u: &[f64; 6]) -> [f64; MAX_JOINTS] {
    let mut v = [0.0; MAX_JOINTS];
    let mut norm2 = 0.0;
    for (k, c) in columns.iter().enumerate() {
        if Some(k) != skip {
            let d =
                c[0] * u[0] + c[1] * u[1] + c[2] * u[2] + c[3] * u[3] + c[4] * u[4] + c[5] * u[5];
            v[k] = d;
            norm2 += d * d;
        }
    }
    let inv = 1.0 / norm2.sqrt();
    for x in &mut v {
        *x *= inv;
    }
    v
}

/// Lane `l` of the fast result as a triplet, or the exact SVD's triplet `index` of the columns
/// without `skip` where the fast one cannot be certified or σ² < [`VECTOR_RATIO`]·tr G.
fn triplet_of(
    lanes: &Smallest,
    l: usize,
    columns: &[Column],
    skip: Option<usize>,
    scale: f64,
    index: usize,
) -> Option<Triplet> {
    let sigma = lanes.sigma.0[l];
    match &lanes.u {
        Some(u) if !lanes.uncertain_vector[l] && sigma * sigma >= VECTOR_RATIO * scale => {
            let u = u.map(|x| x.0[l]);
            Some((sigma, u, right_vector(columns, skip, &u)))
        }
        _ => triplet(&svd_without(columns, skip), index, columns.len(), skip),
    }
}

/// Measures and gradients at an evaluated configuration.
pub fn analyze_with_gradients(eval: &ChainEval) -> FastAnalysis {
    let n = eval.n;
    let columns = &eval.columns[..n];
    let g = gram(columns);
    let scale = trace(&g);
    let failures = if n > TASK_DIM {
        failure_values_from_gram(columns, &g, scale)
    } else {
        failure_values(columns)
    };
    let mut out = FastAnalysis {
        failures,
        sigma_max: 0.0,
        sigma_min: 0.0,
        isotropy: 0.0,
        grad_k: [0.0; MAX_JOINTS],
        grad_i: [0.0; MAX_JOINTS],
    };
    if !(scale > 0.0) {
        return out;
    }
    if n < TASK_DIM {
        return out;
    }
    // Lane 0: ᶠJᶠJᵀ of the worst failure; lane 1: G (σ₆ of J); lane 2: −G (σ₁ of J).
    let f = failures.worst;
    let mut neg = g;
    for row in &mut neg {
        for x in row.iter_mut() {
            *x = -*x;
        }
    }
    let mut mats = [g; LANES];
    mats[0] = downdate(&g, &columns[f], 0.0);
    mats[2] = neg;
    let mut skip = [NO_SKIP; LANES];
    skip[0] = f;
    let lanes = smallest_singular(pack(&mats), columns, &skip, scale, true);
    if n > TASK_DIM
        && let Some((_, u, v)) = triplet_of(&lanes, 0, columns, Some(f), scale, TASK_DIM - 1)
    {
        contract(eval, &u, &v[..n], &mut out.grad_k[..n]);
    }
    let (Some((s1, u1, v1)), Some((s6, u6, v6))) = (
        triplet_of(&lanes, 2, columns, None, 0.0, 0),
        triplet_of(&lanes, 1, columns, None, scale, TASK_DIM - 1),
    ) else {
        return out;
    };
    if !(s1 > 0.0) {
        return out;
    }
    out.sigma_max = s1;
    out.sigma_min = s6;
    out.isotropy = s6 / s1;
    let mut d1 = [0.0; MAX_JOINTS];
    let mut d6 = [0.0; MAX_JOINTS];
    contract(eval, &u1, &v1[..n], &mut d1[..n]);
    contract(eval, &u6, &v6[..n], &mut d6[..n]);
    for i in 0..n {
        out.grad_i[i] = (s1 * d6[i] - s6 * d1[i]) / (s1 * s1);
    }
    out
}
