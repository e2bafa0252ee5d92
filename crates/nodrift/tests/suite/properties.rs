//! Property tests of the rotation invariants, with edge-case strategies (axis-aligned and
//! singular angles, tiny and huge magnitudes) besides uniform random floats. Native only:
//! proptest's runner is not built for the browser, where the suite's other modules run.
#![allow(clippy::unwrap_used)]

use std::f32::consts::{FRAC_PI_2, PI};

use crate::reference::{euler_matrix, matrix_angle, quat_angle, quat_matrix};
use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Quat, Vec3};
use nodrift::{interp, quat};
use proptest::prelude::*;

/// Angles that break naive code: zero, the singular values, +-pi, and tiny offsets from them.
fn angle() -> impl Strategy<Value = f32> {
    prop_oneof![
        3 => -PI..PI,
        1 => prop::sample::select(vec![0.0, FRAC_PI_2, -FRAC_PI_2, PI, -PI, 1e-7, -1e-7, 1e-30]),
        1 => (prop::sample::select(vec![0.0, FRAC_PI_2, -FRAC_PI_2, PI]), -1e-4f32..1e-4)
            .prop_map(|(s, d)| s + d),
    ]
}

/// Quaternion components of any magnitude, including denormal and huge ones, never all zero.
fn quaternion() -> impl Strategy<Value = Quat> {
    let comp = prop_oneof![
        4 => -1.0f32..1.0,
        1 => prop::sample::select(vec![0.0, 1.0, -1.0, 1e-40, 1e30, -1e30, 0.5]),
    ];
    [comp.clone(), comp.clone(), comp.clone(), comp]
        .prop_map(Quat::from_array)
        .prop_filter("not zero", |q| q.to_array().iter().any(|c| *c != 0.0))
}

fn order() -> impl Strategy<Value = EulerOrder> {
    prop::sample::select(EulerOrder::ALL.to_vec())
}

