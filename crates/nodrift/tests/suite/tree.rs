//! `TransformTree`: world matrices against an f64 reference composed by hand, no drift over many
//! updates, exact scales under set-rotation, large worlds with an anchor (next to the plain f32
//! path's error), dirty tracking against a full recompute, reparenting that keeps the world,
//! shear reported, and every error.
#![allow(missing_docs)]
// A failed unwrap is a failed test, with the error in the message.
#![allow(clippy::unwrap_used)]

use crate::reference::{M3, Rng, mat_mul, quat_matrix};
use nodrift::Error;
use nodrift::glam::{DVec3, Mat4, Quat, Vec3};
use nodrift::tree::{NodeTrs, TransformTree};
use nodrift::trs::Trs;

/// An affine transform in f64 for the reference: `m[row][col]` and a translation.
#[derive(Clone, Copy)]
struct Ref {
    m: M3,
    t: [f64; 3],
}

impl Ref {
    const IDENTITY: Self = Self {
        m: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        t: [0.0; 3],
    };

    /// `T * R * S` from a node's parts, from the textbook rotation matrix.
    fn of(l: &NodeTrs) -> Self {
        let r = quat_matrix(l.rotation);
        let s = [l.scale.x, l.scale.y, l.scale.z].map(f64::from);
        let mut m = r;
        for row in &mut m {
            for (c, v) in row.iter_mut().enumerate() {
                *v *= s[c];
            }
        }
        Self {
            m,
            t: l.translation.to_array(),
        }
    }

    /// `self * other`.
    fn mul(&self, o: &Self) -> Self {
        let m = mat_mul(&self.m, &o.m);
        let mut t = self.t;
        for (i, ti) in t.iter_mut().enumerate() {
            *ti += (0..3).map(|k| self.m[i][k] * o.t[k]).sum::<f64>();
        }
        Self { m, t }
    }

    /// Column-major 16, like the tree's output.
    fn cols(&self) -> [f64; 16] {
        let mut c = [0.0; 16];
        for j in 0..3 {
            for i in 0..3 {
                c[4 * j + i] = self.m[i][j];
            }
            c[12 + j] = self.t[j];
        }
        c[15] = 1.0;
        c
    }
}

fn random_local(rng: &mut Rng, spread: f64) -> NodeTrs {
    let s = |rng: &mut Rng| {
        let v = rng.uniform(0.3, 2.0) as f32;
        if rng.uniform(0.0, 1.0) < 0.1 { -v } else { v }
    };
    NodeTrs::new(
        DVec3::new(
            rng.uniform(-spread, spread),
            rng.uniform(-spread, spread),
            rng.uniform(-spread, spread),
        ),
        rng.rotation(),
        Vec3::new(s(rng), s(rng), s(rng)),
    )
}

/// A random tree of `n` nodes (each node's parent is a random earlier node, or none), and the
/// parents it was built with.
fn random_tree(rng: &mut Rng, n: usize) -> (TransformTree, Vec<Option<u32>>) {
    let mut t = TransformTree::new(n).unwrap();
    let mut parents = Vec::new();
    for i in 0..n {
        let p = if i == 0 || rng.uniform(0.0, 1.0) < 0.05 {
            None
        } else {
            Some((rng.next_u64() % i as u64) as u32)
        };
        let id = t.add(p, random_local(rng, 5.0)).unwrap();
        assert_eq!(id as usize, i);
        parents.push(p);
    }
    (t, parents)
}

/// The world of every node by the reference, from the tree's own parents and locals.
fn reference_worlds(t: &TransformTree) -> Vec<Option<Ref>> {
    fn world(t: &TransformTree, id: u32, memo: &mut Vec<Option<Ref>>) -> Ref {
        if let Some(w) = memo[id as usize] {
            return w;
        }
        let local = Ref::of(&t.local(id).unwrap());
        let w = match t.parent(id).unwrap() {
            None => local,
            Some(p) => world(t, p, memo).mul(&local),
        };
        memo[id as usize] = Some(w);
        w
    }
    let mut memo = vec![None; t.capacity()];
    for id in 0..t.id_limit() {
        if t.contains(id) {
            world(t, id, &mut memo);
        }
    }
    memo
}

