//! The bindings in headless Chromium (`wasm-pack test --headless --chrome`): they call the
//! core, and every bad input comes back as a JS `Error` whose message names the argument.

#![cfg(target_family = "wasm")]
#![allow(clippy::unwrap_used)]

use js_sys::Float32Array;
use nodrift_wasm::{
    DriftSimulator, Quat, TransformPool, Trs, compose_trs, decompose, mul_quats,
    set_rotation_naive, slerp_quats,
};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::{wasm_bindgen_test, wasm_bindgen_test_configure};

wasm_bindgen_test_configure!(run_in_browser);

/// The message of the JS `Error` a binding returned.
fn message(e: JsError) -> String {
    let v: JsValue = e.into();
    let e: js_sys::Error = v.dyn_into().unwrap();
    String::from(e.message())
}

#[wasm_bindgen_test]
fn error_messages_match_the_core_display_for_every_variant() {
    use nodrift::Error as E;
    // The bindings format the numbers with JS, to keep Rust's float formatting out of the
    // module; the text must still be the core's, number for number.
    let all = [
        E::NonFinite { arg: "q" },
        E::ZeroLength { arg: "axis" },
        E::UnknownEulerOrder {
            given: "XYQ".into(),
        },
        E::SingularMatrix { determinant: 0.0 },
        E::SingularMatrix {
            determinant: -1.5e-7,
        },
        E::Reflection { determinant: -2.0 },
        E::ProjectiveMatrix,
        E::ShearedMatrix {
            shear: 0.123_456_79,
        },
        E::OutOfRange {
            arg: "grid",
            expected: "a finite number > 0",
        },
        E::WrongLength {
            arg: "m",
            expected: 16,
            given: 9,
        },
    ];
    for e in all {
        let js = nodrift_wasm::error_message_for_tests(&e);
        assert_eq!(js, e.to_string());
    }
}

#[wasm_bindgen_test]
fn quat_methods_call_the_core() {
    let q = Quat::from_axis_angle(0.0, 0.0, 2.0, core::f32::consts::FRAC_PI_2).unwrap();
    let v = q.rotate_vec3(1.0, 0.0, 0.0).unwrap().to_vec();
    assert!((v[0]).abs() < 1e-6 && (v[1] - 1.0).abs() < 1e-6, "{v:?}");
    let e = q.to_euler("ZYX").unwrap().to_vec();
    assert!((e[0] - core::f32::consts::FRAC_PI_2).abs() < 1e-6, "{e:?}");
    let back = Quat::from_euler(e[0], e[1], e[2], "ZYX").unwrap();
    assert!(q.angle_to(&back).unwrap() < 1e-6);
    let m = q.to_mat4().unwrap().to_vec();
    let r = Quat::from_mat4(&m).unwrap();
    assert!(q.angle_to(&r).unwrap() < 1e-6);
    assert_eq!(q.to_string_js(), "Quat(0, 0, 0.70710677, 0.70710677)");
}

#[wasm_bindgen_test]
fn bad_input_is_an_error_naming_the_argument() {
    let cases = [
        (
            Quat::from_axis_angle(0.0, 0.0, 0.0, 1.0).err(),
            "Quat.fromAxisAngle: `axis` has zero length",
        ),
        (
            Quat::new(f32::NAN, 0.0, 0.0, 1.0).err(),
            "new Quat: `x` contains NaN",
        ),
        (
            Quat::from_euler(0.0, 0.0, 0.0, "XYQ").err(),
            "Quat.fromEuler: unknown Euler order \"XYQ\"",
        ),
        (
            Quat::from_euler(f32::INFINITY, 0.0, 0.0, "XYZ").err(),
            "Quat.fromEuler: `a` contains NaN",
        ),
        (
            Quat::from_mat4(&[0.0; 9]).err(),
            "Quat.fromMat4: `m` has length 9, expected 16",
        ),
        (
            Quat::new(0.0, 0.0, 0.0, 0.0).unwrap().normalize().err(),
            "Quat.normalize: `q` has zero length",
        ),
        (
            Trs::from_mat4(&[0.0; 16]).err(),
            "Trs.fromMat4: matrix is projective",
        ),
        (
            decompose(&[
                1.0, 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1.,
            ])
            .err(),
            "decompose: matrix is singular",
        ),
        (
            DriftSimulator::new(None).unwrap().step(-1.0).err(),
            "DriftSimulator.step: `frames` must be an integer",
        ),
        (
            TransformPool::new(1.5).err(),
            "new TransformPool: `capacity` must be an integer",
        ),
    ];
    for (e, expected) in cases {
        let m = message(e.expect(expected));
        assert!(
            m.starts_with(expected),
            "{m:?} does not start with {expected:?}"
        );
    }
}

