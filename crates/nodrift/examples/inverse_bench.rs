//! World-to-local, measured: the seed says a separate translation, rotation and scale make the
//! inverse "cost more". [`Trs::inverse_matrix`] is a closed form; here it is against glam's
//! general `Mat4::inverse` and its affine `Affine3A::inverse`, each from its own storage.
//!
//! ```text
//! cargo run --release -p nodrift --example inverse_bench
//! ```
//!
//! A benchmark, not a test: it prints the median of several runs, in ns per inverse.

use std::hint::black_box;
use std::time::Instant;

use nodrift::glam::{Affine3A, Mat4, Quat, Vec3};
use nodrift::trs::Trs;

const COUNT: usize = 4096;
const REPEATS: usize = 200;
const RUNS: usize = 15;

fn main() {
    // A fixed pseudo-random set, so every run measures the same work.
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0
    };
    let trs: Vec<Trs> = (0..COUNT)
        .map(|_| {
            let axis = Vec3::new(next(), next(), next() + 2.0).normalize();
            let scale = Vec3::new(next(), next(), next()) * 2.0
                + Vec3::splat(if next() > 0.0 { 2.5 } else { -2.5 });
            Trs::new(
                Vec3::new(next(), next(), next()) * 10.0,
                Quat::from_axis_angle(axis, next() * 3.0),
                scale,
            )
        })
        .collect();
    let mats: Vec<Mat4> = trs.iter().map(Trs::to_mat4).collect();
    let affines: Vec<Affine3A> = trs
        .iter()
        .map(|t| Affine3A::from_scale_rotation_translation(t.scale, t.rotation, t.translation))
        .collect();

    // Interleaved, so that a busy machine slows all three alike.
    let mut samples = [Vec::new(), Vec::new(), Vec::new()];
    for _ in 0..RUNS {
        samples[0].push(ns_per_item(|| {
            for t in &trs {
                black_box(black_box(t).inverse_matrix());
            }
        }));
        samples[1].push(ns_per_item(|| {
            for m in &mats {
                black_box(black_box(m).inverse());
            }
        }));
        samples[2].push(ns_per_item(|| {
            for a in &affines {
                black_box(black_box(a).inverse());
            }
        }));
    }
    let [trs_ns, mat_ns, aff_ns] = samples.map(|mut v| {
        v.sort_by(f64::total_cmp);
        v[RUNS / 2]
    });

    // The closed form agrees with the general inverse.
    let worst = trs
        .iter()
        .zip(&mats)
        .map(|(t, m)| (t.inverse_matrix() - m.inverse()).abs_diff_eq(Mat4::ZERO, 1e-3))
        .filter(|ok| !ok)
        .count();

    println!("inverse of {COUNT} transforms, median of {RUNS} runs x {REPEATS}, ns per inverse:");
    println!("  Trs::inverse_matrix (closed form S^-1 R^T) {trs_ns:8.2}");
    println!(
        "  glam Mat4::inverse (general 4x4)          {mat_ns:8.2}   {:.2}x the closed form",
        mat_ns / trs_ns
    );
    println!(
        "  glam Affine3A::inverse (3x3 + translation) {aff_ns:8.2}   {:.2}x the closed form",
        aff_ns / trs_ns
    );
    println!("  results differing by more than 1e-3: {worst}");
}

/// One run: [`REPEATS`] passes over the set, in nanoseconds per item.
fn ns_per_item(mut f: impl FnMut()) -> f64 {
    f(); // warm up caches
    let start = Instant::now();
    for _ in 0..REPEATS {
        f();
    }
    start.elapsed().as_secs_f64() * 1e9 / (REPEATS * COUNT) as f64
}
