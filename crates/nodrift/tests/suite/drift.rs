//! The seed's strategies (`nodrift::matrix`) and the drift experiment (`nodrift::drift`): the
//! naive path drifts like the seed's table, the fixes hold the scale exactly, Gram-Schmidt
//! holds orthogonality but not scale, and the simulator is deterministic and incremental.
#![allow(missing_docs)]
// A failed unwrap is a failed test, with the error in the message.
#![allow(clippy::unwrap_used)]

use crate::reference::SPECIAL_F32;
use nodrift::Error;
use nodrift::drift::{FRAMES_PER_SECOND, Params, RATES, RotationSource, Simulator, Strategy};
use nodrift::glam::{Mat3, Mat4, Quat, Vec3, Vec4};
use nodrift::{drift, matrix};

/// Frames for the long runs: enough to matter, short enough for a debug build and a browser.
const LONG: u64 = if cfg!(target_family = "wasm") {
    50_000
} else {
    300_000
};

fn run(params: Params, frames: u64) -> Simulator {
    let mut sim = Simulator::new(params).unwrap();
    sim.step(frames);
    sim
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn naive_reproduces_the_seed() {
    let sim = run(Params::default(), 40_000);
    let naive = sim.result(Strategy::Naive);
    let first = naive.first_frame;
    // The seed: 1e-5 at frame 202, 1e-4 at 1654, 1e-3 at 16955.
    let f5 = first[0].unwrap();
    let f4 = first[3].unwrap();
    let f3 = first[6].unwrap();
    assert!(f5 <= 1000, "1e-5 at {f5}");
    assert!((1000..3000).contains(&f4), "1e-4 at {f4}");
    assert!((10_000..30_000).contains(&f3), "1e-3 at {f3}");
    // Roughly linear: ten times the error takes about ten times the frames.
    let ratio = f3 as f64 / f4 as f64;
    assert!((7.0..14.0).contains(&ratio), "{ratio}");
    assert!(naive.scale_error > 1e-3 && naive.scale_error <= naive.max_scale_error);
    // Within 25 % of the seed's own frames over its first seven rows (past 1e-3 the seed's
    // error grew faster than ours; see the README).
    for (i, seed) in drift::SEED_TABLE.iter().enumerate() {
        assert_eq!(
            seed.rate,
            drift::RATES[i],
            "the seed's table has the simulator's rates"
        );
        if i < 7 {
            let ours = first[i].unwrap() as f64;
            let ratio = ours / seed.frame as f64;
            assert!(
                (0.75..1.25).contains(&ratio),
                "rate {}: frame {ours} vs the seed's {}",
                seed.rate,
                seed.frame
            );
        }
    }
    // The exact frames, as the release example prints them. The same numbers natively and in
    // the browser: the simulator does not depend on the platform's libm or SIMD. (With the
    // column lengths read in f64 and rounded once, as `matrix::scale_of` does.)
    let golden = [163, 417, 815, 1717, 3318, 8328, 17040].map(Some);
    assert_eq!(first[..7], golden);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn the_fixes_keep_the_scale_exactly() {
    for params in [
        Params::default(),
        Params {
            scale: Vec3::new(1.3, 0.7, 2.1),
            source: RotationSource::IncrementalProduct,
            ..Params::default()
        },
        Params {
            scale: Vec3::new(-0.25, 3.0, 1e-3),
            angle_per_frame: 0.3,
            ..Params::default()
        },
    ] {
        let sim = run(params, LONG);
        for s in [
            Strategy::Trs,
            Strategy::RotationAndScale,
            Strategy::QuantizedScale,
        ] {
            let r = sim.result(s);
            assert_eq!(r.max_scale_error, 0.0, "{s} {params:?}");
            assert_eq!(
                r.scale.to_array().map(f32::to_bits),
                r.initial_scale.to_array().map(f32::to_bits),
                "{s}"
            );
            assert_eq!(r.first_frame, [None; RATES.len()]);
            // The matrix itself is within rounding of that scale, and stays there.
            assert!(
                r.max_matrix_scale_error < 1e-6,
                "{s}: {}",
                r.max_matrix_scale_error
            );
            assert!(
                r.max_orthogonality_error < 1e-6,
                "{s}: {}",
                r.max_orthogonality_error
            );
        }
        assert!(
            sim.result(Strategy::Naive).max_scale_error > 1e-4,
            "{params:?}"
        );
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn gram_schmidt_fixes_orthogonality_not_scale() {
    let params = Params::default();
    let frames = 100_000;
    let sim = run(params, frames);
    let gs = sim.result(Strategy::GramSchmidt);
    assert!(
        gs.max_orthogonality_error < 2e-7,
        "{}",
        gs.max_orthogonality_error
    );
    assert!(
        gs.max_scale_error > 1e-4,
        "Gram-Schmidt keeps whatever scale drift there is: {}",
        gs.max_scale_error
    );

    // The same turning without Gram-Schmidt loses orthogonality.
    let step = Mat3::from_quat(Quat::from_axis_angle(
        params.axis.normalize(),
        params.angle_per_frame,
    ));
    let mut m = Mat3::from_diagonal(params.scale);
    for _ in 0..frames {
        m = step * m;
    }
    let plain = matrix::orthogonality_error(&Mat4::from_mat3(m));
    assert!(
        plain > 10.0 * gs.max_orthogonality_error as f32,
        "plain {plain} vs {}",
        gs.max_orthogonality_error
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn f32_quaternions_make_the_drift_linear() {
    let f32_made = run(Params::default(), 30_000);
    let f64_made = run(
        Params {
            source: RotationSource::FreshFromAngleF64,
            ..Params::default()
        },
        30_000,
    );
    let (a, b) = (
        f32_made.result(Strategy::Naive).max_scale_error,
        f64_made.result(Strategy::Naive).max_scale_error,
    );
    assert!(a > 20.0 * b, "f32 {a} vs f64 {b}");
    assert!(
        b > 0.0,
        "even perfect quaternions drift a little in the naive path"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn deterministic_and_incremental() {
    let params = Params {
        scale: Vec3::new(1.3, 0.7, 2.1),
        ..Params::default()
    };
    let whole = run(params, 12_345);
    let mut chunked = Simulator::new(params).unwrap();
    for chunk in [1, 0, 999, 5000, 6345] {
        chunked.step(chunk);
    }
    assert_eq!(chunked.frames_done(), 12_345);
    assert_eq!(whole.strategy_results(), chunked.strategy_results());
    assert_eq!(whole.params(), &params);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn table_and_series_are_consistent() {
    let sim = run(Params::default(), 50_000);
    for (r, s) in sim.strategy_results().iter().zip(Strategy::ALL) {
        assert_eq!(r.strategy, s);
        let table = r.table();
        for (i, row) in table.iter().enumerate() {
            assert_eq!(row.rate, RATES[i]);
            assert_eq!(
                row.seconds_at_60hz,
                row.frame.map(|f| f as f64 / FRAMES_PER_SECOND)
            );
            if i > 0 && row.frame.is_some() {
                assert!(
                    table[i - 1]
                        .frame
                        .is_some_and(|f| f <= row.frame.unwrap_or(0))
                );
            }
            if row.frame.is_some() {
                assert!(r.max_scale_error >= row.rate);
            } else {
                assert!(r.max_scale_error < row.rate);
            }
        }
        // Log-spaced: about 20 points per decade of 50 000 frames, the last ending at the last frame.
        let series = &r.series;
        assert!((60..=110).contains(&series.len()), "{}", series.len());
        assert!(series.windows(2).all(|w| w[0].frame < w[1].frame));
        assert_eq!(series.first().map(|p| p.frame), Some(1));
        assert_eq!(series.last().map(|p| p.frame), Some(50_000));
        let max = series.iter().map(|p| p.scale_error).fold(0.0, f64::max);
        assert_eq!(max, r.max_scale_error);
        let max = series
            .iter()
            .map(|p| p.orthogonality_error)
            .fold(0.0, f64::max);
        assert_eq!(max, r.max_orthogonality_error);
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn exaggeration_speeds_up_the_drift() {
    let normal = run(Params::default(), 2_000);
    let coarse = run(
        Params {
            mantissa_bits: Some(12),
            quantize_grid: 1.0 / 64.0,
            ..Params::default()
        },
        2_000,
    );
    let (a, b) = (
        normal.result(Strategy::Naive).max_scale_error,
        coarse.result(Strategy::Naive).max_scale_error,
    );
    assert!(b > 10.0 * a, "{b} vs {a}");
    for s in [
        Strategy::Trs,
        Strategy::RotationAndScale,
        Strategy::QuantizedScale,
    ] {
        assert_eq!(coarse.result(s).max_scale_error, 0.0, "{s}");
    }
    // The rounding reached the matrices: 12 mantissa bits leave the low 11 bits zero.
    let m = coarse.result(Strategy::Naive).matrix;
    assert!(
        m.to_cols_array().iter().all(|v| v.to_bits() & 0x7FF == 0),
        "{m}"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn bad_params_are_errors() {
    let p = Params::default();
    let err = |p: Params| Simulator::new(p).err();
    assert_eq!(
        err(Params {
            axis: Vec3::ZERO,
            ..p
        }),
        Some(Error::ZeroLength { arg: "axis" })
    );
    assert_eq!(
        err(Params {
            axis: Vec3::NAN,
            ..p
        }),
        Some(Error::NonFinite { arg: "axis" })
    );
    assert_eq!(
        err(Params {
            scale: Vec3::new(1.0, f32::INFINITY, 1.0),
            ..p
        }),
        Some(Error::NonFinite { arg: "scale" })
    );
    assert!(matches!(
        err(Params {
            scale: Vec3::new(1.0, 0.0, 1.0),
            ..p
        }),
        Some(Error::OutOfRange { arg: "scale", .. })
    ));
    assert_eq!(
        err(Params {
            angle_per_frame: f32::NAN,
            ..p
        }),
        Some(Error::NonFinite {
            arg: "angle_per_frame"
        })
    );
    for grid in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert!(matches!(
            err(Params {
                quantize_grid: grid,
                ..p
            }),
            Some(Error::OutOfRange {
                arg: "quantize_grid",
                ..
            })
        ));
    }
    for bits in [0, 24, 100] {
        assert!(matches!(
            err(Params {
                mantissa_bits: Some(bits),
                ..p
            }),
            Some(Error::OutOfRange {
                arg: "mantissa_bits",
                ..
            })
        ));
    }
    assert!(matches!(
        err(Params {
            series_points_per_decade: 0,
            ..p
        }),
        Some(Error::OutOfRange { .. })
    ));
    assert!(
        Simulator::new(Params {
            mantissa_bits: Some(23),
            ..p
        })
        .is_ok()
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn strategy_names() {
    let names: Vec<&str> = Strategy::ALL.iter().map(|s| s.name()).collect();
    assert_eq!(
        names,
        [
            "naive",
            "rotation_and_scale",
            "quantized_scale",
            "gram_schmidt",
            "trs"
        ]
    );
    for s in Strategy::ALL {
        assert_eq!(s.name().parse::<Strategy>(), Ok(s));
        assert_eq!(s.to_string(), s.name());
    }
    assert!(matches!(
        "Naive".parse::<Strategy>(),
        Err(Error::OutOfRange {
            arg: "strategy",
            ..
        })
    ));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn source_names() {
    let names: Vec<&str> = RotationSource::ALL.iter().map(|s| s.name()).collect();
    assert_eq!(names, ["fresh", "fresh_f64", "incremental"]);
    for s in RotationSource::ALL {
        assert_eq!(s.name().parse::<RotationSource>(), Ok(s));
        assert_eq!(s.to_string(), s.name());
    }
    for bad in ["fresh64", "fresh-f64", "Fresh", ""] {
        assert_eq!(
            bad.parse::<RotationSource>(),
            Err(Error::OutOfRange {
                arg: "source",
                expected: "one of fresh, fresh_f64, incremental"
            }),
            "{bad:?}"
        );
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn a_denormal_axis_is_a_direction_too() {
    // 1e-45 squares to 0 in f32: normalized in f32 it was NaN. Its direction is +X.
    for source in RotationSource::ALL {
        let params = |axis| Params {
            axis,
            source,
            ..Params::default()
        };
        let tiny = run(params(Vec3::new(1e-45, 0.0, 0.0)), 2_000);
        let unit = run(params(Vec3::X), 2_000);
        assert_eq!(tiny.strategy_results(), unit.strategy_results(), "{source}");
        for r in tiny.strategy_results() {
            assert!(
                r.matrix.is_finite() && r.max_scale_error.is_finite(),
                "{source} {r:?}"
            );
        }
        // Huge axes, whose squared length overflows f32, as well.
        let huge = run(params(Vec3::new(3e38, 0.0, 0.0)), 2_000);
        assert_eq!(huge.strategy_results(), unit.strategy_results(), "{source}");
    }
}

// --- the strategies on a single matrix ---

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn strategies_write_only_the_3x3() {
    let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.9);
    let start = Mat4::from_scale_rotation_translation(
        Vec3::new(2.0, 3.0, 4.0),
        Quat::IDENTITY,
        Vec3::new(7.0, 8.0, 9.0),
    );
    let want = Mat4::from_scale_rotation_translation(
        Vec3::new(2.0, 3.0, 4.0),
        q,
        Vec3::new(7.0, 8.0, 9.0),
    );

    let mut m = start;
    matrix::set_rotation_naive(&mut m, q);
    assert_eq!(m, want, "from an exact scale, naive gets it right once");
    let mut m = start;
    matrix::set_rotation_and_scale(&mut m, q, Vec3::new(2.0, 3.0, 4.0));
    assert_eq!(m, want);
    let mut m = start;
    matrix::set_rotation_quantized(&mut m, q, 0.5).unwrap();
    assert_eq!(m, want);
    assert_eq!(matrix::scale_of(&want).round(), Vec3::new(2.0, 3.0, 4.0));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn naive_drifts_and_quantized_does_not() {
    let axis = Vec3::new(1.0, 2.0, 3.0).normalize();
    let s0 = Vec3::splat(1.75);
    let mut naive = Mat4::from_scale(s0);
    let mut quant = naive;
    let mut q = Quat::IDENTITY;
    for i in 0..20_000u32 {
        q = Quat::from_axis_angle(axis, i as f32 * 0.02);
        matrix::set_rotation_naive(&mut naive, q);
        matrix::set_rotation_quantized(&mut quant, q, 1.0 / 1024.0).unwrap();
    }
    let drift = (matrix::scale_of(&naive) - s0).abs().max_element() / 1.75;
    assert!(drift > 1e-4, "{drift}");
    // Against the loop's last rotation, not one recomputed from constants: an optimized build
    // folds `sin` of a constant at compile time, which may differ from the run-time `sin` in
    // the last bit (the test failed in `cargo test --release` so).
    assert_eq!(
        quant,
        Mat4::from_scale_rotation_translation(s0, q, Vec3::ZERO)
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn quantize_scale_snaps_and_never_collapses() {
    assert_eq!(
        matrix::quantize_scale(Vec3::new(1.7001, 1e-9, -2.1), 0.25),
        Ok(Vec3::new(1.75, 0.25, -2.0))
    );
    assert_eq!(
        matrix::quantize_scale(Vec3::new(0.3, 0.1, 1.0), 0.1).map(|v| v.x),
        Ok(0.3f32.max(3.0 * 0.1))
    );
    for grid in [0.0, -0.1, f32::NAN, f32::INFINITY] {
        assert!(matrix::quantize_scale(Vec3::ONE, grid).is_err());
        let mut m = Mat4::from_scale(Vec3::splat(2.0));
        assert!(matches!(
            matrix::set_rotation_quantized(&mut m, Quat::from_rotation_x(1.0), grid),
            Err(Error::OutOfRange { arg: "grid", .. })
        ));
        assert_eq!(m, Mat4::from_scale(Vec3::splat(2.0)), "unchanged on error");
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn gram_schmidt_orthonormalizes_and_keeps_lengths() {
    let mut m = Mat4::from_cols(
        Vec4::new(2.0, 0.1, -0.1, 0.0),
        Vec4::new(0.3, 3.0, 0.2, 0.0),
        Vec4::new(-0.2, 0.4, -4.0, 0.0),
        Vec4::new(1.0, 2.0, 3.0, 1.0),
    );
    let before = m;
    let det_before = Mat3::from_mat4(m).determinant();
    matrix::orthonormalize_gram_schmidt(&mut m).unwrap();
    assert!(
        matrix::orthogonality_error(&m) < 1e-7,
        "{}",
        matrix::orthogonality_error(&m)
    );
    assert!(
        (matrix::scale_of(&m) - matrix::scale_of(&before))
            .abs()
            .max_element()
            < 1e-6
    );
    // The x direction is kept; the translation is untouched; handedness is kept.
    let (x, x0) = (m.x_axis.truncate(), before.x_axis.truncate());
    assert!(x.cross(x0).length() / (x.length() * x0.length()) < 1e-7);
    assert_eq!(m.w_axis, before.w_axis);
    assert_eq!(
        Mat3::from_mat4(m).determinant().signum(),
        det_before.signum()
    );

    let mut nan = Mat4::IDENTITY;
    nan.x_axis.y = f32::NAN;
    assert_eq!(
        matrix::orthonormalize_gram_schmidt(&mut nan),
        Err(Error::NonFinite { arg: "m" })
    );
    for bad in [
        Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0)),
        Mat4::from_cols(Vec4::X, Vec4::new(3.0, 0.0, 0.0, 0.0), Vec4::Z, Vec4::W),
        Mat4::ZERO,
    ] {
        let mut m = bad;
        assert!(matches!(
            matrix::orthonormalize_gram_schmidt(&mut m),
            Err(Error::SingularMatrix { .. })
        ));
        assert_eq!(m, bad, "unchanged on error");
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn orthogonality_error_measures_the_worst_pair() {
    assert_eq!(matrix::orthogonality_error(&Mat4::IDENTITY), 0.0);
    let m = Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(0.0, 0.5, 0.5, 0.0), Vec4::W);
    assert!((matrix::orthogonality_error(&m) - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
    assert_eq!(matrix::orthogonality_error(&Mat4::ZERO), 1.0);
    let mut nan = Mat4::IDENTITY;
    nan.z_axis.x = f32::NAN;
    assert!(matrix::orthogonality_error(&nan).is_nan());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn strategies_never_panic() {
    for &a in &SPECIAL_F32 {
        for &b in &SPECIAL_F32 {
            let m0 = Mat4::from_cols(
                Vec4::new(a, b, 0.0, 0.0),
                Vec4::new(b, a, 1.0, 0.0),
                Vec4::new(0.0, a, b, 0.0),
                Vec4::W,
            );
            let q = Quat::from_xyzw(a, b, 0.0, 1.0);
            let mut m = m0;
            matrix::set_rotation_naive(&mut m, q);
            matrix::set_rotation_and_scale(&mut m, q, Vec3::new(a, b, 1.0));
            let _ = matrix::set_rotation_quantized(&mut m, q, 0.01);
            let _ = matrix::set_rotation_quantized(&mut m, q, a);
            let _ = matrix::quantize_scale(Vec3::new(a, b, a), 0.1);
            let mut g = m0;
            if matrix::orthonormalize_gram_schmidt(&mut g).is_ok() {
                assert!(g.is_finite(), "{m0} -> {g}");
            }
            let _ = matrix::orthogonality_error(&m0);
            let _ = matrix::scale_of(&m0);
        }
    }
    // And the simulator survives a collapse of its naive matrix under heavy exaggeration.
    let mut sim = Simulator::new(Params {
        mantissa_bits: Some(1),
        scale: Vec3::splat(1e-30),
        ..Params::default()
    })
    .unwrap();
    sim.step(1000);
    assert_eq!(sim.frames_done(), 1000);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn naive_reads_huge_columns_without_overflow() {
    // The squares of 3e38 overflow f32; the column lengths are taken in f64.
    let mut m = Mat4::from_cols(
        Vec4::new(3e38, 0.0, 0.0, 0.0),
        Vec4::Y,
        Vec4::new(0.0, 0.0, 2.0, 0.0),
        Vec4::W,
    );
    assert_eq!(matrix::scale_of(&m), Vec3::new(3e38, 1.0, 2.0));
    let q = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.9);
    matrix::set_rotation_naive(&mut m, q);
    assert!(m.is_finite(), "{m}");
    let s = matrix::scale_of(&m);
    let relative = (s / Vec3::new(3e38, 1.0, 2.0) - Vec3::ONE)
        .abs()
        .max_element();
    assert!(relative < 1e-6, "{s}");
    // Tiny columns do not underflow to a zero scale either.
    let tiny = Mat4::from_cols(Vec4::new(1e-45, 0.0, 0.0, 0.0), Vec4::Y, Vec4::Z, Vec4::W);
    assert_eq!(matrix::scale_of(&tiny).x, 1e-45);
}

#[cfg(not(target_family = "wasm"))]
mod properties {
    use super::*;
    use nodrift::drift::Strategy;
    use proptest::prelude::{Strategy as _, *};

    fn params() -> impl proptest::strategy::Strategy<Value = Params> {
        (
            (
                0.01f32..100.0,
                0.01f32..100.0,
                0.01f32..100.0,
                any::<bool>(),
            ),
            -1.0f32..1.0,
            (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
                .prop_filter("axis", |(x, y, z)| x * x + y * y + z * z > 1e-3),
            0..3u8,
        )
            .prop_map(
                |((sx, sy, sz, uniform), angle, (ax, ay, az), source)| Params {
                    scale: if uniform {
                        Vec3::splat(sx)
                    } else {
                        Vec3::new(sx, -sy, sz)
                    },
                    angle_per_frame: angle,
                    axis: Vec3::new(ax, ay, az),
                    source: RotationSource::ALL[usize::from(source)],
                    ..Params::default()
                },
            )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn fixes_hold_for_any_params(p in params()) {
            let sim = run(p, 5_000);
            for s in [Strategy::Trs, Strategy::RotationAndScale, Strategy::QuantizedScale] {
                prop_assert_eq!(sim.result(s).max_scale_error, 0.0, "{}", s);
                prop_assert!(sim.result(s).max_orthogonality_error < 1e-6);
            }
            prop_assert!(sim.result(Strategy::GramSchmidt).max_orthogonality_error < 3e-7);
        }
    }
}
