//! The seed's drift experiment: many frames of "set rotation", every strategy side by side.
//!
//! Each frame the object turns a little further about a fixed axis, and every strategy of
//! [`crate::matrix`] (and the [`Trs`] path) applies the new rotation to its own copy of the
//! pose. After each frame the simulator measures, in `f64`:
//!
//! - the **relative scale error**: how far the scale the strategy will use next frame (the one
//!   it carries: the matrix's column lengths for `naive` and `gram_schmidt`, the snapped column
//!   lengths for `quantized_scale`, the stored scale for `rotation_and_scale` and `trs`) has
//!   moved from its value at frame 0, as `max_i |s_i - s0_i| / |s0_i|`. This is what the seed's
//!   table reports, and what grows without bound when a strategy drifts;
//! - the **matrix scale error**: the same, for the column lengths of the `f32` matrix the
//!   strategy produces this frame. It is rounding-sized (about 1e-7) for the drift-free
//!   strategies, and it stays that size: a bounded error, not an accumulating one;
//! - the **orthogonality error** of that matrix, see [`matrix::orthogonality_error`].
//!
//! It keeps the maximum of each, the seed's table (the first frame at which the relative scale
//! error reaches each of [`RATES`], and that time at 60 Hz), and a series for plotting,
//! downsampled to a fixed number of points per decade of frames (the maximum of each bucket).
//!
//! Why the naive path drifts *linearly*, as in the seed, rather than as a random walk: the
//! engine-made `f32` quaternion is off unit length by the same tiny amount every frame (see
//! [`RotationSource`]), the rebuilt 3x3 is scaled by that amount, and the naive path reads it
//! back as scale and keeps it. A steady bias of about 6e-8 per frame adds up to the seed's
//! 1e-3 after about 17 000 frames.
//!
//! The simulator is deterministic across platforms: `sin` and `cos` are computed in `f64` and
//! rounded, and everything else is IEEE `f32` arithmetic in a fixed order (no libm, no SIMD
//! reductions), so a run gives the same numbers natively and in wasm (a test checks the exact
//! frames of the table in both). It runs incrementally: call [`Simulator::step`] with a chunk
//! of frames per UI frame.
//!
//! ```
//! use nodrift::drift::{Params, Simulator, Strategy};
//! let mut sim = Simulator::new(Params::default())?;
//! sim.step(5_000);
//! assert!(sim.result(Strategy::Naive).max_scale_error > 1e-5); // the seed's phenomenon
//! assert_eq!(sim.result(Strategy::Trs).max_scale_error, 0.0); // the fix
//! # Ok::<(), nodrift::Error>(())
//! ```

use core::fmt;
use core::str::FromStr;

use glam::{DVec3, Mat3, Mat4, Quat, Vec3};

use crate::error::{Error, Result};
use crate::trs::Trs;
use crate::{batch, matrix, quat};

/// One row of the seed's own table: the relative scale error, the first frame at which the
/// naive path reached it, and that frame's time at 60 Hz, as the seed prints it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeedRow {
    /// The relative scale error (one of [`RATES`]).
    pub rate: f64,
    /// The frame at which the seed's naive matrix reached it.
    pub frame: u64,
    /// The time at 60 Hz, as printed in the seed.
    pub time: &'static str,
}

/// The seed's table, as printed in the source document: what [`Params::default`] reproduces
/// (see the tests, the `drift` example and the playground's drift view).
pub const SEED_TABLE: [SeedRow; 10] = {
    const fn row(rate: f64, frame: u64, time: &'static str) -> SeedRow {
        SeedRow { rate, frame, time }
    }
    [
        row(1e-5, 202, "3 s"),
        row(2e-5, 437, "7 s"),
        row(5e-5, 897, "15 s"),
        row(1e-4, 1654, "28 s"),
        row(2e-4, 3511, "58 s"),
        row(5e-4, 8823, "2 min"),
        row(1e-3, 16955, "4 min"),
        row(2e-3, 24605, "7 min"),
        row(5e-3, 52203, "15 min"),
        row(1e-2, 100575, "28 min"),
    ]
};

