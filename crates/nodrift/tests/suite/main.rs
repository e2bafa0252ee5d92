//! The core's integration tests, as one test binary: one link natively and one page of
//! headless Chromium on wasm (`npm test`: `cargo test --target wasm32-unknown-unknown` with
//! wasm-bindgen-test-runner), instead of one per file. Each module is one concept; the same
//! bodies run on both targets (`#[wasm_bindgen_test(unsupported = test)]`), except the
//! property tests, which need proptest's OS random source and run natively only.
#![allow(missing_docs)]

#[cfg(target_family = "wasm")]
wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

mod reference;

mod accuracy;
mod batch;
mod drift;
mod edges;
#[cfg(not(target_family = "wasm"))]
mod properties;
mod tree;
mod trs;

// The browser run tests what ships: the npm package and the playground are built with SIMD128
// (glam's SIMD128 backend, nodrift's batch lanes), and `.cargo/config.toml` builds every wasm
// target of the workspace so. A RUSTFLAGS in the environment replaces that; this stops the
// build instead of quietly testing the scalar path twice (the native run covers it).
#[cfg(all(target_family = "wasm", not(target_feature = "simd128")))]
compile_error!(
    "the browser tests are built without SIMD128: unset RUSTFLAGS or add `-C target-feature=+simd128` to it"
);
