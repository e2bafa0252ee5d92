//! Euler angles in all 24 orders, both ways, accurate up to and at gimbal lock.
//!
//! An order is three axes, each different from the one before: the six Tait-Bryan sequences
//! `XYZ XZY YXZ YZX ZXY ZYX` and the six proper Euler sequences `XYX XZX YXY YZY ZXZ ZYZ`, each
//! *intrinsic* (every turn about the axes of the already turned body; the default, as in
//! three.js) or *extrinsic* (every turn about the fixed world axes; spelled `"XYZ-ext"`).
//!
//! Angles are *positional*, as in glam, Eigen and SciPy: the first angle turns about the first
//! axis of the order. So `from_euler("YXZ", a, b, c) == qY(a) qX(b) qZ(c)`, and the seed's
//! Eq. 5 (yaw about z, then pitch about y, then roll about x) is `from_euler("ZYX", yaw, pitch,
//! roll)`. three.js names its angles by axis instead: three.js `Euler(x, y, z, "YXZ")` is
//! nodrift `from_euler("YXZ", y, x, z)`. Extrinsic `"XYZ-ext"` with `(a, b, c)` equals intrinsic
//! `"ZYX"` with `(c, b, a)`.
//!
//! Extraction follows Bernardes and Viollet (2022, "Quaternion to Euler angles conversion: a
//! direct, general and computationally efficient method"), one formula for all 24 orders, with
//! the middle angle from `atan2` rather than `asin`/`acos`, computed in f64: no branch for
//! ordinary inputs and full accuracy near the singularity, where `asin` of a number near 1 loses
//! half its digits (that is where three.js, Babylon and glam lose 1e-4 to 1e-2 rad).

use core::fmt;
use core::str::FromStr;

use crate::fmath::atan2;

use glam::{DQuat, Quat, Vec3};

use crate::error::{Error, Result};
use crate::quat::{canonical_f64, unit_f64};

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

impl Axis {
    /// The axis's index: 0 for x, 1 for y, 2 for z.
    #[inline]
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Self::X => 0,
            Self::Y => 1,
            Self::Z => 2,
        }
    }

    /// The unit vector along the axis.
    ///
    /// ```
    /// use nodrift::{euler::Axis, glam::Vec3};
    /// assert_eq!(Axis::Y.unit(), Vec3::Y);
    /// assert_eq!(Axis::Z.index(), 2);
    /// assert_eq!(Axis::X.letter(), 'X');
    /// ```
    #[inline]
    #[must_use]
    pub const fn unit(self) -> Vec3 {
        match self {
            Self::X => Vec3::X,
            Self::Y => Vec3::Y,
            Self::Z => Vec3::Z,
        }
    }

    /// The axis's letter, `'X'`, `'Y'` or `'Z'`.
    #[inline]
    #[must_use]
    pub const fn letter(self) -> char {
        match self {
            Self::X => 'X',
            Self::Y => 'Y',
            Self::Z => 'Z',
        }
    }
}

/// One of the 24 Euler orders: three axes, intrinsic or extrinsic.
///
/// Parse one from a string with [`str::parse`] (`"ZYX"`, `"zxz"`, `"XYZ-ext"`), or take one of
/// [`EulerOrder::ALL`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerOrder {
    axes: [Axis; 3],
    extrinsic: bool,
}

/// How close (radians) the middle angle may come to its singular value before
/// [`is_gimbal_locked`] reports a lock: 1e-3 rad, about 0.06 degrees.
///
/// Within it the first and third axes are less than 1e-3 rad from parallel, so the first and
/// third angles are no longer separately meaningful (only their sum or difference is); outside
/// it, [`to_euler`] still round-trips to within 1e-6 rad (extraction stays accurate everywhere),
/// but an animation driven by Euler angles needs large, fast changes of the outer angles.
pub const GIMBAL_LOCK_THRESHOLD: f32 = 1e-3;

