//! `TransformTree`: a scene hierarchy in wasm memory (see [`nodrift::tree`]); no math here.
//!
//! JS holds a handle. The locals are the core tree's own columns, indexed by node id, which JS
//! views directly (translations as a `Float64Array`, rotations and scales as `Float32Array`s);
//! world matrices are written either into an area of the tree (which JS copies into a
//! `Float32Array` in one `set`) or straight into an `F32Buffer`. Ids for `writeWorldMatrices`
//! arrive through an id area of the tree, a chunk of at most [`IDS_CHUNK`] at a time.

use core::cell::RefCell;

use nodrift::glam::{DVec3, Quat, Vec3};
use nodrift::tree::{self, NodeTrs, TransformTree};
use wasm_bindgen::prelude::*;

use crate::buffer::{Aligned, with_buffer_mut};
use crate::io::{fail, put64, status};
use crate::slab::Slab;

/// Matrices per chunk of `writeWorldMatrices(out, ids)`: the id and matrix areas hold this
/// many (or `capacity`, if smaller, and at least 1), not one per node.
pub const IDS_CHUNK: usize = 4096;

struct Tree {
    tree: TransformTree,
    /// `16 * room` floats for world matrices on their way to a JS array (`room` as for `ids`).
    matrices: Aligned,
    /// `room = capacity.clamp(1, IDS_CHUNK)` ids for `writeWorldMatrices(out, ids)`.
    ids: Vec<u32>,
}

thread_local! {
    static TREES: RefCell<Slab<Tree>> = const { RefCell::new(Slab::new()) };
}

/// The parent JS passes: `u32::MAX` (JS `-1 >>> 0`) for none.
#[inline]
fn parent(p: u32) -> Option<u32> {
    (p != u32::MAX).then_some(p)
}

fn with<R>(h: u32, f: impl FnOnce(&mut Tree) -> nodrift::Result<R>) -> nodrift::Result<R> {
    TREES.with_borrow_mut(|s| s.get_mut(h).and_then(f))
}

/// A tree with room for `capacity` nodes: its handle, or 0 with the error kept.
#[wasm_bindgen]
#[must_use]
pub fn tree_new(capacity: u32) -> u32 {
    let make = || -> nodrift::Result<Tree> {
        let tree = TransformTree::new(capacity as usize)?;
        let room = (capacity as usize).clamp(1, IDS_CHUNK);
        let mut ids = Vec::new();
        ids.try_reserve_exact(room)
            .map_err(|_| nodrift::Error::OutOfMemory { bytes: 4 * room })?;
        ids.resize(room, 0);
        Ok(Tree {
            tree,
            matrices: Aligned::new(16 * room, &[])?,
            ids,
        })
    };
    match make().and_then(|t| TREES.with_borrow_mut(|s| s.insert(t))) {
        Ok(h) => h,
        Err(e) => {
            fail(e);
            0
        }
    }
}

/// The bytes a tree of `capacity` nodes asks for (for the out-of-memory message).
#[wasm_bindgen]
#[must_use]
pub fn tree_bytes(capacity: u32) -> f64 {
    let room = (capacity as usize).clamp(1, IDS_CHUNK);
    #[allow(clippy::cast_precision_loss)]
    let b = TransformTree::bytes_for(capacity as usize).saturating_add(68 * room) as f64;
    b
}

/// The largest capacity.
#[wasm_bindgen]
#[must_use]
pub fn tree_max_capacity() -> u32 {
    #[allow(clippy::cast_possible_truncation)]
    let n = tree::MAX_CAPACITY as u32;
    n
}

/// Frees tree `handle` (nothing for a handle already freed).
#[wasm_bindgen]
pub fn tree_free(handle: u32) {
    TREES.with_borrow_mut(|s| s.remove(handle));
}

/// The addresses of the translations (f64), rotations, scales, the matrix area (f32) and the
/// id area (u32) into the output area.
#[wasm_bindgen]
#[must_use]
pub fn tree_views(handle: u32) -> u32 {
    status(with(handle, |t| {
        #[allow(clippy::cast_precision_loss)]
        let a = [
            t.tree.local_translations().as_ptr() as usize as f64,
            t.tree.local_rotations().as_ptr() as usize as f64,
            t.tree.local_scales().as_ptr() as usize as f64,
            t.matrices.get().as_ptr() as usize as f64,
            t.ids.as_ptr() as usize as f64,
        ];
        put64(0, &a);
        Ok(())
    }))
}

/// `size capacity idLimit` into the output area.
#[wasm_bindgen]
#[must_use]
pub fn tree_info(handle: u32) -> u32 {
    status(with(handle, |t| {
        #[allow(clippy::cast_precision_loss)]
        put64(
            0,
            &[
                t.tree.len() as f64,
                t.tree.capacity() as f64,
                f64::from(t.tree.id_limit()),
            ],
        );
        Ok(())
    }))
}

