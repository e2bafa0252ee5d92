//! Batch kernels over a staging area kept in wasm memory.
//!
//! JS copies at most [`CHUNK`] elements of each input into its slot of the staging area, runs
//! the kernel on them, and copies the output slot into the user's array; then the next chunk.
//! The staging area is allocated once (by [`batch_staging_ptr`], at `init`), so a batch call
//! never allocates, never grows memory, and holds no borrow while JS code runs. Lengths are
//! checked for the whole arrays first, by [`batch_count`], with the core's rules and errors.

use core::cell::RefCell;

use nodrift::Error;
use nodrift::batch::{self, Kernel};
use wasm_bindgen::prelude::*;

use crate::io::{fail, put64};
use crate::quat::order;

/// Elements per chunk: small enough that the staging area stays in cache, large enough that
/// the call overhead does not show.
pub const CHUNK: usize = 1024;

/// Floats per slot: a chunk of the widest element (a 4x4 matrix).
const SLOT: usize = 16 * CHUNK;

/// Slots: up to three inputs, then the output.
const SLOTS: usize = 4;

/// The kernels by the index JS passes (the order of the JS layer's table in `js/batch.js`).
pub(crate) const KERNELS: [Kernel; 11] = [
    Kernel::ComposeTrs,
    Kernel::MulQuats,
    Kernel::HamiltonQuats,
    Kernel::MulMat4s,
    Kernel::SlerpQuats,
    Kernel::SlerpQuatsEach,
    Kernel::TransformPoints,
    Kernel::RotateVec3s,
    Kernel::FromEuler,
    Kernel::ToEuler,
    Kernel::NormalizeQuats,
];

thread_local! {
    /// A static array rather than a `Vec`: it is part of the module's initial memory, so
    /// `init` allocates nothing and never grows (and so detaches) memory.
    static STAGING: RefCell<[f32; SLOTS * SLOT]> = const { RefCell::new([0.0; SLOTS * SLOT]) };
}

/// The address of the staging area (`4 * 16 * CHUNK` floats: slots 0, 1 and 2 for the
/// inputs, slot 3 for the output).
#[wasm_bindgen]
#[must_use]
pub fn batch_staging_ptr() -> usize {
    STAGING.with(|s| s.as_ptr() as usize)
}

/// Elements per chunk ([`CHUNK`]) and floats per slot, in the output area.
#[wasm_bindgen]
pub fn batch_layout() {
    #[allow(clippy::cast_precision_loss)]
    put64(0, &[CHUNK as f64, SLOT as f64]);
}

/// The strides of `kernel`'s arguments (inputs, then `out`; 0 for a fixed 16-float argument)
/// into the output area; returns how many there are (0 for an unknown kernel).
#[wasm_bindgen]
#[must_use]
pub fn batch_strides(kernel: u32) -> u32 {
    let Some(k) = KERNELS.get(kernel as usize) else {
        return 0;
    };
    let s = k.strides();
    #[allow(clippy::cast_precision_loss)]
    let v: Vec<f64> = s.iter().map(|&x| x as f64).collect();
    put64(0, &v);
    s.len() as u32
}

/// The element count of `kernel` for arguments of these lengths (inputs, then `out`; unused
/// ones 0) into the output area, or the failure status with the core's error.
#[wasm_bindgen]
#[must_use]
pub fn batch_count(kernel: u32, l0: f64, l1: f64, l2: f64, l3: f64) -> u32 {
    let Some(k) = KERNELS.get(kernel as usize).copied() else {
        return fail(unknown_kernel());
    };
    // JS passes lengths of real arrays: integers below 2^53, which fit a usize on wasm32
    // only below 2^32; anything larger cannot be one of our arrays anyway.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let len = |l: f64| {
        if (0.0..=f64::from(u32::MAX)).contains(&l) {
            l as usize
        } else {
            usize::MAX
        }
    };
    let lens = [len(l0), len(l1), len(l2), len(l3)];
    match k.count(&lens[..k.strides().len()]) {
        Ok(n) => {
            #[allow(clippy::cast_precision_loss)]
            put64(0, &[n as f64]);
            0
        }
        Err(e) => fail(e),
    }
}

fn unknown_kernel() -> Error {
    Error::OutOfRange {
        arg: "kernel",
        expected: "a batch kernel index",
    }
}

