//! An independent f64 reference for rotations, written from the textbook definitions with
//! rotation matrices (not from the library's quaternion code), to measure nodrift's error.
//!
//! Shared by the tests and `examples/accuracy.rs` (through `#[path]`), so the numbers the README
//! prints are the numbers the tests assert.
#![allow(dead_code, missing_docs)]

use nodrift::euler::{Axis, EulerOrder};
use nodrift::glam::{Mat3, Quat};

pub type M3 = [[f64; 3]; 3]; // m[row][col]

/// The f32 values that break naive code: signed zeros, denormals, huge values, the largest
/// finite ones, infinity and NaN. The no-panic tests feed every function pairs of them.
pub const SPECIAL_F32: [f32; 12] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-40,
    1e-20,
    1e30,
    -1e38,
    f32::MAX,
    -f32::MAX,
    f32::INFINITY,
    f32::NAN,
];

pub fn mat_mul(a: &M3, b: &M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// The rotation by `angle` about a coordinate axis, acting on column vectors.
pub fn elementary(axis: Axis, angle: f64) -> M3 {
    let (s, c) = angle.sin_cos();
    match axis {
        Axis::X => [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]],
        Axis::Y => [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]],
        Axis::Z => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
    }
}

/// The matrix of Euler angles: intrinsic `R1(a) R2(b) R3(c)`, extrinsic `R3(c) R2(b) R1(a)`.
pub fn euler_matrix(order: EulerOrder, angles: [f64; 3]) -> M3 {
    let ax = order.axes();
    let m = [0, 1, 2].map(|i| elementary(ax[i], angles[i]));
    if order.is_extrinsic() {
        mat_mul(&mat_mul(&m[2], &m[1]), &m[0])
    } else {
        mat_mul(&mat_mul(&m[0], &m[1]), &m[2])
    }
}

/// The rotation matrix of a quaternion (normalized in f64 first), for column vectors.
pub fn quat_matrix(q: Quat) -> M3 {
    let n = [q.x, q.y, q.z, q.w].map(f64::from);
    let len = n.iter().map(|v| v * v).sum::<f64>().sqrt();
    let [x, y, z, w] = n.map(|v| v / len);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

pub fn mat3_of(m: &Mat3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = f64::from(m.col(j)[i]);
        }
    }
    out
}

/// The angle (radians) between two rotation matrices, from `|A - B|_F = 2 sqrt(2) sin(θ/2)`:
/// accurate for small angles, unlike `acos((trace - 1) / 2)`.
pub fn matrix_angle(a: &M3, b: &M3) -> f64 {
    let mut f = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            f += (a[i][j] - b[i][j]).powi(2);
        }
    }
    2.0 * (f.sqrt() / (2.0 * 2f64.sqrt())).min(1.0).asin()
}

/// The angle between two quaternion rotations, through their matrices.
pub fn quat_angle(a: Quat, b: Quat) -> f64 {
    matrix_angle(&quat_matrix(a), &quat_matrix(b))
}

/// Axis (unit) and angle of a rotation matrix, angle in [0, pi].
pub fn matrix_axis_angle(m: &M3) -> ([f64; 3], f64) {
    let v = [m[2][1] - m[1][2], m[0][2] - m[2][0], m[1][0] - m[0][1]];
    let s = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() / 2.0; // sin θ
    let c = (m[0][0] + m[1][1] + m[2][2] - 1.0) / 2.0; // cos θ
    let angle = s.atan2(c);
    if s == 0.0 && c > 0.0 {
        return ([1.0, 0.0, 0.0], 0.0); // the identity: any axis
    }
    if s > 1e-4 || c > 0.0 {
        // The antisymmetric part is 2 sin(θ) n: exact enough in f64 unless θ is near 180.
        return (v.map(|x| x / (2.0 * s)), angle);
    }
    // Near 180 degrees: axis from the largest column of the symmetric part of (M + I) / 2,
    // which is n n^T up to a multiple of I of size (1 + cos θ) / 2.
    let b = |i: usize, j: usize| ((m[i][j] + m[j][i]) / 2.0 + if i == j { 1.0 } else { 0.0 }) / 2.0;
    let k = (0..3)
        .max_by(|&i, &j| b(i, i).total_cmp(&b(j, j)))
        .unwrap_or(0);
    let col = [b(0, k), b(1, k), b(2, k)];
    let len = (col[0] * col[0] + col[1] * col[1] + col[2] * col[2]).sqrt();
    let mut n = col.map(|x| x / len);
    // Orient the axis with the antisymmetric part so that the angle stays in [0, pi].
    if n[0] * v[0] + n[1] * v[1] + n[2] * v[2] < 0.0 {
        n = n.map(|x| -x);
    }
    (n, angle)
}