impl EulerOrder {
    /// All 24 orders: the 12 sequences intrinsic, then the same 12 extrinsic.
    pub const ALL: [Self; 24] = {
        use Axis::{X, Y, Z};
        const SEQ: [[Axis; 3]; 12] = [
            [X, Y, Z],
            [X, Z, Y],
            [Y, X, Z],
            [Y, Z, X],
            [Z, X, Y],
            [Z, Y, X],
            [X, Y, X],
            [X, Z, X],
            [Y, X, Y],
            [Y, Z, Y],
            [Z, X, Z],
            [Z, Y, Z],
        ];
        let mut all = [Self {
            axes: [X, Y, Z],
            extrinsic: false,
        }; 24];
        let mut i = 0;
        while i < 24 {
            all[i] = Self {
                axes: SEQ[i % 12],
                extrinsic: i >= 12,
            };
            i += 1;
        }
        all
    };

    /// The order with these axes.
    ///
    /// # Errors
    ///
    /// [`Error::UnknownEulerOrder`] when two consecutive axes are equal (`XXY`, `XYY`).
    pub fn new(axes: [Axis; 3], extrinsic: bool) -> Result<Self> {
        if axes[0] == axes[1] || axes[1] == axes[2] {
            let given: String = axes.iter().map(|a| a.letter()).collect();
            return Err(Error::UnknownEulerOrder { given });
        }
        Ok(Self { axes, extrinsic })
    }

    /// The three axes in the order the angles refer to them.
    #[inline]
    #[must_use]
    pub const fn axes(self) -> [Axis; 3] {
        self.axes
    }

    /// Whether the turns are about the fixed world axes.
    #[inline]
    #[must_use]
    pub const fn is_extrinsic(self) -> bool {
        self.extrinsic
    }

    /// Whether this is a proper Euler sequence (first axis == third axis, like `ZXZ`); otherwise
    /// it is Tait-Bryan (three different axes, like `ZYX`).
    #[inline]
    #[must_use]
    pub const fn is_proper(self) -> bool {
        self.axes[0].index() == self.axes[2].index()
    }

    /// The value of the middle angle at gimbal lock: `±pi/2` for Tait-Bryan orders, `0` and
    /// `pi` for proper Euler orders. Returned as the two values.
    #[must_use]
    pub fn singular_middle_angles(self) -> [f32; 2] {
        use core::f32::consts::{FRAC_PI_2, PI};
        if self.is_proper() {
            [0.0, PI]
        } else {
            [-FRAC_PI_2, FRAC_PI_2]
        }
    }

    /// The same rotation sequence in the other frame: intrinsic `XYZ` is extrinsic `ZYX` with
    /// the angles reversed.
    #[must_use]
    pub const fn reversed(self) -> Self {
        Self {
            axes: [self.axes[2], self.axes[1], self.axes[0]],
            extrinsic: !self.extrinsic,
        }
    }
}

impl fmt::Display for EulerOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for a in self.axes {
            write!(f, "{}", a.letter())?;
        }
        if self.extrinsic {
            f.write_str("-ext")?;
        }
        Ok(())
    }
}

impl FromStr for EulerOrder {
    type Err = Error;

    /// Parses `"XYZ"` (intrinsic) or `"XYZ-ext"` (extrinsic); letters in either case.
    fn from_str(s: &str) -> Result<Self> {
        let unknown = || Error::UnknownEulerOrder {
            given: s.to_owned(),
        };
        let trimmed = s.trim();
        // `get` rather than slicing: no panic path (and its formatting code) in the wasm.
        let cut = trimmed.len().saturating_sub(4);
        let (letters, extrinsic) = match (trimmed.get(..cut), trimmed.get(cut..)) {
            (Some(head), Some(tail)) if tail.eq_ignore_ascii_case("-ext") => (head, true),
            _ => (trimmed, false),
        };
        let mut axes = [Axis::X; 3];
        let mut n = 0;
        for ch in letters.chars() {
            let axis = match ch.to_ascii_uppercase() {
                'X' => Axis::X,
                'Y' => Axis::Y,
                'Z' => Axis::Z,
                _ => return Err(unknown()),
            };
            if n == 3 {
                return Err(unknown());
            }
            axes[n] = axis;
            n += 1;
        }
        if n != 3 {
            return Err(unknown());
        }
        Self::new(axes, extrinsic).map_err(|_| unknown())
    }
}

