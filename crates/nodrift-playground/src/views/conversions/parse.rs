//! The conversions view's numbers: the limits of its fields (used by the fields, the link and
//! the paste box alike), the paste box's parser, and what makes a typed matrix a rotation.

use nodrift::glam::{Mat3, Mat4, Vec4};

use crate::input::{Limit, parse_f32};

/// A quaternion component (any length: nodrift normalizes it).
pub(super) const QUAT: Limit = Limit::new("quaternion component", -1e6, 1e6);
/// An axis component of the axis-angle input (any length).
pub(super) const AXIS: Limit = Limit::new("axis component", -1e6, 1e6);
/// The angle of the axis-angle input, degrees: its slider's range.
pub(super) const ANGLE: Limit = Limit::new("angle (degrees)", -360.0, 360.0);
/// An Euler angle, degrees: its slider's range.
pub(super) const EULER: Limit = Limit::new("Euler angle (degrees)", -180.0, 180.0);
/// A matrix entry (the 3x3 part and the bottom row of a 4x4).
pub(super) const ENTRY: Limit = Limit::new("matrix entry", -1e6, 1e6);
/// A translation component of a 4x4.
pub(super) const TRANSLATION: Limit = Limit::new("translation", -1e9, 1e9);

/// The largest |cos| between two axes that still counts as a rotation times a scale: looser
/// than the core's default (1e-5), so that matrices typed with six decimals or slightly
/// drifted ones are accepted, while a visible shear is named.
pub(super) const SHEAR_LIMIT: f32 = 1e-3;

/// A 4x4 as the view keeps it: rows of the 3x3 as printed (`m[row][col]`, for column vectors),
/// the translation column and the bottom row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Matrix {
    /// Rows of the 3x3 part.
    pub(super) rows: [[f32; 3]; 3],
    /// The fourth column's first three entries.
    pub(super) translation: [f32; 3],
    /// The fourth row (`0 0 0 1` for an affine matrix).
    pub(super) bottom: [f32; 4],
}

impl Default for Matrix {
    fn default() -> Self {
        Self::from_mat3(Mat3::IDENTITY)
    }
}

