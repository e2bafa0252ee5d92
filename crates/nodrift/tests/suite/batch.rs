//! The batch kernels agree with the one-at-a-time functions, and reject wrong lengths.
//! One body per test, run natively (`cargo test`) and in the browser (wasm-bindgen-test).

#![allow(clippy::unwrap_used)]

use nodrift::batch::{self, Kernel};
use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat4, Quat, Vec3};
use nodrift::{Error, interp, quat};

/// A small deterministic generator (xorshift), so the tests need no dependencies.
struct Rng(u32);

impl Rng {
    fn f(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 17;
        self.0 ^= self.0 << 5;
        (self.0 >> 8) as f32 / (1u32 << 24) as f32 * 2.0 - 1.0
    }
    fn quat(&mut self) -> Quat {
        Quat::from_xyzw(self.f(), self.f(), self.f(), self.f()).normalize()
    }
    fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.f(), self.f(), self.f()) * 4.0
    }
}

/// Equal to within a few f32 ulps (the kernels write the math out in glam's scalar order; the
/// SIMD backends of glam may round in another order).
#[track_caller]
fn assert_close(got: &[f32], expected: &[f32]) {
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(expected) {
        assert!(
            (g - e).abs() <= 4.0 * f32::EPSILON * e.abs().max(1.0),
            "{got:?} vs {expected:?}"
        );
    }
}