/// Whether `kernel` rejects values (and so is checked before anything is written): 1 or 0.
#[wasm_bindgen]
#[must_use]
pub fn batch_checks_values(kernel: u32) -> u32 {
    KERNELS
        .get(kernel as usize)
        .map_or(0, |k| u32::from(k.checks_values()))
}

/// Checks the values of `n <= CHUNK` elements in the staging input slots as `kernel` would,
/// without computing or writing anything: the first pass over a batch that must leave `out`
/// untouched when a value is rejected.
#[wasm_bindgen]
#[must_use]
pub fn batch_check(kernel: u32, n: u32, t: f32) -> u32 {
    let n = n as usize;
    let Some(k) = KERNELS.get(kernel as usize).copied() else {
        return fail(unknown_kernel());
    };
    if n > CHUNK {
        return fail(Error::OutOfRange {
            arg: "n",
            expected: "at most one chunk of elements",
        });
    }
    STAGING.with_borrow(|s| {
        let strides = k.strides();
        let part = |i: usize| {
            let w = strides.get(i).copied().unwrap_or(0).min(16);
            &s[i * SLOT..i * SLOT + w * n]
        };
        let inputs = strides.len() - 1;
        let arg = |i: usize| if i < inputs { part(i) } else { &[][..] };
        match k.check_values([arg(0), arg(1), arg(2)], t) {
            Ok(()) => 0,
            Err(e) => fail(e),
        }
    })
}

/// Runs `kernel` on `n <= CHUNK` elements in the staging slots (`t`: the slerp parameter;
/// `order_index`: the Euler order), writing slot 3.
#[wasm_bindgen]
#[must_use]
pub fn batch_run(kernel: u32, n: u32, t: f32, order_index: u32) -> u32 {
    let n = n as usize;
    if n > CHUNK {
        return fail(Error::OutOfRange {
            arg: "n",
            expected: "at most one chunk of elements",
        });
    }
    let Some(k) = KERNELS.get(kernel as usize).copied() else {
        return fail(unknown_kernel());
    };
    STAGING.with_borrow_mut(|s| {
        let (inputs, out) = s.split_at_mut(3 * SLOT);
        let (a, rest) = inputs.split_at(SLOT);
        let (b, c) = rest.split_at(SLOT);
        let strides = k.strides();
        let (ins, os) = strides.split_at(strides.len() - 1);
        // A stride of 0 is the fixed 16-float argument (transform_points' matrix).
        fn take(slot: &[f32], w: usize, n: usize) -> &[f32] {
            &slot[..if w == 0 { 16 } else { w * n }]
        }
        let part = |slot, i: usize| take(slot, ins.get(i).copied().unwrap_or(0), n);
        let out = &mut out[..os[0] * n];
        let r = run_kernel(k, part(a, 0), part(b, 1), part(c, 2), out, t, order_index);
        match r {
            Ok(()) => 0,
            Err(e) => fail(e),
        }
    })
}

/// Runs kernel `k` on its slice arguments in order (`c` unused for two-input kernels, `b` and
/// `c` for one-input kernels), writing `out`.
pub(crate) fn run_kernel(
    k: Kernel,
    a: &[f32],
    b: &[f32],
    c: &[f32],
    out: &mut [f32],
    t: f32,
    order_index: u32,
) -> nodrift::Result<()> {
    match k {
        Kernel::ComposeTrs => batch::compose_trs(a, b, c, out),
        Kernel::MulQuats => batch::mul_quats(a, b, out),
        Kernel::HamiltonQuats => batch::hamilton_quats(a, b, out),
        Kernel::MulMat4s => batch::mul_mat4s(a, b, out),
        Kernel::SlerpQuats => batch::slerp_quats(a, b, t, out),
        Kernel::SlerpQuatsEach => batch::slerp_quats_each(a, b, c, out),
        Kernel::TransformPoints => batch::transform_points(a, b, out),
        Kernel::RotateVec3s => batch::rotate_vec3s(a, b, out),
        Kernel::FromEuler => order(order_index).and_then(|o| batch::from_euler(o, a, out)),
        Kernel::ToEuler => order(order_index).and_then(|o| batch::to_euler(o, a, out)),
        Kernel::NormalizeQuats => batch::normalize_quats(a, out),
    }
}
