//! `DriftSimulator`: the seed's drift experiment, for web apps.

use nodrift::drift::{self, Params, RotationSource, Strategy};
use nodrift::glam::Vec3;
use wasm_bindgen::prelude::*;

use crate::util::{count, err, f32s, fail, set};

#[wasm_bindgen(typescript_custom_section)]
const TS_DRIFT: &'static str = r#"
/** A strategy of the drift experiment (see the matrix strategy functions and `Trs`). */
export type DriftStrategy = "naive" | "rotation_and_scale" | "quantized_scale" | "gram_schmidt" | "trs";

/** Settings of {@link DriftSimulator}; every field is optional (defaults reproduce the seed). */
export interface DriftOptions {
  /** Initial scale: a number (uniform) or `[x, y, z]`; finite, non-zero. Default 1.7. */
  scale?: number | ArrayLike<number>;
  /** Radians turned per frame. Default 0.001. */
  anglePerFrame?: number;
  /** Axis turned about, any non-zero length. Default `[1, 2, 3]`. */
  axis?: ArrayLike<number>;
  /** `"fresh"`: a new quaternion from the accumulated angle each frame (default);
   * `"incremental"`: last frame's quaternion times the step, renormalized. */
  source?: "fresh" | "incremental";
  /** Grid step of the quantized-scale strategy, > 0. Default 1/1024. */
  quantizeGrid?: number;
  /** Round every matrix to this many mantissa bits (1 to 23) after each frame, to exaggerate
   * the drift for demonstrations; `null` (default) is plain f32. */
  mantissaBits?: number | null;
  /** Points per decade of frames in the series, 1 to 1000. Default 20. */
  seriesPointsPerDecade?: number;
}

/** One row of the seed's table: when the relative scale error first reached `rate`. */
export interface DriftTableRow {
  rate: number;
  /** The first frame (from 1) with an error >= `rate`, or `null` if not reached yet. */
  frame: number | null;
  /** `frame / 60`, or `null`. */
  secondsAt60Hz: number | null;
}

/** What {@link DriftSimulator} measured for one strategy so far. */
export interface DriftResult {
  strategy: DriftStrategy;
  /** The scale the strategy carries at frame 0, `Float32Array(3)`. */
  initialScale: Float32Array;
  /** The scale it carries now, `Float32Array(3)`. */
  scale: Float32Array;
  /** Its matrix after the last frame, column-major `Float32Array(16)`. */
  matrix: Float32Array;
  /** Relative scale error after the last frame, `max |s - s0| / |s0|`. */
  scaleError: number;
  maxScaleError: number;
  /** The largest relative error of the matrix's column lengths (rounding-sized when drift-free). */
  maxMatrixScaleError: number;
  /** The largest |cos| between two matrix columns seen. */
  maxOrthogonalityError: number;
  /** The seed's table, one row per rate from 1e-5 to 1e-2. */
  table: DriftTableRow[];
}

/** The downsampled history of one strategy, for plotting (maxima per bucket of frames). */
export interface DriftSeries {
  frames: Float64Array;
  scaleErrors: Float64Array;
  orthogonalityErrors: Float64Array;
}
"#;

const OPTIONS: [&str; 7] = [
    "scale",
    "anglePerFrame",
    "axis",
    "source",
    "quantizeGrid",
    "mantissaBits",
    "seriesPointsPerDecade",
];

/// The seed's drift experiment: every "set rotation" strategy applied to its own copy of a
/// pose, frame after frame, with the scale and orthogonality errors measured in f64. The naive
/// strategy reproduces the seed's table (relative scale error 1e-5 after a few hundred frames,
/// growing about linearly); `trs` and `rotation_and_scale` stay exact.
///
/// Deterministic: the same options give the same numbers in every browser, in Node and
/// natively. Advance it in chunks with `step(frames)` (about 10^7 frames per second in total).
#[wasm_bindgen]
pub struct DriftSimulator(drift::Simulator);

fn get(options: &JsValue, key: &str) -> Option<JsValue> {
    let v = js_sys::Reflect::get(options, &JsValue::from_str(key)).ok()?;
    if v.is_undefined() { None } else { Some(v) }
}

fn number(key: &str, v: &JsValue) -> Result<f64, JsError> {
    v.as_f64().ok_or_else(|| {
        fail(
            "new DriftSimulator",
            &format!("`options.{key}` must be a number"),
        )
    })
}

