//! `DriftSimulator`: the seed's drift experiment, behind a handle.

use core::cell::RefCell;

use nodrift::Error;
use nodrift::drift::{Params, RATES, RotationSource, Simulator, Strategy};
use nodrift::glam::Vec3;
use wasm_bindgen::prelude::*;

use crate::io::{fail, put_name, put64};
use crate::slab::Slab;

struct Entry {
    sim: Simulator,
    /// The last series handed to JS: frames, then scale errors, then orthogonality errors.
    series: Vec<f64>,
}

thread_local! {
    static SIMS: RefCell<Slab<Entry>> = const { RefCell::new(Slab::new()) };
}

/// The name of strategy `i` in the seed's order as bytes in the result area; returns its
/// length (0 past the end).
#[wasm_bindgen]
#[must_use]
pub fn drift_strategy_name(i: u32) -> u32 {
    put_name(Strategy::ALL.get(i as usize).map_or("", |s| s.name()))
}

/// The name of rotation source `i` as bytes in the result area; returns its length (0 past
/// the end).
#[wasm_bindgen]
#[must_use]
pub fn drift_source_name(i: u32) -> u32 {
    put_name(RotationSource::ALL.get(i as usize).map_or("", |s| s.name()))
}

/// The rates of the seed's table, into the output area; returns how many.
#[wasm_bindgen]
#[must_use]
pub fn drift_rates() -> u32 {
    put64(0, &RATES);
    RATES.len() as u32
}

/// A simulator at frame 0 (`source`: an index into the sources; `mantissa_bits` 0 for plain
/// f32): its handle, or 0 with the error kept.
#[wasm_bindgen]
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn drift_new(
    sx: f32,
    sy: f32,
    sz: f32,
    angle_per_frame: f32,
    ax: f32,
    ay: f32,
    az: f32,
    source: u32,
    quantize_grid: f32,
    mantissa_bits: u32,
    series_points_per_decade: u32,
) -> u32 {
    let made = RotationSource::ALL
        .get(source as usize)
        .copied()
        .ok_or(Error::OutOfRange {
            arg: "source",
            expected: "a rotation source",
        })
        .and_then(|source| {
            Simulator::new(Params {
                scale: Vec3::new(sx, sy, sz),
                angle_per_frame,
                axis: Vec3::new(ax, ay, az),
                source,
                quantize_grid,
                mantissa_bits: (mantissa_bits != 0).then_some(mantissa_bits),
                series_points_per_decade,
            })
        })
        .and_then(|sim| {
            SIMS.with_borrow_mut(|s| {
                s.insert(Entry {
                    sim,
                    series: Vec::new(),
                })
            })
        });
    match made {
        Ok(h) => h,
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// Frees simulator `handle` (nothing for a handle already freed).
#[wasm_bindgen]
pub fn drift_free(handle: u32) {
    SIMS.with_borrow_mut(|s| s.remove(handle));
}

/// Runs `frames` more frames (a whole number, checked by JS).
#[wasm_bindgen]
#[must_use]
pub fn drift_step(handle: u32, frames: f64) -> u32 {
    if !((0.0..=9_007_199_254_740_992.0).contains(&frames) && frames.fract() == 0.0) {
        return fail(Error::OutOfRange {
            arg: "frames",
            expected: "an integer from 0 to 2^53",
        });
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let n = frames as u64;
    SIMS.with_borrow_mut(|s| match s.get_mut(handle) {
        Ok(e) => {
            e.sim.step(n);
            0
        }
        Err(e) => fail(e),
    })
}

/// The frames run so far, into the output area.
#[wasm_bindgen]
#[must_use]
pub fn drift_frames_done(handle: u32) -> u32 {
    SIMS.with_borrow(|s| match s.get(handle) {
        Ok(e) => {
            #[allow(clippy::cast_precision_loss)]
            put64(0, &[e.sim.frames_done() as f64]);
            0
        }
        Err(e) => fail(e),
    })
}

fn strategy(i: u32) -> nodrift::Result<Strategy> {
    Strategy::ALL
        .get(i as usize)
        .copied()
        .ok_or(Error::OutOfRange {
            arg: "strategy",
            expected: "a drift strategy",
        })
}

/// What strategy `i` measured, into the output area: initial scale (3), scale (3), matrix
/// (16), scale error, its maximum, the maximum matrix scale error, the maximum orthogonality
/// error, then per rate of the table the first frame, then its seconds at 60 Hz (-1: not
/// reached).
#[wasm_bindgen]
#[must_use]
pub fn drift_result(handle: u32, i: u32) -> u32 {
    SIMS.with_borrow(
        |s| match s.get(handle).and_then(|e| Ok((e, strategy(i)?))) {
            Ok((e, st)) => {
                let r = e.sim.result(st);
                let f = |v: Vec3| v.to_array().map(f64::from);
                put64(0, &f(r.initial_scale));
                put64(3, &f(r.scale));
                put64(6, &r.matrix.to_cols_array().map(f64::from));
                put64(
                    22,
                    &[
                        r.scale_error,
                        r.max_scale_error,
                        r.max_matrix_scale_error,
                        r.max_orthogonality_error,
                    ],
                );
                let table = r.table();
                #[allow(clippy::cast_precision_loss)]
                let frames = table.map(|row| row.frame.map_or(-1.0, |f| f as f64));
                let seconds = table.map(|row| row.seconds_at_60hz.unwrap_or(-1.0));
                put64(26, &frames);
                put64(26 + RATES.len(), &seconds);
                0
            }
            Err(e) => fail(e),
        },
    )
}

/// The plotting series of strategy `i`: its length into the output area, and the address of
/// `3 * length` f64 (frames, scale errors, orthogonality errors) as the return value (0 with
/// the error kept). Valid until the next call for this simulator.
#[wasm_bindgen]
#[must_use]
pub fn drift_series(handle: u32, i: u32) -> usize {
    let r = SIMS.with_borrow_mut(|s| {
        let e = s.get_mut(handle)?;
        let series = &e.sim.result(strategy(i)?).series;
        let n = series.len();
        e.series.clear();
        e.series
            .try_reserve(3 * n)
            .map_err(|_| Error::OutOfMemory { bytes: 24 * n })?;
        #[allow(clippy::cast_precision_loss)]
        e.series.extend(series.iter().map(|p| p.frame as f64));
        e.series.extend(series.iter().map(|p| p.scale_error));
        e.series
            .extend(series.iter().map(|p| p.orthogonality_error));
        #[allow(clippy::cast_precision_loss)]
        put64(0, &[n as f64]);
        Ok(e.series.as_ptr() as usize)
    });
    match r {
        Ok(p) => p,
        Err(e) => {
            fail(e);
            0
        }
    }
}