fn flat<const N: usize>(items: impl IntoIterator<Item = [f32; N]>) -> Vec<f32> {
    items.into_iter().flatten().collect()
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn compose_trs_matches_glam_per_element() {
    let mut rng = Rng(7);
    let n = 37;
    let t: Vec<Vec3> = (0..n).map(|_| rng.vec3()).collect();
    let r: Vec<Quat> = (0..n).map(|_| rng.quat()).collect();
    let s: Vec<Vec3> = (0..n).map(|_| rng.vec3()).collect();
    let mut out = vec![0.0; 16 * n];
    batch::compose_trs(
        &flat(t.iter().map(|v| v.to_array())),
        &flat(r.iter().map(|q| q.to_array())),
        &flat(s.iter().map(|v| v.to_array())),
        &mut out,
    )
    .unwrap();
    for i in 0..n {
        let m = Mat4::from_scale_rotation_translation(s[i], r[i], t[i]);
        assert_close(&out[16 * i..16 * i + 16], &m.to_cols_array());
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn quat_kernels_match_per_element() {
    let mut rng = Rng(11);
    let n = 50;
    let a: Vec<Quat> = (0..n).map(|_| rng.quat()).collect();
    let b: Vec<Quat> = (0..n).map(|_| rng.quat()).collect();
    let fa = flat(a.iter().map(|q| q.to_array()));
    let fb = flat(b.iter().map(|q| q.to_array()));
    let ts: Vec<f32> = (0..n).map(|i| i as f32 / n as f32).collect();

    let mut out = vec![0.0; 4 * n];
    batch::hamilton_quats(&fa, &fb, &mut out).unwrap();
    for i in 0..n {
        assert_close(
            &out[4 * i..4 * i + 4],
            &quat::hamilton(a[i], b[i]).to_array(),
        );
    }
    // The product of rotations is the raw product, renormalized.
    batch::mul_quats(&fa, &fb, &mut out).unwrap();
    for i in 0..n {
        let want = quat::hamilton(a[i], b[i]).normalize();
        assert_close(&out[4 * i..4 * i + 4], &want.to_array());
        assert!((quat::length(Quat::from_slice(&out[4 * i..])) - 1.0).abs() < 1e-6);
    }
    let scaled: Vec<f32> = fa.iter().map(|v| v * 3.0).collect();
    batch::mul_quats(&scaled, &fb, &mut out).unwrap();
    for i in 0..n {
        let got = Quat::from_slice(&out[4 * i..4 * i + 4]);
        assert!(quat::angle_between(got, quat::mul(a[i], b[i]).unwrap()).unwrap() < 1e-6);
        assert!((got.length() - 1.0).abs() < 1e-6);
    }

    // The batch slerp evaluates the weights by polynomials: within 1e-6 rad of the f64 slerp.
    batch::slerp_quats(&fa, &fb, 0.3, &mut out).unwrap();
    for i in 0..n {
        let got = Quat::from_slice(&out[4 * i..4 * i + 4]);
        assert!(
            quat::angle_between(got, interp::slerp_exact(a[i], b[i], 0.3).unwrap()).unwrap() < 1e-6
        );
    }

    batch::slerp_quats_each(&fa, &fb, &ts, &mut out).unwrap();
    for i in 0..n {
        let got = Quat::from_slice(&out[4 * i..4 * i + 4]);
        assert!(
            quat::angle_between(got, interp::slerp_exact(a[i], b[i], ts[i]).unwrap()).unwrap()
                < 1e-6
        );
    }

    let scaled: Vec<f32> = fa.iter().map(|v| v * 3.0).collect();
    batch::normalize_quats(&scaled, &mut out).unwrap();
    for i in 0..n {
        assert_eq!(
            &out[4 * i..4 * i + 4],
            &quat::normalize(a[i] * 3.0).unwrap().to_array()
        );
    }

    let v: Vec<Vec3> = (0..n).map(|_| rng.vec3()).collect();
    let mut out3 = vec![0.0; 3 * n];
    batch::rotate_vec3s(&fa, &flat(v.iter().map(|v| v.to_array())), &mut out3).unwrap();
    for i in 0..n {
        let expected = quat::rotate_vec3(a[i], v[i]).unwrap();
        let got = Vec3::from_slice(&out3[3 * i..3 * i + 3]);
        assert!(
            (got - expected).length() < 1e-5,
            "element {i}: {got} vs {expected}"
        );
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn a_million_chained_mul_quats_stay_unit() {
    let d = quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.01)
        .unwrap()
        .to_array();
    let (mut q, mut raw) = ([0.0, 0.0, 0.0, 1.0f32], [0.0, 0.0, 0.0, 1.0f32]);
    let mut next = [0.0; 4];
    let mut worst = 0.0f64;
    for _ in 0..1_000_000 {
        batch::mul_quats(&q, &d, &mut next).unwrap();
        q = next;
        worst = worst.max((quat::length(Quat::from_array(q)) - 1.0).abs());
        batch::hamilton_quats(&raw, &d, &mut next).unwrap();
        raw = next;
    }
    assert!(
        worst <= 1e-6,
        "| |q| - 1 | = {worst:e} within 10^6 products"
    );
    let raw_drift = (quat::length(Quat::from_array(raw)) - 1.0).abs();
    assert!(
        raw_drift > worst,
        "the raw product did not drift: {raw_drift:e}"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mul_quats_leaves_zero_and_non_finite_products_as_they_are() {
    // Products: zero; tiny, with |p|² = 8e-47 underflowing to 0 in f32; infinite (9e76).
    let a = [
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3e-12, 0.0, 0.0, 0.0, 3e38,
    ];
    let b = [
        0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 3e-12, 0.0, 0.0, 0.0, 3e38,
    ];
    let mut out = [7.0; 12];
    batch::mul_quats(&a, &b, &mut out).unwrap();
    let mut raw = [7.0; 12];
    batch::hamilton_quats(&a, &b, &mut raw).unwrap();
    assert_eq!(raw[7], 3e-12 * 3e-12);
    assert_eq!(raw[11], f32::INFINITY);
    // Left as they are, where 1 / sqrt(|p|²) would have made NaN of them.
    assert_eq!(out, raw);
    assert!(out.iter().all(|v| !v.is_nan()), "{out:?}");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn kernel_count_gives_exactly_the_kernels_errors() {
    /// Runs `kernel` on zero-filled slices of these lengths.
    fn run(kernel: Kernel, lens: &[usize]) -> nodrift::Result<()> {
        let mut v: Vec<Vec<f32>> = lens.iter().map(|&n| vec![0.0; n]).collect();
        // Unit quaternions where the kernels read rotations, so that no value is rejected.
        for (x, s) in v.iter_mut().zip(kernel.strides()) {
            if *s == 4 {
                x.chunks_exact_mut(4).for_each(|q| q[3] = 1.0);
            }
        }
        let (out, ins) = v.split_last_mut().unwrap();
        let order = EulerOrder::ALL[0];
        match (kernel, ins) {
            (Kernel::ComposeTrs, [t, r, s]) => batch::compose_trs(t, r, s, out),
            (Kernel::MulQuats, [a, b]) => batch::mul_quats(a, b, out),
            (Kernel::HamiltonQuats, [a, b]) => batch::hamilton_quats(a, b, out),
            (Kernel::MulMat4s, [a, b]) => batch::mul_mat4s(a, b, out),
            (Kernel::SlerpQuats, [a, b]) => batch::slerp_quats(a, b, 0.5, out),
            (Kernel::SlerpQuatsEach, [a, b, t]) => batch::slerp_quats_each(a, b, t, out),
            (Kernel::TransformPoints, [m, p]) => batch::transform_points(m, p, out),
            (Kernel::RotateVec3s, [r, v]) => batch::rotate_vec3s(r, v, out),
            (Kernel::FromEuler, [a]) => batch::from_euler(order, a, out),
            (Kernel::ToEuler, [q]) => batch::to_euler(order, q, out),
            (Kernel::NormalizeQuats, [q]) => batch::normalize_quats(q, out),
            (k, ins) => panic!("{k:?} with {} inputs", ins.len()),
        }
    }
    let mut checked = 0;
    for kernel in Kernel::ALL {
        let strides = kernel.strides();
        assert_eq!(Kernel::ALL.iter().filter(|k| **k == kernel).count(), 1);
        // Right lengths for n = 0..3, and every single length off by a little.
        for n in 0..3 {
            let good: Vec<usize> = strides
                .iter()
                .map(|&s| if s == 0 { 16 } else { s * n })
                .collect();
            assert_eq!(kernel.count(&good), Ok(n), "{kernel:?} {good:?}");
            run(kernel, &good).unwrap();
            for i in 0..good.len() {
                for delta in [1, 2, 3, 5, 16] {
                    for len in [good[i] + delta, good[i].saturating_sub(delta)] {
                        let mut lens = good.clone();
                        lens[i] = len;
                        // Same variant, arg and numbers, hence the same message.
                        let got = kernel.count(&lens).map(|_| ());
                        assert_eq!(got, run(kernel, &lens), "{kernel:?} {lens:?}");
                        checked += 1;
                    }
                }
            }
        }
        // A wrong number of lengths is an error, never a panic.
        for k in [0, strides.len() - 1, strides.len() + 1] {
            assert_eq!(
                kernel.count(&vec![0; k]),
                Err(Error::OutOfRange {
                    arg: "lens",
                    expected: "one length per slice argument"
                })
            );
        }
        // Lengths near usize::MAX neither panic nor overflow.
        for len in [usize::MAX, usize::MAX - 1, usize::MAX / 3] {
            let _ = kernel.count(&vec![len; strides.len()]);
            let mut lens = vec![0; strides.len()];
            lens[0] = len;
            let _ = kernel.count(&lens);
        }
    }
    assert!(checked > 500);
    // The table of strides, as the kernels' docs state it.
    assert_eq!(Kernel::ComposeTrs.strides(), [3, 4, 3, 16]);
    assert_eq!(Kernel::SlerpQuatsEach.strides(), [4, 4, 1, 4]);
    assert_eq!(Kernel::TransformPoints.strides(), [0, 3, 3]);
    assert_eq!(Kernel::FromEuler.strides(), [3, 4]);
    assert_eq!(Kernel::ToEuler.strides(), [4, 3]);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn batch_slerp_is_within_1e_6_rad_of_the_f64_slerp_everywhere() {
    let mut rng = Rng(17);
    let mut worst = 0.0f32;
    let mut a = Vec::new();
    let mut b = Vec::new();
    for i in 0..3000 {
        let q = rng.quat();
        let axis = rng.vec3().normalize();
        // Random pairs, nearly identical ones (down to 1e-7 rad), nearly opposite ones (q vs
        // about -q, the same rotation), and rotations nearly 180 degrees apart.
        let tiny = 10f32.powf(-7.0 * (rng.f() * 0.5 + 0.5));
        let r = match i % 4 {
            0 => rng.quat(),
            1 => q * Quat::from_axis_angle(axis, tiny),
            2 => -(q * Quat::from_axis_angle(axis, tiny)),
            _ => q * Quat::from_axis_angle(axis, core::f32::consts::PI - tiny),
        };
        a.extend(q.to_array());
        b.extend(r.to_array());
    }
    // Scaled inputs are normalized first.
    a[0..4].iter_mut().for_each(|v| *v *= 3.0);
    let mut out = vec![0.0; a.len()];
    for t in [0.0, 1e-3, 0.25, 0.5, 0.8, 1.0] {
        batch::slerp_quats(&a, &b, t, &mut out).unwrap();
        for i in 0..a.len() / 4 {
            let got = Quat::from_slice(&out[4 * i..4 * i + 4]);
            let exact = interp::slerp_exact(
                Quat::from_slice(&a[4 * i..]),
                Quat::from_slice(&b[4 * i..]),
                t,
            )
            .unwrap();
            let e = quat::angle_between(got, exact).unwrap();
            assert!(e < 1e-6, "pair {i} t {t}: {got} vs {exact} ({e:e} rad)");
            worst = worst.max(e);
            assert!((got.length() - 1.0).abs() < 1e-6);
        }
    }
    println!("batch slerp: worst {worst:e} rad against the f64 slerp");
    assert!(worst < 1e-6, "worst {worst:e} rad");
    // Outside [0, 1] and for zero inputs the f64 path is used.
    batch::slerp_quats(&a[..4], &b[..4], 1.5, &mut out[..4]).unwrap();
    let exact = interp::slerp_exact(Quat::from_slice(&a), Quat::from_slice(&b), 1.5).unwrap();
    assert!(quat::angle_between(Quat::from_slice(&out), exact).unwrap() < 1e-6);
    let e = batch::slerp_quats(&[0.0; 4], &b[..4], 0.5, &mut out[..4]).unwrap_err();
    assert_eq!(e, Error::ZeroLength { arg: "a" });
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn mat4_kernels_match_glam() {
    let mut rng = Rng(5);
    let n = 9;
    let ms: Vec<Mat4> = (0..2 * n)
        .map(|_| Mat4::from_scale_rotation_translation(rng.vec3(), rng.quat(), rng.vec3()))
        .collect();
    let (a, b) = ms.split_at(n);
    let mut out = vec![0.0; 16 * n];
    batch::mul_mat4s(
        &flat(a.iter().map(Mat4::to_cols_array)),
        &flat(b.iter().map(Mat4::to_cols_array)),
        &mut out,
    )
    .unwrap();
    for i in 0..n {
        assert_close(&out[16 * i..16 * i + 16], &(a[i] * b[i]).to_cols_array());
    }

    let points: Vec<Vec3> = (0..n).map(|_| rng.vec3()).collect();
    let fp = flat(points.iter().map(|p| p.to_array()));
    let mut out3 = vec![0.0; 3 * n];
    batch::transform_points(&a[0].to_cols_array(), &fp, &mut out3).unwrap();
    for (i, p) in points.iter().enumerate() {
        assert_eq!(
            &out3[3 * i..3 * i + 3],
            &a[0].transform_point3(*p).to_array()
        );
    }
    // A projective matrix divides by w, like gl-matrix and three.js.
    // A perspective projection (OpenGL style, fov 1 rad, aspect 1.5, near 0.1, far 100).
    let f = 1.0 / 0.5f32.tan();
    let proj = Mat4::from_cols_array(&[
        f / 1.5,
        0.0,
        0.0,
        0.0,
        0.0,
        f,
        0.0,
        0.0,
        0.0,
        0.0,
        -100.1 / 99.9,
        -1.0,
        0.0,
        0.0,
        -20.0 / 99.9,
        0.0,
    ]);
    batch::transform_points(&proj.to_cols_array(), &fp, &mut out3).unwrap();
    for (i, p) in points.iter().enumerate() {
        assert_close(&out3[3 * i..3 * i + 3], &proj.project_point3(*p).to_array());
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn euler_kernels_match_per_element_for_all_orders() {
    let mut rng = Rng(3);
    let n = 12;
    for order in EulerOrder::ALL {
        let angles: Vec<f32> = (0..3 * n).map(|_| rng.f() * 3.0).collect();
        let mut quats = vec![0.0; 4 * n];
        batch::from_euler(order, &angles, &mut quats).unwrap();
        let mut back = vec![0.0; 3 * n];
        batch::to_euler(order, &quats, &mut back).unwrap();
        for i in 0..n {
            let a = &angles[3 * i..3 * i + 3];
            // The batch conversion computes in f32 lanes: within 2.5e-7 per component of the
            // per-element one (f64, rounded once); see `from_euler_batch_accuracy`.
            let q = euler::from_euler(order, a[0], a[1], a[2]);
            let got = &quats[4 * i..4 * i + 4];
            for (g, w) in got.iter().zip(q.to_array()) {
                assert!(
                    (g - w).abs() <= 2.5e-7,
                    "{order} element {i}: {got:?} vs {q}"
                );
            }
            // Away from gimbal lock (these angles are) the f32 extraction is within a few
            // ulp of the per-element one (f64, rounded once); the round trip near lock is in
            // the accuracy tests.
            let want = euler::to_euler(order, Quat::from_slice(got)).unwrap();
            for (g, w) in back[3 * i..3 * i + 3].iter().zip(want) {
                assert!(
                    (g - w).abs() <= 1e-6,
                    "{order} element {i}: {back:?} vs {want:?}"
                );
            }
        }
    }
}

/// The batch Euler conversion's documented accuracy, over all orders and the whole range of
/// angles its reduction takes (`|angle| <= 16384`), against the f64 conversion; beyond that
/// and for non-finite angles it is the per-element conversion exactly.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn from_euler_batch_accuracy() {
    let mut rng = Rng(29);
    let mut worst = 0.0f32;
    for order in EulerOrder::ALL {
        for scale in [1.0, 4.0, 100.0, 16384.0] {
            let n = 203;
            let mut angles: Vec<f32> = (0..3 * n).map(|_| rng.f() * scale).collect();
            // Exact multiples of pi/2 and their neighbours: the quadrant boundaries.
            for (i, k) in (-8..8).enumerate() {
                angles[i] = k as f32 * core::f32::consts::FRAC_PI_2;
                angles[3 * n - 1 - i] = f32::from_bits(angles[i].to_bits() + 1);
            }
            let mut quats = vec![0.0; 4 * n];
            batch::from_euler(order, &angles, &mut quats).unwrap();
            for i in 0..n {
                let a = &angles[3 * i..3 * i + 3];
                let want = euler::from_euler(order, a[0], a[1], a[2]).to_array();
                for (g, w) in quats[4 * i..4 * i + 4].iter().zip(want) {
                    worst = worst.max((g - w).abs());
                }
            }
        }
        let odd = [1e5, -3e7, f32::NAN, f32::INFINITY, 0.5, 16385.0];
        let mut quats = vec![0.0; 8];
        batch::from_euler(order, &odd, &mut quats).unwrap();
        for (i, a) in odd.chunks(3).enumerate() {
            let want = euler::from_euler(order, a[0], a[1], a[2]).to_array();
            let got = &quats[4 * i..4 * i + 4];
            assert!(
                got.iter()
                    .zip(want)
                    .all(|(g, w)| g.to_bits() == w.to_bits()),
                "{order}: {a:?} gives {got:?}, per element {want:?}"
            );
        }
    }
    assert!(worst <= 2.5e-7, "worst component error {worst:e}");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn wrong_lengths_are_errors_naming_the_argument_and_leave_out_untouched() {
    let q2 = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    let mut out = [7.0; 32];

    let e = batch::compose_trs(&[0.0; 6], &q2[..7], &[1.0; 6], &mut out).unwrap_err();
    assert!(
        matches!(
            e,
            Error::OutOfRange {
                arg: "rotations",
                ..
            }
        ),
        "{e}"
    );
    let e = batch::compose_trs(&[0.0; 5], &q2, &[1.0; 6], &mut out).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            arg: "translations",
            expected: 6,
            given: 5
        }
    );
    let e = batch::compose_trs(&[0.0; 6], &q2, &[1.0; 6], &mut out[..31]).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            arg: "out",
            expected: 32,
            given: 31
        }
    );
    assert!(out.iter().all(|v| *v == 7.0));

    let e = batch::mul_quats(&q2, &q2[..4], &mut out[..8]).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            arg: "b",
            expected: 8,
            given: 4
        }
    );
    let e = batch::slerp_quats_each(&q2, &q2, &[0.5], &mut out[..8]).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            arg: "t",
            expected: 2,
            given: 1
        }
    );
    let e = batch::transform_points(&[0.0; 15], &[0.0; 3], &mut out[..3]).unwrap_err();
    assert_eq!(
        e,
        Error::WrongLength {
            arg: "matrix",
            expected: 16,
            given: 15
        }
    );
    let e = batch::from_euler(EulerOrder::ALL[0], &[0.0; 4], &mut out[..4]).unwrap_err();
    assert!(matches!(e, Error::OutOfRange { arg: "angles", .. }), "{e}");
    assert!(e.to_string().contains("multiple of 3"), "{e}");

    // Values are checked where the per-element function checks them.
    let e = batch::slerp_quats(&q2, &q2, f32::NAN, &mut out[..8]).unwrap_err();
    assert_eq!(e, Error::NonFinite { arg: "t" });
    let e = batch::normalize_quats(&[0.0; 4], &mut out[..4]).unwrap_err();
    assert_eq!(e, Error::ZeroLength { arg: "quats" });

    // Empty batches are fine.
    batch::compose_trs(&[], &[], &[], &mut []).unwrap();
    batch::mul_quats(&[], &[], &mut []).unwrap();
    batch::hamilton_quats(&[], &[], &mut []).unwrap();
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn check_values_gives_exactly_the_kernels_error_without_computing() {
    // Quaternions from a small set of hostile components, in every position, so zero, tiny,
    // huge, NaN and infinite elements land at every index of four-lane blocks and the tail.
    let parts = [0.0, -0.0, 1.0, 0.5, 1e-45, 3e38, f32::NAN, f32::INFINITY];
    let mut seed = 7_u32;
    let mut next = || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as usize
    };
    let quats = |n: usize, next: &mut dyn FnMut() -> usize| -> Vec<f32> {
        (0..4 * n)
            .map(|_| {
                if next().is_multiple_of(5) {
                    parts[next() % parts.len()]
                } else {
                    0.5
                }
            })
            .collect()
    };
    let order: EulerOrder = "ZYX".parse().expect("order");
    for round in 0..400 {
        let n = 1 + round % 9;
        let a = quats(n, &mut next);
        let b = quats(n, &mut next);
        let ts: Vec<f32> = (0..n)
            .map(|_| [0.3, 0.0, 1.0, f32::NAN, 2.0][next() % 5])
            .collect();
        let t = [0.4, f32::NAN, f32::INFINITY, 1.5][round % 4];
        let mut out = vec![0.0; 4 * n];
        let mut out3 = vec![0.0; 3 * n];
        let cases = [
            (
                Kernel::SlerpQuats,
                batch::slerp_quats(&a, &b, t, &mut out).err(),
                [&a[..], &b[..], &[][..]],
            ),
            (
                Kernel::SlerpQuatsEach,
                batch::slerp_quats_each(&a, &b, &ts, &mut out).err(),
                [&a[..], &b[..], &ts[..]],
            ),
            (
                Kernel::ToEuler,
                batch::to_euler(order, &a, &mut out3).err(),
                [&a[..], &[][..], &[][..]],
            ),
            (
                Kernel::NormalizeQuats,
                batch::normalize_quats(&a, &mut out).err(),
                [&a[..], &[][..], &[][..]],
            ),
            (
                Kernel::MulQuats,
                batch::mul_quats(&a, &b, &mut out).err(),
                [&a[..], &b[..], &[][..]],
            ),
        ];
        for (kernel, got, inputs) in cases {
            assert_eq!(
                kernel.check_values(inputs, t).err(),
                got,
                "{kernel:?}, round {round}"
            );
            assert_eq!(kernel.checks_values(), kernel != Kernel::MulQuats);
        }
    }
}