#[allow(clippy::cast_possible_truncation)]
fn vector(key: &str, v: &JsValue) -> Result<Vec3, JsError> {
    let bad = || {
        fail(
            "new DriftSimulator",
            &format!("`options.{key}` must be an array of 3 numbers"),
        )
    };
    if !v.is_object() {
        return Err(bad());
    }
    let a = js_sys::Float64Array::new(v).to_vec();
    match a[..] {
        [x, y, z] => Ok(Vec3::new(x as f32, y as f32, z as f32)),
        _ => Err(bad()),
    }
}

fn strategy(func: &'static str, name: &str) -> Result<Strategy, JsError> {
    name.parse().map_err(err(func))
}

/// The core names the fields of `Params` in snake_case; errors name the JS options instead.
fn js_names(e: nodrift::Error) -> nodrift::Error {
    use nodrift::Error as E;
    let name = |arg: &'static str| match arg {
        "scale" => "options.scale",
        "axis" => "options.axis",
        "angle_per_frame" => "options.anglePerFrame",
        "quantize_grid" => "options.quantizeGrid",
        "mantissa_bits" => "options.mantissaBits",
        "series_points_per_decade" => "options.seriesPointsPerDecade",
        other => other,
    };
    match e {
        E::NonFinite { arg } => E::NonFinite { arg: name(arg) },
        E::ZeroLength { arg } => E::ZeroLength { arg: name(arg) },
        E::OutOfRange { arg, expected } => E::OutOfRange {
            arg: name(arg),
            expected,
        },
        E::WrongLength {
            arg,
            expected,
            given,
        } => E::WrongLength {
            arg: name(arg),
            expected,
            given,
        },
        other => other,
    }
}