#[allow(clippy::too_many_arguments)]
#[inline]
fn local(
    tx: f64,
    ty: f64,
    tz: f64,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> NodeTrs {
    NodeTrs::new(
        DVec3::new(tx, ty, tz),
        Quat::from_xyzw(rx, ry, rz, rw),
        Vec3::new(sx, sy, sz),
    )
}

/// Adds a node under `parent_id` (`u32::MAX`: a root); its id into the output area.
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
#[must_use]
pub fn tree_add(
    handle: u32,
    parent_id: u32,
    tx: f64,
    ty: f64,
    tz: f64,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> u32 {
    status(with(handle, |t| {
        let l = local(tx, ty, tz, rx, ry, rz, rw, sx, sy, sz);
        let id = t.tree.add(parent(parent_id), l)?;
        put64(0, &[f64::from(id)]);
        Ok(())
    }))
}

/// Removes node `id` and its subtree; how many into the output area.
#[wasm_bindgen]
#[must_use]
pub fn tree_remove(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        let n = t.tree.remove(id)?;
        #[allow(clippy::cast_precision_loss)]
        put64(0, &[n as f64]);
        Ok(())
    }))
}

/// Sets the local transform of node `id`.
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
#[must_use]
pub fn tree_set_local(
    handle: u32,
    id: u32,
    tx: f64,
    ty: f64,
    tz: f64,
    rx: f32,
    ry: f32,
    rz: f32,
    rw: f32,
    sx: f32,
    sy: f32,
    sz: f32,
) -> u32 {
    status(with(handle, |t| {
        t.tree
            .set_local(id, local(tx, ty, tz, rx, ry, rz, rw, sx, sy, sz))
    }))
}

/// Sets the local translation of node `id`.
#[wasm_bindgen]
#[must_use]
pub fn tree_set_translation(handle: u32, id: u32, x: f64, y: f64, z: f64) -> u32 {
    status(with(handle, |t| {
        t.tree.set_translation(id, DVec3::new(x, y, z))
    }))
}

/// Sets the local rotation of node `id` (the scale is not touched).
#[wasm_bindgen]
#[must_use]
pub fn tree_set_rotation(handle: u32, id: u32, x: f32, y: f32, z: f32, w: f32) -> u32 {
    status(with(handle, |t| {
        t.tree.set_rotation(id, Quat::from_xyzw(x, y, z, w))
    }))
}

/// Sets the local scale of node `id`.
#[wasm_bindgen]
#[must_use]
pub fn tree_set_scale(handle: u32, id: u32, x: f32, y: f32, z: f32) -> u32 {
    status(with(handle, |t| t.tree.set_scale(id, Vec3::new(x, y, z))))
}

/// Writes a node transform as ten numbers (the translation exact in f64).
fn put_node(l: &NodeTrs) {
    let (p, q, s) = (l.translation, l.rotation, l.scale);
    put64(
        0,
        &[
            p.x,
            p.y,
            p.z,
            f64::from(q.x),
            f64::from(q.y),
            f64::from(q.z),
            f64::from(q.w),
            f64::from(s.x),
            f64::from(s.y),
            f64::from(s.z),
        ],
    );
}

/// The local transform of node `id` into the output area (ten numbers).
#[wasm_bindgen]
#[must_use]
pub fn tree_local(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        put_node(&t.tree.local(id)?);
        Ok(())
    }))
}

/// The parent of node `id` into the output area (-1 for a root).
#[wasm_bindgen]
#[must_use]
pub fn tree_parent(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        let p = t.tree.parent(id)?.map_or(-1.0, f64::from);
        put64(0, &[p]);
        Ok(())
    }))
}

/// Whether `id` is a node (1 or 0 into the output area).
#[wasm_bindgen]
#[must_use]
pub fn tree_contains(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        put64(0, &[f64::from(u8::from(t.tree.contains(id)))]);
        Ok(())
    }))
}

/// Marks ids `first..first + count` as changed (checked). On a value error, the id of the
/// first bad node is in the output area.
#[wasm_bindgen]
#[must_use]
pub fn tree_mark_changed(handle: u32, first: u32, count: u32) -> u32 {
    status(with(handle, |t| {
        let r = t.tree.mark_changed(first, count);
        if r.is_err()
            && let Some((id, _)) = t.tree.first_bad_local(first, count)
        {
            put64(0, &[f64::from(id)]);
        }
        r
    }))
}

/// Marks every node as changed (checked); the first bad id as for [`tree_mark_changed`].
#[wasm_bindgen]
#[must_use]
pub fn tree_mark_all_changed(handle: u32) -> u32 {
    status(with(handle, |t| {
        let r = t.tree.mark_all_changed();
        if r.is_err()
            && let Some((id, _)) = t.tree.first_bad_local(0, t.tree.id_limit())
        {
            put64(0, &[f64::from(id)]);
        }
        r
    }))
}

/// Recomputes the world transforms of the changed nodes and their descendants.
#[wasm_bindgen]
#[must_use]
pub fn tree_update(handle: u32) -> u32 {
    status(with(handle, |t| {
        t.tree.update();
        Ok(())
    }))
}

