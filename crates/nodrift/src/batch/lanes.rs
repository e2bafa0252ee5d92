//! Four `f32` lanes, for the batch kernels: one `v128` with wasm's SIMD128, else an array.
//!
//! The kernels are written once against [`F32x4`] and compile to SIMD128 instructions in the
//! npm package (built with `+simd128`) and to plain per-lane arithmetic elsewhere (native
//! tests, wasm without SIMD). Only IEEE operations that round exactly once are offered (no
//! fused multiply-add, no approximate reciprocals), so both backends give the same bits and
//! the native tests check what the package computes.
//!
//! Data in the kernels is in structure-of-arrays form: one `F32x4` holds the same component
//! of four elements. [`transpose`], [`load3`] and [`store3`] convert from and to the packed
//! array-of-structures layout of the batch slices.

use core::ops::{Add, Div, Mul, Neg, Sub};

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use core::arch::wasm32 as w;

/// Four `f32` lanes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F32x4(Repr);

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type Repr = w::v128;
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
type Repr = [f32; 4];

/// Four lane-wise truth values, from the comparisons of [`F32x4`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Mask(MaskRepr);

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type MaskRepr = w::v128;
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
type MaskRepr = [bool; 4];

/// Defines a lane-wise binary operation for both backends.
macro_rules! binary {
    ($(#[$doc:meta])* $name:ident, $simd:ident, |$a:ident, $b:ident| $scalar:expr) => {
        $(#[$doc])*
        #[inline(always)]
        #[must_use]
        pub(crate) fn $name(self, other: Self) -> Self {
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            {
                Self(w::$simd(self.0, other.0))
            }
            #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
            {
                Self(core::array::from_fn(|i| {
                    let ($a, $b) = (self.0[i], other.0[i]);
                    $scalar
                }))
            }
        }
    };
}

/// Defines a lane-wise comparison for both backends.
macro_rules! compare {
    ($(#[$doc:meta])* $name:ident, $simd:ident, $op:tt) => {
        $(#[$doc])*
        #[inline(always)]
        #[must_use]
        pub(crate) fn $name(self, other: Self) -> Mask {
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            {
                Mask(w::$simd(self.0, other.0))
            }
            #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
            {
                Mask(core::array::from_fn(|i| self.0[i] $op other.0[i]))
            }
        }
    };
}

impl F32x4 {
    /// `[a, b, c, d]`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn new(a: f32, b: f32, c: f32, d: f32) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4(a, b, c, d))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self([a, b, c, d])
        }
    }

    /// `v` in every lane.
    #[inline(always)]
    #[must_use]
    pub(crate) fn splat(v: f32) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_splat(v))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self([v; 4])
        }
    }

    /// Four consecutive floats (one `v128.load` once optimized).
    #[inline(always)]
    #[must_use]
    pub(crate) fn load(a: &[f32; 4]) -> Self {
        Self::new(a[0], a[1], a[2], a[3])
    }

    /// The four lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn to_array(self) -> [f32; 4] {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            [
                w::f32x4_extract_lane::<0>(self.0),
                w::f32x4_extract_lane::<1>(self.0),
                w::f32x4_extract_lane::<2>(self.0),
                w::f32x4_extract_lane::<3>(self.0),
            ]
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            self.0
        }
    }

    /// Writes the four lanes to `out`.
    #[inline(always)]
    pub(crate) fn store(self, out: &mut [f32; 4]) {
        *out = self.to_array();
    }

    binary!(
        /// Lane-wise `a + b`.
        add, f32x4_add, |a, b| a + b
    );
    binary!(
        /// Lane-wise `a - b`.
        sub, f32x4_sub, |a, b| a - b
    );
    binary!(
        /// Lane-wise `a * b`.
        mul, f32x4_mul, |a, b| a * b
    );
    binary!(
        /// Lane-wise `a / b`.
        div, f32x4_div, |a, b| a / b
    );
    binary!(
        /// Lane-wise `if b < a { b } else { a }` (wasm's `pmin`: NaN in `b` is not chosen).
        min, f32x4_pmin, |a, b| if b < a { b } else { a }
    );
    binary!(
        /// Lane-wise `if a < b { b } else { a }` (wasm's `pmax`).
        max, f32x4_pmax, |a, b| if a < b { b } else { a }
    );
    compare!(
        /// Lane-wise `a < b`.
        lt, f32x4_lt, <
    );
    compare!(
        /// Lane-wise `a <= b`.
        le, f32x4_le, <=
    );
    compare!(
        /// Lane-wise `a == b`.
        eq, f32x4_eq, ==
    );

    /// Lane-wise square root.
    #[inline(always)]
    #[must_use]
    pub(crate) fn sqrt(self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_sqrt(self.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(self.0.map(f32::sqrt))
        }
    }

    /// Lane-wise `|a|`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn abs(self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_abs(self.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(self.0.map(f32::abs))
        }
    }

    /// Lane-wise rounding to the nearest integer, ties to even.
    #[inline(always)]
    #[must_use]
    pub(crate) fn round(self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_nearest(self.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(self.0.map(f32::round_ties_even))
        }
    }

    /// Lane-wise rounding down.
    #[inline(always)]
    #[must_use]
    pub(crate) fn floor(self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_floor(self.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(self.0.map(f32::floor))
        }
    }

    /// Lane-wise `if mask { a } else { b }`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn select(mask: Mask, a: Self, b: Self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::v128_bitselect(a.0, b.0, mask.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(core::array::from_fn(|i| {
                if mask.0[i] { a.0[i] } else { b.0[i] }
            }))
        }
    }

    /// The sum of the lane-wise products of four pairs, `((a0 b0 + a1 b1) + a2 b2) + a3 b3`,
    /// in that order (the order of the scalar code it replaces).
    #[inline(always)]
    #[must_use]
    pub(crate) fn dot4(a: [Self; 4], b: [Self; 4]) -> Self {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
    }
}