/// The rotation of Euler angles `(a, b, c)` in `order` (radians, positional: `a` turns about
/// the first axis of the order).
///
/// Intrinsic: `q = q1(a) q2(b) q3(c)`. Extrinsic: `q = q3(c) q2(b) q1(a)`. Computed in f64
/// and rounded once, so the result is the correctly rounded unit quaternion. Non-finite angles
/// give a non-finite quaternion; see [`try_from_euler`] for a checked version.
///
/// ```
/// use nodrift::euler::{from_euler, EulerOrder};
/// use nodrift::glam::Quat;
/// let q = from_euler("ZYX".parse()?, 0.1, 0.2, 0.3);
/// let seed_eq5 = Quat::from_rotation_z(0.1) * Quat::from_rotation_y(0.2) * Quat::from_rotation_x(0.3);
/// assert!(q.abs_diff_eq(seed_eq5, 1e-6));
/// # Ok::<(), nodrift::Error>(())
/// ```
#[must_use]
pub fn from_euler(order: EulerOrder, a: f32, b: f32, c: f32) -> Quat {
    from_euler_f64(order, [f64::from(a), f64::from(b), f64::from(c)]).as_quat()
}

/// [`from_euler`] that rejects non-finite angles.
///
/// # Errors
///
/// [`Error::NonFinite`] naming the angle (`"a"`, `"b"` or `"c"`).
pub fn try_from_euler(order: EulerOrder, a: f32, b: f32, c: f32) -> Result<Quat> {
    for (v, arg) in [(a, "a"), (b, "b"), (c, "c")] {
        if !v.is_finite() {
            return Err(Error::NonFinite { arg });
        }
    }
    Ok(from_euler(order, a, b, c))
}

fn from_euler_f64(order: EulerOrder, angles: [f64; 3]) -> DQuat {
    let elementary = |axis: Axis, angle: f64| {
        let (s, c) = crate::fmath::sin_cos(angle * 0.5);
        let mut v = [0.0; 3];
        v[axis.index()] = s;
        DQuat::from_xyzw(v[0], v[1], v[2], c)
    };
    let [q1, q2, q3] = [0, 1, 2].map(|i| elementary(order.axes[i], angles[i]));
    if order.extrinsic {
        q3 * q2 * q1
    } else {
        q1 * q2 * q3
    }
}

