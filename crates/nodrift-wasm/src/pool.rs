//! `TransformPool`: many transforms stored in wasm memory, viewed from JS without copies.

use js_sys::{Float32Array, WebAssembly};
use nodrift::batch;
use nodrift::glam::{Quat, Vec3};
use wasm_bindgen::prelude::*;

use crate::trs::Trs;
use crate::util::{count, err, fail, num_f64, vec3};

/// Storage for `len` elements of `stride` floats whose first element is 16-byte aligned.
struct Column {
    buf: Vec<f32>,
    start: usize,
    len: usize,
}

impl Column {
    fn new(n: usize, stride: usize, fill: &[f32]) -> Self {
        let len = n * stride;
        let mut buf = vec![0.0; len + 3];
        // Up to 3 floats of slack put the start on a 16-byte boundary (dlmalloc gives 8).
        let misalign = (buf.as_ptr() as usize / 4) % 4;
        let start = (4 - misalign) % 4;
        for chunk in buf[start..start + len].chunks_exact_mut(stride) {
            chunk.copy_from_slice(fill);
        }
        Self { buf, start, len }
    }

    fn get(&self) -> &[f32] {
        &self.buf[self.start..self.start + self.len]
    }

    fn get_mut(&mut self) -> &mut [f32] {
        &mut self.buf[self.start..self.start + self.len]
    }

    /// A `Float32Array` onto this column in the wasm memory as it is now.
    fn view(&self) -> Float32Array {
        let memory: WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
        let s = self.get();
        #[allow(clippy::cast_possible_truncation)]
        Float32Array::new_with_byte_offset_and_length(
            &memory.buffer(),
            s.as_ptr() as u32,
            s.len() as u32,
        )
    }
}

const IDENTITY_MAT4: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

/// `capacity` transforms whose translations, rotations, scales and matrices live in wasm
/// memory, for work on many objects without copying: write the parts through the views,
/// call `compose()`, and hand `matrices` to WebGL or three.js (`InstancedMesh`) directly.
///
/// Layout: four packed, 16-byte aligned arrays in the batch layout — `translations`
/// (`3 * length` floats, `x y z`), `rotations` (`4 * length`, `x y z w`), `scales`
/// (`3 * length`) and `matrices` (`16 * length`, column-major). New pools hold identity
/// transforms.
///
/// **Views and memory growth.** A `Float32Array` over wasm memory is detached (length 0, writes
/// lost) when the memory grows, which any allocation can cause (creating a `Quat`, a larger
/// pool, a batch call). So do not keep the arrays these getters return across calls into
/// nodrift: read the getter again (it is cheap, and always returns a view of the current
/// memory). Within one stretch of JS code with no nodrift calls a view stays valid.
#[wasm_bindgen]
pub struct TransformPool {
    translations: Column,
    rotations: Column,
    scales: Column,
    matrices: Column,
    len: usize,
}

#[wasm_bindgen]
impl TransformPool {
    /// A pool of `capacity` identity transforms (fixed size; up to 2^24).
    ///
    /// @throws {Error} unless `capacity` is an integer from 0 to 2^24.
    #[wasm_bindgen(constructor)]
    pub fn new(capacity: f64) -> Result<TransformPool, JsError> {
        let n = usize::try_from(count(
            "new TransformPool",
            "capacity",
            capacity,
            16_777_216.0,
        )?)
        .map_err(|_| fail("new TransformPool", "`capacity` is too large"))?;
        Ok(Self {
            translations: Column::new(n, 3, &[0.0; 3]),
            rotations: Column::new(n, 4, &Quat::IDENTITY.to_array()),
            scales: Column::new(n, 3, &[1.0; 3]),
            matrices: Column::new(n, 16, &IDENTITY_MAT4),
            len: n,
        })
    }

