//! Prints the measured accuracy of nodrift against an f64 reference, next to glam measured in
//! the same process on the same inputs. `cargo run -p nodrift --example accuracy`
//! (add `--release` to make it quicker; the numbers are the same).
#![allow(missing_docs)]
// It measures glam's lossy methods next to nodrift's, on purpose (see clippy.toml).
#![allow(clippy::disallowed_methods)]

#[path = "../tests/suite/reference/mod.rs"]
mod reference;

use nodrift::euler::{self, EulerOrder};
use nodrift::glam::{EulerRot, Quat, Vec3};
use nodrift::{batch, interp, quat};
use reference::{
    Rng, euler_cases, euler_matrix, matrix_angle, quat_angle, quat_matrix, slerp_matrix,
};

fn glam_order(order: EulerOrder) -> Option<EulerRot> {
    use EulerRot::*;
    let all = [
        XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ, XYZEx, XZYEx, YXZEx, YZXEx,
        ZXYEx, ZYXEx, XYXEx, XZXEx, YXYEx, YZYEx, ZXZEx, ZYZEx,
    ];
    EulerOrder::ALL
        .iter()
        .position(|o| *o == order)
        .map(|i| all[i])
}

/// Worst orientation error (rad) of `to_euler` over all 24 orders, on random angles and
/// within 1e-4 rad of gimbal lock: the angle between q and the reference matrix of the angles.
fn euler_worst(to_euler: impl Fn(EulerOrder, Quat) -> [f32; 3]) -> (f64, f64) {
    let mut rng = Rng::new(10);
    let (mut random, mut near_lock) = (0.0f64, 0.0f64);
    for order in EulerOrder::ALL {
        let cases = euler_cases(order, &mut rng, 2000);
        let n_lock = cases.len() - 2000;
        for (i, angles) in cases.into_iter().enumerate() {
            let a = angles.map(|v| v as f32);
            let q = euler::from_euler(order, a[0], a[1], a[2]);
            let back = to_euler(order, q);
            let err = matrix_angle(&quat_matrix(q), &euler_matrix(order, back.map(f64::from)));
            let err = if err.is_nan() { f64::INFINITY } else { err };
            if i < n_lock {
                near_lock = near_lock.max(err)
            } else {
                random = random.max(err)
            }
        }
    }
    (random, near_lock)
}

/// Worst orientation error (rad) of an Euler -> quaternion conversion of whole batches, over
/// all 24 orders, random angles and angles near gimbal lock: the angle between each
/// quaternion and the reference matrix of its angles.
fn from_euler_worst(convert: impl Fn(EulerOrder, &[f32]) -> Vec<Quat>) -> f64 {
    let mut rng = Rng::new(12);
    let mut worst = 0.0f64;
    for order in EulerOrder::ALL {
        let cases = euler_cases(order, &mut rng, 2000);
        let angles: Vec<f32> = cases.iter().flatten().map(|v| *v as f32).collect();
        for (q, a) in convert(order, &angles).into_iter().zip(angles.chunks(3)) {
            let want = euler_matrix(order, [a[0], a[1], a[2]].map(f64::from));
            let err = matrix_angle(&quat_matrix(q), &want);
            worst = worst.max(if err.is_nan() { f64::INFINITY } else { err });
        }
    }
    worst
}

/// Worst relative error of an angle-between function for angles from 1e-6 rad to pi.
fn angle_worst(angle: impl Fn(Quat, Quat) -> f32, smallest: f64) -> f64 {
    let mut rng = Rng::new(11);
    let mut worst = 0.0f64;
    for _ in 0..20_000 {
        let theta = 10f64.powf(rng.uniform(smallest.log10(), 0.49));
        let a = rng.rotation();
        let d = rng.direction().map(|v| v as f32);
        let b = a * Quat::from_axis_angle(Vec3::from_array(d).normalize(), theta as f32);
        let want = quat_angle(a, b);
        let got = f64::from(angle(a, b));
        let rel = if got.is_nan() {
            f64::INFINITY
        } else {
            (got - want).abs() / want
        };
        worst = worst.max(rel);
    }
    worst
}

/// Worst max-entry difference of matrix -> quat -> matrix, random and near 180 degrees.
fn matrix_worst(from_mat3: impl Fn(&nodrift::glam::Mat3) -> Quat) -> (f64, f64) {
    let mut rng = Rng::new(12);
    let (mut random, mut near_pi) = (0.0f64, 0.0f64);
    for i in 0..20_000 {
        let angle = if i % 2 == 0 {
            rng.uniform(0.0, 3.1)
        } else {
            std::f64::consts::PI - 10f64.powf(rng.uniform(-7.0, -2.0))
        };
        let n = Vec3::from_array(rng.direction().map(|v| v as f32)).normalize();
        let m = nodrift::glam::Mat3::from_quat(Quat::from_axis_angle(n, angle as f32));
        let m2 = nodrift::glam::Mat3::from_quat(from_mat3(&m).normalize());
        let d = (m - m2)
            .to_cols_array()
            .iter()
            .fold(0f64, |acc, v| acc.max(f64::from(v.abs())));
        if i % 2 == 0 {
            random = random.max(d)
        } else {
            near_pi = near_pi.max(d)
        }
    }
    (random, near_pi)
}

