//! `sin`, `cos` and `atan2` in f64, inline, for the Euler conversions.
//!
//! On `wasm32-unknown-unknown` the standard library's f64 `sin`, `cos` and `atan2` are a
//! software libm, out of line: about 30-40 ns each, which made one Euler conversion cost
//! 100-130 ns. These are fdlibm's kernels (the polynomials V8's `Math.sin` and `Math.atan2`
//! also use) with a two-constant Cody-Waite argument reduction, accurate to about 1 ulp of
//! f64 for the arguments Euler angles take; the results are rounded to f32 afterwards, so the
//! difference from a correctly rounded libm never shows. Arguments they do not handle
//! (huge angles, non-finite or zero inputs to `atan2`) go to the standard library.

// The constants are fdlibm's, digit for digit as published (they round to the intended bits).
#![allow(clippy::excessive_precision)]

use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

// fdlibm __kernel_sin / __kernel_cos minimax coefficients on [-pi/4, pi/4].
const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

// pi/2 in three parts (fdlibm's pio2_1, pio2_2, pio2_2t): `k * PIO2_1` is exact for the
// k used here, so the reduced argument keeps its accuracy.
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;

/// Above this the two-part reduction loses accuracy; the standard library takes over.
const REDUCE_MAX: f64 = 1e5;

/// `(sin x, cos x)`.
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > REDUCE_MAX {
        return x.sin_cos();
    }
    // Ties to even: one wasm instruction (`f64.nearest`); `round` is a libm call there.
    let k = (x * (2.0 / PI)).round_ties_even();
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
    let z = r * r;
    let s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let c = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    // `k` is an integer below 1e5 in size: the cast is exact.
    #[allow(clippy::cast_possible_truncation)]
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

// fdlibm atan: atan(x) for x in the reduction intervals' anchors, split into high and low parts.
const ATAN_HI: [f64; 4] = [
    4.636_476_090_008_060_935_15e-1,
    FRAC_PI_4,
    9.827_937_232_473_290_540_82e-1,
    FRAC_PI_2,
];
const ATAN_LO: [f64; 4] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
    1.390_331_103_123_099_845_16e-17,
    6.123_233_995_736_766_035_87e-17,
];
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// `atan(x)` for `0 <= x <= 1` (fdlibm's reduction to intervals around 0, 0.5 and 1).
#[inline]
fn atan_unit(x: f64) -> f64 {
    let (id, x) = if x < 0.4375 {
        (None, x)
    } else if x < 0.6875 {
        (Some(0), (2.0 * x - 1.0) / (2.0 + x))
    } else {
        (Some(1), (x - 1.0) / (x + 1.0))
    };
    let z = x * x;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    match id {
        None => x - x * (s1 + s2),
        Some(i) => ATAN_HI[i] - ((x * (s1 + s2) - ATAN_LO[i]) - x),
    }
}

/// `atan2(y, x)`, with the standard library's answers for zeros and non-finite inputs.
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    let (ay, ax) = (y.abs(), x.abs());
    if !(ay.is_finite() && ax.is_finite()) || ax == 0.0 || ay == 0.0 {
        return y.atan2(x);
    }
    // The argument of atan stays in [0, 1]: the larger magnitude divides the smaller.
    let a = if ay <= ax {
        atan_unit(ay / ax)
    } else {
        (FRAC_PI_2 - atan_unit(ax / ay)) + ATAN_LO[3]
    };
    let a = if x < 0.0 {
        (PI - a) + 2.0 * ATAN_LO[3]
    } else {
        a
    };
    a.copysign(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The largest error in units of the last place of f64 near `exact`.
    fn ulps(got: f64, exact: f64) -> f64 {
        let ulp = f64::EPSILON * exact.abs().max(f64::MIN_POSITIVE);
        (got - exact).abs() / ulp
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn sin_cos_match_the_standard_library_to_a_few_ulps() {
        let mut worst: f64 = 0.0;
        let mut x = -1000.0_f64;
        while x < 1000.0 {
            let (s, c) = sin_cos(x);
            let (es, ec) = x.sin_cos();
            // Absolute error against the larger of the two magnitudes (near a zero of sin the
            // relative error is the reduction's, ~1e-16 absolute).
            worst = worst.max((s - es).abs()).max((c - ec).abs());
            x += 0.013_7;
        }
        assert!(worst < 4e-16, "worst absolute error {worst:e}");
        assert_eq!(sin_cos(1e300), 1e300_f64.sin_cos());
        assert!(sin_cos(f64::NAN).0.is_nan());
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn atan2_matches_the_standard_library_to_a_few_ulps() {
        let mut worst: f64 = 0.0;
        for i in -200..=200 {
            for j in -200..=200 {
                let (y, x) = (f64::from(i) * 0.0173 + 1e-3, f64::from(j) * 0.0311 - 2e-3);
                worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
            }
        }
        for (y, x) in [(1e-300, 1.0), (1.0, 1e-300), (3e38, 1e-38), (-1e-20, -1.0)] {
            worst = worst.max(ulps(atan2(y, x), y.atan2(x)));
        }
        assert!(worst <= 4.0, "worst {worst} ulps");
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
            (1.0, 0.0),
            (0.0, -1.0),
        ] {
            assert_eq!(
                atan2(y, x).to_bits(),
                y.atan2(x).to_bits(),
                "atan2({y}, {x})"
            );
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }
}
