//! The job machinery of the studies, resumable jobs: the work is cut into small units (one trajectory point, one
//! pose of a workspace slice, one block of σave configurations) done one [`Job::step`] at a
//! time, so a caller can run them on a background thread or time-sliced between the frames of
//! a single-threaded browser tab, cancel between units and show partial results as they
//! refine.
//!
//! Units are done in a coarse-to-fine order where the analysis allows it (`coarse_to_fine`),
//! so the first few percent of the work already give a rough picture of the whole.

pub mod control;
pub(crate) mod pose_grid;

pub(crate) use control::par_map;
pub use control::{AnalysisError, Control, rng_for};

/// A resumable analysis.
pub trait Job: Send {
    /// Work units in all.
    fn total(&self) -> usize;
    /// Units done so far.
    fn done(&self) -> usize;
    /// Does the next unit; returns whether work remains.
    fn step(&mut self) -> bool;
    /// Whether every unit is done.
    fn finished(&self) -> bool {
        self.done() >= self.total()
    }
}

/// Steps `job` to the end, reporting progress and honouring the cancel flag of `control`.
pub fn run_to_end(job: &mut dyn Job, control: Control<'_>) -> Result<(), AnalysisError> {
    while !job.finished() {
        if control.cancelled() {
            return Err(AnalysisError::Cancelled);
        }
        job.step();
        (control.progress)(job.done(), job.total());
    }
    Ok(())
}

/// The indices `0..n` in coarse-to-fine order: 0, then every 2^k-th index for decreasing k
/// (n/2, n/4, 3n/4, …), each index once. After the first m entries the indices are spread
/// evenly over the range, so a partial result is a coarser sampling of the full one.
pub(crate) fn coarse_to_fine(n: usize) -> Vec<usize> {
    let mut order = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut stride = n.next_power_of_two();
    while stride >= 1 {
        for i in (0..n).step_by(stride) {
            if !seen[i] {
                seen[i] = true;
                order.push(i);
            }
        }
        stride /= 2;
    }
    order
}

/// The cell of a `w` × `h` grid that stands for cell (`r`, `c`) at spacing `s`: its row and
/// column offsets from the centre cell (`h`/2, `w`/2) truncated towards zero to multiples of
/// `s`. Truncation towards the centre keeps the ancestor of a cell inside any convex region
/// around the centre that holds the cell (the ball of a workspace slice).
pub(crate) fn grid_ancestor(w: usize, h: usize, r: usize, c: usize, s: usize) -> usize {
    let trunc = |x: usize, centre: usize| {
        let d = x as isize - centre as isize;
        (centre as isize + d / s as isize * s as isize) as usize
    };
    trunc(r, h / 2) * w + trunc(c, w / 2)
}

/// The cells of a `w` × `h` grid (row-major indices) in coarse-to-fine order: the centre
/// cell, then the sub-grids through the centre of spacing 2^k for decreasing k, so after each
/// level the computed cells form a uniformly spaced sub-grid ([`grid_ancestor`]).
pub(crate) fn coarse_to_fine_grid(w: usize, h: usize) -> Vec<usize> {
    let mut order = Vec::with_capacity(w * h);
    let mut seen = vec![false; w * h];
    let mut stride = w.max(h).next_power_of_two();
    while stride >= 1 {
        for r in 0..h {
            for c in 0..w {
                let i = r * w + c;
                if !seen[i] && grid_ancestor(w, h, r, c, stride) == i {
                    seen[i] = true;
                    order.push(i);
                }
            }
        }
        stride /= 2;
    }
    order
}

/// The cell of a `w` × `h` × `d` grid (index `(k·h + r)·w + c`, layer k, row r, column c)
/// that stands for cell (`k`, `r`, `c`) at spacing `s`: as [`grid_ancestor`], each offset
/// from the centre cell (`d`/2, `h`/2, `w`/2) truncated towards zero to a multiple of `s`, so
/// the ancestor of a cell inside a ball about the centre is inside it too.
pub(crate) fn grid_ancestor_3d(dims: [usize; 3], cell: [usize; 3], s: usize) -> usize {
    let [w, h, d] = dims;
    let [c, r, k] = cell;
    let trunc = |x: usize, centre: usize| {
        let off = x as isize - centre as isize;
        (centre as isize + off / s as isize * s as isize) as usize
    };
    (trunc(k, d / 2) * h + trunc(r, h / 2)) * w + trunc(c, w / 2)
}

