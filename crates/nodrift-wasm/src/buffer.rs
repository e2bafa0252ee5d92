//! `F32Buffer`: a float array that lives in wasm memory, for batch calls without copies.
//!
//! JS holds a handle; the batch kernels run directly on the buffers' memory when every array
//! argument of a call is one ([`batch_run_direct`]).

use core::cell::RefCell;

use nodrift::Error;
use wasm_bindgen::prelude::*;

use crate::batch::{KERNELS, run_kernel};
use crate::io::{fail, put64};
use crate::slab::Slab;

/// The largest buffer, in floats (2^28: 1 GiB).
pub const MAX_LEN: usize = 1 << 28;

/// Floats whose first one is 16-byte aligned (SIMD loads).
pub(crate) struct Aligned {
    buf: Vec<f32>,
    start: usize,
    len: usize,
}

impl Aligned {
    /// `len` copies of `fill`'s pattern (`len` a multiple of its length), or `OutOfMemory`.
    pub(crate) fn new(len: usize, fill: &[f32]) -> nodrift::Result<Self> {
        let mut buf = Vec::new();
        // Up to 3 floats of slack put the start on a 16-byte boundary (the allocator gives 8).
        buf.try_reserve_exact(len + 3)
            .map_err(|_| Error::OutOfMemory {
                bytes: 4 * (len + 3),
            })?;
        buf.resize(len + 3, 0.0);
        let start = (4 - (buf.as_ptr() as usize / 4) % 4) % 4;
        if !fill.is_empty() {
            for chunk in buf[start..start + len].chunks_exact_mut(fill.len()) {
                chunk.copy_from_slice(fill);
            }
        }
        Ok(Self { buf, start, len })
    }

    pub(crate) fn get(&self) -> &[f32] {
        &self.buf[self.start..self.start + self.len]
    }

    pub(crate) fn get_mut(&mut self) -> &mut [f32] {
        &mut self.buf[self.start..self.start + self.len]
    }
}

thread_local! {
    static BUFFERS: RefCell<Slab<Aligned>> = const { RefCell::new(Slab::new()) };
}

/// Runs `f` on the floats of buffer `handle` (for kernels of other resources that write into a
/// buffer, such as the tree's world matrices).
pub(crate) fn with_buffer_mut<R>(
    handle: u32,
    f: impl FnOnce(&mut [f32]) -> nodrift::Result<R>,
) -> nodrift::Result<R> {
    BUFFERS.with_borrow_mut(|s| s.get_mut(handle).and_then(|b| f(b.get_mut())))
}

/// A buffer of `len` zeros: its handle, or 0 with the error kept.
#[wasm_bindgen]
#[must_use]
pub fn buffer_new(len: u32) -> u32 {
    let n = len as usize;
    let made = if n > MAX_LEN {
        Err(Error::OutOfRange {
            arg: "length",
            expected: "an integer from 0 to 2^28",
        })
    } else {
        Aligned::new(n, &[]).and_then(|b| BUFFERS.with_borrow_mut(|s| s.insert(b)))
    };
    match made {
        Ok(h) => h,
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// Frees buffer `handle` (nothing for a handle already freed).
#[wasm_bindgen]
pub fn buffer_free(handle: u32) {
    BUFFERS.with_borrow_mut(|s| s.remove(handle));
}

/// The address of buffer `handle`'s first float into the output area, or the failure status.
#[wasm_bindgen]
#[must_use]
pub fn buffer_ptr(handle: u32) -> u32 {
    BUFFERS.with_borrow(|s| match s.get(handle) {
        Ok(b) => {
            #[allow(clippy::cast_precision_loss)]
            put64(0, &[b.get().as_ptr() as usize as f64]);
            0
        }
        Err(e) => fail(e),
    })
}

/// Runs `kernel` directly on buffers: `out` is written, `h0 h1 h2` are the inputs in order
/// (0 for an argument the kernel does not take). The lengths are the buffers' own (checked by
/// the kernel); `out` must not be one of the inputs (JS copies then).
#[wasm_bindgen]
#[must_use]
pub fn batch_run_direct(
    kernel: u32,
    t: f32,
    order_index: u32,
    out: u32,
    h0: u32,
    h1: u32,
    h2: u32,
) -> u32 {
    let Some(k) = KERNELS.get(kernel as usize).copied() else {
        return fail(Error::OutOfRange {
            arg: "kernel",
            expected: "a batch kernel index",
        });
    };
    if out == 0 || [h0, h1, h2].contains(&out) {
        return fail(Error::OutOfRange {
            arg: "out",
            expected: "a buffer that is not also an input",
        });
    }
    BUFFERS.with_borrow_mut(|s| {
        // The output is taken out of the slab while the kernel runs (moving a Vec does not
        // move its heap memory), so the inputs can be borrowed from the slab beside it.
        let mut o = match s.get_mut(out) {
            Ok(b) => core::mem::replace(
                b,
                Aligned {
                    buf: Vec::new(),
                    start: 0,
                    len: 0,
                },
            ),
            Err(e) => return fail(e),
        };
        let r = (|| {
            let input = |h: u32| -> nodrift::Result<&[f32]> {
                if h == 0 {
                    Ok(&[])
                } else {
                    s.get(h).map(Aligned::get)
                }
            };
            run_kernel(
                k,
                input(h0)?,
                input(h1)?,
                input(h2)?,
                o.get_mut(),
                t,
                order_index,
            )
        })();
        if let Ok(slot) = s.get_mut(out) {
            *slot = o;
        }
        match r {
            Ok(()) => 0,
            Err(e) => fail(e),
        }
    })
}

/// Checks the values of buffers `h0 h1 h2` as `kernel` would (see [`crate::batch::batch_check`]).
#[wasm_bindgen]
#[must_use]
pub fn batch_check_direct(kernel: u32, t: f32, h0: u32, h1: u32, h2: u32) -> u32 {
    let Some(k) = KERNELS.get(kernel as usize).copied() else {
        return fail(Error::OutOfRange {
            arg: "kernel",
            expected: "a batch kernel index",
        });
    };
    BUFFERS.with_borrow(|s| {
        let input = |h: u32| -> nodrift::Result<&[f32]> {
            if h == 0 {
                Ok(&[])
            } else {
                s.get(h).map(Aligned::get)
            }
        };
        match (|| k.check_values([input(h0)?, input(h1)?, input(h2)?], t))() {
            Ok(()) => 0,
            Err(e) => fail(e),
        }
    })
}
