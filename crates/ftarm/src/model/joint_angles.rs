//! Joint angles a user gives: reduced modulo 360° past a bound and checked against the joint
//! limits, so that θ₁ = 3.6e9° is the 0° it is equivalent to (not a value whose sine has lost
//! its digits) and a configuration outside the limits is refused by default, the joint named.

use crate::error::{Error, Result, Words, shown};
use crate::model::robot::Robot;

/// Angles within ±this many degrees are taken as given; larger ones are reduced modulo 360°
/// into (−180°, 180°] (exactly: the remainder of a float division is exact).
pub const AS_GIVEN_DEG: f64 = 360.0;

/// What to do with a configuration outside the joint limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OutsideLimits {
    /// Refuse it, naming the joint (the default).
    #[default]
    Refuse,
    /// Accept it (analyses of the kinematics alone, which may go past a physical limit).
    Allow,
}

/// `deg` as given when |deg| ≤ [`AS_GIVEN_DEG`], else reduced modulo 360° into (−180°, 180°].
pub fn reduce_deg(deg: f64) -> f64 {
    if deg.abs() <= AS_GIVEN_DEG || !deg.is_finite() {
        return deg;
    }
    let r = deg.rem_euclid(360.0);
    if r > 180.0 { r - 360.0 } else { r }
}

impl Robot {
    /// The configuration `theta_deg` (degrees, as a user gives it) in radians: length n,
    /// finite, each angle reduced by [`reduce_deg`]; for a joint with limits, an angle outside
    /// them is moved by whole turns into them when one does, else refused, unless `outside` is
    /// [`OutsideLimits::Allow`], which keeps every angle as given. `what` is the caller's field
    /// ([`Error::Field`]; a refusal names `allow_outside_limits`, the field that allows it).
    pub fn admit_theta_deg(
        &self,
        theta_deg: &[f64],
        what: &str,
        outside: OutsideLimits,
    ) -> Result<Vec<f64>> {
        self.check_theta_field(theta_deg, what)?;
        let mut theta = Vec::with_capacity(theta_deg.len());
        for (i, (&deg, joint)) in theta_deg.iter().zip(self.joints()).enumerate() {
            let mut d = reduce_deg(deg);
            if let Some([lo, hi]) = joint.limits.map(|l| l.map(f64::to_degrees)) {
                // The turn that brings d nearest the middle of the limits.
                let turned = d - 360.0 * ((d - 0.5 * (lo + hi)) / 360.0).round();
                // An allowed angle is kept as given, so it stays the caller's bits.
                let refused = !(lo..=hi).contains(&d) && outside == OutsideLimits::Refuse;
                if refused && (lo..=hi).contains(&turned) {
                    d = turned;
                } else if refused {
                    let name = self.joint_name(i);
                    let joint = if name == format!("joint {}", i + 1) {
                        name
                    } else {
                        format!("joint {} ({name})", i + 1)
                    };
                    return Err(Error::field_words(
                        Words::field(what),
                        Words::text(format!(
                            "{joint} at {}° is outside its limits [{}°, {}°] (",
                            shown(deg),
                            shown(lo),
                            shown(hi)
                        ))
                        .then_field("allow_outside_limits")
                        .then(" to analyse such a configuration)"),
                    ));
                }
            }
            theta.push(d.to_radians());
        }
        Ok(theta)
    }

    /// [`Self::admit_theta_deg`] for a configuration in radians.
    pub fn admit_theta(
        &self,
        theta: &[f64],
        what: &str,
        outside: OutsideLimits,
    ) -> Result<Vec<f64>> {
        let deg: Vec<f64> = theta.iter().map(|t| t.to_degrees()).collect();
        let admitted = self.admit_theta_deg(&deg, what, outside)?;
        // Angles kept as given keep their exact radians.
        Ok(admitted
            .iter()
            .zip(theta.iter().zip(&deg))
            .map(|(&a, (&t, &d))| if a == d.to_radians() { t } else { a })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::presets::preset;

    #[test]
    fn large_angles_reduce_exactly() {
        assert_eq!(reduce_deg(3.6e9), 0.0);
        assert_eq!(reduce_deg(300.0), 300.0);
        assert_eq!(reduce_deg(-360.0), -360.0);
        assert_eq!(reduce_deg(540.0), 180.0);
        assert_eq!(reduce_deg(-540.0), 180.0);
        assert_eq!(reduce_deg(725.5), 5.5);
        assert_eq!(reduce_deg(-725.5), -5.5);
    }

    #[test]
    fn limits_are_enforced_by_default_with_the_joint_named() {
        let panda = preset("panda").expect("preset");
        let mut deg: Vec<f64> = panda.home().iter().map(|t| t.to_degrees()).collect();
        deg[0] = 400.0;
        // 400° is 40°, inside ±166°: moved by a turn.
        let t = panda
            .admit_theta_deg(&deg, "theta", OutsideLimits::Refuse)
            .expect("turned");
        assert!((t[0] - 40f64.to_radians()).abs() < 1e-15);
        deg[0] = 170.0;
        let e = panda
            .admit_theta_deg(&deg, "theta", OutsideLimits::Refuse)
            .expect_err("outside");
        let msg = e.to_string();
        assert!(
            msg.starts_with("theta: joint 1 at 170° is outside its limits [-166.0031°, 166.0031°]"),
            "{msg}"
        );
        // The field and the one that would allow it are named apart from the words.
        assert_eq!(e.field_name(), Some("theta"));
        let spelled = e.spelled(&|f| f.to_uppercase()).to_string();
        assert!(spelled.starts_with("THETA: joint 1 at 170°"), "{spelled}");
        assert!(
            spelled.ends_with("(ALLOW_OUTSIDE_LIMITS to analyse such a configuration)"),
            "{spelled}"
        );
        let t = panda
            .admit_theta_deg(&deg, "theta", OutsideLimits::Allow)
            .expect("allowed");
        assert!((t[0] - 170f64.to_radians()).abs() < 1e-15);
    }

    #[test]
    fn radians_inside_the_limits_are_kept_bit_for_bit() {
        let panda = preset("panda").expect("preset");
        let home = panda.home().to_vec();
        let t = panda
            .admit_theta(&home, "theta", OutsideLimits::Refuse)
            .expect("home");
        assert_eq!(t, home);
    }
}
