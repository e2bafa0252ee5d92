//! Times `TransformTree::update` and the f32 write natively on the 29,524-node tree of
//! `npm run bench:tree` (branching 3, 10 levels): `cargo run --release --example tree_bench`.
#![allow(missing_docs, clippy::unwrap_used)]

use std::time::Instant;

use nodrift::glam::{DVec3, Quat, Vec3};
use nodrift::tree::{NodeTrs, TransformTree};

fn main() {
    let n = (0..10).map(|k| 3_usize.pow(k)).sum::<usize>();
    let mut tree = TransformTree::new(n).unwrap();
    for i in 0..n {
        let parent = (i > 0).then(|| ((i - 1) / 3) as u32);
        let a = i as f32 * 0.37;
        let local = NodeTrs::new(
            DVec3::new(f64::from(a.sin()), 1.0, 0.5),
            Quat::from_rotation_y(a),
            Vec3::splat(0.95),
        );
        tree.add(parent, local).unwrap();
    }
    let mut out = vec![0.0_f32; 16 * n];
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let (mut up, mut wr) = (Vec::new(), Vec::new());
    for frame in 0..200 {
        let r = tree.local_rotations_mut();
        for (k, q) in r.chunks_exact_mut(4).enumerate() {
            let q2 = Quat::from_rotation_y((k + frame) as f32 * 0.01);
            q.copy_from_slice(&q2.to_array());
        }
        tree.mark_all_changed().unwrap();
        let t0 = Instant::now();
        tree.update();
        let t1 = Instant::now();
        tree.write_world_matrices(&mut out, None, DVec3::ZERO)
            .unwrap();
        let t2 = Instant::now();
        up.push((t1 - t0).as_secs_f64() * 1e6);
        wr.push((t2 - t1).as_secs_f64() * 1e6);
    }
    println!(
        "{n} nodes: update (every node) {:.0} us, write (copy of the kept matrices) {:.0} us",
        median(up),
        median(wr)
    );
}
