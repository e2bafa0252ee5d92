//! Two `f64` lanes: one `v128` with wasm's SIMD128, else an array. For the tree's `f64`
//! world transforms, whose x and y rows go through the same arithmetic side by side.
//!
//! As with [`F32x4`](super::lanes::F32x4), only operations that round exactly once are
//! offered, so both backends give the same bits as the scalar formula in the same order.

use core::ops::{Add, Mul, Sub};

use glam::Vec4;

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use core::arch::wasm32 as w;

/// Two `f64` lanes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F64x2(Repr);

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
type Repr = w::v128;
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
type Repr = [f64; 2];

impl F64x2 {
    /// `[a, b]`.
    #[inline(always)]
    #[must_use]
    pub(crate) fn new(a: f64, b: f64) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f64x2(a, b))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self([a, b])
        }
    }

    /// `v` in both lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn splat(v: f64) -> Self {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            Self(w::f64x2_splat(v))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Self([v; 2])
        }
    }

    /// The two lanes.
    #[inline(always)]
    #[must_use]
    pub(crate) fn to_array(self) -> [f64; 2] {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            [
                w::f64x2_extract_lane::<0>(self.0),
                w::f64x2_extract_lane::<1>(self.0),
            ]
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            self.0
        }
    }

    /// `[x, y, z, w]` in `f32` from the lanes `[x, y]` and `z`, each rounded once (as `as f32`
    /// does), and `last`.
    #[inline(always)]
    #[must_use]
    #[allow(clippy::cast_possible_truncation)]
    pub(crate) fn to_vec4(self, z: f64, last: f32) -> Vec4 {
        #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
        {
            let xy = w::f32x4_demote_f64x2_zero(self.0);
            Vec4::from(w::f32x4_replace_lane::<3>(
                w::f32x4_replace_lane::<2>(xy, z as f32),
                last,
            ))
        }
        #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
        {
            Vec4::new(self.0[0] as f32, self.0[1] as f32, z as f32, last)
        }
    }
}

/// `impl $Op for F64x2`: lane-wise, one SIMD128 instruction or the same scalar operation.
macro_rules! lane_op {
    ($Op:ident, $op:ident, $simd:ident, $scalar:tt) => {
        impl $Op for F64x2 {
            type Output = Self;
            #[inline(always)]
            fn $op(self, o: Self) -> Self {
                #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
                {
                    Self(w::$simd(self.0, o.0))
                }
                #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
                {
                    Self([self.0[0] $scalar o.0[0], self.0[1] $scalar o.0[1]])
                }
            }
        }
    };
}

lane_op!(Add, add, f64x2_add, +);
lane_op!(Sub, sub, f64x2_sub, -);
lane_op!(Mul, mul, f64x2_mul, *);