/// Rodrigues' formula.
pub fn axis_angle_matrix(n: [f64; 3], angle: f64) -> M3 {
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let [x, y, z] = n;
    [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]
}

pub fn transpose(m: &M3) -> M3 {
    let mut out = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = m[j][i];
        }
    }
    out
}

/// The reference slerp: `A exp(t log(A^T B))` along the shorter arc, with matrices.
pub fn slerp_matrix(a: Quat, b: Quat, t: f64) -> M3 {
    let ma = quat_matrix(a);
    let rel = mat_mul(&transpose(&ma), &quat_matrix(b));
    let (n, angle) = matrix_axis_angle(&rel);
    mat_mul(&ma, &axis_angle_matrix(n, angle * t))
}

/// A small deterministic generator (xorshift64*), the same natively and in the browser.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }

    /// A uniformly random rotation (Shoemake's method), as f32.
    pub fn rotation(&mut self) -> Quat {
        let (u1, u2, u3) = (
            self.uniform(0.0, 1.0),
            self.uniform(0.0, 1.0),
            self.uniform(0.0, 1.0),
        );
        let tau = std::f64::consts::TAU;
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        Quat::from_xyzw(
            (a * (tau * u2).sin()) as f32,
            (a * (tau * u2).cos()) as f32,
            (b * (tau * u3).sin()) as f32,
            (b * (tau * u3).cos()) as f32,
        )
    }

    /// A random unit vector, as f64.
    pub fn direction(&mut self) -> [f64; 3] {
        let z = self.uniform(-1.0, 1.0);
        let phi = self.uniform(0.0, std::f64::consts::TAU);
        let r = (1.0 - z * z).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    }
}

/// The hard Euler inputs: random outer angles with the middle angle at, and within
/// 1e-7 .. 1e-4 rad of, each singular value, plus ordinary random angles.
pub fn euler_cases(order: EulerOrder, rng: &mut Rng, random: usize) -> Vec<[f64; 3]> {
    use std::f64::consts::PI;
    let mut cases = Vec::new();
    let singular: &[f64] = if order.is_proper() {
        &[0.0, PI]
    } else {
        &[-PI / 2.0, PI / 2.0]
    };
    for &s in singular {
        for delta in [0.0, 1e-7, 1e-6, 1e-5, 3e-5, 1e-4] {
            for sign in [-1.0, 1.0] {
                let mid = s + sign * delta;
                let in_range = if order.is_proper() {
                    (0.0..=PI).contains(&mid)
                } else {
                    mid.abs() <= PI / 2.0
                };
                if !in_range {
                    continue;
                }
                for _ in 0..4 {
                    cases.push([rng.uniform(-PI, PI), mid, rng.uniform(-PI, PI)]);
                }
            }
        }
    }
    let (lo, hi) = if order.is_proper() {
        (0.0, PI)
    } else {
        (-PI / 2.0, PI / 2.0)
    };
    for _ in 0..random {
        cases.push([
            rng.uniform(-PI, PI),
            rng.uniform(lo, hi),
            rng.uniform(-PI, PI),
        ]);
    }
    cases
}