impl Mask {
    /// Lane-wise `a && b`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn and(self, other: Self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::v128_and(self.0, other.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(core::array::from_fn(|i| self.0[i] && other.0[i]))
        }
    }

    /// Lane-wise `a || b`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn or(self, other: Self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::v128_or(self.0, other.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(core::array::from_fn(|i| self.0[i] || other.0[i]))
        }
    }

    /// Whether any lane is true.
    #[inline(always)]
    #[must_use]
    pub(crate) fn any(self) -> bool {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            w::v128_any_true(self.0)
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            self.0.iter().any(|&b| b)
        }
    }

    /// The four lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn to_array(self) -> [bool; 4] {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            [
                w::i32x4_extract_lane::<0>(self.0) != 0,
                w::i32x4_extract_lane::<1>(self.0) != 0,
                w::i32x4_extract_lane::<2>(self.0) != 0,
                w::i32x4_extract_lane::<3>(self.0) != 0,
            ]
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            self.0
        }
    }

    /// Whether every lane is true.
    #[inline(always)]
    #[must_use]
    pub(crate) fn all(self) -> bool {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            w::i32x4_all_true(self.0)
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            self.0.iter().all(|&b| b)
        }
    }
}

impl Add for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        F32x4::add(self, other)
    }
}

impl Sub for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        F32x4::sub(self, other)
    }
}

impl Mul for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        F32x4::mul(self, other)
    }
}

impl Div for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn div(self, other: Self) -> Self {
        F32x4::div(self, other)
    }
}

impl Neg for F32x4 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f32x4_neg(self.0))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self(self.0.map(|v| -v))
        }
    }
}

/// Two-source lane shuffle: lanes `0..4` pick from `a`, `4..8` from `b`.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
macro_rules! shuffle {
    ($a:expr, $b:expr, [$i0:literal, $i1:literal, $i2:literal, $i3:literal]) => {
        F32x4(w::i32x4_shuffle::<$i0, $i1, $i2, $i3>($a.0, $b.0))
    };
}

/// Two-source lane shuffle: lanes `0..4` pick from `a`, `4..8` from `b`.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
macro_rules! shuffle {
    ($a:expr, $b:expr, [$i0:literal, $i1:literal, $i2:literal, $i3:literal]) => {{
        let (a, b) = ($a.0, $b.0);
        let pick = |i: usize| if i < 4 { a[i] } else { b[i - 4] };
        F32x4([pick($i0), pick($i1), pick($i2), pick($i3)])
    }};
}

/// The 4x4 transpose: rows in, columns out (array-of-structures <-> structure-of-arrays for
/// four 4-float elements).
#[inline(always)]
#[must_use]
pub(crate) fn transpose(r: [F32x4; 4]) -> [F32x4; 4] {
    let t0 = shuffle!(r[0], r[1], [0, 4, 1, 5]);
    let t1 = shuffle!(r[0], r[1], [2, 6, 3, 7]);
    let t2 = shuffle!(r[2], r[3], [0, 4, 1, 5]);
    let t3 = shuffle!(r[2], r[3], [2, 6, 3, 7]);
    [
        shuffle!(t0, t2, [0, 1, 4, 5]),
        shuffle!(t0, t2, [2, 3, 6, 7]),
        shuffle!(t1, t3, [0, 1, 4, 5]),
        shuffle!(t1, t3, [2, 3, 6, 7]),
    ]
}