/// The world matrix of node `id` relative to the anchor, into the output area (16 numbers).
#[wasm_bindgen]
#[must_use]
pub fn tree_world_matrix(handle: u32, id: u32, ax: f64, ay: f64, az: f64) -> u32 {
    status(with(handle, |t| {
        let m = t.tree.world_matrix(id, DVec3::new(ax, ay, az))?;
        put64(0, &m.to_cols_array().map(f64::from));
        Ok(())
    }))
}

/// The world transform of node `id` as ten numbers, or the shear error.
#[wasm_bindgen]
#[must_use]
pub fn tree_world_trs(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        put_node(&t.tree.world_trs(id)?);
        Ok(())
    }))
}

/// World matrices into the tree's matrix area: for the first `count` ids of the id area
/// (`by_ids` 1), or for ids `0..count` (`by_ids` 0).
#[wasm_bindgen]
#[must_use]
pub fn tree_write_matrices(handle: u32, by_ids: u32, count: u32, ax: f64, ay: f64, az: f64) -> u32 {
    status(with(handle, |t| {
        let Tree {
            tree,
            matrices,
            ids,
        } = t;
        let n = count as usize;
        let out = matrices.get_mut().get_mut(..n.saturating_mul(16)).ok_or(
            nodrift::Error::OutOfRange {
                arg: "count",
                expected: "at most the tree's capacity",
            },
        )?;
        let ids = if by_ids == 0 {
            None
        } else {
            Some(ids.get(..n).ok_or(nodrift::Error::OutOfRange {
                arg: "count",
                expected: "at most the tree's capacity",
            })?)
        };
        tree.write_world_matrices(out, ids, DVec3::new(ax, ay, az))
    }))
}

/// World matrices straight into `F32Buffer` `buffer`, from matrix `offset` on: `count` of them,
/// for the first `count` ids of the id area (`by_ids` 1) or for ids `0..count` (`by_ids` 0).
#[allow(clippy::too_many_arguments)]
#[wasm_bindgen]
#[must_use]
pub fn tree_write_matrices_to_buffer(
    handle: u32,
    buffer: u32,
    offset: u32,
    by_ids: u32,
    count: u32,
    ax: f64,
    ay: f64,
    az: f64,
) -> u32 {
    status(with(handle, |t| {
        let n = count as usize;
        let at = (offset as usize).saturating_mul(16);
        let end = at.saturating_add(n.saturating_mul(16));
        let ids = if by_ids == 0 {
            None
        } else {
            Some(t.ids.get(..n).ok_or(nodrift::Error::OutOfRange {
                arg: "count",
                expected: "at most the tree's capacity",
            })?)
        };
        with_buffer_mut(buffer, |b| {
            let len = b.len();
            let out = b.get_mut(at..end).ok_or(nodrift::Error::WrongLength {
                arg: "out",
                expected: end,
                given: len,
            })?;
            t.tree
                .write_world_matrices(out, ids, DVec3::new(ax, ay, az))
        })
    }))
}

/// Moves node `id` under `parent_id` (`u32::MAX`: make it a root); the residual into the
/// output area.
#[wasm_bindgen]
#[must_use]
pub fn tree_reparent(handle: u32, id: u32, parent_id: u32, keep_world: u32) -> u32 {
    status(with(handle, |t| {
        let r = t.tree.reparent(id, parent(parent_id), keep_world != 0)?;
        put64(0, &[f64::from(r)]);
        Ok(())
    }))
}

/// The world position of node `id` in f64 into the output area (3 numbers).
#[wasm_bindgen]
#[must_use]
pub fn tree_world_position(handle: u32, id: u32) -> u32 {
    status(with(handle, |t| {
        put64(0, &t.tree.world_affine(id)?.translation.to_array());
        Ok(())
    }))
}

/// Checks that the first `count` ids of the id area are nodes (before a write in chunks).
#[wasm_bindgen]
#[must_use]
pub fn tree_check_ids(handle: u32, count: u32) -> u32 {
    status(with(handle, |t| {
        let ids = t.ids.get(..count as usize).unwrap_or(&[]);
        for &id in ids {
            if !t.tree.contains(id) {
                return Err(nodrift::Error::UnknownNode { arg: "ids", id });
            }
        }
        Ok(())
    }))
}

/// Brings the tree's own f32 world matrices (by id, `16 * capacity` floats) up to date for the
/// anchor and writes their address into the output area; JS copies what it needs in one `set`.
#[wasm_bindgen]
#[must_use]
pub fn tree_world_matrices(handle: u32, ax: f64, ay: f64, az: f64) -> u32 {
    status(with(handle, |t| {
        let m = t.tree.world_matrices(DVec3::new(ax, ay, az))?;
        #[allow(clippy::cast_precision_loss)]
        put64(0, &[m.as_ptr() as usize as f64]);
        Ok(())
    }))
}