/// The cells of a `w` × `h` × `d` grid (`dims`, indices as [`grid_ancestor_3d`]) in
/// coarse-to-fine order: the centre cell, then the sub-grids through the centre of spacing
/// 2^k for decreasing k, so after each level the computed cells form a uniformly spaced
/// sub-grid (the 3-D form of [`coarse_to_fine_grid`]).
pub(crate) fn coarse_to_fine_grid_3d(dims: [usize; 3]) -> Vec<usize> {
    let [w, h, d] = dims;
    let mut order = Vec::with_capacity(w * h * d);
    let mut seen = vec![false; w * h * d];
    let mut stride = w.max(h).max(d).next_power_of_two();
    while stride >= 1 {
        for k in 0..d {
            for r in 0..h {
                for c in 0..w {
                    let i = (k * h + r) * w + c;
                    if !seen[i] && grid_ancestor_3d(dims, [c, r, k], stride) == i {
                        seen[i] = true;
                        order.push(i);
                    }
                }
            }
        }
        stride /= 2;
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_are_permutations_and_coarse_first() {
        for n in [0, 1, 2, 7, 16, 91] {
            let o = coarse_to_fine(n);
            let mut s = o.clone();
            s.sort_unstable();
            assert_eq!(s, (0..n).collect::<Vec<_>>());
        }
        assert_eq!(coarse_to_fine(8), vec![0, 4, 2, 6, 1, 3, 5, 7]);
        for (w, h) in [(1, 1), (3, 5), (16, 16), (20, 9)] {
            let o = coarse_to_fine_grid(w, h);
            let mut s = o.clone();
            s.sort_unstable();
            assert_eq!(s, (0..w * h).collect::<Vec<_>>());
        }
        // 4×4: the centre (2, 2), then the 2-spaced sub-grid through it, then the rest.
        assert_eq!(&coarse_to_fine_grid(4, 4)[..4], &[10, 0, 2, 8]);
        assert_eq!(grid_ancestor(4, 4, 3, 1, 2), 2 * 4 + 2);
        assert_eq!(grid_ancestor(5, 5, 0, 4, 2), 4);
        assert_eq!(grid_ancestor(5, 5, 1, 0, 4), 2 * 5 + 2);
    }

    /// The 3-D order is a permutation, starts at the centre, and after the cells of each
    /// level the computed cells are exactly the sub-grid through the centre of that spacing.
    #[test]
    fn grid_3d_order_is_a_permutation_refined_level_by_level() {
        for dims in [[1, 1, 1], [2, 3, 4], [5, 5, 5], [6, 6, 6], [9, 4, 7]] {
            let [w, h, d] = dims;
            let o = coarse_to_fine_grid_3d(dims);
            let mut s = o.clone();
            s.sort_unstable();
            assert_eq!(s, (0..w * h * d).collect::<Vec<_>>(), "{dims:?}");
            assert_eq!(o[0], ((d / 2) * h + h / 2) * w + w / 2, "{dims:?}");
            let on_grid = |i: usize, s: usize| {
                let (c, r, k) = (i % w, (i / w) % h, i / (w * h));
                let off =
                    |x: usize, centre: usize| (x as isize - centre as isize) % s as isize == 0;
                off(c, w / 2) && off(r, h / 2) && off(k, d / 2)
            };
            let mut stride = w.max(h).max(d).next_power_of_two();
            let mut at = 0;
            while stride >= 1 {
                let level: Vec<usize> = (0..w * h * d).filter(|&i| on_grid(i, stride)).collect();
                let mut done: Vec<usize> = o[..level.len()].to_vec();
                done.sort_unstable();
                assert_eq!(done, level, "{dims:?} at spacing {stride}");
                assert!(level.len() >= at);
                at = level.len();
                stride /= 2;
            }
        }
        assert_eq!(grid_ancestor_3d([4, 4, 4], [3, 1, 0], 2), 2 * 4 + 2);
        assert_eq!(
            grid_ancestor_3d([5, 5, 5], [4, 0, 2], 4),
            (2 * 5 + 2) * 5 + 2
        );
    }
}