    /// The number of transforms.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> usize {
        self.len
    }

    /// The translations, `3 * length` floats `x y z`, as a view of wasm memory (re-read it
    /// after any nodrift call; see the class docs).
    #[wasm_bindgen(getter)]
    pub fn translations(&self) -> Float32Array {
        self.translations.view()
    }

    /// The rotations, `4 * length` floats `x y z w` (unit quaternions), as a view of wasm
    /// memory (re-read it after any nodrift call).
    #[wasm_bindgen(getter)]
    pub fn rotations(&self) -> Float32Array {
        self.rotations.view()
    }

    /// The scales, `3 * length` floats `x y z`, as a view of wasm memory (re-read it after any
    /// nodrift call).
    #[wasm_bindgen(getter)]
    pub fn scales(&self) -> Float32Array {
        self.scales.view()
    }

    /// The composed matrices, `16 * length` floats, column-major, as a view of wasm memory
    /// (re-read it after any nodrift call). Up to date after `compose()`.
    #[wasm_bindgen(getter)]
    pub fn matrices(&self) -> Float32Array {
        self.matrices.view()
    }

    /// Composes every matrix from its translation, rotation and scale (`T * R * S`, as
    /// `composeTrs`), in place, with no copies.
    pub fn compose(&mut self) -> Result<(), JsError> {
        batch::compose_trs(
            self.translations.get(),
            self.rotations.get(),
            self.scales.get(),
            self.matrices.get_mut(),
        )
        .map_err(err("TransformPool.compose"))
    }

    /// Renormalizes every rotation in place (after many incremental products).
    ///
    /// @throws {Error} for a zero or non-finite rotation (the ones before it are normalized).
    #[wasm_bindgen(js_name = normalizeRotations)]
    pub fn normalize_rotations(&mut self) -> Result<(), JsError> {
        let r = self.rotations.get_mut();
        let mut q = [0.0; 4];
        for chunk in r.chunks_exact_mut(4) {
            q.copy_from_slice(chunk);
            batch::normalize_quats(&q, chunk).map_err(err("TransformPool.normalizeRotations"))?;
        }
        Ok(())
    }

    fn index(&self, func: &'static str, index: f64) -> Result<usize, JsError> {
        #[allow(clippy::cast_precision_loss)]
        let max = self.len.saturating_sub(1) as f64;
        let i = count(func, "index", index, max)?;
        match usize::try_from(i) {
            Ok(i) if i < self.len => Ok(i),
            _ => Err(fail(
                func,
                &format!(
                    "`index` {} is out of range for a pool of length {}",
                    num_f64(index),
                    self.len
                ),
            )),
        }
    }

    /// Transform `index` as a new `Trs`.
    ///
    /// @throws {Error} unless `index` is an integer below `length`.
    pub fn get(&self, index: f64) -> Result<Trs, JsError> {
        let i = self.index("TransformPool.get", index)?;
        let (t, r, s) = (
            self.translations.get(),
            self.rotations.get(),
            self.scales.get(),
        );
        let (t, r, s) = (
            &t[3 * i..3 * i + 3],
            &r[4 * i..4 * i + 4],
            &s[3 * i..3 * i + 3],
        );
        Ok(Trs(nodrift::trs::Trs::new(
            Vec3::new(t[0], t[1], t[2]),
            Quat::from_xyzw(r[0], r[1], r[2], r[3]),
            Vec3::new(s[0], s[1], s[2]),
        )))
    }

    /// Sets transform `index` from a `Trs` (its matrix is updated by the next `compose()`).
    ///
    /// @throws {Error} unless `index` is an integer below `length`.
    pub fn set(&mut self, index: f64, trs: &Trs) -> Result<(), JsError> {
        let i = self.index("TransformPool.set", index)?;
        let trs = trs.0;
        self.translations.get_mut()[3 * i..3 * i + 3].copy_from_slice(&trs.translation.to_array());
        self.rotations.get_mut()[4 * i..4 * i + 4].copy_from_slice(&trs.rotation.to_array());
        self.scales.get_mut()[3 * i..3 * i + 3].copy_from_slice(&trs.scale.to_array());
        Ok(())
    }

    /// Sets the translation of transform `index` from an array of 3.
    ///
    /// @throws {Error} unless `index` is an integer below `length` and `translation` has 3
    /// finite values.
    #[wasm_bindgen(js_name = setTranslation)]
    pub fn set_translation(&mut self, index: f64, translation: &[f32]) -> Result<(), JsError> {
        const F: &str = "TransformPool.setTranslation";
        let i = self.index(F, index)?;
        let t = vec3(F, "translation", translation)?;
        self.translations.get_mut()[3 * i..3 * i + 3].copy_from_slice(&t.to_array());
        Ok(())
    }
}