/// A duration for people, as the seed writes them: "3 s", "4 min", "1.5 h", "2.3 days".
///
/// ```
/// use nodrift::drift::human_duration;
/// assert_eq!(human_duration(202.0 / 60.0), "3 s");
/// assert_eq!(human_duration(16955.0 / 60.0), "5 min");
/// assert_eq!(human_duration(5400.0), "1.5 h");
/// assert_eq!(human_duration(200_000.0), "2.3 days");
/// ```
#[must_use]
pub fn human_duration(seconds: f64) -> String {
    // Each unit up to where its rounded value would read as the next one ("60 s", "24.0 h").
    if seconds < 59.5 {
        format!("{seconds:.0} s")
    } else if seconds < 3570.0 {
        format!("{:.0} min", seconds / 60.0)
    } else if seconds < 86_220.0 {
        format!("{:.1} h", seconds / 3600.0)
    } else {
        format!("{:.1} days", seconds / 86_400.0)
    }
}

/// The rates of the seed's table: relative scale errors, from 1e-5 to 1e-2.
pub const RATES: [f64; 10] = [1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2];

/// Frames per second used to turn frame numbers into the table's times.
pub const FRAMES_PER_SECOND: f64 = 60.0;

/// One way of applying a rotation each frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Strategy {
    /// [`matrix::set_rotation_naive`]: the scale is read back from the matrix. Drifts.
    Naive,
    /// [`matrix::set_rotation_and_scale`] with the initial scale, kept by the caller.
    RotationAndScale,
    /// [`matrix::set_rotation_quantized`] with [`Params::quantize_grid`].
    QuantizedScale,
    /// The rotation lives in the matrix: each frame the 3x3 is multiplied by the frame's
    /// rotation step (as an engine without quaternions turns an object), then re-orthonormalized
    /// by [`matrix::orthonormalize_gram_schmidt`]. It always turns incrementally, whatever the
    /// [`RotationSource`]. Stays orthogonal; the scale drifts.
    GramSchmidt,
    /// [`Trs::set_rotation`], composed to a matrix each frame. The scale is never touched.
    Trs,
}

impl Strategy {
    /// All strategies, in the order of the seed.
    pub const ALL: [Self; 5] = [
        Self::Naive,
        Self::RotationAndScale,
        Self::QuantizedScale,
        Self::GramSchmidt,
        Self::Trs,
    ];

    /// The strategy's name, as in the JSON output: `"naive"`, `"rotation_and_scale"`,
    /// `"quantized_scale"`, `"gram_schmidt"` or `"trs"`.
    #[inline]
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Naive => "naive",
            Self::RotationAndScale => "rotation_and_scale",
            Self::QuantizedScale => "quantized_scale",
            Self::GramSchmidt => "gram_schmidt",
            Self::Trs => "trs",
        }
    }
}

impl fmt::Display for Strategy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Strategy {
    type Err = Error;

    /// Parses a [`Strategy::name`].
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|st| st.name() == s)
            .ok_or(Error::OutOfRange {
                arg: "strategy",
                expected: "one of naive, rotation_and_scale, quantized_scale, gram_schmidt, trs",
            })
    }
}

/// How the rotation of each frame is produced.
///
/// Which one matters more than it seems. An engine builds its quaternion in `f32`, and the
/// normalized `f32` axis is off unit length by a fixed rounding error, so every quaternion is
/// off unit length *in the same direction*, frame after frame; the naive strategy compounds
/// that into a steady, linear drift (the seed's table). Made in `f64` and rounded once, the
/// quaternions' errors are unbiased, and the naive drift is a slower random walk. An axis that
/// is exactly unit in `f32`, like `Vec3::Z`, behaves the same way.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum RotationSource {
    /// A fresh quaternion each frame from the accumulated angle, as an engine makes it:
    /// `Quat::from_axis_angle(axis.normalize(), angle)` in `f32` (with `sin` and `cos`
    /// correctly rounded, computed via `f64`, so results do not depend on the platform's libm).
    /// The angle, `frame * angle_per_frame` reduced to one turn, is computed in `f64`.
    #[default]
    FreshFromAngle,
    /// A fresh quaternion each frame, computed entirely in `f64` and rounded once: as close to
    /// unit length as an `f32` quaternion can be.
    FreshFromAngleF64,
    /// The last frame's quaternion times the step (made as in [`Self::FreshFromAngle`]),
    /// renormalized, in `f32`: the rotation also accumulates rounding (in orientation, not in
    /// length, thanks to the renormalization).
    IncrementalProduct,
}