/// The Euler angles `[a, b, c]` of `q` in `order` (radians, positional).
///
/// Ranges: the first and third angles in `[-pi, pi]`; the middle one in `[-pi/2, pi/2]` for
/// Tait-Bryan orders and `[0, pi]` for proper Euler orders. At gimbal lock exactly (see
/// [`is_gimbal_locked`]) the third angle is 0 and the first carries the whole turn about the
/// aligned axes. `q` need not be unit; `q` and `-q` give the same angles.
///
/// Accuracy: `from_euler(order, to_euler(order, q))` is within 1e-6 rad of `q` for every
/// orientation and order, including within 1e-4 rad of gimbal lock (tested against an f64
/// reference; the worst measured is printed by `cargo run -p nodrift --example accuracy`).
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q`.
pub fn to_euler(order: EulerOrder, q: Quat) -> Result<[f32; 3]> {
    // One of q and -q, always the same one, so that both give the same angles bit for bit.
    let q = canonical_f64(q, "q")?;
    Ok(to_euler_f64(order, q).map(|v| v as f32))
}

/// The axis indices `(i, j, k)` of Bernardes and Viollet for the extrinsic form of `order`
/// (`k` the third axis, also for proper sequences, where the sequence repeats `i`), whether
/// the sequence is proper, and the sign of the permutation `(i, j, k)`: +1 for cyclic (XYZ),
/// -1 otherwise.
pub(crate) fn permutation(order: EulerOrder) -> ([usize; 3], bool, f64) {
    // The method is written for extrinsic sequences: intrinsic ones are the reversed sequence.
    let ext = if order.extrinsic {
        order
    } else {
        order.reversed()
    };
    let i = ext.axes[0].index();
    let j = ext.axes[1].index();
    let proper = ext.is_proper();
    let k = if proper {
        3 - i - j
    } else {
        ext.axes[2].index()
    };
    let sign = if (i + 1) % 3 == j { 1.0 } else { -1.0 };
    ([i, j, k], proper, sign)
}

/// The permuted quaternion parts `(a, b, c, d)` of Bernardes and Viollet, step 1, for the
/// extrinsic form of `order`, and whether the sequence is proper and the permutation's sign.
fn permuted(order: EulerOrder, q: DQuat) -> ([f64; 4], bool, f64) {
    let ([i, j, k], proper, sign) = permutation(order);
    let v = [q.x, q.y, q.z];
    let parts = if proper {
        [q.w, v[i], v[j], v[k] * sign]
    } else {
        [
            q.w - v[j],
            v[i] + v[k] * sign,
            v[j] + q.w,
            v[k] * sign - v[i],
        ]
    };
    (parts, proper, sign)
}

fn to_euler_f64(order: EulerOrder, q: DQuat) -> [f64; 3] {
    use core::f64::consts::{FRAC_PI_2, PI};
    let ([a, b, c, d], proper, sign) = permuted(order, q);
    // a..d come from f32 components, so their squares can neither overflow nor underflow in
    // f64: a plain square root is as good as `hypot` here, and inline.
    let ab = (a * a + b * b).sqrt();
    let cd = (c * c + d * d).sqrt();
    let mut middle = 2.0 * atan2(cd, ab);
    let half_sum = atan2(b, a);
    let half_diff = atan2(d, c);
    // Only at the singularity exactly is one of the pairs zero: then its atan2 is meaningless,
    // only the other combination of the outer angles is defined, and it all goes into the angle
    // that ends up first. Anywhere else both atan2 are accurate in f64.
    let ext = order.extrinsic;
    let (mut first, mut third) = if cd == 0.0 {
        if ext {
            (2.0 * half_sum, 0.0)
        } else {
            (0.0, 2.0 * half_sum)
        }
    } else if ab == 0.0 {
        if ext {
            (-2.0 * half_diff, 0.0)
        } else {
            (0.0, 2.0 * half_diff)
        }
    } else {
        (half_sum - half_diff, half_sum + half_diff)
    };
    if !proper {
        third *= sign;
        middle -= FRAC_PI_2;
    }
    if !order.extrinsic {
        core::mem::swap(&mut first, &mut third);
    }
    let wrap = |x: f64| {
        if x > PI {
            x - 2.0 * PI
        } else if x < -PI {
            x + 2.0 * PI
        } else {
            x
        }
    };
    [wrap(first), middle, wrap(third)]
}

/// How far (radians) the middle angle of `q` in `order` is from gimbal lock: 0 at the
/// singularity, up to `pi/2`.
///
/// Computed from the same `atan2` pair as [`to_euler`], so it is accurate down to 0.
///
/// # Errors
///
/// [`Error::NonFinite`] or [`Error::ZeroLength`] for an invalid `q`.
pub fn gimbal_lock_distance(order: EulerOrder, q: Quat) -> Result<f32> {
    let q = unit_f64(q, "q")?;
    let ([a, b, c, d], _, _) = permuted(order, q);
    let ab = (a * a + b * b).sqrt();
    let cd = (c * c + d * d).sqrt();
    Ok((2.0 * atan2(ab.min(cd), ab.max(cd))) as f32)
}

/// Whether `q`, written as Euler angles in `order`, is at gimbal lock: the middle angle within
/// [`GIMBAL_LOCK_THRESHOLD`] of its singular value (see [`EulerOrder::singular_middle_angles`]),
/// where the first and third axes line up and one degree of freedom is lost.
///
/// Returns `false` for an invalid (zero or non-finite) `q`; use [`gimbal_lock_distance`] to
/// get an error instead.
#[must_use]
pub fn is_gimbal_locked(order: EulerOrder, q: Quat) -> bool {
    gimbal_lock_distance(order, q).is_ok_and(|d| d < GIMBAL_LOCK_THRESHOLD)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn parses_all_orders_and_prints_them_back() {
        for order in EulerOrder::ALL {
            let text = order.to_string();
            assert_eq!(text.parse::<EulerOrder>(), Ok(order), "{text}");
        }
        assert_eq!(
            "zyx".parse::<EulerOrder>().map(|o| o.to_string()),
            Ok("ZYX".into())
        );
        for bad in [
            "",
            "XY",
            "XYZW",
            "XXY",
            "XYY",
            "ABC",
            "XYZ-",
            "XYZ-int",
            "-ext",
            "ÄÖÜ-ext",
        ] {
            assert!(bad.parse::<EulerOrder>().is_err(), "{bad:?} parsed");
        }
    }
}