fn all_matrices(t: &mut TransformTree) -> Vec<f32> {
    let mut out = vec![0.0; 16 * t.capacity()];
    t.write_world_matrices(&mut out, None, DVec3::ZERO).unwrap();
    out
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn world_matrices_match_an_f64_reference_within_1e6_relative() {
    let mut rng = Rng::new(11);
    let (mut t, _) = random_tree(&mut rng, 2000);
    t.update();
    let refs = reference_worlds(&t);
    let out = all_matrices(&mut t);
    let mut worst = 0.0_f64;
    let mut worst64 = 0.0_f64;
    for id in 0..2000_u32 {
        let r = refs[id as usize].unwrap().cols();
        let scale = r.iter().fold(1.0_f64, |a, v| a.max(v.abs()));
        let a = t.world_affine(id).unwrap();
        let a16 = nodrift::glam::DMat4::from(a).to_cols_array();
        for k in 0..16 {
            let m = &out[16 * id as usize..16 * id as usize + 16];
            worst = worst.max((f64::from(m[k]) - r[k]).abs() / scale);
            worst64 = worst64.max((a16[k] - r[k]).abs() / scale);
        }
    }
    assert!(worst <= 1e-6, "f32 matrices: {worst:e} relative");
    assert!(worst64 <= 1e-12, "f64 world: {worst64:e} relative");
}

/// Scaled to stay near two seconds in a debug build (a tenth of that in the browser, where the
/// debug wasm runs several times slower): 200 full updates of a 10^4-node tree
/// (2 * 10^6 node updates, every local rewritten with the same values each time, through the
/// setters and through the bulk views) and 10^6 updates of a 4-node chain, rather than the
/// 10^6 updates of 10^4 nodes (10^10 node updates, hours) of the wording. Every update
/// recomputes from the locals and nothing is carried from one frame to the next, so the count
/// cannot matter; the test shows that it does not.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn same_locals_give_bit_identical_world_matrices_forever() {
    let mut rng = Rng::new(5);
    let (mut t, _) = random_tree(&mut rng, 10_000);
    let first = all_matrices(&mut t);
    let locals: Vec<NodeTrs> = (0..10_000).map(|id| t.local(id).unwrap()).collect();
    let frames = if cfg!(target_family = "wasm") {
        20
    } else {
        200
    };
    for frame in 0..frames {
        if frame % 2 == 0 {
            for (id, l) in locals.iter().enumerate() {
                t.set_rotation(id as u32, l.rotation).unwrap();
            }
        } else {
            let r: Vec<f32> = t.local_rotations().to_vec();
            t.local_rotations_mut().copy_from_slice(&r);
            t.mark_all_changed().unwrap();
        }
        t.update();
    }
    let last = all_matrices(&mut t);
    assert!(
        first
            .iter()
            .zip(&last)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );

    let mut chain = TransformTree::new(4).unwrap();
    let mut parent = None;
    for _ in 0..4 {
        parent = Some(chain.add(parent, random_local(&mut rng, 3.0)).unwrap());
    }
    let leaf = parent.unwrap();
    let q = chain.local(0).unwrap().rotation;
    let first = chain.world_matrix(leaf, DVec3::ZERO).unwrap();
    let steps = if cfg!(target_family = "wasm") {
        100_000
    } else {
        1_000_000
    };
    for _ in 0..steps {
        chain.set_rotation(0, q).unwrap();
        chain.update();
    }
    let last = chain.world_matrix(leaf, DVec3::ZERO).unwrap();
    assert_eq!(
        first.to_cols_array().map(f32::to_bits),
        last.to_cols_array().map(f32::to_bits)
    );
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn set_rotation_leaves_every_scale_exact() {
    let mut t = TransformTree::new(3).unwrap();
    let s = [Vec3::splat(1.7), Vec3::splat(0.3), Vec3::splat(2.9)];
    let a = t
        .add(None, NodeTrs::new(DVec3::ZERO, Quat::IDENTITY, s[0]))
        .unwrap();
    let b = t
        .add(Some(a), NodeTrs::new(DVec3::X, Quat::IDENTITY, s[1]))
        .unwrap();
    let c = t
        .add(Some(b), NodeTrs::new(DVec3::Y, Quat::IDENTITY, s[2]))
        .unwrap();
    let expected = f64::from(s[0].x) * f64::from(s[1].x) * f64::from(s[2].x);
    for frame in 0..100_000 {
        let id = [a, b, c][frame % 3];
        t.set_rotation(
            id,
            Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), frame as f32 * 0.02),
        )
        .unwrap();
        if frame % 1000 == 0 {
            let w = t.world_affine(c).unwrap();
            for col in [w.matrix3.x_axis, w.matrix3.y_axis, w.matrix3.z_axis] {
                assert!(
                    (col.length() / expected - 1.0).abs() < 1e-12,
                    "frame {frame}"
                );
            }
        }
    }
    for (id, s) in [a, b, c].into_iter().zip(s) {
        assert_eq!(t.local(id).unwrap().scale, s, "bit for bit");
    }
    let w = t.world_trs(c).unwrap();
    assert!((f64::from(w.scale.x) / expected - 1.0).abs() < 1e-6);
}

