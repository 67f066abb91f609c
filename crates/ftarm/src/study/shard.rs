//! Shards: shard I of N of a study does the contiguous block of its work units
//! ⌊U·I/N⌋ .. ⌊U·(I+1)/N⌋. Every unit draws its random numbers from its own generator
//! ([`crate::job::rng_for`] with the unit's global index), so a unit computes the same values in a
//! shard as in the single run and the union of the N shards is exactly the single run
//! ([`super::merge`] puts them back together in unit order).

use std::ops::Range;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Largest number of shards accepted.
pub const MAX_SHARDS: usize = 1 << 20;

/// Shard `index` of `count` (0-based, as Slurm's `SLURM_ARRAY_TASK_ID` and Kubernetes'
/// `JOB_COMPLETION_INDEX` are).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Shard {
    /// I, 0 ≤ I < N.
    pub index: usize,
    /// N ≥ 1.
    pub count: usize,
}

impl Shard {
    /// The whole study: shard 0 of 1.
    pub const WHOLE: Self = Self { index: 0, count: 1 };

    /// Shard `index` of `count`, refused unless 1 ≤ count ≤ [`MAX_SHARDS`] and index < count.
    pub fn new(index: usize, count: usize) -> Result<Self> {
        if !(1..=MAX_SHARDS).contains(&count) {
            return Err(Error::field(
                "shard",
                format!("the shard count must lie in 1..={MAX_SHARDS}, got {count}"),
            ));
        }
        if index >= count {
            return Err(Error::field(
                "shard",
                format!(
                    "shard index {index} is not below the shard count {count} (indices are 0-based)"
                ),
            ));
        }
        Ok(Self { index, count })
    }

    /// Parses `I/N`.
    pub fn parse(text: &str) -> Result<Self> {
        let bad = || {
            Error::field(
                "shard",
                format!("'{text}' is not I/N (shard I of N, 0 ≤ I < N, for example 0/4)"),
            )
        };
        let (i, n) = text.trim().split_once('/').ok_or_else(bad)?;
        let i: usize = i.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        Self::new(i, n)
    }

    /// The units of this shard out of `units` in all.
    pub fn range(&self, units: usize) -> Range<usize> {
        let at = |i: usize| (units as u128 * i as u128 / self.count as u128) as usize;
        at(self.index)..at(self.index + 1)
    }

    /// Whether this is the whole study.
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_tile_the_units_in_order() {
        for units in [0, 1, 5, 7, 100, 3001] {
            for count in [1, 2, 3, 7, 13] {
                let mut next = 0;
                for index in 0..count {
                    let r = Shard::new(index, count).expect("valid").range(units);
                    assert_eq!(r.start, next);
                    assert!(r.len() <= units.div_ceil(count));
                    next = r.end;
                }
                assert_eq!(next, units);
            }
        }
    }

    #[test]
    fn parses_and_refuses() {
        assert_eq!(
            Shard::parse("2/7").expect("2/7"),
            Shard::new(2, 7).expect("2/7")
        );
        assert_eq!(Shard::parse(" 0 / 1 ").expect("0/1"), Shard::WHOLE);
        for bad in ["7/7", "1/0", "x/3", "3", "-1/3", "1/2/3", ""] {
            let e = Shard::parse(bad).expect_err(bad).to_string();
            assert!(e.starts_with("shard: "), "{bad}: {e}");
            let field = Shard::parse(bad).expect_err("refused");
            assert_eq!(field.field_name(), Some("shard"));
        }
        assert!(
            Shard::parse("7/7")
                .expect_err("7/7")
                .to_string()
                .contains("0-based")
        );
    }
}