#[wasm_bindgen_test]
fn batch_functions_write_out_only_on_success() {
    let out = Float32Array::new_with_length(16);
    out.fill(7.0, 0, 16);
    let q = [0.0, 0.0, 0.0, 1.0];
    compose_trs(&out, &[1.0, 2.0, 3.0], &q, &[1.0, 1.0, 1.0]).unwrap();
    assert_eq!(out.to_vec()[12..], [1.0, 2.0, 3.0, 1.0]);

    out.fill(7.0, 0, 16);
    let m = message(compose_trs(&out, &[1.0, 2.0], &q, &[1.0, 1.0, 1.0]).unwrap_err());
    assert_eq!(m, "composeTrs: `translations` has length 2, expected 3");
    assert!(out.to_vec().iter().all(|v| *v == 7.0));

    let m = message(mul_quats(&JsValue::from(3), &q, &q).unwrap_err());
    assert_eq!(m, "mulQuats: `out` must be a Float32Array");
    let out4 = Float32Array::new_with_length(4);
    let m = message(slerp_quats(&out4, &q, &q, f32::NAN).unwrap_err());
    assert_eq!(m, "slerpQuats: `t` contains NaN or infinity");
}

#[wasm_bindgen_test]
fn naive_set_rotation_changes_the_array_in_place() {
    let m = Float32Array::from(
        &[
            2.0, 0., 0., 0., 0., 2., 0., 0., 0., 0., 2., 0., 1., 2., 3., 1.,
        ][..],
    );
    set_rotation_naive(&m, &Quat::from_axis_angle(0.0, 1.0, 0.0, 0.5).unwrap()).unwrap();
    let v = m.to_vec();
    assert_eq!(v[12..], [1.0, 2.0, 3.0, 1.0]);
    assert!((v[0] - 2.0 * 0.5f32.cos()).abs() < 1e-6, "{v:?}");
}

#[wasm_bindgen_test]
fn pool_views_survive_memory_growth_when_read_again() {
    let mut pool = TransformPool::new(4.0).unwrap();
    let t = pool.translations();
    t.set_index(5, 42.0);
    // Grow the memory: every view made before is detached.
    let memory: js_sys::WebAssembly::Memory = wasm_bindgen::memory().unchecked_into();
    memory.grow(2);
    assert_eq!(t.length(), 0, "the old view is detached");
    let t = pool.translations();
    assert_eq!(t.length(), 12);
    assert_eq!(
        t.get_index(5),
        42.0,
        "the value written before growth is there"
    );
    t.set_index(0, 5.0);
    pool.compose().unwrap();
    assert_eq!(
        pool.matrices().get_index(12),
        5.0,
        "a write through the new view reached wasm"
    );
    assert_eq!(pool.matrices().get_index(16 + 14), 42.0);
    // Storage is 16-byte aligned.
    assert_eq!(pool.rotations().byte_offset() % 16, 0);
    assert_eq!(pool.matrices().byte_offset() % 16, 0);
}

#[wasm_bindgen_test]
fn trs_set_rotation_keeps_the_scale_bit_exact() {
    let mut t = Trs::new();
    t.set_scale(1.3, 0.7, 2.1).unwrap();
    for i in 0..10_000 {
        t.set_rotation(&Quat::from_axis_angle(1.0, 2.0, 3.0, i as f32 * 1e-3).unwrap())
            .unwrap();
    }
    assert_eq!(t.scale().to_vec(), [1.3, 0.7, 2.1]);
    let back = Trs::from_mat4(&t.to_mat4().to_vec()).unwrap();
    let s = back.scale().to_vec();
    assert!((s[0] - 1.3).abs() < 1e-6 && (s[1] - 0.7).abs() < 1e-6 && (s[2] - 2.1).abs() < 1e-6);
}

#[wasm_bindgen_test]
fn drift_simulator_reproduces_the_seed() {
    let mut sim = DriftSimulator::new(None).unwrap();
    sim.step(5000.0).unwrap();
    assert_eq!(sim.frames_done(), 5000.0);
    let get = |o: &JsValue, k: &str| {
        js_sys::Reflect::get(o, &k.into())
            .unwrap()
            .as_f64()
            .unwrap()
    };
    let naive: JsValue = sim.result("naive").unwrap().into();
    let trs: JsValue = sim.result("trs").unwrap().into();
    assert!(get(&naive, "maxScaleError") > 1e-5);
    assert_eq!(get(&trs, "maxScaleError"), 0.0);
    assert!(sim.result("bogus").is_err());
}
