//! Every rotation function on the f32 values that break naive code: NaN, infinities, zeros,
//! denormals and huge values. None may panic; each answers with a value or a clear error.
#![allow(missing_docs)]

use crate::reference::SPECIAL_F32;
use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat3, Mat4, Quat, Vec3, Vec4};
use nodrift::{Error, interp, quat};

fn special_quats() -> Vec<Quat> {
    let mut out = Vec::new();
    for &a in &SPECIAL_F32 {
        for &b in &SPECIAL_F32 {
            out.push(Quat::from_xyzw(a, b, 0.5 * a, 1.0));
            out.push(Quat::from_xyzw(a, 0.0, 0.0, b));
        }
    }
    out
}

/// A result is acceptable if it is an error, or a finite value.
fn finite_or_err<T>(r: &nodrift::Result<T>, finite: impl Fn(&T) -> bool) -> bool {
    r.as_ref().map_or(true, finite)
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn no_function_panics_or_returns_non_finite_values_on_special_inputs() {
    let fq = |q: &Quat| q.is_finite();
    let v = Vec3::new(0.3, 0.4, 0.5);
    for q in special_quats() {
        for r in special_quats().into_iter().step_by(7) {
            assert!(finite_or_err(&quat::mul(q, r), fq));
            assert!(finite_or_err(&interp::slerp(q, r, 0.3), fq));
            assert!(finite_or_err(&interp::slerp_long(q, r, 0.3), fq));
            assert!(finite_or_err(&interp::nlerp(q, r, 0.3), fq));
            assert!(finite_or_err(&interp::squad(q, r, q, r, 0.3), fq));
            assert!(finite_or_err(&quat::angle_between(q, r), |a| a.is_finite()));
        }
        assert!(finite_or_err(&quat::normalize(q), fq));
        assert!(finite_or_err(&quat::inverse(q), fq));
        assert!(finite_or_err(&quat::rotate_vec3(q, v), |v| v.is_finite()));
        assert!(finite_or_err(&quat::to_axis_angle(q), |(a, t)| a
            .is_finite()
            && t.is_finite()));
        assert!(finite_or_err(&quat::to_mat3(q), |m| m.is_finite()));
        assert!(finite_or_err(&interp::log(q), fq));
        assert!(finite_or_err(&interp::exp(q), fq));
        assert!(finite_or_err(&interp::pow(q, 0.5), fq));
        assert!(finite_or_err(&interp::swing_twist(q, Vec3::Y), |(s, t)| s
            .is_finite()
            && t.is_finite()));
        for order in EulerOrder::ALL {
            assert!(finite_or_err(&euler::to_euler(order, q), |a| a
                .iter()
                .all(|x| x.is_finite())));
            let _ = euler::is_gimbal_locked(order, q);
        }
    }
    for &a in &SPECIAL_F32 {
        for &b in &SPECIAL_F32 {
            let d = Vec3::new(a, b, 1.0);
            assert!(finite_or_err(&quat::from_axis_angle(d, b), fq));
            assert!(finite_or_err(
                &interp::from_rotation_arc(d, Vec3::new(b, 1.0, a)),
                fq
            ));
            assert!(finite_or_err(
                &interp::look_rotation(d, Vec3::new(0.0, a, b)),
                fq
            ));
            assert!(finite_or_err(
                &euler::try_from_euler(EulerOrder::ALL[5], a, b, 0.1),
                fq
            ));
            let m = Mat3::from_cols(d, Vec3::new(b, 1.0, 0.0), Vec3::new(0.0, a, 1.0));
            assert!(finite_or_err(&quat::from_mat3(&m), fq));
            assert!(finite_or_err(&quat::from_mat4(&Mat4::from_mat3(m)), fq));
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn errors_name_what_is_wrong() {
    let nan = Quat::from_xyzw(f32::NAN, 0.0, 0.0, 1.0);
    assert_eq!(quat::normalize(nan), Err(Error::NonFinite { arg: "q" }));
    assert_eq!(
        quat::normalize(Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
        Err(Error::ZeroLength { arg: "q" })
    );
    assert_eq!(
        interp::slerp(Quat::IDENTITY, nan, 0.5),
        Err(Error::NonFinite { arg: "b" })
    );
    assert_eq!(
        interp::slerp(Quat::IDENTITY, Quat::IDENTITY, f32::NAN),
        Err(Error::NonFinite { arg: "t" })
    );
    assert_eq!(
        quat::from_axis_angle(Vec3::ZERO, 1.0),
        Err(Error::ZeroLength { arg: "axis" })
    );
    assert_eq!(
        quat::from_axis_angle(Vec3::X, f32::INFINITY),
        Err(Error::NonFinite { arg: "angle" })
    );
    assert!(matches!(
        quat::from_mat3(&Mat3::ZERO),
        Err(Error::SingularMatrix { .. })
    ));
    let mirror = Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0));
    assert!(matches!(
        quat::from_mat3(&mirror),
        Err(Error::Reflection { .. })
    ));
    let mut projective = Mat4::IDENTITY;
    projective.x_axis = Vec4::new(1.0, 0.0, 0.0, 0.5);
    assert_eq!(quat::from_mat4(&projective), Err(Error::ProjectiveMatrix));
    let flat = Mat3::from_cols(Vec3::X, Vec3::X, Vec3::Z);
    assert!(matches!(
        quat::from_mat3(&flat),
        Err(Error::SingularMatrix { .. })
    ));
    assert!(matches!(
        interp::look_rotation(Vec3::Y, Vec3::Y),
        Err(Error::OutOfRange { arg: "up", .. })
    ));
    let err = "XYZW".parse::<EulerOrder>().expect_err("not an order");
    assert!(
        err.to_string().contains("\"XYZW\"") && err.to_string().contains("-ext"),
        "{err}"
    );
    assert!(
        quat::inverse(Quat::from_xyzw(1e-40, 0.0, 0.0, 0.0)).is_err(),
        "1/|q|^2 overflows f32"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn denormal_and_huge_quaternions_are_rotations_too() {
    let tiny = Quat::from_xyzw(0.0, 1e-40, 0.0, 1e-40);
    let huge = Quat::from_xyzw(0.0, 3e38, 0.0, 3e38);
    let want = Quat::from_rotation_y(std::f32::consts::FRAC_PI_2);
    for q in [tiny, huge] {
        assert!(quat::angle_between(q, want).expect("valid") < 1e-6);
        assert!((quat::rotate_vec3(q, Vec3::Z).expect("valid") - Vec3::X).length() < 1e-6);
    }
    assert!(quat::mul(huge, huge).expect("valid").is_finite());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn seed_equations_in_their_correct_form() {
    // Eq. 5: yaw about z, then pitch about y, then roll about x is intrinsic ZYX.
    let (yaw, pitch, roll) = (0.4f32, -0.3f32, 1.1f32);
    let q = euler::from_euler("ZYX".parse().expect("order"), yaw, pitch, roll);
    let eq5 =
        Quat::from_rotation_z(yaw) * Quat::from_rotation_y(pitch) * Quat::from_rotation_x(roll);
    assert!(q.abs_diff_eq(eq5, 1e-6));
    // Eq. 6, corrected, for row vectors is the transpose of to_mat3: check the two typo entries.
    let q = quat::normalize(Quat::from_xyzw(0.1, 0.5, -0.3, 0.8)).expect("valid");
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let row_form = quat::to_mat3(q).expect("valid").transpose(); // row_form.col(j)[i] = entry (i, j)
    assert!(
        (row_form.col(1)[0] - (2.0 * x * y + 2.0 * w * z)).abs() < 1e-6,
        "entry (0,1)"
    );
    assert!(
        (row_form.col(2)[1] - (2.0 * y * z + 2.0 * w * x)).abs() < 1e-6,
        "entry (1,2)"
    );
    // Table 1 product: vector part v x v' + w v' + w' v.
    let (a, b) = (
        Quat::from_xyzw(0.1, 0.2, 0.3, 0.9),
        Quat::from_xyzw(-0.4, 0.5, 0.1, 0.7),
    );
    let (va, vb) = (a.xyz(), b.xyz());
    let want_v = va.cross(vb) + a.w * vb + b.w * va;
    let p = quat::hamilton(a, b);
    assert!((p.xyz() - want_v).length() < 1e-6 && (p.w - (a.w * b.w - va.dot(vb))).abs() < 1e-6);
}
