//! `Trs`: composition, the drift-free `set_rotation`, inverse, honest products, and the
//! decompositions (`from_mat4`, `decompose_polar`) on the inputs where peers fail: reflections,
//! tiny scales, 180-degree rotations, shear, singular and projective matrices.
#![allow(missing_docs)]
// A failed unwrap is a failed test, with the error in the message.
#![allow(clippy::unwrap_used)]

use crate::reference::SPECIAL_F32;
use nodrift::Error;
use nodrift::glam::{Mat3, Mat4, Quat, Vec3, Vec4};
use nodrift::trs::{SHEAR_TOLERANCE, Trs, decompose_polar};

/// The angle between two rotations in f64, `q` and `-q` being the same rotation.
fn angle(a: Quat, b: Quat) -> f64 {
    let a = [a.x, a.y, a.z, a.w].map(f64::from);
    let mut b = [b.x, b.y, b.z, b.w].map(f64::from);
    if a.iter().zip(&b).map(|(x, y)| x * y).sum::<f64>() < 0.0 {
        b = b.map(|v| -v);
    }
    let d: f64 = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt();
    let s: f64 = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x + y).powi(2))
        .sum::<f64>()
        .sqrt();
    2.0 * 2.0 * d.atan2(s) // 4D angle between unit quaternions, doubled: the rotation angle
}

fn rel(a: f32, b: f32) -> f64 {
    (f64::from(a) - f64::from(b)).abs() / f64::from(b).abs()
}

/// Each column of `a` within `tol` of `b`'s, relative to `b`'s column length.
fn cols_close(a: &Mat4, b: &Mat4, tol: f64) -> bool {
    (0..4).all(|j| {
        let (ca, cb) = (a.col(j), b.col(j));
        let scale = f64::from(cb.truncate().length()).max(if j == 3 { 1.0 } else { 0.0 });
        f64::from((ca - cb).length()) <= tol * scale.max(f64::MIN_POSITIVE)
    })
}

/// Checks decompose(compose(t, r, s)): magnitudes of the scale within `tol` relative, the
/// reflection on x, the recomposed matrix equal, and for positive scales the parts themselves.
fn check_round_trip(t: Vec3, r: Quat, s: Vec3, tol: f64) {
    let m = Mat4::from_scale_rotation_translation(s, r, t);
    let d = Trs::from_mat4(&m).unwrap_or_else(|e| panic!("{t} {r} {s}: {e}"));
    for i in 0..3 {
        assert!(
            rel(d.scale[i].abs(), s[i].abs()) <= tol,
            "scale {i}: {} vs {s}",
            d.scale
        );
    }
    let negative =
        s.x.is_sign_negative() as u8 + s.y.is_sign_negative() as u8 + s.z.is_sign_negative() as u8;
    assert_eq!(
        d.scale.x < 0.0,
        negative % 2 == 1,
        "reflection goes to x: {}",
        d.scale
    );
    assert!(d.scale.y > 0.0 && d.scale.z > 0.0, "{}", d.scale);
    assert_eq!(d.translation, t);
    assert!(
        cols_close(&d.to_mat4(), &m, tol),
        "recompose {s} {r}: {} vs {m}",
        d.to_mat4()
    );
    if negative == 0 {
        assert!(
            angle(d.rotation, r) <= tol,
            "rotation {} vs {r}: {}",
            d.rotation,
            angle(d.rotation, r)
        );
    }
}

