//! The accuracy targets of DESIGN.md, measured against the f64 reference in `reference/`.
//! The same bodies run natively (`cargo test`) and in headless Chromium (`npm test`: `cargo test --target wasm32-unknown-unknown` with wasm-bindgen-test-runner).
#![allow(missing_docs)]

use crate::reference::{
    Rng, euler_cases, euler_matrix, mat3_of, matrix_angle, quat_angle, quat_matrix, slerp_matrix,
};
use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{Mat3, Quat, Vec3};
use nodrift::{batch, interp, quat};

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn from_euler_matches_the_matrix_product_in_all_24_orders() {
    let mut rng = Rng::new(1);
    for order in EulerOrder::ALL {
        for angles in euler_cases(order, &mut rng, 200) {
            let a = angles.map(|v| v as f32);
            let q = euler::from_euler(order, a[0], a[1], a[2]);
            let want = euler_matrix(order, a.map(f64::from));
            let err = matrix_angle(&quat_matrix(q), &want);
            assert!(
                err <= 2e-7,
                "{order} {angles:?}: from_euler off by {err:e} rad"
            );
            assert!(
                (q.length() - 1.0).abs() <= 1e-7,
                "{order}: |q| = {}",
                q.length()
            );
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn euler_round_trip_within_1e_6_rad_in_all_orders_and_at_gimbal_lock() {
    let mut rng = Rng::new(2);
    let mut worst = 0.0f64;
    for order in EulerOrder::ALL {
        for angles in euler_cases(order, &mut rng, 300) {
            let a = angles.map(|v| v as f32);
            let q = euler::from_euler(order, a[0], a[1], a[2]);
            let back = euler::to_euler(order, q).expect("valid quaternion");
            // Extraction, against the reference matrix of the returned angles ...
            let err = matrix_angle(&quat_matrix(q), &euler_matrix(order, back.map(f64::from)));
            // ... and the full round trip through the library.
            let again = euler::from_euler(order, back[0], back[1], back[2]);
            let round = quat_angle(q, again);
            worst = worst.max(err).max(round);
            assert!(
                err <= 1e-6,
                "{order} {angles:?} -> {back:?}: extraction off by {err:e} rad"
            );
            assert!(
                round <= 1e-6,
                "{order} {angles:?} -> {back:?}: round trip off by {round:e} rad"
            );
            // q and -q are one rotation and give the same angles.
            assert_eq!(
                euler::to_euler(order, -q).ok(),
                Some(back),
                "{order}: -q differs"
            );
        }
    }
    assert!(worst > 0.0, "the measurement measured nothing");
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn euler_angles_lie_in_their_documented_ranges() {
    use std::f32::consts::{FRAC_PI_2, PI};
    let mut rng = Rng::new(3);
    for order in EulerOrder::ALL {
        for _ in 0..300 {
            let [a, b, c] = euler::to_euler(order, rng.rotation()).expect("valid");
            assert!(
                a.abs() <= PI && c.abs() <= PI,
                "{order}: outer angles {a} {c}"
            );
            if order.is_proper() {
                assert!((0.0..=PI).contains(&b), "{order}: middle {b}");
            } else {
                assert!(b.abs() <= FRAC_PI_2, "{order}: middle {b}");
            }
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn gimbal_lock_is_reported_within_the_threshold_only() {
    use std::f32::consts::FRAC_PI_2;
    let zyx: EulerOrder = "ZYX".parse().expect("order");
    let locked = euler::from_euler(zyx, 0.3, FRAC_PI_2, -0.2);
    assert!(euler::is_gimbal_locked(zyx, locked));
    let near = euler::from_euler(zyx, 0.3, FRAC_PI_2 - 5e-4, -0.2);
    assert!(euler::is_gimbal_locked(zyx, near));
    let free = euler::from_euler(zyx, 0.3, FRAC_PI_2 - 3e-3, -0.2);
    assert!(!euler::is_gimbal_locked(zyx, free));
    let d = euler::gimbal_lock_distance(zyx, free).expect("valid");
    assert!((d - 3e-3).abs() < 1e-5, "distance {d}");
    let zxz: EulerOrder = "ZXZ".parse().expect("order");
    assert!(euler::is_gimbal_locked(zxz, Quat::from_rotation_z(1.0)));
    assert!(!euler::is_gimbal_locked(
        zxz,
        euler::from_euler(zxz, 0.1, 0.5, 0.2)
    ));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn angle_between_within_1e_6_relative_down_to_1e_6_rad() {
    let mut rng = Rng::new(4);
    for exp10 in [-6.0, -5.0, -4.0, -3.0, -2.0, -1.0, 0.0, 0.49] {
        for _ in 0..100 {
            let theta = 10f64.powf(exp10) * rng.uniform(1.0, 3.0);
            let a = rng.rotation();
            let d = rng.direction().map(|v| v as f32);
            let b = a * quat::from_axis_angle(Vec3::from_array(d), theta as f32).expect("axis");
            let want = quat_angle(a, b); // of the f32 inputs actually given
            let got = f64::from(quat::angle_between(a, b).expect("valid"));
            let rel = (got - want).abs() / want;
            assert!(
                rel <= 1e-6,
                "angle {want:e}: got {got:e}, relative error {rel:e}"
            );
            assert_eq!(
                quat::angle_between(a, -b).ok(),
                Some(got as f32),
                "-b is the same rotation"
            );
        }
    }
    assert_eq!(quat::angle_between(Quat::IDENTITY, Quat::IDENTITY), Ok(0.0));
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn matrix_quat_matrix_within_2e_6_including_near_180_degrees() {
    use std::f64::consts::PI;
    let mut rng = Rng::new(5);
    let mut angles: Vec<f64> = (0..200).map(|_| rng.uniform(0.0, PI)).collect();
    angles.extend([
        PI,
        PI - 1e-7,
        PI - 1e-6,
        PI - 1e-5,
        PI - 1e-3,
        0.0,
        1e-7,
        1e-4,
    ]);
    for angle in angles {
        let n = rng.direction().map(|v| v as f32);
        let q = quat::from_axis_angle(Vec3::from_array(n), angle as f32).expect("axis");
        let m = quat::to_mat3(q).expect("unit");
        let q2 = quat::from_mat3(&m).expect("a rotation");
        assert!(
            (q2.length() - 1.0).abs() <= 1e-7,
            "from_mat3 not renormalized: |q| = {}",
            q2.length()
        );
        let m2 = quat::to_mat3(q2).expect("unit");
        let diff = (m - m2)
            .to_cols_array()
            .iter()
            .fold(0f32, |acc, v| acc.max(v.abs()));
        assert!(
            diff <= 2e-6,
            "angle {angle}: matrix -> quat -> matrix differs by {diff:e}"
        );
        // Against the reference too: the quaternion is the matrix's rotation.
        let err = matrix_angle(&quat_matrix(q2), &mat3_of(&m));
        assert!(err <= 2e-6, "angle {angle}: from_mat3 off by {err:e} rad");
        // Scaled matrices (including tiny and large scales) give the same rotation.
        for s in [
            Vec3::new(2.0, 0.5, 3.0),
            Vec3::splat(1e-6),
            Vec3::new(1e6, 1.0, 7.0),
        ] {
            let scaled = m * Mat3::from_diagonal(s);
            let q3 = quat::from_mat3(&scaled).expect("scaled rotation");
            let err = quat_angle(q3, q2);
            assert!(err <= 2e-6, "scale {s}: rotation off by {err:e} rad");
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn slerp_within_1e_6_rad_for_nearly_identical_and_nearly_opposite_inputs() {
    let mut rng = Rng::new(6);
    let deltas = [
        0.0,
        1e-7,
        1e-6,
        1e-5,
        1e-3,
        0.1,
        1.0,
        3.0,
        std::f64::consts::PI - 2.65e-6,
    ];
    for &delta in &deltas {
        for _ in 0..40 {
            let a = rng.rotation();
            let n = rng.direction().map(|v| v as f32);
            let r = quat::from_axis_angle(Vec3::from_array(n), delta as f32).expect("axis");
            for b in [a * r, -(a * r)] {
                for t in [0.0, 0.25, 0.5, 0.9, 1.0] {
                    let got = interp::slerp(a, b, t as f32).expect("valid");
                    let err = matrix_angle(&quat_matrix(got), &slerp_matrix(a, b, t));
                    assert!(
                        err <= 1e-6,
                        "delta {delta:e}, t {t}: slerp off by {err:e} rad"
                    );
                    assert!((got.length() - 1.0).abs() <= 1e-7);
                }
            }
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn a_million_chained_compositions_stay_unit() {
    let step = quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0), 0.01).expect("axis");
    let (mut q, mut raw) = (Quat::IDENTITY, Quat::IDENTITY);
    for _ in 0..1_000_000 {
        q = quat::mul(q, step).expect("unit");
        raw = quat::hamilton(raw, step);
    }
    let drift = (q.length() - 1.0).abs();
    assert!(drift <= 1e-6, "|q| - 1 = {drift:e} after 10^6 compositions");
    // The unnormalized product is the exact Hamilton product and does drift; `mul` is the fix.
    assert!(
        (raw.length() - 1.0).abs() > drift,
        "raw product did not drift: the test is not testing"
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn squad_is_continuous_even_for_keys_far_apart() {
    let zyx: EulerOrder = "ZYX".parse().expect("order");
    let deg = |a: f32, b: f32, c: f32| {
        euler::from_euler(zyx, a.to_radians(), b.to_radians(), c.to_radians())
    };
    // Keys the playground found a jump with (the last slerp chose its own hemisphere).
    let keys = [
        deg(0.0, 0.0, 0.0),
        deg(150.0, 70.0, 40.0),
        deg(-100.0, -20.0, 170.0),
    ];
    let mut rng = Rng::new(7);
    let mut cases = vec![
        [keys[0], keys[0], keys[1], keys[2]],
        [keys[0], keys[1], keys[2], keys[2]],
    ];
    cases.extend((0..100).map(|_| {
        [
            rng.rotation(),
            rng.rotation(),
            rng.rotation(),
            rng.rotation(),
        ]
    }));
    for [q0, q1, q2, q3] in cases {
        let steps = 400;
        let mut prev = interp::squad(q0, q1, q2, q3, 0.0).expect("valid");
        let total = quat_angle(q1, q2);
        for i in 1..=steps {
            let q = interp::squad(q0, q1, q2, q3, i as f32 / steps as f32).expect("valid");
            let step = quat_angle(prev, q);
            // A smooth curve moves a few times the chord per step at most; a jump is ~pi.
            assert!(
                step <= 20.0 * total.max(0.1) / f64::from(steps),
                "squad jumps by {step} rad at step {i}"
            );
            prev = q;
        }
    }
}

/// The batch conversions work in f32 SIMD lanes: their round trip (the Euler angles of a
/// batch of quaternions, against the reference matrix of those angles) holds the same
/// 1e-6 rad, also within 1e-4 rad of gimbal lock, and so does Euler -> quaternion.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn batch_euler_conversions_within_1e_6_rad_in_all_orders_and_at_gimbal_lock() {
    let mut rng = Rng::new(3);
    let (mut worst_to, mut worst_from) = (0.0f64, 0.0f64);
    for order in EulerOrder::ALL {
        let cases = euler_cases(order, &mut rng, 301);
        let angles: Vec<f32> = cases.iter().flatten().map(|v| *v as f32).collect();
        let mut quats = vec![0.0; angles.len() / 3 * 4];
        batch::from_euler(order, &angles, &mut quats).expect("lengths fit");
        let mut back = vec![0.0; angles.len()];
        batch::to_euler(order, &quats, &mut back).expect("valid quaternions");
        for ((q, a), b) in quats.chunks(4).zip(angles.chunks(3)).zip(back.chunks(3)) {
            let q = Quat::from_slice(q);
            let from = matrix_angle(
                &quat_matrix(q),
                &euler_matrix(order, [a[0], a[1], a[2]].map(f64::from)),
            );
            let to = matrix_angle(
                &quat_matrix(q),
                &euler_matrix(order, [b[0], b[1], b[2]].map(f64::from)),
            );
            assert!(
                from <= 1e-6,
                "{order} {a:?}: from_euler off by {from:e} rad"
            );
            assert!(
                to <= 1e-6,
                "{order} {a:?} -> {b:?}: to_euler off by {to:e} rad"
            );
            worst_from = worst_from.max(from);
            worst_to = worst_to.max(to);
        }
    }
    // Printed with --nocapture; the README's accuracy table has them (example `accuracy`).
    println!("batch from_euler worst {worst_from:e} rad, to_euler worst {worst_to:e} rad");
}
