//! `Trs`: translation, rotation and scale kept apart (the seed's `Pose`).

use nodrift::trs;
use wasm_bindgen::prelude::*;

use crate::quat::Quat;
use crate::util::{err, f32s, finite, mat4, num, set, vec3, xyz};

#[wasm_bindgen(typescript_custom_section)]
const TS_POLAR: &'static str = r#"
/** The nearest translation, rotation and scale to a matrix, from {@link decomposePolar}. */
export interface PolarDecomposition {
  /** The nearest TRS (rotation: the orthogonal polar factor; scale: the best diagonal for it). */
  trs: Trs;
  /** `|A - R S|` (Frobenius) of the 3x3: rounding-sized for a TRS, larger with shear. */
  residual: number;
}
"#;

/// A transform kept as translation, rotation and scale (`M = T * R * S`, column-major,
/// `p' = M p`), the seed's `Pose`: the matrix is composed on demand, and `setRotation` never
/// touches the scale, so it cannot drift (bit-exact over any number of calls).
///
/// A mutable value class: `setTranslation`, `setRotation` and `setScale` change it in place;
/// the other methods return new objects. Free it with `free()` or `using`.
///
/// The product of two TRS (or an inverse) is in general not a TRS (a non-uniform scale
/// followed by a rotation is shear): `mul` and `inverse` throw then; `mulMatrix` and
/// `inverseMatrix` always give the exact matrix.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct Trs(pub(crate) trs::Trs);

#[wasm_bindgen]
impl Trs {
    /// The identity transform: no translation, no rotation, unit scale.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Trs {
        Trs(trs::Trs::IDENTITY)
    }

    /// A transform from its parts: `translation` and `scale` are arrays of 3, `rotation` a
    /// `Quat` (used as given; unit expected). Negative scale components are reflections.
    ///
    /// @throws {Error} unless `translation` and `scale` have 3 finite values.
    #[wasm_bindgen(js_name = fromParts)]
    pub fn from_parts(translation: &[f32], rotation: &Quat, scale: &[f32]) -> Result<Trs, JsError> {
        const F: &str = "Trs.fromParts";
        Ok(Trs(trs::Trs::new(
            vec3(F, "translation", translation)?,
            rotation.0,
            vec3(F, "scale", scale)?,
        )))
    }

    /// Decomposes an affine column-major matrix (`Float32Array(16)`) into translation,
    /// rotation and scale (in f64 inside). The scale is the column lengths; a reflection goes on
    /// the x axis (negative `scale[0]`), so the result recomposes to the same matrix. Exact
    /// for negative and tiny scales.
    ///
    /// @throws {Error} unless `m` has 16 finite values; for a projective matrix (bottom row not
    /// `0 0 0 1`), a singular one, or one with shear (use `decomposePolar` for the nearest TRS).
    #[wasm_bindgen(js_name = fromMat4)]
    pub fn from_mat4(m: &[f32]) -> Result<Trs, JsError> {
        const F: &str = "Trs.fromMat4";
        trs::Trs::from_mat4(&mat4(F, "m", m)?)
            .map(Trs)
            .map_err(err(F))
    }

    /// The translation as a new `Float32Array(3)`.
    #[wasm_bindgen(getter)]
    pub fn translation(&self) -> js_sys::Float32Array {
        f32s(&self.0.translation.to_array())
    }

    /// The rotation, as a new `Quat`.
    #[wasm_bindgen(getter)]
    pub fn rotation(&self) -> Quat {
        Quat(self.0.rotation)
    }

    /// The scale as a new `Float32Array(3)`.
    #[wasm_bindgen(getter)]
    pub fn scale(&self) -> js_sys::Float32Array {
        f32s(&self.0.scale.to_array())
    }

    /// Sets the translation.
    ///
    /// @throws {Error} for a non-finite component.
    #[wasm_bindgen(js_name = setTranslation)]
    pub fn set_translation(&mut self, x: f32, y: f32, z: f32) -> Result<(), JsError> {
        self.0.translation = xyz("Trs.setTranslation", "translation", x, y, z)?;
        Ok(())
    }

    /// Sets the rotation. The scale is not read or written: it stays bit-exact, however often
    /// this is called (the drift-free `set_rotation` of the seed).
    ///
    /// @throws {Error} for a non-finite `rotation`.
    #[wasm_bindgen(js_name = setRotation)]
    pub fn set_rotation(&mut self, rotation: &Quat) -> Result<(), JsError> {
        if !rotation.0.is_finite() {
            return Err(err("Trs.setRotation")(nodrift::Error::NonFinite {
                arg: "rotation",
            }));
        }
        self.0.set_rotation(rotation.0);
        Ok(())
    }

    /// Sets the scale (negative components are reflections).
    ///
    /// @throws {Error} for a non-finite component.
    #[wasm_bindgen(js_name = setScale)]
    pub fn set_scale(&mut self, x: f32, y: f32, z: f32) -> Result<(), JsError> {
        self.0.scale = xyz("Trs.setScale", "scale", x, y, z)?;
        Ok(())
    }

    /// The column-major matrix `T * R * S` as a new `Float32Array(16)`, ready for WebGL,
    /// `THREE.Matrix4.fromArray` and gl-matrix.
    #[wasm_bindgen(js_name = toMat4)]
    pub fn to_mat4(&self) -> js_sys::Float32Array {
        f32s(&self.0.to_mat4().to_cols_array())
    }

    /// The inverse (world-to-local) matrix `S^-1 R^T T^-1` in closed form, a new
    /// `Float32Array(16)`. Exact for every TRS; holds infinities for a zero scale component.
    #[wasm_bindgen(js_name = inverseMatrix)]
    pub fn inverse_matrix(&self) -> js_sys::Float32Array {
        f32s(&self.0.inverse_matrix().to_cols_array())
    }

    /// The inverse as a `Trs`, when it is one (uniform scale, identity rotation, or a rotation
    /// that only mixes axes of equal scale).
    ///
    /// @throws {Error} for a zero scale component, or when the inverse has shear (use
    /// `inverseMatrix`).
    pub fn inverse(&self) -> Result<Trs, JsError> {
        self.0.inverse().map(Trs).map_err(err("Trs.inverse"))
    }

    /// The product `this * other` (`other` applied first, as a child of `this`) as a `Trs`,
    /// when it is one.
    ///
    /// @throws {Error} when the product has shear (a non-uniform parent scale with a rotated
    /// child: use `mulMatrix`), or is singular.
    pub fn mul(&self, other: &Trs) -> Result<Trs, JsError> {
        self.0.try_mul(&other.0).map(Trs).map_err(err("Trs.mul"))
    }

    /// The exact product `this * other` as a new column-major `Float32Array(16)`, shear and
    /// all.
    #[wasm_bindgen(js_name = mulMatrix)]
    pub fn mul_matrix(&self, other: &Trs) -> js_sys::Float32Array {
        f32s(&self.0.mul_matrix(&other.0).to_cols_array())
    }

    /// `R (S p) + T` for the point `(x, y, z)`, as a new `Float32Array(3)`.
    ///
    /// @throws {Error} for a non-finite point.
    #[wasm_bindgen(js_name = transformPoint)]
    pub fn transform_point(&self, x: f32, y: f32, z: f32) -> Result<js_sys::Float32Array, JsError> {
        let p = xyz("Trs.transformPoint", "point", x, y, z)?;
        Ok(f32s(&self.0.transform_point(p).to_array()))
    }

    /// `R (S v)` for the direction `(x, y, z)` (translation does not move it), as a new
    /// `Float32Array(3)`.
    ///
    /// @throws {Error} for a non-finite vector.
    #[wasm_bindgen(js_name = transformVector)]
    pub fn transform_vector(
        &self,
        x: f32,
        y: f32,
        z: f32,
    ) -> Result<js_sys::Float32Array, JsError> {
        let v = xyz("Trs.transformVector", "vector", x, y, z)?;
        Ok(f32s(&self.0.transform_vector(v).to_array()))
    }

    /// Interpolates towards `other`: translation and scale linearly, rotation by slerp
    /// (shortest arc). `t = 0` gives `this`, `t = 1` gives `other`.
    ///
    /// @throws {Error} for a non-finite `t` or an invalid rotation.
    pub fn lerp(&self, other: &Trs, t: f32) -> Result<Trs, JsError> {
        let t = finite("Trs.lerp", "t", t)?;
        lerp(&self.0, &other.0, t).map(Trs).map_err(err("Trs.lerp"))
    }

    /// A copy of this transform.
    #[wasm_bindgen(js_name = clone)]
    pub fn clone_js(&self) -> Trs {
        *self
    }

    /// `"Trs(t: [x, y, z], r: [x, y, z, w], s: [x, y, z])"`.
    #[wasm_bindgen(js_name = toString)]
    pub fn to_string_js(&self) -> String {
        let list = |v: &[f32]| v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ");
        format!(
            "Trs(t: [{}], r: [{}], s: [{}])",
            list(&self.0.translation.to_array()),
            list(&self.0.rotation.to_array()),
            list(&self.0.scale.to_array())
        )
    }
}

