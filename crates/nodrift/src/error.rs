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
    /// An allocation failed (the JS bindings report this when wasm memory cannot grow).
    OutOfMemory {
        /// How many bytes were requested.
        bytes: usize,
    },
    /// A node id that is not a node of the [`crate::tree::TransformTree`]: never added, or removed.
    UnknownNode {
        /// The argument.
        arg: &'static str,
        /// The id given.
        id: u32,
    },
    /// A [`crate::tree::TransformTree`] that already holds as many nodes as it has room for.
    TreeFull {
        /// Its capacity.
        capacity: usize,
    },
}

impl Error {
    /// A stable, machine-readable code for the kind of error, such as `"NON_FINITE"`.
    ///
    /// Messages are for people and may be reworded; codes are for programs (the JS bindings
    /// set them as the thrown error's `code`) and do not change once published.
    ///
    /// ```
    /// use nodrift::Error;
    /// assert_eq!(Error::ZeroLength { arg: "axis" }.code(), "ZERO_LENGTH");
    /// assert_eq!(Error::ProjectiveMatrix.code(), "PROJECTIVE");
    /// ```
    #[inline]
    #[must_use]
    pub const fn code(&self) -> &'static str {
        match self {
            Self::NonFinite { .. } => "NON_FINITE",
            Self::ZeroLength { .. } => "ZERO_LENGTH",
            Self::UnknownEulerOrder { .. } => "UNKNOWN_EULER_ORDER",
            Self::SingularMatrix { .. } => "SINGULAR",
            Self::Reflection { .. } => "REFLECTION",
            Self::ProjectiveMatrix => "PROJECTIVE",
            Self::ShearedMatrix { .. } => "SHEAR",
            Self::OutOfRange { .. } => "OUT_OF_RANGE",
            Self::WrongLength { .. } => "WRONG_LENGTH",
            Self::OutOfMemory { .. } => "OUT_OF_MEMORY",
            Self::UnknownNode { .. } => "UNKNOWN_NODE",
            Self::TreeFull { .. } => "TREE_FULL",
        }
    }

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
            Self::OutOfMemory { bytes } => {
                write!(out, "out of memory: could not allocate {bytes} bytes")
            }
            Self::UnknownNode { arg, id } => write!(
                out,
                "`{arg}` {id} is not a node of this tree (never added, or removed)"
            ),
            Self::TreeFull { capacity } => write!(
                out,
                "the tree is full: it has room for {capacity} nodes; make a larger one"
            ),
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

#[cfg(test)]
mod tests {
    use super::*;

    /// One value of every variant, in declaration order.
    fn one_of_each() -> Vec<Error> {
        vec![
            Error::NonFinite { arg: "a" },
            Error::ZeroLength { arg: "a" },
            Error::UnknownEulerOrder {
                given: "ABC".into(),
            },
            Error::SingularMatrix { determinant: 0.0 },
            Error::Reflection { determinant: -1.0 },
            Error::ProjectiveMatrix,
            Error::ShearedMatrix { shear: 0.5 },
            Error::OutOfRange {
                arg: "a",
                expected: "b",
            },
            Error::WrongLength {
                arg: "a",
                expected: 2,
                given: 1,
            },
            Error::OutOfMemory { bytes: 1 << 20 },
            Error::UnknownNode { arg: "a", id: 3 },
            Error::TreeFull { capacity: 4 },
        ]
    }

    /// The position of `e`'s variant in the declaration; exhaustive, so a new variant does not
    /// compile until it is numbered here, and then the test fails until `one_of_each` has it.
    fn variant_index(e: &Error) -> usize {
        match e {
            Error::NonFinite { .. } => 0,
            Error::ZeroLength { .. } => 1,
            Error::UnknownEulerOrder { .. } => 2,
            Error::SingularMatrix { .. } => 3,
            Error::Reflection { .. } => 4,
            Error::ProjectiveMatrix => 5,
            Error::ShearedMatrix { .. } => 6,
            Error::OutOfRange { .. } => 7,
            Error::WrongLength { .. } => 8,
            Error::OutOfMemory { .. } => 9,
            Error::UnknownNode { .. } => 10,
            Error::TreeFull { .. } => 11,
        }
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn every_variant_has_a_distinct_stable_code() {
        let all = one_of_each();
        let indices: Vec<usize> = all.iter().map(variant_index).collect();
        assert_eq!(indices, (0..=11).collect::<Vec<_>>(), "one of each variant");
        let codes: Vec<&str> = all.iter().map(Error::code).collect();
        // Published: the JS bindings and their users match on these strings.
        assert_eq!(
            codes,
            [
                "NON_FINITE",
                "ZERO_LENGTH",
                "UNKNOWN_EULER_ORDER",
                "SINGULAR",
                "REFLECTION",
                "PROJECTIVE",
                "SHEAR",
                "OUT_OF_RANGE",
                "WRONG_LENGTH",
                "OUT_OF_MEMORY",
                "UNKNOWN_NODE",
                "TREE_FULL",
            ]
        );
        for (i, c) in codes.iter().enumerate() {
            assert!(!codes[..i].contains(c), "{c} twice");
            assert!(
                c.bytes().all(|b| b.is_ascii_uppercase() || b == b'_'),
                "{c}"
            );
        }
    }

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn out_of_memory_says_how_much() {
        assert_eq!(
            Error::OutOfMemory { bytes: 1_048_576 }.to_string(),
            "out of memory: could not allocate 1048576 bytes"
        );
    }
}