/// A satellite chain 10^7 m from the origin, drawn relative to a camera 30 m away: the anchored
/// matrices are within 1e-4 m of the f64 truth; the plain f32 path (f32 world matrices, the
/// camera subtracted in f32) is off by about a metre.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn large_world_with_an_anchor_is_exact_where_plain_f32_is_off_by_a_metre() {
    let mut rng = Rng::new(3);
    let mut t = TransformTree::new(8).unwrap();
    let base = DVec3::new(1.0e7 + 0.123_456, -3.0e6 + 0.654_321, 2.5e6 + 0.5);
    let mut locals = vec![NodeTrs::new(base, rng.rotation(), Vec3::ONE)];
    for _ in 1..8 {
        locals.push(NodeTrs::new(
            DVec3::new(
                rng.uniform(-4.0, 4.0),
                rng.uniform(-4.0, 4.0),
                rng.uniform(-4.0, 4.0),
            ),
            rng.rotation(),
            Vec3::splat(rng.uniform(0.8, 1.25) as f32),
        ));
    }
    let mut parent = None;
    for l in &locals {
        parent = Some(t.add(parent, *l).unwrap());
    }
    let camera = base + DVec3::new(20.0, -10.0, 20.0);
    let mut truth = Ref::IDENTITY;
    let mut plain = Mat4::IDENTITY;
    let (mut worst_anchored, mut worst_plain) = (0.0_f64, 0.0_f64);
    for (id, l) in locals.iter().enumerate() {
        truth = truth.mul(&Ref::of(l));
        plain *= Trs::new(l.translation.as_vec3(), l.rotation, l.scale).to_mat4();
        let m = t.world_matrix(id as u32, camera).unwrap();
        for i in 0..3 {
            let exact = truth.t[i] - camera[i];
            worst_anchored = worst_anchored.max((f64::from(m.w_axis[i]) - exact).abs());
            let f32_path = plain.w_axis[i] - camera.as_vec3()[i];
            worst_plain = worst_plain.max((f64::from(f32_path) - exact).abs());
        }
    }
    println!("position error at 1e7 m: anchored {worst_anchored:e} m, plain f32 {worst_plain:e} m");
    assert!(worst_anchored <= 1e-4, "anchored: {worst_anchored:e} m");
    assert!(
        worst_plain >= 0.1,
        "plain f32 should show the problem: {worst_plain:e} m"
    );
}

