//! `F8`: eight f64 lanes processed together (structure of arrays). The kernel puts one failure
//! Jacobian (or J itself) in each lane, so the seven or so independent eigenvalue problems of
//! one configuration run side by side: the compiler turns the lane loops into SIMD
//! instructions, and the long division/square-root latency chains overlap.

use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// Number of lanes.
pub const LANES: usize = 8;

/// Eight f64 values.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct F8(pub [f64; LANES]);

/// One flag per lane.
pub type M8 = [bool; LANES];

impl F8 {
    /// All lanes equal to `x`.
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Self([x; LANES])
    }

    /// `f` applied lane by lane.
    #[inline(always)]
    #[must_use]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self(self.0.map(f))
    }

    /// `f` applied to matching lanes of `self` and `o`.
    #[inline(always)]
    #[must_use]
    pub fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let mut r = [0.0; LANES];
        for (x, (a, b)) in r.iter_mut().zip(self.0.iter().zip(&o.0)) {
            *x = f(*a, *b);
        }
        Self(r)
    }

    /// Lane-wise square root.
    #[inline(always)]
    #[must_use]
    pub fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }

    /// Lane-wise |x|.
    #[inline(always)]
    #[must_use]
    pub fn abs(self) -> Self {
        self.map(f64::abs)
    }

    /// Lane-wise maximum (for finite values).
    #[inline(always)]
    #[must_use]
    pub fn max(self, o: Self) -> Self {
        self.zip(o, |a, b| if a > b { a } else { b })
    }

    /// Lane-wise `self < o`.
    #[inline(always)]
    pub fn lt(self, o: Self) -> M8 {
        let mut m = [false; LANES];
        for (x, (a, b)) in m.iter_mut().zip(self.0.iter().zip(&o.0)) {
            *x = a < b;
        }
        m
    }

    /// `a` where `mask` is set, else `b`.
    #[inline(always)]
    pub fn select(mask: M8, a: Self, b: Self) -> Self {
        let mut r = [0.0; LANES];
        for i in 0..LANES {
            r[i] = if mask[i] { a.0[i] } else { b.0[i] };
        }
        Self(r)
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt, $assign_trait:ident, $assign:ident) => {
        impl $trait for F8 {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: Self) -> Self {
                let mut r = [0.0; LANES];
                for i in 0..LANES {
                    r[i] = self.0[i] $op o.0[i];
                }
                Self(r)
            }
        }
        impl $assign_trait for F8 {
            #[inline(always)]
            fn $assign(&mut self, o: Self) {
                *self = *self $op o;
            }
        }
    };
}
lane_op!(Add, add, +, AddAssign, add_assign);
lane_op!(Sub, sub, -, SubAssign, sub_assign);
lane_op!(Mul, mul, *, MulAssign, mul_assign);
lane_op!(Div, div, /, DivAssign, div_assign);

use std::ops::{DivAssign, MulAssign};

impl Neg for F8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|x| -x)
    }
}

/// Whether any lane is set.
#[inline(always)]
pub fn any(m: &M8) -> bool {
    m.iter().any(|&b| b)
}

/// Lane-wise `a && b`.
#[inline(always)]
pub fn and(a: M8, b: M8) -> M8 {
    let mut r = [false; LANES];
    for i in 0..LANES {
        r[i] = a[i] && b[i];
    }
    r
}

/// Lane-wise `a || b`.
#[inline(always)]
pub fn or(a: M8, b: M8) -> M8 {
    let mut r = [false; LANES];
    for i in 0..LANES {
        r[i] = a[i] || b[i];
    }
    r
}

/// Lane-wise `!a`.
#[inline(always)]
pub fn not(a: M8) -> M8 {
    a.map(|b| !b)
}

/// What the Householder reduction needs of a number type: f64 (one matrix) or F8 (eight).
pub trait Lane:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + AddAssign
    + SubAssign
{
    /// One flag per lane.
    type Mask: Copy;
    /// Every lane equal to `x`.
    fn splat(x: f64) -> Self;
    /// Square root.
    #[must_use]
    fn sqrt(self) -> Self;
    /// `self < o` per lane.
    fn less(self, o: Self) -> Self::Mask;
    /// `a` where `m`, else `b`.
    fn choose(m: Self::Mask, a: Self, b: Self) -> Self;
    /// −n where x ≥ 0, else n (the sign choice of a Householder reflector).
    fn reflector_alpha(n: Self, x: Self) -> Self;
}

impl Lane for f64 {
    type Mask = bool;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn less(self, o: Self) -> bool {
        self < o
    }
    #[inline(always)]
    fn choose(m: bool, a: Self, b: Self) -> Self {
        if m { a } else { b }
    }
    #[inline(always)]
    fn reflector_alpha(n: Self, x: Self) -> Self {
        if x >= 0.0 { -n } else { n }
    }
}

impl Lane for F8 {
    type Mask = M8;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; LANES])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f64::sqrt)
    }
    #[inline(always)]
    fn less(self, o: Self) -> M8 {
        self.lt(o)
    }
    #[inline(always)]
    fn choose(m: M8, a: Self, b: Self) -> Self {
        Self::select(m, a, b)
    }
    #[inline(always)]
    fn reflector_alpha(n: Self, x: Self) -> Self {
        n.zip(x, |n, x| if x >= 0.0 { -n } else { n })
    }
}
