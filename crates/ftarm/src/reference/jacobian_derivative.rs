//! ∂J/∂θ by eq. 13, and the contraction `Σ_k w_k uᵀ ∂j_k/∂θ_i` that eqs. 11 and 17 need,
//! evaluated for all i in O(n) with prefix and suffix sums. Levers are in units of the robot's
//! length scale L ([`Kinematics::scaled_lever`]), so the linear rows are those of J/L.

use nalgebra::{Vector3, Vector6};

use crate::reference::kinematics::Kinematics;

/// ∂j_k/∂θ_i (eq. 13; 0-based joint indices).
///
/// For i < k: `[(z_iᵀp_k) z_k − (z_iᵀz_k) p_k ; z_i × z_k]`;
/// for i ≥ k: `[(z_kᵀp_i) z_i − (z_iᵀz_k) p_i ; 0]`.
pub fn column_derivative(kin: &Kinematics, i: usize, k: usize) -> Vector6<f64> {
    let (zi, zk) = (kin.axes[i], kin.axes[k]);
    let zz = zi.dot(&zk);
    if i < k {
        let pk = kin.scaled_lever(k);
        let lin = zk * zi.dot(&pk) - pk * zz;
        let ang = zi.cross(&zk);
        Vector6::new(lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    } else {
        let pi = kin.scaled_lever(i);
        let lin = zi * zk.dot(&pi) - pi * zz;
        Vector6::new(lin.x, lin.y, lin.z, 0.0, 0.0, 0.0)
    }
}

/// `g_i = Σ_k w_k · uᵀ (∂j_k/∂θ_i)` for every joint i: the directional derivative of the
/// bilinear form `uᵀ J w` (eq. 11 with `u = u₆`, `w = v₆`; eq. 17 for σ₁ and σ₆).
///
/// Expanding eq. 13 with `u = [u_l; u_a]` gives, per i,
/// `z_i · Σ_{k>i} w_k ((u_l·z_k) p_k − (u_l·p_k) z_k + z_k × u_a)`
/// `+ (u_l·z_i)(p_i·Z_i) − (u_l·p_i)(z_i·Z_i)` with `Z_i = Σ_{k≤i} w_k z_k`.
pub fn contract(kin: &Kinematics, u: &Vector6<f64>, w: &[f64], out: &mut [f64]) {
    let n = kin.dof();
    debug_assert_eq!(w.len(), n, "weights have the wrong length");
    debug_assert_eq!(out.len(), n, "output has the wrong length");
    let ul = Vector3::new(u[0], u[1], u[2]);
    let ua = Vector3::new(u[3], u[4], u[5]);
    // Suffix pass: A_i = Σ_{k>i} w_k a_k.
    let mut suffix = Vector3::zeros();
    for i in (0..n).rev() {
        out[i] = kin.axes[i].dot(&suffix);
        let (zk, pk) = (kin.axes[i], kin.scaled_lever(i));
        suffix += (pk * ul.dot(&zk) - zk * ul.dot(&pk) + zk.cross(&ua)) * w[i];
    }
    // Prefix pass: Z_i = Σ_{k≤i} w_k z_k.
    let mut prefix = Vector3::zeros();
    for i in 0..n {
        let (zi, pi) = (kin.axes[i], kin.scaled_lever(i));
        prefix += zi * w[i];
        out[i] += ul.dot(&zi) * pi.dot(&prefix) - ul.dot(&pi) * zi.dot(&prefix);
    }
}