/// Random edits (setters, bulk writes with `mark_changed`, adds, removes, reparents), each
/// followed by `update`: always bit-identical to recomputing every node.
#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn dirty_updates_equal_a_full_recompute() {
    let seeds = if cfg!(target_family = "wasm") { 8 } else { 40 };
    for seed in 0..seeds {
        let mut rng = Rng::new(100 + seed);
        let (mut t, _) = random_tree(&mut rng, 300);
        t.update();
        for round in 0..30 {
            let edits = 1 + rng.next_u64() % 8;
            for _ in 0..edits {
                let limit = t.id_limit().max(1);
                let id = (rng.next_u64() % u64::from(limit)) as u32;
                let live = t.contains(id);
                match rng.next_u64() % 9 {
                    0 if live => t.set_local(id, random_local(&mut rng, 5.0)).unwrap(),
                    1 if live => t.set_rotation(id, rng.rotation()).unwrap(),
                    2 if live => t
                        .set_translation(id, DVec3::splat(rng.uniform(-3.0, 3.0)))
                        .unwrap(),
                    3 if live => t
                        .set_scale(id, Vec3::splat(rng.uniform(0.5, 2.0) as f32))
                        .unwrap(),
                    4 => {
                        let first = id.min(t.capacity() as u32 - 1);
                        let count = (rng.next_u64() % 20) as u32;
                        let count = count.min(t.capacity() as u32 - first);
                        for k in first..first + count {
                            let q = rng.rotation();
                            t.local_rotations_mut()[4 * k as usize..4 * k as usize + 4]
                                .copy_from_slice(&q.to_array());
                        }
                        t.mark_changed(first, count).unwrap();
                    }
                    5 if live && t.len() > 50 => {
                        t.remove(id).unwrap();
                    }
                    6 if t.len() < t.capacity() => {
                        let p = live.then_some(id);
                        t.add(p, random_local(&mut rng, 5.0)).unwrap();
                    }
                    7 | 8 if live => {
                        let p = (rng.next_u64() % u64::from(limit)) as u32;
                        let p = t.contains(p).then_some(p);
                        let keep = rng.next_u64().is_multiple_of(2);
                        match t.reparent(id, p, keep) {
                            Ok(_) | Err(Error::OutOfRange { arg: "parent", .. }) => {}
                            Err(e) => panic!("reparent: {e}"),
                        }
                    }
                    _ => {}
                }
            }
            if round % 3 != 0 {
                t.update();
            }
            let dirty = all_matrices(&mut t);
            let mut full = t.clone();
            full.mark_all_changed().unwrap();
            full.update();
            let clean = all_matrices(&mut full);
            assert!(
                dirty
                    .iter()
                    .zip(&clean)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "seed {seed} round {round}"
            );
            // The kept matrices (all ids, incrementally updated) equal matrices computed
            // directly from the world transforms (by ids), for this round's anchor too.
            let anchor = DVec3::splat(f64::from(round % 4) * 1.5);
            let ids: Vec<u32> = (0..t.id_limit()).filter(|&id| t.contains(id)).collect();
            let mut direct = vec![0.0; 16 * ids.len()];
            t.write_world_matrices(&mut direct, Some(&ids), anchor)
                .unwrap();
            let kept = t.world_matrices(anchor).unwrap().to_vec();
            for (k, &id) in ids.iter().enumerate() {
                let a = &kept[16 * id as usize..16 * id as usize + 16];
                assert!(
                    a.iter()
                        .zip(&direct[16 * k..16 * k + 16])
                        .all(|(x, y)| x.to_bits() == y.to_bits()),
                    "seed {seed} round {round} id {id}"
                );
            }
            for id in (0..t.capacity() as u32).filter(|&id| !t.contains(id)) {
                assert!(
                    kept[16 * id as usize..16 * id as usize + 16]
                        .iter()
                        .all(|&v| v == 0.0),
                    "a free id has zeros"
                );
            }
            // And against the reference, so a wrong structure cannot pass by being self-consistent.
            let refs = reference_worlds(&t);
            for id in 0..t.id_limit() {
                if let Some(r) = refs[id as usize] {
                    let r = r.cols();
                    let scale = r.iter().fold(1.0_f64, |a, v| a.max(v.abs()));
                    let m = &dirty[16 * id as usize..16 * id as usize + 16];
                    for k in 0..16 {
                        assert!(
                            (f64::from(m[k]) - r[k]).abs() <= 1e-5 * scale,
                            "seed {seed} round {round} id {id}"
                        );
                    }
                }
            }
        }
    }
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn an_unchanged_update_does_nothing() {
    let mut rng = Rng::new(9);
    let (mut t, _) = random_tree(&mut rng, 100);
    assert!(t.needs_update());
    t.update();
    assert!(!t.needs_update());
    t.set_rotation(5, Quat::IDENTITY).unwrap();
    assert!(t.needs_update());
    t.update();
    assert!(!t.needs_update());
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn reparent_keeps_the_world_and_reports_the_shear_it_cannot_keep() {
    let mut t = TransformTree::new(8).unwrap();
    let uniform = t
        .add(
            None,
            NodeTrs::new(
                DVec3::new(5.0, 1.0, -2.0),
                Quat::from_rotation_y(0.7),
                Vec3::splat(2.0),
            ),
        )
        .unwrap();
    let stretched = t
        .add(
            None,
            NodeTrs::new(
                DVec3::new(-3.0, 0.0, 1.0),
                Quat::IDENTITY,
                Vec3::new(3.0, 1.0, 1.0),
            ),
        )
        .unwrap();
    let child = t
        .add(
            Some(uniform),
            NodeTrs::new(
                DVec3::new(1.0, 2.0, 3.0),
                Quat::from_rotation_x(0.4),
                Vec3::new(1.0, 0.5, 2.0),
            ),
        )
        .unwrap();
    let grandchild = t
        .add(Some(child), NodeTrs::from_translation(DVec3::X))
        .unwrap();
    let before = t.world_matrix(child, DVec3::ZERO).unwrap();
    let before_gc = t.world_matrix(grandchild, DVec3::ZERO).unwrap();

    // Under a rotated, uniformly scaled root and back: a TRS keeps the world exactly.
    let root2 = t
        .add(
            None,
            NodeTrs::new(
                DVec3::new(0.0, 9.0, 0.0),
                Quat::from_rotation_z(1.1),
                Vec3::splat(0.5),
            ),
        )
        .unwrap();
    let r = t.reparent(child, Some(root2), true).unwrap();
    assert!(r < 1e-6, "residual {r}");
    assert_eq!(t.parent(child).unwrap(), Some(root2));
    assert!(
        t.world_matrix(child, DVec3::ZERO)
            .unwrap()
            .abs_diff_eq(before, 1e-5)
    );
    assert!(
        t.world_matrix(grandchild, DVec3::ZERO)
            .unwrap()
            .abs_diff_eq(before_gc, 1e-5)
    );

    // Under a non-uniformly scaled parent, the rotated child's world would need shear: the
    // residual says how much was dropped, and world_trs refuses the sheared result.
    let r = t.reparent(child, Some(stretched), true).unwrap();
    assert!(r > 0.1, "residual {r}");
    assert!(matches!(
        t.world_trs(child),
        Err(Error::ShearedMatrix { .. })
    ));
    // Without keepWorld the local stays, and the world changes.
    let local = t.local(child).unwrap();
    assert_eq!(t.reparent(child, None, false), Ok(0.0));
    assert_eq!(t.local(child).unwrap(), local);
    assert!(t.world_trs(child).is_ok());
    // A node cannot go under its own descendant, and nothing changes.
    assert!(matches!(
        t.reparent(child, Some(grandchild), true),
        Err(Error::OutOfRange { arg: "parent", .. })
    ));
    assert_eq!(t.parent(child).unwrap(), None);
}

#[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
fn errors_are_returned_never_panics() {
    assert!(matches!(
        TransformTree::new(usize::MAX),
        Err(Error::OutOfRange {
            arg: "capacity",
            ..
        })
    ));
    let mut t = TransformTree::new(4).unwrap();
    let a = t.add(None, NodeTrs::IDENTITY).unwrap();
    assert_eq!(
        t.add(Some(7), NodeTrs::IDENTITY),
        Err(Error::UnknownNode {
            arg: "parent",
            id: 7
        })
    );
    assert_eq!(
        t.add(Some(u32::MAX), NodeTrs::IDENTITY),
        Err(Error::UnknownNode {
            arg: "parent",
            id: u32::MAX
        })
    );
    let nan = NodeTrs::from_translation(DVec3::new(f64::NAN, 0.0, 0.0));
    assert_eq!(
        t.add(None, nan),
        Err(Error::NonFinite { arg: "translation" })
    );
    assert!(matches!(
        t.set_translation(a, DVec3::splat(1e300)),
        Err(Error::OutOfRange {
            arg: "translation",
            ..
        })
    ));
    assert_eq!(
        t.set_scale(a, Vec3::new(1.0, f32::INFINITY, 1.0)),
        Err(Error::NonFinite { arg: "scale" })
    );
    assert_eq!(t.len(), 1, "a failed add adds nothing");
    let mut out = [0.0; 16];
    assert!(matches!(
        t.write_world_matrices(&mut out[..15], Some(&[a]), DVec3::ZERO),
        Err(Error::WrongLength { arg: "out", .. })
    ));
    assert_eq!(
        t.write_world_matrices(&mut out, Some(&[3]), DVec3::ZERO),
        Err(Error::UnknownNode { arg: "ids", id: 3 })
    );
    assert_eq!(
        t.write_world_matrices(&mut out, Some(&[a]), DVec3::splat(f64::NAN)),
        Err(Error::NonFinite { arg: "anchor" })
    );
    let mut all = [0.0; 16 * 5];
    assert!(
        matches!(
            t.write_world_matrices(&mut all, None, DVec3::ZERO),
            Err(Error::WrongLength { .. })
        ),
        "more than capacity"
    );
    assert!(
        t.write_world_matrices(&mut all[..16], None, DVec3::ZERO)
            .is_ok()
    );
    assert!(matches!(
        t.mark_changed(3, 2),
        Err(Error::OutOfRange { arg: "count", .. })
    ));
    t.local_rotations_mut()[..4].fill(0.0);
    assert_eq!(
        t.mark_changed(0, 4),
        Err(Error::ZeroLength {
            arg: "localRotations"
        })
    );
    assert_eq!(
        t.first_bad_local(0, 4),
        Some((
            0,
            Error::ZeroLength {
                arg: "localRotations"
            }
        ))
    );
    assert_eq!(
        t.mark_all_changed(),
        Err(Error::ZeroLength {
            arg: "localRotations"
        })
    );
    t.local_rotations_mut()[3] = 1.0;
    t.mark_all_changed().unwrap();
    // Extreme but finite: an f32 overflow is reported, not hidden.
    t.set_scale(a, Vec3::splat(3e38)).unwrap();
    let b = t
        .add(
            Some(a),
            NodeTrs::new(DVec3::ZERO, Quat::IDENTITY, Vec3::splat(3e38)),
        )
        .unwrap();
    assert!(matches!(
        t.world_matrix(b, DVec3::ZERO),
        Err(Error::OutOfRange { arg: "world", .. })
    ));
    // Zero scale: world matrix fine, world_trs and keepWorld under it are errors.
    t.set_scale(a, Vec3::ZERO).unwrap();
    assert!(t.world_matrix(a, DVec3::ZERO).is_ok());
    assert!(matches!(t.world_trs(a), Err(Error::SingularMatrix { .. })));
    let c = t.add(None, NodeTrs::IDENTITY).unwrap();
    assert!(matches!(
        t.reparent(c, Some(a), true),
        Err(Error::SingularMatrix { .. })
    ));
    assert_eq!(t.parent(c), Ok(None));
    let mut empty = TransformTree::new(0).unwrap();
    assert_eq!(
        empty.add(None, NodeTrs::IDENTITY),
        Err(Error::TreeFull { capacity: 0 })
    );
    empty.update();
    assert!(
        empty
            .write_world_matrices(&mut [], None, DVec3::ZERO)
            .is_ok()
    );
    assert!(empty.mark_all_changed().is_ok());
}
