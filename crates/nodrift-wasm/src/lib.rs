//! # nodrift-wasm
//!
//! The private, low-level wasm surface of the npm package `nodrift`. Users never see it: the
//! public API is the hand-written JS layer in `js/` (`Quat`, `Trs`, the batch functions,
//! `TransformPool`, `TransformTree`, `DriftSimulator`), which holds values as plain JS objects and calls in here
//! for every computation.
//!
//! The shape of every export is the same, so that a call costs no allocation and JS keeps
//! control of everything a user can observe:
//!
//! - numbers in, as `f32` arguments (matrices through the operand area of [`io`]);
//! - results out, in the output area of [`io`], which JS reads as a `Float64Array`;
//! - a status: 0 for success; otherwise the core's [`nodrift::Error`] is kept, and JS asks for
//!   its message and code ([`io::error_message`], [`io::error_code`]) and throws;
//! - objects that own memory are behind handles (module `slab`), never raw pointers.
//!
//! There is no math here: each export validates nothing JS could not get wrong by accident
//! (it rechecks finiteness, indices and handles, so that no input can panic), calls the core,
//! and writes the result. Nothing panics on any input: the release profile aborts on panic,
//! which JS would see as `RuntimeError: unreachable`.

pub mod batch;
pub mod buffer;
pub mod drift;
pub mod io;
pub mod matrix;
pub mod pool;
pub mod quat;
mod slab;
pub mod tree;
pub mod trs;