fn axis_angle(axis: Vec3, a: f32) -> Quat {
    Quat::from_axis_angle(axis.normalize(), a)
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn compose_and_transform_agree_with_glam() {
    let t = Trs::new(
        Vec3::new(1.0, -2.0, 3.0),
        axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.8),
        Vec3::new(1.3, 0.7, -2.1),
    );
    let m = t.to_mat4();
    assert_eq!(
        m,
        Mat4::from_scale_rotation_translation(t.scale, t.rotation, t.translation)
    );
    let p = Vec3::new(0.3, -0.4, 2.0);
    assert!((t.transform_point(p) - m.transform_point3(p)).length() < 1e-5);
    assert!((t.transform_vector(p) - m.transform_vector3(p)).length() < 1e-5);
    assert_eq!(Trs::default(), Trs::IDENTITY);
    assert_eq!(Trs::IDENTITY.to_mat4(), Mat4::IDENTITY);
    assert_eq!(
        Trs::from_scale_rotation_translation(t.scale, t.rotation, t.translation),
        t
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn set_rotation_keeps_scale_bit_exact() {
    let scale = Vec3::new(1.3, 0.7, 2.1);
    let mut t = Trs::new(Vec3::ONE, Quat::IDENTITY, scale);
    for i in 0..100_000u32 {
        t.set_rotation(axis_angle(Vec3::new(1.0, 2.0, 3.0), i as f32 * 0.02));
        assert_eq!(
            t.scale.to_array().map(f32::to_bits),
            scale.to_array().map(f32::to_bits)
        );
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn decompose_edge_cases_round_trip() {
    let rotations = [
        Quat::IDENTITY,
        axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.7),
        Quat::from_rotation_x(core::f32::consts::PI),
        Quat::from_rotation_y(core::f32::consts::PI),
        Quat::from_rotation_z(core::f32::consts::PI),
        axis_angle(Vec3::new(1.0, 1.0, 0.0), core::f32::consts::PI),
        axis_angle(Vec3::new(-1.0, 0.3, 0.2), core::f32::consts::PI - 1e-4),
        Quat::from_xyzw(0.0, 0.0, 0.0, -1.0),
    ];
    let scales = [
        Vec3::ONE,
        Vec3::new(1.3, 0.7, 2.1),
        Vec3::new(-1.0, 1.0, 1.0),
        Vec3::new(1.0, -1.0, 1.0),
        Vec3::new(1.0, 1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
        Vec3::splat(-2.0),
        Vec3::splat(1e-6),
        Vec3::new(1e-6, 1.0, 1e3),
        Vec3::new(-1e-6, 2e-6, 3e-6),
        Vec3::splat(1e6),
    ];
    for r in rotations {
        for s in scales {
            check_round_trip(Vec3::new(5.0, -6.0, 7.0), r, s, 1e-6);
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn gl_matrix_failure_is_fixed() {
    // gl-matrix recomposes scale (-1, 1, 1) with an error of about 1.0 (ANCHORS.md).
    let m = Mat4::from_scale_rotation_translation(
        Vec3::new(-1.0, 1.0, 1.0),
        Quat::IDENTITY,
        Vec3::ZERO,
    );
    let d = Trs::from_mat4(&m).unwrap();
    assert_eq!(d.scale, Vec3::new(-1.0, 1.0, 1.0));
    assert!(angle(d.rotation, Quat::IDENTITY) < 1e-7);
    assert_eq!(d.to_mat4(), m);
    // A reflection on y is moved to x, with a half turn about z; the matrix is the same.
    let m = Mat4::from_scale_rotation_translation(
        Vec3::new(2.0, -3.0, 4.0),
        Quat::IDENTITY,
        Vec3::ZERO,
    );
    let d = Trs::from_mat4(&m).unwrap();
    assert_eq!(d.scale, Vec3::new(-2.0, 3.0, 4.0));
    assert!(angle(d.rotation, Quat::from_rotation_z(core::f32::consts::PI)) < 1e-7);
    assert!(d.to_mat4().abs_diff_eq(m, 1e-6));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn decompose_errors_are_specific() {
    let mut nan = Mat4::IDENTITY;
    nan.y_axis.z = f32::NAN;
    assert_eq!(Trs::from_mat4(&nan), Err(Error::NonFinite { arg: "m" }));
    let mut inf = Mat4::IDENTITY;
    inf.w_axis.x = f32::INFINITY;
    assert_eq!(Trs::from_mat4(&inf), Err(Error::NonFinite { arg: "m" }));

    let mut projection = Mat4::IDENTITY;
    projection.z_axis.w = -1.0; // what a perspective matrix has
    assert_eq!(Trs::from_mat4(&projection), Err(Error::ProjectiveMatrix));
    let mut w2 = Mat4::IDENTITY;
    w2.w_axis.w = 2.0;
    assert_eq!(decompose_polar(&w2), Err(Error::ProjectiveMatrix));

    let flat = Mat4::from_scale(Vec3::new(1.0, 0.0, 1.0));
    assert!(
        matches!(Trs::from_mat4(&flat), Err(Error::SingularMatrix { determinant }) if determinant == 0.0)
    );
    let collinear = Mat4::from_cols(Vec4::X, Vec4::new(2.0, 0.0, 0.0, 0.0), Vec4::Z, Vec4::W);
    assert!(matches!(
        Trs::from_mat4(&collinear),
        Err(Error::SingularMatrix { .. })
    ));
    assert!(matches!(
        decompose_polar(&collinear),
        Err(Error::SingularMatrix { .. })
    ));
    assert!(matches!(
        Trs::from_mat4(&Mat4::ZERO),
        Err(Error::ProjectiveMatrix)
    ));

    // 45 degrees between x and y: |cos| = 0.7071, reported as the shear.
    let sheared = Mat4::from_cols(Vec4::X, Vec4::new(1.0, 1.0, 0.0, 0.0), Vec4::Z, Vec4::W);
    match Trs::from_mat4(&sheared) {
        Err(Error::ShearedMatrix { shear }) => {
            assert!((shear - core::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6)
        }
        other => panic!("{other:?}"),
    }
    // Slight shear: rejected by default, accepted with a looser tolerance.
    let slight = Mat4::from_cols(Vec4::X, Vec4::new(1e-4, 1.0, 0.0, 0.0), Vec4::Z, Vec4::W);
    assert!(
        matches!(Trs::from_mat4(&slight), Err(Error::ShearedMatrix { shear }) if shear > SHEAR_TOLERANCE)
    );
    assert!(Trs::from_mat4_with_tolerance(&slight, 1e-3).is_ok());
    assert!(Trs::from_mat4_with_tolerance(&Mat4::IDENTITY, f32::NAN).is_err());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn polar_finds_the_rotation_of_a_stretch() {
    // A = R0 * P with P symmetric positive definite: the polar rotation is exactly R0.
    let r0 = axis_angle(Vec3::new(0.2, -1.0, 0.5), 2.0);
    let p = Mat3::from_cols(
        Vec3::new(2.0, 0.3, 0.0),
        Vec3::new(0.3, 1.0, 0.1),
        Vec3::new(0.0, 0.1, 1.5),
    );
    let a = Mat3::from_quat(r0) * p;
    let mut m = Mat4::from_mat3(a);
    m.w_axis = Vec4::new(1.0, 2.0, 3.0, 1.0);
    let polar = decompose_polar(&m).unwrap();
    assert!(
        angle(polar.rotation, r0) < 1e-6,
        "{}",
        angle(polar.rotation, r0)
    );
    assert!(
        (polar.scale - Vec3::new(2.0, 1.0, 1.5)).abs().max_element() < 1e-5,
        "{}",
        polar.scale
    );
    assert_eq!(polar.translation, Vec3::new(1.0, 2.0, 3.0));
    // The residual is the off-diagonal part of P: sqrt(2 * (0.3^2 + 0.1^2)).
    assert!(
        (polar.residual - (2.0f32 * (0.09 + 0.01)).sqrt()).abs() < 1e-5,
        "{}",
        polar.residual
    );
    assert!(Trs::from_mat4(&m).is_err());

    // With a reflection, the rotation is still a rotation and the scale's x is negative.
    let reflected = m * Mat4::from_scale(Vec3::new(1.0, -1.0, 1.0));
    let polar = decompose_polar(&reflected).unwrap();
    assert!(
        polar.scale.x < 0.0 && polar.scale.y > 0.0 && polar.scale.z > 0.0,
        "{}",
        polar.scale
    );
    assert!((Mat3::from_quat(polar.rotation).determinant() - 1.0).abs() < 1e-5);

    // On a TRS it agrees with from_mat4, with a rounding-sized residual.
    let trs = Trs::new(
        Vec3::X,
        axis_angle(Vec3::new(1.0, 2.0, 3.0), 2.5),
        Vec3::new(-1.3, 0.7, 2.1),
    );
    let polar = decompose_polar(&trs.to_mat4()).unwrap();
    let direct = Trs::from_mat4(&trs.to_mat4()).unwrap();
    assert!(polar.residual < 1e-6, "{}", polar.residual);
    assert!(angle(polar.rotation, direct.rotation) < 1e-6);
    assert!((polar.scale - direct.scale).abs().max_element() < 1e-6);
    assert!(polar.trs().to_mat4().abs_diff_eq(trs.to_mat4(), 1e-5));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn inverse_matrix_is_the_inverse() {
    for s in [
        Vec3::ONE,
        Vec3::new(1.3, 0.7, -2.1),
        Vec3::splat(1e-3),
        Vec3::new(-1.0, 1.0, 1.0),
    ] {
        let t = Trs::new(
            Vec3::new(4.0, -1.0, 2.0),
            axis_angle(Vec3::new(3.0, -1.0, 2.0), 2.2),
            s,
        );
        let product = t.inverse_matrix() * t.to_mat4();
        assert!(product.abs_diff_eq(Mat4::IDENTITY, 2e-6), "{s}: {product}");
        assert!(cols_close(
            &t.inverse_matrix(),
            &t.to_mat4().inverse(),
            1e-5
        ));
    }
    // Zero scale: no panic, no finite garbage.
    let zero = Trs::new(Vec3::ONE, Quat::IDENTITY, Vec3::new(0.0, 1.0, 1.0));
    assert!(!zero.inverse_matrix().is_finite());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn try_inverse_matrix_is_inverse_matrix_or_an_error() {
    let r = axis_angle(Vec3::new(3.0, -1.0, 2.0), 2.2);
    for s in [
        Vec3::ONE,
        Vec3::new(1.3, 0.7, -2.1),
        Vec3::splat(1e-3),
        Vec3::new(-1.0, 1.0, 1.0),
        Vec3::splat(1e-30),
    ] {
        let t = Trs::new(Vec3::new(4.0, -1.0, 2.0), r, s);
        let want = t.inverse_matrix().to_cols_array().map(f32::to_bits);
        let got = t
            .try_inverse_matrix()
            .unwrap()
            .to_cols_array()
            .map(f32::to_bits);
        assert_eq!(got, want, "{s}: bit for bit");
    }
    for s in [
        Vec3::new(0.0, 1.0, 1.0),
        Vec3::new(2.0, -0.0, 1.0),
        Vec3::ZERO,
    ] {
        let t = Trs::new(Vec3::ONE, r, s);
        assert_eq!(
            t.try_inverse_matrix(),
            Err(Error::SingularMatrix {
                determinant: s.x * s.y * s.z
            }),
            "{s}"
        );
    }
    let out_of_range = Err(Error::OutOfRange {
        arg: "trs",
        expected: "a transform whose inverse fits in f32",
    });
    // 1 / 1e-39 overflows f32; so does a huge translation over a tiny scale.
    let tiny = Trs::new(Vec3::ONE, r, Vec3::new(1.0, 1e-39, 1.0));
    assert!(!tiny.inverse_matrix().is_finite());
    assert_eq!(tiny.try_inverse_matrix(), out_of_range);
    let far = Trs::new(Vec3::splat(1e30), Quat::IDENTITY, Vec3::splat(1e-10));
    assert!(far.inverse_matrix().x_axis.is_finite());
    assert_eq!(far.try_inverse_matrix(), out_of_range);
    let nan = Trs::new(
        Vec3::ONE,
        Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0),
        Vec3::ONE,
    );
    assert_eq!(nan.try_inverse_matrix(), out_of_range);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn inverse_only_when_it_is_a_trs() {
    let r = axis_angle(Vec3::new(1.0, 2.0, 3.0), 1.1);
    // Uniform scale: exact closed form.
    let uniform = Trs::new(Vec3::new(1.0, 2.0, 3.0), r, Vec3::splat(-2.5));
    let inv = uniform.inverse().unwrap();
    assert!(cols_close(&inv.to_mat4(), &uniform.inverse_matrix(), 1e-6));
    assert_eq!(inv.scale, Vec3::splat(-0.4));
    // Identity rotation: exact, any scale.
    let axis_scaled = Trs::new(
        Vec3::new(1.0, 2.0, 3.0),
        Quat::IDENTITY,
        Vec3::new(2.0, 4.0, -8.0),
    );
    let inv = axis_scaled.inverse().unwrap();
    assert_eq!(
        inv,
        Trs::new(
            Vec3::new(-0.5, -0.5, 0.375),
            Quat::IDENTITY,
            Vec3::new(0.5, 0.25, -0.125)
        )
    );
    // A quarter turn swaps axes: still a TRS, with the scale permuted.
    let quarter = Trs::new(
        Vec3::X,
        Quat::from_rotation_z(core::f32::consts::FRAC_PI_2),
        Vec3::new(2.0, 3.0, 4.0),
    );
    let inv = quarter.inverse().unwrap();
    assert!(cols_close(&inv.to_mat4(), &quarter.inverse_matrix(), 1e-6));
    assert!(
        (inv.scale - Vec3::new(1.0 / 3.0, 0.5, 0.25))
            .abs()
            .max_element()
            < 1e-6,
        "{}",
        inv.scale
    );
    // Non-uniform scale under a general rotation: the inverse has shear, so no TRS.
    let general = Trs::new(Vec3::X, r, Vec3::new(1.0, 2.0, 3.0));
    assert!(matches!(general.inverse(), Err(Error::ShearedMatrix { shear }) if shear > 0.1));

    assert!(matches!(
        Trs::new(Vec3::X, r, Vec3::new(1.0, 0.0, 1.0)).inverse(),
        Err(Error::SingularMatrix { .. })
    ));
    assert_eq!(
        Trs::new(Vec3::NAN, r, Vec3::ONE).inverse(),
        Err(Error::NonFinite { arg: "self" })
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn products_are_honest_about_shear() {
    let parent_uniform = Trs::new(
        Vec3::new(1.0, 0.0, 0.0),
        Quat::from_rotation_y(0.4),
        Vec3::splat(2.0),
    );
    let parent_stretched = Trs::new(Vec3::ZERO, Quat::IDENTITY, Vec3::new(2.0, 1.0, 1.0));
    let child = Trs::new(
        Vec3::new(0.0, 1.0, 0.0),
        Quat::from_rotation_z(0.5),
        Vec3::new(1.0, 3.0, 1.0),
    );

    let exact = parent_uniform.try_mul(&child).unwrap();
    assert!(cols_close(
        &exact.to_mat4(),
        &parent_uniform.mul_matrix(&child),
        1e-6
    ));
    assert_eq!(
        parent_uniform.mul_matrix(&child),
        parent_uniform.to_mat4() * child.to_mat4()
    );

    // The classic case: a stretched parent and a rotated child. The product has shear.
    match parent_stretched.try_mul(&child) {
        Err(Error::ShearedMatrix { shear }) => {
            let m = parent_stretched.mul_matrix(&child);
            assert!((shear - nodrift::matrix::orthogonality_error(&m)).abs() < 1e-6);
            assert!(shear > 0.1);
        }
        other => panic!("{other:?}"),
    }
    // A child without rotation composes exactly under any parent.
    let unrotated = Trs::new(
        Vec3::new(1.0, 1.0, 1.0),
        Quat::IDENTITY,
        Vec3::new(1.0, 3.0, 1.0),
    );
    let p = parent_stretched.try_mul(&unrotated).unwrap();
    assert_eq!(
        p,
        Trs::new(
            Vec3::new(2.0, 1.0, 1.0),
            Quat::IDENTITY,
            Vec3::new(2.0, 3.0, 1.0)
        )
    );
    assert_eq!(
        parent_stretched.try_mul(&Trs::new(
            Vec3::ZERO,
            Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0),
            Vec3::ONE
        )),
        Err(Error::NonFinite { arg: "other" })
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn lerp_interpolates_each_part() {
    let a = Trs::new(Vec3::ZERO, Quat::IDENTITY, Vec3::ONE);
    let b = Trs::new(
        Vec3::new(2.0, 4.0, 6.0),
        Quat::from_rotation_x(1.2),
        Vec3::new(3.0, 1.0, 5.0),
    );
    let mid = a.lerp(&b, 0.5).unwrap();
    assert_eq!(mid.translation, Vec3::new(1.0, 2.0, 3.0));
    assert_eq!(mid.scale, Vec3::new(2.0, 1.0, 3.0));
    assert!(angle(mid.rotation, Quat::from_rotation_x(0.6)) < 1e-6);
    assert!(angle(a.lerp(&b, 1.0).unwrap().rotation, b.rotation) < 1e-6);
    assert!(a.lerp(&b, f32::NAN).is_err());
    assert_eq!(
        a.lerp(&Trs::new(Vec3::INFINITY, Quat::IDENTITY, Vec3::ONE), 0.5),
        Err(Error::NonFinite { arg: "other" })
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn nothing_panics_on_hostile_floats() {
    for &a in &SPECIAL_F32 {
        for &b in &SPECIAL_F32 {
            let m = Mat4::from_cols(
                Vec4::new(a, b, 0.0, 0.0),
                Vec4::new(0.0, a, b, 0.0),
                Vec4::new(b, 0.0, 1.0, 0.0),
                Vec4::new(a, b, a, 1.0),
            );
            for t in [Trs::from_mat4(&m), decompose_polar(&m).map(|p| p.trs())]
                .into_iter()
                .flatten()
            {
                assert!(t.is_finite(), "{m}: {t:?}");
            }
            let t = Trs::new(
                Vec3::splat(a),
                Quat::from_xyzw(a, b, 0.0, 1.0),
                Vec3::new(a, b, 1.0),
            );
            let _ = t.inverse_matrix();
            if let Ok(m) = t.try_inverse_matrix() {
                assert!(m.is_finite(), "{t:?}: {m}");
            }
            let _ = t.to_mat4();
            for t in [t.inverse(), t.try_mul(&t), t.lerp(&Trs::IDENTITY, 0.5)]
                .into_iter()
                .flatten()
            {
                assert!(t.is_finite(), "{t:?}");
            }
        }
    }
}

#[cfg(not(target_family = "wasm"))]
mod properties {
    use super::*;
    use proptest::prelude::{Strategy, *};

    /// A scale component: sign times a log-uniform magnitude in [1e-6, 1e6].
    fn scale_component() -> impl Strategy<Value = f32> {
        (any::<bool>(), -6.0f64..6.0).prop_map(|(neg, e)| {
            let v = 10f64.powf(e) as f32;
            if neg { -v } else { v }
        })
    }

    fn rotation() -> impl Strategy<Value = Quat> {
        // Uniform over the sphere of unit quaternions, plus 180-degree turns.
        prop_oneof![
            (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
                .prop_filter("not tiny", |(x, y, z, w)| x * x + y * y + z * z + w * w
                    > 0.01)
                .prop_map(|(x, y, z, w)| Quat::from_xyzw(x, y, z, w).normalize()),
            (-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0)
                .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 0.01)
                .prop_map(|(x, y, z)| Quat::from_axis_angle(
                    Vec3::new(x, y, z).normalize(),
                    core::f32::consts::PI
                )),
        ]
    }

    fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
        (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn decompose_compose_within_1e6(t in vec3(1e3), r in rotation(),
                                        sx in scale_component(), sy in scale_component(), sz in scale_component()) {
            check_round_trip(t, r, Vec3::new(sx, sy, sz), 1e-6);
        }

        #[test]
        fn polar_of_a_trs_has_no_residual(t in vec3(1e3), r in rotation(),
                                          sx in scale_component(), sy in scale_component(), sz in scale_component()) {
            let s = Vec3::new(sx, sy, sz);
            let m = Mat4::from_scale_rotation_translation(s, r, t);
            let p = decompose_polar(&m).unwrap();
            prop_assert!(f64::from(p.residual) <= 1e-6 * f64::from(s.abs().max_element()), "{} for {s}", p.residual);
        }

        #[test]
        fn inverse_matrix_inverts(t in vec3(10.0), r in rotation(), s in vec3(10.0)
                                  .prop_filter("not tiny", |s| s.abs().min_element() > 0.1)) {
            let trs = Trs::new(t, r, s);
            let p = trs.inverse_matrix().transform_point3(trs.transform_point(Vec3::new(0.5, -0.25, 1.0)));
            prop_assert!((p - Vec3::new(0.5, -0.25, 1.0)).length() < 1e-4, "{p}");
        }

        #[test]
        fn uniform_products_are_exact(a in rotation(), b in rotation(), s in scale_component(),
                                      child_scale in vec3(4.0), ta in vec3(10.0), tb in vec3(10.0)) {
            let parent = Trs::new(ta, a, Vec3::splat(s.clamp(-100.0, 100.0)));
            let child = Trs::new(tb, b, child_scale);
            let product = parent.try_mul(&child).unwrap();
            let exact = parent.mul_matrix(&child);
            prop_assert!(product.to_mat4().abs_diff_eq(exact, 1e-5 * exact.abs().to_cols_array().iter().fold(1.0f32, |m, v| m.max(*v))));
        }
    }
}

/// One matrix -> quaternion in the crate: `quat::from_mat3` and the rotation of
/// `Trs::from_mat4` agree for rotation matrices, including near 180 degrees and on the ties of
/// Shepperd's branches (trace equal to a diagonal entry), to f32 rounding: the f32 matrix is
/// orthonormal only to rounding, and one normalizes its columns, the other takes the nearest
/// rotation, before the same Shepperd step.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn from_mat3_and_trs_from_mat4_agree_on_the_rotation() {
    let mut cases: Vec<Quat> = (0..200)
        .map(|i| {
            let k = i as f32;
            let axis = Vec3::new((k * 0.37).sin(), (k * 0.73).cos(), (k * 1.31).sin() + 0.1);
            axis_angle(axis, (k * 0.618).rem_euclid(1.0) * core::f32::consts::TAU)
        })
        .collect();
    cases.extend([
        Quat::IDENTITY,
        Quat::from_rotation_x(core::f32::consts::PI),
        Quat::from_rotation_y(core::f32::consts::PI - 1e-4),
        Quat::from_rotation_z(core::f32::consts::FRAC_PI_2),
        Quat::from_xyzw(0.5, 0.5, 0.5, 0.5),
    ]);
    for q in cases {
        let m = Mat3::from_quat(q);
        let a = nodrift::quat::from_mat3(&m).unwrap();
        let b = Trs::from_mat4(&Mat4::from_mat3(m)).unwrap().rotation;
        let angle = nodrift::quat::angle_between(a, b).unwrap();
        assert!(
            angle <= 2.5e-7,
            "{q}: from_mat3 {a} vs Trs::from_mat4 {b}: {angle:e} rad"
        );
        assert!(
            a.w >= 0.0 && b.w >= 0.0,
            "{q}: both in the hemisphere w >= 0"
        );
    }
}
