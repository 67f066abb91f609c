//! What a partial file's unit may hold: [`UnitCheck`] range-checks a decoded unit before a
//! merge uses it, so an edited or corrupt share of 5.0, −3 or 1e300 is refused, naming the
//! field, instead of merging into "125 %" (the partial's hash catches accidental edits; this
//! catches values no run can produce).

use crate::analysis::design_search::{D7Row, DesignUnit};
use crate::analysis::optimize::{Candidate, OptimizeUnit};
use crate::analysis::trajectory::PointMaxima;
use crate::analysis::workspace::{PoseOutcome, PositionSample};

/// A unit's own check: `Err(why)` names the field that no run could have written.
pub trait UnitCheck {
    /// Checks the unit's values.
    fn check(&self) -> Result<(), String>;
}

/// `x` of field `what` in `lo..=hi`.
fn within(what: &str, x: f64, lo: f64, hi: f64) -> Result<(), String> {
    if (lo..=hi).contains(&x) {
        Ok(())
    } else {
        Err(format!(
            "{what} = {} is outside [{lo}, {hi}]",
            crate::error::shown(x)
        ))
    }
}

/// The largest K, σ or objective a unit may hold: K is a singular value of a Jacobian whose
/// columns are bounded by the robot's size (≤ 32 joints of ≤ 1000 m, over L ≥ 1e-6 m).
const MAX_MEASURE: f64 = 1e12;

impl UnitCheck for PositionSample {
    fn check(&self) -> Result<(), String> {
        for (k, x) in self.position.iter().enumerate() {
            within(&format!("position[{k}]"), *x, -1e6, 1e6)?;
        }
        within("k3_global", self.k3_global, 0.0, MAX_MEASURE)?;
        within("k3_local", self.k3_local, 0.0, MAX_MEASURE)?;
        within("orient_reach", self.orient_reach, 0.0, 1.0)?;
        within(
            "orient_ft_global",
            self.orient_ft_global,
            0.0,
            self.orient_reach,
        )?;
        within(
            "orient_ft_local",
            self.orient_ft_local,
            0.0,
            self.orient_reach,
        )?;
        Ok(())
    }
}

impl UnitCheck for PoseOutcome {
    fn check(&self) -> Result<(), String> {
        if (self.ft_global || self.ft_local) && !self.reachable {
            return Err("fault tolerant but not reachable".into());
        }
        Ok(())
    }
}

impl UnitCheck for Candidate {
    fn check(&self) -> Result<(), String> {
        within("k", self.k, 0.0, MAX_MEASURE)?;
        within("isotropy", self.isotropy, 0.0, 1.0)?;
        within("objective", self.objective, 0.0, MAX_MEASURE)?;
        for (i, t) in self.theta_deg.iter().enumerate() {
            within(&format!("theta_deg[{i}]"), *t, -180.0, 180.0)?;
        }
        if self.worst_joint == 0 || self.worst_joint > self.theta_deg.len() {
            return Err(format!("worst_joint = {} is not a joint", self.worst_joint));
        }
        Ok(())
    }
}

impl UnitCheck for OptimizeUnit {
    fn check(&self) -> Result<(), String> {
        self.start
            .end
            .check()
            .map_err(|e| format!("start.end.{e}"))?;
        if let Some(r) = &self.refined {
            r.check().map_err(|e| format!("refined.{e}"))?;
        }
        Ok(())
    }
}

impl UnitCheck for D7Row {
    fn check(&self) -> Result<(), String> {
        within("d7", self.d7, 0.0, 1e6)?;
        for (name, c) in [
            ("stepper_best_k", &self.stepper_best_k),
            ("stepper_best_objective", &self.stepper_best_objective),
            ("refined_best_k", &self.refined_best_k),
        ] {
            c.check().map_err(|e| format!("{name}.{e}"))?;
        }
        Ok(())
    }
}

impl UnitCheck for DesignUnit {
    fn check(&self) -> Result<(), String> {
        match self {
            Self::SigmaChunk(sums) => {
                for (i, &(s, s2)) in sums.iter().enumerate() {
                    within(&format!("sums[{i}]"), s, 0.0, f64::MAX)?;
                    within(&format!("squares[{i}]"), s2, 0.0, f64::MAX)?;
                }
                Ok(())
            }
            Self::BestK(row) => row.check(),
        }
    }
}

impl UnitCheck for PointMaxima {
    fn check(&self) -> Result<(), String> {
        for (i, (k, theta)) in self.1.iter().enumerate() {
            within(&format!("maxima[{i}].k"), *k, 0.0, MAX_MEASURE)?;
            if let Some(t) = theta.iter().find(|t| !t.is_finite()) {
                return Err(format!("maxima[{i}].theta holds {t}"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> PositionSample {
        PositionSample {
            position: [0.1, 0.2, 0.3],
            reach3: true,
            k3_global: 0.3,
            k3_local: 0.2,
            orient_reach: 0.5,
            orient_ft_global: 0.25,
            orient_ft_local: 0.125,
        }
    }

    #[test]
    fn shares_outside_zero_to_one_are_refused() {
        assert_eq!(sample().check(), Ok(()));
        for bad in [5.0, -3.0, 1e300] {
            let s = PositionSample {
                orient_reach: bad,
                ..sample()
            };
            let e = s.check().expect_err("a share out of range");
            assert!(e.starts_with("orient_reach = "), "{e}");
        }
        let s = PositionSample {
            orient_ft_global: 0.75,
            ..sample()
        };
        assert!(
            s.check()
                .expect_err("ft above reach")
                .starts_with("orient_ft_global")
        );
        let s = PositionSample {
            k3_global: -1.0,
            ..sample()
        };
        assert!(s.check().expect_err("negative K").starts_with("k3_global"));
    }
}