#[wasm_bindgen]
impl DriftSimulator {
    /// A simulator at frame 0 with the given options (see `DriftOptions`; all optional).
    ///
    /// @throws {Error} for an unknown option, a value of the wrong type, or one out of range
    /// (zero or non-finite scale or axis, `quantizeGrid <= 0`, `mantissaBits` outside 1..23).
    #[wasm_bindgen(constructor)]
    #[allow(clippy::cast_possible_truncation)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "DriftOptions")] options: Option<js_sys::Object>,
    ) -> Result<DriftSimulator, JsError> {
        const F: &str = "new DriftSimulator";
        let mut p = Params::default();
        if let Some(o) = options {
            let ov: &JsValue = o.as_ref();
            for key in js_sys::Object::keys(&o).iter() {
                let key = key.as_string().unwrap_or_default();
                if !OPTIONS.contains(&key.as_str()) {
                    return Err(fail(
                        F,
                        &format!("unknown option `{key}`: expected {}", OPTIONS.join(", ")),
                    ));
                }
            }
            if let Some(v) = get(ov, "scale") {
                p.scale = match v.as_f64() {
                    Some(s) => Vec3::splat(s as f32),
                    None => vector("scale", &v)?,
                };
            }
            if let Some(v) = get(ov, "anglePerFrame") {
                p.angle_per_frame = number("anglePerFrame", &v)? as f32;
            }
            if let Some(v) = get(ov, "axis") {
                p.axis = vector("axis", &v)?;
            }
            if let Some(v) = get(ov, "source") {
                p.source = match v.as_string().as_deref() {
                    Some("fresh") => RotationSource::FreshFromAngle,
                    Some("incremental") => RotationSource::IncrementalProduct,
                    _ => {
                        return Err(fail(
                            F,
                            "`options.source` must be \"fresh\" or \"incremental\"",
                        ));
                    }
                };
            }
            if let Some(v) = get(ov, "quantizeGrid") {
                p.quantize_grid = number("quantizeGrid", &v)? as f32;
            }
            if let Some(v) = get(ov, "mantissaBits") {
                p.mantissa_bits = if v.is_null() {
                    None
                } else {
                    Some(
                        count(F, "options.mantissaBits", number("mantissaBits", &v)?, 23.0)? as u32,
                    )
                };
            }
            if let Some(v) = get(ov, "seriesPointsPerDecade") {
                let n = number("seriesPointsPerDecade", &v)?;
                p.series_points_per_decade =
                    count(F, "options.seriesPointsPerDecade", n, 1000.0)? as u32;
            }
        }
        drift::Simulator::new(p)
            .map(DriftSimulator)
            .map_err(|e| err(F)(js_names(e)))
    }

    /// The strategies, in the order of the seed: `naive`, `rotation_and_scale`,
    /// `quantized_scale`, `gram_schmidt`, `trs`.
    #[wasm_bindgen(unchecked_return_type = "DriftStrategy[]")]
    pub fn strategies() -> js_sys::Array {
        Strategy::ALL
            .iter()
            .map(|s| JsValue::from_str(s.name()))
            .collect()
    }

    /// Runs `frames` more frames (an integer, up to 2^53).
    ///
    /// @throws {Error} unless `frames` is a non-negative integer.
    pub fn step(&mut self, frames: f64) -> Result<(), JsError> {
        let n = count(
            "DriftSimulator.step",
            "frames",
            frames,
            9_007_199_254_740_992.0,
        )?;
        self.0.step(n);
        Ok(())
    }

    /// How many frames have run.
    #[wasm_bindgen(getter, js_name = framesDone)]
    #[allow(clippy::cast_precision_loss)]
    pub fn frames_done(&self) -> f64 {
        self.0.frames_done() as f64
    }

    /// What was measured so far for `strategy`.
    ///
    /// @throws {Error} for an unknown strategy name.
    #[wasm_bindgen(unchecked_return_type = "DriftResult")]
    pub fn result(
        &self,
        #[wasm_bindgen(unchecked_param_type = "DriftStrategy")] strategy: &str,
    ) -> Result<js_sys::Object, JsError> {
        let s = self::strategy("DriftSimulator.result", strategy)?;
        Ok(result_object(self.0.result(s)))
    }

    /// What was measured so far, for every strategy in the order of `strategies()`.
    #[wasm_bindgen(unchecked_return_type = "DriftResult[]")]
    pub fn results(&self) -> js_sys::Array {
        self.0
            .strategy_results()
            .iter()
            .map(|r| JsValue::from(result_object(r)))
            .collect()
    }

    /// The downsampled history of `strategy`, for plotting.
    ///
    /// @throws {Error} for an unknown strategy name.
    #[wasm_bindgen(unchecked_return_type = "DriftSeries")]
    #[allow(clippy::cast_precision_loss)]
    pub fn series(
        &self,
        #[wasm_bindgen(unchecked_param_type = "DriftStrategy")] strategy: &str,
    ) -> Result<js_sys::Object, JsError> {
        let s = self::strategy("DriftSimulator.series", strategy)?;
        let series = &self.0.result(s).series;
        let frames: Vec<f64> = series.iter().map(|p| p.frame as f64).collect();
        let scale: Vec<f64> = series.iter().map(|p| p.scale_error).collect();
        let ortho: Vec<f64> = series.iter().map(|p| p.orthogonality_error).collect();
        let o = js_sys::Object::new();
        set(&o, "frames", js_sys::Float64Array::from(&frames[..]));
        set(&o, "scaleErrors", js_sys::Float64Array::from(&scale[..]));
        set(
            &o,
            "orthogonalityErrors",
            js_sys::Float64Array::from(&ortho[..]),
        );
        Ok(o)
    }
}

#[allow(clippy::cast_precision_loss)]
fn result_object(r: &drift::StrategyResult) -> js_sys::Object {
    let o = js_sys::Object::new();
    set(&o, "strategy", r.strategy.name());
    set(&o, "initialScale", f32s(&r.initial_scale.to_array()));
    set(&o, "scale", f32s(&r.scale.to_array()));
    set(&o, "matrix", f32s(&r.matrix.to_cols_array()));
    set(&o, "scaleError", r.scale_error);
    set(&o, "maxScaleError", r.max_scale_error);
    set(&o, "maxMatrixScaleError", r.max_matrix_scale_error);
    set(&o, "maxOrthogonalityError", r.max_orthogonality_error);
    let table: js_sys::Array = r
        .table()
        .iter()
        .map(|row| {
            let t = js_sys::Object::new();
            set(&t, "rate", row.rate);
            set(
                &t,
                "frame",
                row.frame
                    .map_or(JsValue::NULL, |f| JsValue::from_f64(f as f64)),
            );
            set(
                &t,
                "secondsAt60Hz",
                row.seconds_at_60hz.map_or(JsValue::NULL, JsValue::from_f64),
            );
            JsValue::from(t)
        })
        .collect();
    set(&o, "table", table);
    o
}
