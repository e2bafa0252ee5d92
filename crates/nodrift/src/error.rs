//! The one error type of nodrift.

use core::fmt;

/// Why a nodrift operation could not produce a result.
///
/// Every variant names the argument or the property that is wrong, so the message can be
/// shown to a user as it is (the JS bindings throw it as an `Error`).
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An input held NaN or an infinity where a finite number is needed.
    NonFinite {
        /// The argument that held it.
        arg: &'static str,
    },
    /// A quaternion, vector or axis of (near) zero length where a direction is needed.
    ZeroLength {
        /// The argument that was too short.
        arg: &'static str,
    },
    /// An Euler order string that is none of the 24 orders.
    UnknownEulerOrder {
        /// What was given.
        given: String,
    },
    /// A matrix whose 3x3 part has (near) zero determinant: no rotation or scale can be read.
    SingularMatrix {
        /// The determinant of the 3x3 part.
        determinant: f32,
    },
    /// A matrix with negative determinant (a mirror) where a rotation is needed.
    Reflection {
        /// The determinant of the 3x3 part.
        determinant: f32,
    },
    /// A 4x4 matrix whose bottom row is not `0 0 0 1`: a projection, not an affine transform.
    ProjectiveMatrix,
    /// A matrix that is not rotation times scale: its axes are not orthogonal.
    ShearedMatrix {
        /// The largest |cos| of the angle between two scaled axes (0 for no shear).
        shear: f32,
    },
    /// A value outside the range it must lie in.
    OutOfRange {
        /// The argument.
        arg: &'static str,
        /// What the range is, in words.
        expected: &'static str,
    },
    /// A slice or array of the wrong length.
    WrongLength {
        /// The argument.
        arg: &'static str,
        /// The length that was needed.
        expected: usize,
        /// The length that was given.
        given: usize,
    },
}

impl Error {
    /// Writes the message, with the numbers it contains formatted by `number`.
    ///
    /// [`Display`](fmt::Display) formats them with Rust's `{:e}`. The wasm bindings pass
    /// JavaScript's number formatting instead, which keeps Rust's float formatting code (about
    /// 10 KiB gzip) out of the module while the words stay defined here, once.
    ///
    /// # Errors
    ///
    /// Only those of `out`.
    pub fn write_message(
        &self,
        out: &mut dyn fmt::Write,
        number: &dyn Fn(f32) -> String,
    ) -> fmt::Result {
        match self {
            Self::NonFinite { arg } => write!(out, "`{arg}` contains NaN or infinity"),
            Self::ZeroLength { arg } => write!(out, "`{arg}` has zero length, no direction"),
            Self::UnknownEulerOrder { given } => write!(
                out,
                "unknown Euler order \"{given}\": expected one of XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ, optionally with the suffix \"-ext\" for extrinsic"
            ),
            Self::SingularMatrix { determinant } => write!(
                out,
                "matrix is singular (determinant of the 3x3 part is {}): it has no rotation and scale",
                number(*determinant)
            ),
            Self::Reflection { determinant } => write!(
                out,
                "matrix is a reflection (determinant {} < 0): no rotation equals it; decompose it into a transform with a negative scale instead",
                number(*determinant)
            ),
            Self::ProjectiveMatrix => out.write_str(
                "matrix is projective (bottom row is not 0 0 0 1): it is not a translation, rotation and scale",
            ),
            Self::ShearedMatrix { shear } => write!(
                out,
                "matrix has shear (largest |cos| between axes is {}): it is not a translation, rotation and scale; use decompose_polar for the nearest one",
                number(*shear)
            ),
            Self::OutOfRange { arg, expected } => {
                write!(out, "`{arg}` is out of range: expected {expected}")
            }
            Self::WrongLength { arg, expected, given } => {
                write!(out, "`{arg}` has length {given}, expected {expected}")
            }
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_message(f, &|x| format!("{x:e}"))
    }
}

impl std::error::Error for Error {}

/// The result type of fallible nodrift operations.
pub type Result<T, E = Error> = core::result::Result<T, E>;