/// Worst slerp error (rad) for nearly identical and nearly opposite rotations.
fn slerp_worst(slerp: impl Fn(Quat, Quat, f32) -> Quat) -> f64 {
    let mut rng = Rng::new(13);
    let mut worst = 0.0f64;
    for i in 0..20_000 {
        let a = rng.rotation();
        let delta = 10f64.powf(rng.uniform(-7.0, -2.0));
        let delta = if i % 2 == 0 {
            delta
        } else {
            std::f64::consts::PI - delta
        };
        let n = Vec3::from_array(rng.direction().map(|v| v as f32)).normalize();
        let b = a * Quat::from_axis_angle(n, delta as f32);
        let b = if i % 4 < 2 { b } else { -b };
        let t = rng.uniform(0.0, 1.0);
        let got = slerp(a, b, t as f32);
        let err = matrix_angle(&quat_matrix(got), &slerp_matrix(a, b, t));
        worst = worst.max(if err.is_nan() { f64::INFINITY } else { err });
    }
    worst
}

fn chained_drift(mul: impl Fn(Quat, Quat) -> Quat) -> f64 {
    let step = Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 0.01);
    let mut q = Quat::IDENTITY;
    for _ in 0..1_000_000 {
        q = mul(q, step);
    }
    (f64::from(q.length()) - 1.0).abs()
}

fn main() {
    let nd_euler = euler_worst(|o, q| euler::to_euler(o, q).unwrap_or([f32::NAN; 3]));
    let glam_euler = euler_worst(|o, q| {
        let (a, b, c) = q.to_euler(glam_order(o).unwrap_or(EulerRot::XYZ));
        [a, b, c]
    });
    let nd_batch_euler = euler_worst(|o, q| {
        let mut out = [f32::NAN; 3];
        batch::to_euler(o, &q.to_array(), &mut out).map_or([f32::NAN; 3], |()| out)
    });
    let nd_from_euler = from_euler_worst(|order, angles| {
        let mut out = vec![0.0; angles.len() / 3 * 4];
        match batch::from_euler(order, angles, &mut out) {
            Ok(()) => out.chunks(4).map(Quat::from_slice).collect(),
            Err(_) => vec![Quat::NAN; angles.len() / 3],
        }
    });
    let glam_from_euler = from_euler_worst(|order, angles| {
        let rot = glam_order(order).unwrap_or(EulerRot::XYZ);
        angles
            .chunks(3)
            .map(|a| Quat::from_euler(rot, a[0], a[1], a[2]))
            .collect()
    });
    let nd_angle = angle_worst(|a, b| quat::angle_between(a, b).unwrap_or(f32::NAN), 1e-6);
    let glam_angle = angle_worst(|a, b| a.angle_between(b), 1e-6);
    let nd_mat = matrix_worst(|m| quat::from_mat3(m).unwrap_or(Quat::NAN));
    let glam_mat = matrix_worst(Quat::from_mat3);
    let nd_slerp = slerp_worst(|a, b, t| interp::slerp(a, b, t).unwrap_or(Quat::NAN));
    let glam_slerp = slerp_worst(|a, b, t| a.slerp(b, t));
    let nd_drift = chained_drift(|a, b| quat::mul(a, b).unwrap_or(Quat::NAN));
    let glam_drift = chained_drift(|a, b| a * b);

    let row = |what: &str, target: &str, nd: f64, glam: f64, js: &str| {
        let ok = if nd <= target.parse::<f64>().unwrap_or(0.0) {
            "yes"
        } else {
            "NO"
        };
        println!("| {what} | {target} | {nd:.1e} | {ok} | {glam:.1e} | {js} |");
    };
    println!(
        "| measure (f32, vs f64 reference) | target | nodrift | meets | glam 0.34 | JS peers (ANCHORS.md) |"
    );
    println!("| --- | --- | --- | --- | --- | --- |");
    row(
        "Euler round trip, 24 orders, random (rad)",
        "1e-6",
        nd_euler.0,
        glam_euler.0,
        "-",
    );
    row(
        "Euler round trip, within 1e-4 rad of gimbal lock (rad)",
        "1e-6",
        nd_euler.1,
        glam_euler.1,
        "three.js 3.1e-4 (f64), Babylon 7.5e-4 (f64)",
    );
    row(
        "Euler round trip, batch (f32 SIMD), random and near lock (rad)",
        "1e-6",
        nd_batch_euler.0.max(nd_batch_euler.1),
        glam_euler.0.max(glam_euler.1),
        "-",
    );
    row(
        "Euler -> quat, batch (f32 SIMD), 24 orders (rad)",
        "1e-6",
        nd_from_euler,
        glam_from_euler,
        "-",
    );
    row(
        "angle between, 1e-6 rad .. pi (relative)",
        "1e-6",
        nd_angle,
        glam_angle,
        "gl-matrix: NaN for q vs q",
    );
    row(
        "matrix -> quat -> matrix, random (max entry)",
        "2e-6",
        nd_mat.0,
        glam_mat.0,
        "-",
    );
    row(
        "matrix -> quat -> matrix, near 180 deg (max entry)",
        "2e-6",
        nd_mat.1,
        glam_mat.1,
        "gl-matrix: not normalized",
    );
    row(
        "slerp, nearly identical / opposite (rad)",
        "1e-6",
        nd_slerp,
        glam_slerp,
        "lerp fallbacks",
    );
    row(
        "abs(abs(q) - 1) after 10^6 chained multiplies",
        "1e-6",
        nd_drift,
        glam_drift,
        "gl-matrix 3e-3 to 6e-3",
    );
}