/// Four 4-float elements (16 floats) as four lanes each of their components.
#[inline(always)]
#[must_use]
pub(crate) fn load4(a: &[f32; 16]) -> [F32x4; 4] {
    let (r, _) = a.as_chunks::<4>();
    transpose([
        F32x4::load(&r[0]),
        F32x4::load(&r[1]),
        F32x4::load(&r[2]),
        F32x4::load(&r[3]),
    ])
}

/// The inverse of [`load4`].
#[inline(always)]
pub(crate) fn store4(c: [F32x4; 4], out: &mut [f32; 16]) {
    let r = transpose(c);
    let (o, _) = out.as_chunks_mut::<4>();
    for (o, r) in o.iter_mut().zip(r) {
        r.store(o);
    }
}

/// Four 3-float elements (12 floats: `x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3`) as `[x, y, z]`
/// lanes.
#[inline(always)]
#[must_use]
pub(crate) fn load3(a: &[f32; 12]) -> [F32x4; 3] {
    let (r, _) = a.as_chunks::<4>();
    let (v0, v1, v2) = (F32x4::load(&r[0]), F32x4::load(&r[1]), F32x4::load(&r[2]));
    let x = shuffle!(v0, v1, [0, 3, 6, 0]);
    let y = shuffle!(v0, v1, [1, 4, 7, 0]);
    let z = shuffle!(v0, v1, [2, 5, 0, 0]);
    [
        shuffle!(x, v2, [0, 1, 2, 5]),
        shuffle!(y, v2, [0, 1, 2, 6]),
        shuffle!(z, v2, [0, 1, 4, 7]),
    ]
}

/// The inverse of [`load3`].
#[inline(always)]
pub(crate) fn store3(c: [F32x4; 3], out: &mut [f32; 12]) {
    let [x, y, z] = c;
    let v0 = shuffle!(x, y, [0, 4, 0, 1]);
    let v1 = shuffle!(x, y, [5, 0, 2, 6]);
    let v2 = shuffle!(x, y, [0, 3, 7, 0]);
    let (o, _) = out.as_chunks_mut::<4>();
    shuffle!(v0, z, [0, 1, 4, 3]).store(&mut o[0]);
    shuffle!(v1, z, [0, 5, 2, 3]).store(&mut o[1]);
    shuffle!(v2, z, [6, 1, 2, 7]).store(&mut o[2]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn layouts_round_trip() {
        let a: [f32; 16] = core::array::from_fn(|i| i as f32);
        let c = load4(&a);
        assert_eq!(c[1].to_array(), [1.0, 5.0, 9.0, 13.0]);
        let mut back = [0.0; 16];
        store4(c, &mut back);
        assert_eq!(back, a);

        let p: [f32; 12] = core::array::from_fn(|i| i as f32);
        let c = load3(&p);
        assert_eq!(c[0].to_array(), [0.0, 3.0, 6.0, 9.0]);
        assert_eq!(c[1].to_array(), [1.0, 4.0, 7.0, 10.0]);
        assert_eq!(c[2].to_array(), [2.0, 5.0, 8.0, 11.0]);
        let mut back = [0.0; 12];
        store3(c, &mut back);
        assert_eq!(back, p);
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn lanes_follow_ieee_and_the_documented_nan_rules() {
        let a = F32x4::new(1.0, -2.0, f32::NAN, 4.0);
        let b = F32x4::splat(2.0);
        assert_eq!((a * b).to_array()[..2], [2.0, -4.0]);
        assert_eq!(a.min(b).to_array()[..2], [1.0, -2.0]);
        // pmin/pmax: a NaN in `a` is kept, a NaN in `b` is not chosen.
        assert!(a.min(b).to_array()[2].is_nan());
        assert_eq!(b.min(a).to_array()[2], 2.0);
        assert!(!a.lt(b).all());
        assert!(F32x4::splat(0.5).lt(b).all());
        let s = F32x4::select(a.lt(b), F32x4::splat(1.0), F32x4::splat(0.0));
        assert_eq!(s.to_array(), [1.0, 1.0, 0.0, 0.0]);
        assert_eq!(
            F32x4::new(0.5, 1.5, 2.5, -0.5).round().to_array(),
            [0.0, 2.0, 2.0, -0.0]
        );
        assert_eq!(
            F32x4::new(0.5, -1.5, 2.0, -0.0).floor().to_array(),
            [0.0, -2.0, 2.0, -0.0]
        );
    }
}