impl Matrix {
    /// A 3x3, no translation, affine.
    pub(super) fn from_mat3(m: Mat3) -> Self {
        Self {
            rows: core::array::from_fn(|r| core::array::from_fn(|c| m.col(c)[r])),
            translation: [0.0; 3],
            bottom: [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// From 16 column-major numbers (WebGL, three.js, glam).
    pub(super) fn from_cols(m: Mat4) -> Self {
        let c = m.to_cols_array_2d();
        Self {
            rows: core::array::from_fn(|r| core::array::from_fn(|col| c[col][r])),
            translation: [c[3][0], c[3][1], c[3][2]],
            bottom: [c[0][3], c[1][3], c[2][3], c[3][3]],
        }
    }

    /// The 4x4 for nodrift.
    pub(super) fn mat4(&self) -> Mat4 {
        let (m, t, b) = (&self.rows, &self.translation, &self.bottom);
        Mat4::from_cols(
            Vec4::new(m[0][0], m[1][0], m[2][0], b[0]),
            Vec4::new(m[0][1], m[1][1], m[2][1], b[1]),
            Vec4::new(m[0][2], m[1][2], m[2][2], b[2]),
            Vec4::new(t[0], t[1], t[2], b[3]),
        )
    }

    /// The rotation of the matrix, or the core's reason why it has none: singular, mirror,
    /// projective or shear, in that order (16 zeros are singular before they are projective).
    pub(super) fn rotation(&self) -> nodrift::Result<nodrift::glam::Quat> {
        let m = self.mat4();
        let q = nodrift::quat::from_mat3(&Mat3::from_mat4(m))?;
        if m.row(3) != Vec4::W {
            return Err(nodrift::Error::ProjectiveMatrix);
        }
        nodrift::trs::Trs::from_mat4_with_tolerance(&m, SHEAR_LIMIT)?;
        Ok(q)
    }
}

/// A short name for a refusal of the core, shown before its message.
pub(super) fn kind(e: &nodrift::Error) -> &'static str {
    match e {
        nodrift::Error::SingularMatrix { .. } => "singular",
        nodrift::Error::Reflection { .. } => "mirror",
        nodrift::Error::ProjectiveMatrix => "projective",
        nodrift::Error::ShearedMatrix { .. } => "shear",
        nodrift::Error::ZeroLength { .. } => "zero length",
        nodrift::Error::NonFinite { .. } => "not finite",
        _ => "invalid",
    }
}

/// What the paste box understood.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Pasted {
    /// 3 numbers: Euler angles in degrees, in the current order.
    Euler([f32; 3]),
    /// 4 numbers: `x y z w`.
    Quat([f32; 4]),
    /// 9 or 16 numbers, column-major.
    Matrix(Matrix),
}

/// Parses the paste box: 3, 4, 9 or 16 numbers separated by commas, spaces, semicolons or
/// brackets, each a finite number inside its field's limit.
///
/// # Errors
///
/// A message for the paste box: what is not a number, which value is outside its limit, or
/// the wrong count. What the numbers mean (a mirror, a zero quaternion) is checked later, by
/// the core, like a typed value.
pub(super) fn parse_paste(text: &str) -> Result<Pasted, String> {
    let nums = text
        .split(|c: char| c == ',' || c.is_whitespace() || "[];()".contains(c))
        .filter(|s| !s.is_empty())
        .map(|s| parse_f32(s).map_err(|e| e.to_string()))
        .collect::<Result<Vec<f32>, String>>()?;
    let check = |limit: Limit, v: &[f32]| -> Result<(), String> {
        v.iter()
            .try_for_each(|x| limit.check(*x).map(|_| ()).map_err(|e| e.to_string()))
    };
    match nums.len() {
        3 => {
            check(EULER, &nums)?;
            Ok(Pasted::Euler([nums[0], nums[1], nums[2]]))
        }
        4 => {
            check(QUAT, &nums)?;
            Ok(Pasted::Quat([nums[0], nums[1], nums[2], nums[3]]))
        }
        9 => {
            check(ENTRY, &nums)?;
            Ok(Pasted::Matrix(Matrix::from_mat3(Mat3::from_cols_slice(
                &nums,
            ))))
        }
        16 => {
            let m = Matrix::from_cols(Mat4::from_cols_slice(&nums));
            check(ENTRY, &m.rows.concat())?;
            check(ENTRY, &m.bottom)?;
            check(TRANSLATION, &m.translation)?;
            Ok(Pasted::Matrix(m))
        }
        n => Err(format!(
            "{n} numbers: expected 3 (Euler, degrees), 4 (quaternion x y z w), 9 (3x3) or 16 (4x4), column-major"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nodrift::glam::{Quat, Vec3};

    fn err_kind(m: &Matrix) -> &'static str {
        m.rotation().map_or_else(|e| kind(&e), |_| "ok")
    }

    #[test]
    fn nine_and_sixteen_numbers_are_named_alike() {
        let mirror9 = "-1 0 0  0 1 0  0 0 1";
        let mirror16 = "-1 0 0 0  0 1 0 0  0 0 1 0  5 6 7 1";
        for (text, expected) in [
            (mirror9, "mirror"),
            (mirror16, "mirror"),
            ("0 0 0 0 0 0 0 0 0", "singular"),
            ("0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0", "singular"),
            ("1 0 0  1 1 0  0 0 1", "shear"),
            ("1 0 0 0  1 1 0 0  0 0 1 0  0 0 0 1", "shear"),
            ("1 0 0 0.5  0 1 0 0  0 0 1 0  0 0 0 1", "projective"),
            ("2 0 0 0  0 2 0 0  0 0 2 0  1 2 3 1", "ok"),
            ("1e-7 0 0  0 1e-7 0  0 0 1e-7", "ok"),
        ] {
            let Ok(Pasted::Matrix(m)) = parse_paste(text) else {
                panic!("{text}: not a matrix");
            };
            assert_eq!(err_kind(&m), expected, "{text}");
        }
    }

    #[test]
    fn a_four_by_four_keeps_its_translation() {
        let m4 = Mat4::from_scale_rotation_translation(
            Vec3::splat(2.0),
            Quat::from_rotation_z(0.5),
            Vec3::new(1.0, -2.0, 3.5),
        );
        let text = m4.to_cols_array().map(|v| v.to_string()).join(", ");
        let Ok(Pasted::Matrix(m)) = parse_paste(&text) else {
            panic!("not a matrix");
        };
        assert_eq!(m.translation, [1.0, -2.0, 3.5]);
        assert_eq!(m.mat4().to_cols_array(), m4.to_cols_array());
        let q = m.rotation().unwrap_or_else(|e| panic!("{e}"));
        assert!(nodrift::quat::angle_between(q, Quat::from_rotation_z(0.5)).unwrap_or(1.0) < 1e-6);
    }

    #[test]
    fn non_finite_and_out_of_range_numbers_are_refused_with_a_message() {
        for (text, needle) in [
            ("NaN, 0, 0, 1", "\"NaN\" is not a finite number"),
            ("inf 0 0 1", "\"inf\" is not a finite number"),
            ("1e39, 0, 0, 1", "not a finite number"),
            ("3e38, 0, 0, 1", "quaternion component 3e38 is outside"),
            (
                "200, 0, 0",
                "Euler angle (degrees) 200 is outside -180 to 180",
            ),
            ("1, 2", "2 numbers"),
            ("1, x, 2", "\"x\" is not a number"),
        ] {
            let e = parse_paste(text).err().unwrap_or_default();
            assert!(e.contains(needle), "{text}: {e}");
        }
        assert_eq!(
            parse_paste("[0, 0, 0.6, 0.8]"),
            Ok(Pasted::Quat([0.0, 0.0, 0.6, 0.8]))
        );
    }
}