impl RotationSource {
    /// All sources, in declaration order.
    pub const ALL: [Self; 3] = [
        Self::FreshFromAngle,
        Self::FreshFromAngleF64,
        Self::IncrementalProduct,
    ];

    /// The source's name, as command lines and URLs spell it: `"fresh"`, `"fresh_f64"` or
    /// `"incremental"`.
    #[inline]
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::FreshFromAngle => "fresh",
            Self::FreshFromAngleF64 => "fresh_f64",
            Self::IncrementalProduct => "incremental",
        }
    }
}

impl fmt::Display for RotationSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for RotationSource {
    type Err = Error;

    /// Parses a [`RotationSource::name`].
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|src| src.name() == s)
            .ok_or(Error::OutOfRange {
                arg: "source",
                expected: "one of fresh, fresh_f64, incremental",
            })
    }
}

/// The experiment's settings. [`Params::default`] reproduces the seed's table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// The initial scale; use `Vec3::splat` for a uniform one. Finite and nonzero.
    pub scale: Vec3,
    /// Radians turned per frame. Finite.
    pub angle_per_frame: f32,
    /// The axis turned about; normalized by [`Simulator::new`]. Finite and nonzero.
    pub axis: Vec3,
    /// How each frame's rotation is made.
    pub source: RotationSource,
    /// Grid step of [`Strategy::QuantizedScale`]. Finite and positive.
    pub quantize_grid: f32,
    /// Exaggerate the drift, for demonstrations: `Some(bits)` rounds every strategy's matrix
    /// to `bits` mantissa bits (round to nearest even; `f32` has 23, `f16` 10, `bf16` 7) after
    /// every frame, as if the pose were stored in a smaller float. Strategies that read the
    /// scale back from the matrix then drift about `2^(23 - bits)` times faster, so the
    /// playground can show in seconds what takes minutes in `f32`. The drift-free strategies
    /// stay drift-free (for `quantized_scale`, while half a grid step stays above one rounding).
    /// `None` (the default) is plain `f32`. Between 1 and 23.
    pub mantissa_bits: Option<u32>,
    /// Points per decade of frames in the plotting series. Between 1 and 1000.
    pub series_points_per_decade: u32,
}

impl Default for Params {
    /// Uniform scale 1.7, 0.02 rad per frame (about 70 degrees a second at 60 Hz) about the
    /// axis (1, 2, 3), a fresh `f32` quaternion every frame. The naive path then follows the
    /// seed's table: 1e-5 within about 200 frames, 1e-3 after about 17 000, linear growth.
    fn default() -> Self {
        Self {
            scale: Vec3::splat(1.7),
            angle_per_frame: 0.02,
            axis: Vec3::new(1.0, 2.0, 3.0),
            source: RotationSource::FreshFromAngle,
            quantize_grid: 1.0 / 1024.0,
            mantissa_bits: None,
            series_points_per_decade: 20,
        }
    }
}

/// One row of the seed's table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableRow {
    /// The relative scale error, one of [`RATES`].
    pub rate: f64,
    /// The first frame (counting from 1) at which the error reached `rate`, if it has.
    pub frame: Option<u64>,
    /// `frame` at [`FRAMES_PER_SECOND`], in seconds.
    pub seconds_at_60hz: Option<f64>,
}

/// One point of the plotting series: the maxima over a bucket of frames.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeriesPoint {
    /// The last frame of the bucket so far.
    pub frame: u64,
    /// The largest relative scale error in the bucket.
    pub scale_error: f64,
    /// The largest orthogonality error in the bucket.
    pub orthogonality_error: f64,
}

