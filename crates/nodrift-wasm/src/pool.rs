//! `TransformPool`: many transforms stored in wasm memory, viewed from JS without copies.
//!
//! Four packed columns in the batch layout (translations, rotations, scales, matrices), each
//! starting on a 16-byte boundary. JS makes `Float32Array` views of them from the addresses
//! given here; composing runs the batch kernel in place.

use core::cell::RefCell;

use nodrift::Error;
use nodrift::batch;
use wasm_bindgen::prelude::*;

use crate::buffer::Aligned;
use crate::io::{fail, put64, status};
use crate::slab::Slab;

/// The largest pool, in transforms (2^24: 1.3 GiB of columns).
pub const MAX_CAPACITY: usize = 1 << 24;

/// Floats per transform in all four columns.
const FLOATS_PER_TRANSFORM: usize = 3 + 4 + 3 + 16;

struct Pool {
    columns: [Aligned; 4],
}

const IDENTITY_MAT4: [f32; 16] = [
    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
];

thread_local! {
    static POOLS: RefCell<Slab<Pool>> = const { RefCell::new(Slab::new()) };
}

/// A pool of `capacity` identity transforms: its handle, or 0 with the error kept.
#[wasm_bindgen]
#[must_use]
pub fn pool_new(capacity: u32) -> u32 {
    let n = capacity as usize;
    if n > MAX_CAPACITY {
        fail(Error::OutOfRange {
            arg: "capacity",
            expected: "an integer from 0 to 2^24",
        });
        return 0;
    }
    let make = || -> nodrift::Result<Pool> {
        Ok(Pool {
            columns: [
                Aligned::new(3 * n, &[0.0; 3])?,
                Aligned::new(4 * n, &[0.0, 0.0, 0.0, 1.0])?,
                Aligned::new(3 * n, &[1.0; 3])?,
                Aligned::new(16 * n, &IDENTITY_MAT4)?,
            ],
        })
    };
    match make().and_then(|p| POOLS.with_borrow_mut(|s| s.insert(p))) {
        Ok(h) => h,
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// The bytes a pool of `capacity` transforms asks for (for the out-of-memory message).
#[wasm_bindgen]
#[must_use]
pub fn pool_bytes(capacity: u32) -> f64 {
    #[allow(clippy::cast_precision_loss)]
    let b = (capacity as usize).saturating_mul(4 * FLOATS_PER_TRANSFORM) as f64;
    b
}

/// Frees pool `handle` (nothing for a handle already freed).
#[wasm_bindgen]
pub fn pool_free(handle: u32) {
    POOLS.with_borrow_mut(|s| s.remove(handle));
}

/// The addresses of the four columns of pool `handle` (translations, rotations, scales,
/// matrices) into the output area, or the failure status.
#[wasm_bindgen]
#[must_use]
pub fn pool_columns(handle: u32) -> u32 {
    POOLS.with_borrow(|s| match s.get(handle) {
        Ok(p) => {
            #[allow(clippy::cast_precision_loss)]
            let a = p
                .columns
                .each_ref()
                .map(|c| c.get().as_ptr() as usize as f64);
            put64(0, &a);
            0
        }
        Err(e) => fail(e),
    })
}

/// Composes every matrix of pool `handle` from its parts, in place.
#[wasm_bindgen]
#[must_use]
pub fn pool_compose(handle: u32) -> u32 {
    POOLS.with_borrow_mut(|s| {
        status(s.get_mut(handle).and_then(|p| {
            let [t, r, sc, m] = &mut p.columns;
            batch::compose_trs(t.get(), r.get(), sc.get(), m.get_mut())
        }))
    })
}

/// Renormalizes every rotation of pool `handle` in place (those before a zero or non-finite
/// one are normalized when it fails).
#[wasm_bindgen]
#[must_use]
pub fn pool_normalize_rotations(handle: u32) -> u32 {
    POOLS.with_borrow_mut(|s| {
        status(s.get_mut(handle).and_then(|p| {
            let mut q = [0.0; 4];
            for chunk in p.columns[1].get_mut().chunks_exact_mut(4) {
                q.copy_from_slice(chunk);
                batch::normalize_quats(&q, chunk).map_err(|e| match e {
                    Error::ZeroLength { .. } => Error::ZeroLength { arg: "rotations" },
                    _ => Error::NonFinite { arg: "rotations" },
                })?;
            }
            Ok(())
        }))
    })
}