impl Default for Trs {
    fn default() -> Self {
        Self::new()
    }
}

/// `Trs::lerp`, whatever its exact signature in the core (it may or may not be fallible).
fn lerp(a: &trs::Trs, b: &trs::Trs, t: f32) -> nodrift::Result<trs::Trs> {
    IntoResult::into_result(a.lerp(b, t))
}

trait IntoResult {
    fn into_result(self) -> nodrift::Result<trs::Trs>;
}

impl IntoResult for trs::Trs {
    fn into_result(self) -> nodrift::Result<trs::Trs> {
        Ok(self)
    }
}

impl IntoResult for nodrift::Result<trs::Trs> {
    fn into_result(self) -> nodrift::Result<trs::Trs> {
        self
    }
}

/// Decomposes an affine column-major matrix into a `Trs`; the same as `Trs.fromMat4`.
///
/// @throws {Error} unless `m` has 16 finite values; for a projective, singular or sheared
/// matrix.
#[wasm_bindgen]
pub fn decompose(m: &[f32]) -> Result<Trs, JsError> {
    const F: &str = "decompose";
    trs::Trs::from_mat4(&mat4(F, "m", m)?)
        .map(Trs)
        .map_err(err(F))
}

/// The nearest translation, rotation and scale to any non-singular affine matrix, sheared or
/// not (polar decomposition in f64), and the residual it leaves.
///
/// @throws {Error} unless `m` has 16 finite values; for a projective or singular matrix.
#[wasm_bindgen(js_name = decomposePolar, unchecked_return_type = "PolarDecomposition")]
pub fn decompose_polar(m: &[f32]) -> Result<js_sys::Object, JsError> {
    const F: &str = "decomposePolar";
    let p = trs::decompose_polar(&mat4(F, "m", m)?).map_err(err(F))?;
    let o = js_sys::Object::new();
    set(&o, "trs", Trs(p.trs()));
    set(&o, "residual", p.residual);
    Ok(o)
}