/// What the simulator measured for one strategy so far.
#[derive(Clone, Debug, PartialEq)]
pub struct StrategyResult {
    /// The strategy.
    pub strategy: Strategy,
    /// The scale it carries at frame 0 (for `quantized_scale`: the initial scale snapped to
    /// the grid); errors are relative to this.
    pub initial_scale: Vec3,
    /// The scale it carries now.
    pub scale: Vec3,
    /// Its matrix after the last frame.
    pub matrix: Mat4,
    /// The relative scale error after the last frame.
    pub scale_error: f64,
    /// The largest relative scale error of any frame.
    pub max_scale_error: f64,
    /// The largest relative error of the matrix's column lengths of any frame.
    pub max_matrix_scale_error: f64,
    /// The largest orthogonality error of any frame.
    pub max_orthogonality_error: f64,
    /// For each of [`RATES`], the first frame at which the scale error reached it.
    pub first_frame: [Option<u64>; RATES.len()],
    /// The downsampled series, one point per bucket, the last one still filling.
    pub series: Vec<SeriesPoint>,
}

impl StrategyResult {
    /// The seed's table for this strategy.
    #[must_use]
    pub fn table(&self) -> [TableRow; RATES.len()] {
        core::array::from_fn(|i| TableRow {
            rate: RATES[i],
            frame: self.first_frame[i],
            seconds_at_60hz: self.first_frame[i].map(|f| f as f64 / FRAMES_PER_SECOND),
        })
    }
}

/// The drift experiment, advanced a chunk of frames at a time.
#[derive(Clone, Debug)]
pub struct Simulator {
    params: Params,
    axis: Vec3,
    axis_f64: DVec3,
    step_quat: Quat,
    step_mat: Mat3,
    rotation: Quat,
    trs: Trs,
    frames_done: u64,
    bucket_end: u64,
    bucket_index: u32,
    results: [StrategyResult; 5],
}

impl Simulator {
    /// A simulator at frame 0: every strategy holds the initial scale and no rotation.
    ///
    /// # Errors
    ///
    /// - [`Error::NonFinite`] if `scale`, `angle_per_frame` or `axis` holds NaN or infinity.
    /// - [`Error::ZeroLength`] if `axis` is zero.
    /// - [`Error::OutOfRange`] if a scale component is zero, or `quantize_grid`,
    ///   `mantissa_bits` or `series_points_per_decade` is out of its range.
    pub fn new(params: Params) -> Result<Self> {
        if !params.scale.is_finite() {
            return Err(Error::NonFinite { arg: "scale" });
        }
        if params.scale.cmpeq(Vec3::ZERO).any() {
            return Err(Error::OutOfRange {
                arg: "scale",
                expected: "nonzero components",
            });
        }
        if !params.angle_per_frame.is_finite() {
            return Err(Error::NonFinite {
                arg: "angle_per_frame",
            });
        }
        if !params.axis.is_finite() {
            return Err(Error::NonFinite { arg: "axis" });
        }
        matrix::check_grid(params.quantize_grid).map_err(|_| Error::OutOfRange {
            arg: "quantize_grid",
            expected: "a finite number > 0",
        })?;
        if params.mantissa_bits.is_some_and(|b| !(1..=23).contains(&b)) {
            return Err(Error::OutOfRange {
                arg: "mantissa_bits",
                expected: "1 to 23",
            });
        }
        if !(1..=1000).contains(&params.series_points_per_decade) {
            return Err(Error::OutOfRange {
                arg: "series_points_per_decade",
                expected: "1 to 1000",
            });
        }
        let axis_f64 = quat::unit_dvec3(params.axis, "axis")?;
        // As an engine normalizes it, in f32, so that FreshFromAngle keeps the engine's rounding.
        // Where f32 cannot (a denormal axis, whose squared length underflows to 0, or a huge
        // one, whose squared length overflows), the f64 direction rounded once: the same as the
        // f32 normalization of a normal-sized axis along it, to within rounding.
        let axis = params
            .axis
            .try_normalize()
            .unwrap_or_else(|| axis_f64.as_vec3());
        let step = f64::from(params.angle_per_frame);
        let step_quat = match params.source {
            RotationSource::FreshFromAngleF64 => quat::axis_angle_f64(axis_f64, step).as_quat(),
            _ => quat_f32(axis, step),
        };
        let s0 = params.scale;
        let m0 = Mat4::from_scale_rotation_translation(s0, Quat::IDENTITY, Vec3::ZERO);
        let result = |strategy, initial_scale| StrategyResult {
            strategy,
            initial_scale,
            scale: initial_scale,
            matrix: m0,
            scale_error: 0.0,
            max_scale_error: 0.0,
            max_matrix_scale_error: 0.0,
            max_orthogonality_error: 0.0,
            first_frame: [None; RATES.len()],
            series: Vec::new(),
        };
        let abs = s0.abs();
        Ok(Self {
            params,
            axis,
            axis_f64,
            step_quat,
            step_mat: Mat3::from_quat(step_quat),
            rotation: Quat::IDENTITY,
            trs: Trs::new(Vec3::ZERO, Quat::IDENTITY, s0),
            frames_done: 0,
            bucket_end: 0,
            bucket_index: 0,
            results: [
                result(Strategy::Naive, abs),
                result(Strategy::RotationAndScale, s0),
                result(
                    Strategy::QuantizedScale,
                    matrix::quantize_unchecked(abs, params.quantize_grid),
                ),
                result(Strategy::GramSchmidt, abs),
                result(Strategy::Trs, s0),
            ],
        })
    }