fn direction() -> impl Strategy<Value = Vec3> {
    [-1.0f32..1.0, -1.0f32..1.0, -1.0f32..1.0]
        .prop_map(Vec3::from_array)
        .prop_filter("not zero", |v| v.length() > 1e-3)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn euler_round_trips_for_any_angles(order in order(), a in angle(), b in angle(), c in angle()) {
        let q = euler::from_euler(order, a, b, c);
        let back = euler::to_euler(order, q).unwrap();
        let err = matrix_angle(&quat_matrix(q), &euler_matrix(order, back.map(f64::from)));
        prop_assert!(err <= 1e-6, "{} ({}, {}, {}) -> {:?}: {:e}", order, a, b, c, back, err);
    }

    #[test]
    fn outputs_are_unit_for_inputs_of_any_length(q in quaternion(), r in quaternion(), t in 0.0f32..1.0) {
        for out in [
            quat::normalize(q).unwrap(),
            quat::mul(q, r).unwrap(),
            interp::slerp(q, r, t).unwrap(),
            interp::pow(q, t).unwrap(),
        ] {
            prop_assert!((out.length() - 1.0).abs() <= 2e-7, "|{:?}| = {}", out, out.length());
        }
    }

    #[test]
    fn q_and_minus_q_are_the_same_rotation(q in quaternion(), order in order(), v in direction()) {
        prop_assert_eq!(euler::to_euler(order, q).unwrap(), euler::to_euler(order, -q).unwrap());
        prop_assert!(quat::angle_between(q, -q).unwrap() <= 1e-7);
        let (a, b) = (quat::rotate_vec3(q, v).unwrap(), quat::rotate_vec3(-q, v).unwrap());
        prop_assert!((a - b).length() <= 1e-6);
        let (axis, angle) = quat::to_axis_angle(q).unwrap();
        prop_assert_eq!(quat::to_axis_angle(-q).unwrap(), (axis, angle));
    }

    #[test]
    fn rotation_preserves_length_and_matches_the_matrix(q in quaternion(), v in direction()) {
        let r = quat::rotate_vec3(q, v).unwrap();
        prop_assert!((r.length() - v.length()).abs() <= 1e-6 * v.length().max(1.0));
        let m = quat::to_mat3(q).unwrap();
        prop_assert!((m * v - r).length() <= 1e-6);
    }

    #[test]
    fn composition_order_first_right_then_left(order in order(), a in angle(), b in angle(), c in angle()) {
        // Intrinsic XYZ == extrinsic ZYX with the angles reversed, for every sequence.
        let reversed = order.reversed();
        let q1 = euler::from_euler(order, a, b, c);
        let q2 = euler::from_euler(reversed, c, b, a);
        prop_assert!(quat_angle(q1, q2) <= 3e-7);
        // mul(p, q) applies q first: rotating by it equals rotating by q, then p.
        let (p, q) = (Quat::from_rotation_x(a), Quat::from_rotation_y(b));
        let v = Vec3::new(0.3, -0.5, 0.8);
        let lhs = quat::rotate_vec3(quat::mul(p, q).unwrap(), v).unwrap();
        let rhs = quat::rotate_vec3(p, quat::rotate_vec3(q, v).unwrap()).unwrap();
        prop_assert!((lhs - rhs).length() <= 1e-6);
    }

    #[test]
    fn axis_angle_round_trips(axis in direction(), angle in 0.0f32..PI) {
        let q = quat::from_axis_angle(axis, angle).unwrap();
        let (axis2, angle2) = quat::to_axis_angle(q).unwrap();
        let q2 = quat::from_axis_angle(axis2, angle2).unwrap();
        prop_assert!(quat_angle(q, q2) <= 1e-6);
        prop_assert!((axis2.length() - 1.0).abs() <= 1e-6);
    }

    #[test]
    fn log_exp_pow_agree(q in quaternion(), t in -2.0f32..2.0) {
        let u = quat::normalize(q).unwrap();
        let back = interp::exp(interp::log(u).unwrap()).unwrap();
        prop_assert!(quat_angle(u, back) <= 1e-6 && (back.length() - 1.0).abs() <= 1e-6);
        // pow(q, t) turns t times as far about the same axis (the short way).
        let (axis, angle) = quat::to_axis_angle(u).unwrap();
        let want = quat::from_axis_angle(axis, angle * t).unwrap();
        prop_assert!(quat_angle(interp::pow(u, t).unwrap(), want) <= 2e-6);
    }

    #[test]
    fn swing_twist_recomposes_and_twist_is_about_the_axis(q in quaternion(), axis in direction()) {
        let (swing, twist) = interp::swing_twist(q, axis).unwrap();
        prop_assert!(quat_angle(swing * twist, q) <= 1e-6);
        let n = axis.normalize();
        prop_assert!(twist.xyz().cross(n).length() <= 1e-6, "twist not about the axis");
        // The swing moves the axis but has no component about it.
        prop_assert!(swing.xyz().dot(n).abs() <= 1e-6, "swing turns about the axis");
    }

    #[test]
    fn from_rotation_arc_maps_from_onto_to(from in direction(), to in direction()) {
        let q = interp::from_rotation_arc(from, to).unwrap();
        let got = quat::rotate_vec3(q, from.normalize()).unwrap();
        prop_assert!((got - to.normalize()).length() <= 2e-6);
        // And with exactly opposite directions.
        let q = interp::from_rotation_arc(from, -from).unwrap();
        prop_assert!((quat::rotate_vec3(q, from).unwrap() + from).length() <= 2e-6 * from.length());
    }

    #[test]
    fn slerp_hits_its_ends_and_moves_at_constant_speed(a in quaternion(), b in quaternion()) {
        let s0 = interp::slerp(a, b, 0.0).unwrap();
        let s1 = interp::slerp(a, b, 1.0).unwrap();
        prop_assert!(quat_angle(s0, a) <= 1e-6 && quat_angle(s1, b) <= 1e-6);
        let total = quat_angle(a, b);
        let quarter = quat_angle(a, interp::slerp(a, b, 0.25).unwrap());
        prop_assert!((quarter - total / 4.0).abs() <= 1e-6);
        // The long way round covers the rest of the full turn.
        let long = quat_angle(a, interp::slerp_long(a, b, 0.5).unwrap());
        prop_assert!((long - (std::f64::consts::PI - total / 2.0)).abs() <= 2e-6);
    }

    #[test]
    fn squad_passes_through_its_keys(q0 in quaternion(), q1 in quaternion(), q2 in quaternion(), q3 in quaternion()) {
        prop_assert!(quat_angle(interp::squad(q0, q1, q2, q3, 0.0).unwrap(), q1) <= 1e-6);
        prop_assert!(quat_angle(interp::squad(q0, q1, q2, q3, 1.0).unwrap(), q2) <= 1e-6);
    }

    #[test]
    fn matrix_round_trip_for_any_rotation(q in quaternion()) {
        let m = quat::to_mat3(q).unwrap();
        let q2 = quat::from_mat3(&m).unwrap();
        prop_assert!(quat_angle(q, q2) <= 2e-6);
        prop_assert!(q2.w >= 0.0);
    }
    #[test]
    fn look_rotation_points_z_at_forward_and_y_toward_up(forward in direction(), up in direction()) {
        prop_assume!(forward.normalize().cross(up.normalize()).length() > 1e-2);
        let q = interp::look_rotation(forward, up).unwrap();
        let z = quat::rotate_vec3(q, Vec3::Z).unwrap();
        let y = quat::rotate_vec3(q, Vec3::Y).unwrap();
        prop_assert!((z - forward.normalize()).length() <= 2e-6);
        // +Y lands in the plane of forward and up, on up's side. The plane's normal in f64: in
        // f32, `forward x up` of nearly parallel directions is off by eps / sin(angle), a few
        // 1e-6 at the 1e-2 allowed here, which would be the test's error, not look_rotation's.
        let normal = forward.as_dvec3().cross(up.as_dvec3()).normalize();
        prop_assert!(y.as_dvec3().dot(normal).abs() <= 2e-6);
        prop_assert!(y.dot(up) > 0.0);
    }

    #[test]
    fn table_1_inverse_norm_and_addition(q in quaternion(), r in quaternion()) {
        prop_assume!(quat::norm(q).is_finite() && quat::norm(q) > 1e-30);
        let inv = quat::inverse(q).unwrap();
        let one = quat::hamilton(inv, q);
        let scale = 1e-6 * (1.0 + quat::norm(q) * quat::norm(inv));
        prop_assert!((one - Quat::IDENTITY).length() <= scale, "q^-1 q = {:?}", one);
        prop_assert_eq!(quat::norm(q), q.length_squared());
        prop_assert_eq!(quat::add(q, r).to_array(), [q.x + r.x, q.y + r.y, q.z + r.z, q.w + r.w]);
        prop_assert_eq!(quat::conjugate(q).to_array(), [-q.x, -q.y, -q.z, q.w]);
    }
}