    /// The settings this simulator runs with.
    #[inline]
    #[must_use]
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// How many frames have run.
    #[inline]
    #[must_use]
    pub fn frames_done(&self) -> u64 {
        self.frames_done
    }

    /// What was measured so far, one entry per strategy in the order of [`Strategy::ALL`].
    #[inline]
    #[must_use]
    pub fn strategy_results(&self) -> &[StrategyResult; 5] {
        &self.results
    }

    /// What was measured so far for `strategy`.
    #[inline]
    #[must_use]
    pub fn result(&self, strategy: Strategy) -> &StrategyResult {
        &self.results[strategy as usize]
    }

    /// Runs `frames` more frames. A few million frames per second for all five strategies
    /// together in a release build (3 to 5 million on a 2-core laptop-class machine), and
    /// tens of times slower in a debug build; pick chunks to fit a UI frame.
    pub fn step(&mut self, frames: u64) {
        for _ in 0..frames {
            self.frame();
        }
    }

    fn frame(&mut self) {
        self.frames_done += 1;
        let n = self.frames_done;
        // Reduced in f64 so that the angle keeps its precision after millions of frames.
        let angle = || (n as f64 * f64::from(self.params.angle_per_frame)) % core::f64::consts::TAU;
        let q = match self.params.source {
            RotationSource::FreshFromAngle => quat_f32(self.axis, angle()),
            RotationSource::FreshFromAngleF64 => {
                quat::axis_angle_f64(self.axis_f64, angle()).as_quat()
            }
            RotationSource::IncrementalProduct => {
                let [a, b] = [self.rotation, self.step_quat].map(|q| q.to_array());
                normalize_scalar(Quat::from_array(batch::hamilton(a, b)))
            }
        };
        self.rotation = q;
        let bits = self.params.mantissa_bits;
        let grid = self.params.quantize_grid;
        let [naive, ras, quant, gs, trs] = &mut self.results;

        matrix::set_rotation_naive(&mut naive.matrix, q);
        round_mantissa(&mut naive.matrix, bits);
        naive.scale = matrix::scale_of(&naive.matrix);

        matrix::set_rotation_and_scale(&mut ras.matrix, q, ras.initial_scale);
        round_mantissa(&mut ras.matrix, bits);

        matrix::set_rotation_quantized_unchecked(&mut quant.matrix, q, grid);
        round_mantissa(&mut quant.matrix, bits);
        quant.scale = matrix::quantize_unchecked(matrix::scale_of(&quant.matrix), grid);

        let turned = self.step_mat * Mat3::from_mat4(gs.matrix);
        gs.matrix.x_axis = turned.x_axis.extend(0.0);
        gs.matrix.y_axis = turned.y_axis.extend(0.0);
        gs.matrix.z_axis = turned.z_axis.extend(0.0);
        // Only fails on a degenerate matrix; then it keeps turning unorthonormalized.
        let _ = matrix::orthonormalize_gram_schmidt(&mut gs.matrix);
        round_mantissa(&mut gs.matrix, bits);
        gs.scale = matrix::scale_of(&gs.matrix);

        self.trs.set_rotation(q);
        trs.matrix = self.trs.to_mat4();
        round_mantissa(&mut trs.matrix, bits);
        trs.scale = self.trs.scale;

        if n > self.bucket_end {
            self.bucket_index += 1;
            let next = 10f64.powf(
                f64::from(self.bucket_index) / f64::from(self.params.series_points_per_decade),
            );
            self.bucket_end = (next.round() as u64).max(n);
            for r in &mut self.results {
                r.series.push(SeriesPoint {
                    frame: n,
                    scale_error: 0.0,
                    orthogonality_error: 0.0,
                });
            }
        }
        for r in &mut self.results {
            r.measure(n);
        }
    }
}

impl StrategyResult {
    #[inline]
    fn measure(&mut self, n: u64) {
        let m = Mat3::from_mat4(self.matrix);
        let err = rel_error(self.scale, self.initial_scale);
        let matrix_err = rel_error(matrix::scale_of(&self.matrix), self.initial_scale);
        let ortho = matrix::orthogonality_error_f64(&m);
        self.scale_error = err;
        self.max_scale_error = self.max_scale_error.max(err);
        self.max_matrix_scale_error = self.max_matrix_scale_error.max(matrix_err);
        self.max_orthogonality_error = self.max_orthogonality_error.max(ortho);
        for (rate, first) in RATES.iter().zip(&mut self.first_frame) {
            if first.is_none() && err >= *rate {
                *first = Some(n);
            }
        }
        if let Some(p) = self.series.last_mut() {
            p.frame = n;
            p.scale_error = p.scale_error.max(err);
            p.orthogonality_error = p.orthogonality_error.max(ortho);
        }
    }
}

/// `max_i |a_i - b_i| / |b_i|` in `f64`; lengths have no sign, so a flipped sign is ignored.
#[inline]
fn rel_error(a: Vec3, b: Vec3) -> f64 {
    let e = |a: f32, b: f32| {
        let (a, b) = (f64::from(a).abs(), f64::from(b).abs());
        (a - b).abs() / b
    };
    e(a.x, b.x).max(e(a.y, b.y)).max(e(a.z, b.z))
}

/// glam's `Quat::from_axis_angle` in `f32`, with correctly rounded `sin` and `cos`.
#[inline]
fn quat_f32(axis: Vec3, angle: f64) -> Quat {
    let half = 0.5 * angle as f32;
    let (s, c) = f64::from(half).sin_cos();
    let (s, c) = (s as f32, c as f32);
    Quat::from_xyzw(axis.x * s, axis.y * s, axis.z * s, c)
}

#[inline]
fn normalize_scalar(q: Quat) -> Quat {
    let inv = 1.0 / (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
    Quat::from_xyzw(q.x * inv, q.y * inv, q.z * inv, q.w * inv)
}

/// Rounds the upper 3x3 to `bits` mantissa bits, for [`Params::mantissa_bits`].
#[inline]
fn round_mantissa(m: &mut Mat4, bits: Option<u32>) {
    let Some(bits) = bits.filter(|b| *b < 23) else {
        return;
    };
    let shift = 23 - bits;
    let round = |x: f32| {
        if !x.is_finite() {
            return x;
        }
        let b = x.to_bits();
        let half = (1u32 << (shift - 1)) - 1 + ((b >> shift) & 1);
        // A carry out of the mantissa bumps the exponent: the next power of two, as it should.
        f32::from_bits((b + half) & !((1u32 << shift) - 1))
    };
    for c in [&mut m.x_axis, &mut m.y_axis, &mut m.z_axis] {
        c.x = round(c.x);
        c.y = round(c.y);
        c.z = round(c.z);
    }
}
