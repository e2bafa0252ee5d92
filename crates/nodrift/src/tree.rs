//! [`TransformTree`]: a scene hierarchy whose world transforms are computed in one call,
//! without drift, and precisely far from the origin.
//!
//! # Layout
//!
//! Nodes live in flat arrays. Each node has a stable **id** (a small integer below
//! [`TransformTree::capacity`], handed out lowest first and reused after [`TransformTree::remove`])
//! and a **slot** in the update order; the id -> slot table is the only indirection. Slots are
//! kept parent-before-child (as in ozz-animation's `LocalToModelJob`), so [`TransformTree::update`]
//! is one forward pass in which every parent is done before its children.
//!
//! - The **locals** are indexed by id, in three packed columns that a caller may also write in
//!   bulk ([`TransformTree::local_translations_mut`] and its siblings, then
//!   [`TransformTree::mark_changed`]): translation in `f64` (`x y z`), rotation in `f32`
//!   (`x y z w`, normalized in `f64` when used), scale in `f32` (`x y z`).
//! - The **world** transforms are indexed by slot and held in `f64` (a 3x3 and a translation),
//!   so a node 10^7 m from the origin keeps far better than millimetres; they are rounded to
//!   `f32` only on the way out, after an optional anchor (a camera, a floating origin) has been
//!   subtracted in `f64` ([`TransformTree::write_world_matrices`]).
//!
//! # Dirty tracking
//!
//! Every setter marks its node. `update` does nothing at all when nothing is marked (an unchanged
//! frame costs one branch), recomputes every node when everything is marked, and otherwise scans
//! the slots once, recomputing the marked nodes and everything below them. Reading a world
//! transform brings the tree up to date first, so a query never sees a stale value. The world
//! transforms are recomputed from the locals every time, never accumulated, so the same locals
//! give bit-identical world matrices, frame after frame.
//!
//! # Shear
//!
//! A parent with a non-uniform scale and a rotated child give a sheared world transform, which
//! no translation, rotation and scale can hold (see [`crate::trs`]). The world matrices are exact
//! either way; [`TransformTree::world_trs`] returns [`Error::ShearedMatrix`] instead of a wrong
//! TRS, and [`TransformTree::reparent`] reports the shear it had to drop as a residual.
//!
//! ```
//! use nodrift::glam::{DVec3, Quat, Vec3};
//! use nodrift::tree::{NodeTrs, TransformTree};
//!
//! let mut tree = TransformTree::new(16)?;
//! let sun = tree.add(None, NodeTrs::from_translation(DVec3::new(1.0e7, 0.0, 0.0)))?;
//! let arm = tree.add(Some(sun), NodeTrs::new(DVec3::new(0.0, 2.0, 0.0), Quat::from_rotation_z(0.5), Vec3::ONE))?;
//! tree.update();
//! let mut m = [0.0_f32; 16];
//! // Relative to an anchor near the nodes: small f32 numbers, exact to the micrometre.
//! tree.write_world_matrices(&mut m, Some(&[arm]), DVec3::new(1.0e7, 0.0, 0.0))?;
//! assert_eq!(&m[12..15], &[0.0, 2.0, 0.0]);
//! tree.set_rotation(sun, Quat::from_rotation_z(core::f32::consts::FRAC_PI_2))?;
//! let w = tree.world_trs(arm)?; // brought up to date first
//! assert!((w.translation - DVec3::new(1.0e7 - 2.0, 0.0, 0.0)).length() < 1e-6);
//! # Ok::<(), nodrift::Error>(())
//! ```

use glam::{DAffine3, DVec3, Mat4, Quat, Vec3, Vec4};

use crate::batch::F64x2;
use crate::error::{Error, Result};
use crate::trs::{self, Trs};

/// The largest capacity, in nodes (2^22: about 750 MiB of arrays).
pub const MAX_CAPACITY: usize = 1 << 22;

/// A free id, or "no slot".
const NONE: u32 = u32::MAX;

/// A world transform in `f64`: the columns of the 3x3, then the translation.
type World = [f64; 12];

const IDENTITY_WORLD: World = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];

/// A local (or world) transform of a tree node: translation in `f64`, rotation and scale in
/// `f32`. The matrix is `T * R * S`, as for [`Trs`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NodeTrs {
    /// Where the node's origin goes, in its parent's space (`f64`: large worlds keep millimetres).
    pub translation: DVec3,
    /// The rotation; normalized (in `f64`) when the tree uses it, so it need not be exactly unit.
    pub rotation: Quat,
    /// The scale along each local axis, applied first.
    pub scale: Vec3,
}

impl Default for NodeTrs {
    #[inline]
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl NodeTrs {
    /// No translation, no rotation, unit scale.
    pub const IDENTITY: Self = Self::new(DVec3::ZERO, Quat::IDENTITY, Vec3::ONE);

    /// A transform from its parts.
    #[inline]
    #[must_use]
    pub const fn new(translation: DVec3, rotation: Quat, scale: Vec3) -> Self {
        Self {
            translation,
            rotation,
            scale,
        }
    }

    /// A pure translation.
    #[inline]
    #[must_use]
    pub const fn from_translation(translation: DVec3) -> Self {
        Self::new(translation, Quat::IDENTITY, Vec3::ONE)
    }

    /// The same transform with the translation rounded to `f32`.
    #[inline]
    #[must_use]
    pub fn to_trs(&self) -> Trs {
        Trs::new(self.translation.as_vec3(), self.rotation, self.scale)
    }

    /// A node transform from a [`Trs`] (exact).
    #[inline]
    #[must_use]
    pub fn from_trs(t: &Trs) -> Self {
        Self::new(t.translation.as_dvec3(), t.rotation, t.scale)
    }

    /// Checks what the tree requires of a local: finite everywhere, a rotation of non-zero
    /// length, components within `f32` range (the translation too, so that world matrices
    /// relative to the origin stay finite for sane scales).
    ///
    /// # Errors
    ///
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] naming `translation`, `rotation` or `scale`;
    /// [`Error::ZeroLength`] (`rotation`) for a zero quaternion.
    pub fn check(&self) -> Result<()> {
        check_parts(
            self.translation.to_array(),
            self.rotation.to_array(),
            self.scale.to_array(),
            ["translation", "rotation", "scale"],
        )
    }
}

/// The checks of [`NodeTrs::check`], on raw parts, with the argument names to report.
fn check_parts(t: [f64; 3], q: [f32; 4], s: [f32; 3], names: [&'static str; 3]) -> Result<()> {
    check_translation(t, names[0])?;
    check_rotation(q, names[1])?;
    check_scale(s, names[2])
}

/// A local translation: finite, and within the range of `f32`.
fn check_translation(t: [f64; 3], arg: &'static str) -> Result<()> {
    if !t.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite { arg });
    }
    if !t.iter().all(|v| v.abs() <= f64::from(f32::MAX)) {
        return Err(Error::OutOfRange {
            arg,
            expected: "components within the range of f32 (about 3.4e38)",
        });
    }
    Ok(())
}

/// A local rotation: finite and of non-zero length.
fn check_rotation(q: [f32; 4], arg: &'static str) -> Result<()> {
    if !q.iter().all(|v| v.is_finite()) {
        return Err(Error::NonFinite { arg });
    }
    if q.iter().map(|&v| f64::from(v) * f64::from(v)).sum::<f64>() == 0.0 {
        return Err(Error::ZeroLength { arg });
    }
    Ok(())
}

/// A local scale: finite.
fn check_scale(s: [f32; 3], arg: &'static str) -> Result<()> {
    if s.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::NonFinite { arg })
    }
}

/// A scene hierarchy: local TRS per node, world transforms in `f64`, dirty tracking. See the
/// [module docs](self) for the layout and the rules.
///
/// All memory is allocated by [`TransformTree::new`]; nothing allocates afterwards, and no
/// method panics on any input.
#[derive(Clone, Debug)]
pub struct TransformTree {
    capacity: usize,
    // ---- by id (`capacity` entries) ----
    translations: Vec<f64>,
    rotations: Vec<f32>,
    scales: Vec<f32>,
    /// The slot of each id, [`NONE`] for a free id.
    slot_of: Vec<u32>,
    /// Ids released by `remove`, reused last-in first-out.
    free_ids: Vec<u32>,
    /// Ids below this have been handed out at least once.
    id_limit: u32,
    // ---- by slot (`len` entries) ----
    id_at: Vec<u32>,
    /// The parent's position (slot + 1), or 0 for a root.
    parent_at: Vec<u32>,
    // ---- by position = slot + 1 (position 0 is the identity "parent" of every root) ----
    world: Vec<World>,
    /// Marked (before `update`), or recomputed in this pass (during it).
    flags: Vec<u8>,
    // ---- scratch for remove and reparent ----
    mark: Vec<u8>,
    remap: Vec<u32>,
    moved: Vec<(u32, u32)>,
    /// Some node is marked; the first marked position.
    dirty: bool,
    first_dirty: usize,
    /// Every node is marked.
    all_dirty: bool,
    // ---- world matrices in f32 by id, relative to `matrices_anchor` ----
    /// Kept up to date by `update` (for the nodes it recomputes) once `matrices_live`.
    matrices: Vec<f32>,
    matrices_anchor: DVec3,
    matrices_live: bool,
    /// Some matrix written since the last full pass may hold a non-finite value.
    matrices_bad: bool,
}

/// `Vec::with_capacity` that reports failure instead of aborting.
fn alloc<T: Clone>(len: usize, fill: T) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| Error::OutOfMemory {
        bytes: len.saturating_mul(core::mem::size_of::<T>()),
    })?;
    v.resize(len, fill);
    Ok(v)
}

/// Reserves room for `len` elements in an empty vector.
fn reserve<T>(len: usize) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| Error::OutOfMemory {
        bytes: len.saturating_mul(core::mem::size_of::<T>()),
    })?;
    Ok(v)
}

impl TransformTree {
    /// An empty tree with room for `capacity` nodes; every id's local is the identity.
    ///
    /// # Errors
    ///
    /// - [`Error::OutOfRange`] (`capacity`) above [`MAX_CAPACITY`].
    /// - [`Error::OutOfMemory`] if the arrays cannot be allocated
    ///   ([`TransformTree::bytes_for`] says how much they take).
    pub fn new(capacity: usize) -> Result<Self> {
        if capacity > MAX_CAPACITY {
            return Err(Error::OutOfRange {
                arg: "capacity",
                expected: "an integer from 0 to 2^22",
            });
        }
        let n = capacity;
        let mut rotations = alloc(4 * n, 0.0_f32)?;
        for q in rotations.chunks_exact_mut(4) {
            q[3] = 1.0;
        }
        let mut world = reserve(n + 1)?;
        world.push(IDENTITY_WORLD);
        let mut flags = reserve(n + 1)?;
        flags.push(0);
        Ok(Self {
            capacity: n,
            translations: alloc(3 * n, 0.0)?,
            rotations,
            scales: alloc(3 * n, 1.0)?,
            slot_of: alloc(n, NONE)?,
            free_ids: reserve(n)?,
            id_limit: 0,
            id_at: reserve(n)?,
            parent_at: reserve(n)?,
            world,
            flags,
            mark: alloc(n + 1, 0)?,
            remap: alloc(n + 1, 0)?,
            moved: reserve(n)?,
            dirty: false,
            first_dirty: usize::MAX,
            all_dirty: false,
            matrices: alloc(16 * n, 0.0)?,
            matrices_anchor: DVec3::ZERO,
            matrices_live: false,
            matrices_bad: false,
        })
    }

    /// The bytes a tree of `capacity` nodes allocates (about 250 per node).
    #[inline]
    #[must_use]
    pub const fn bytes_for(capacity: usize) -> usize {
        let per_node = 8 * 3 + 4 * 4 + 4 * 3 + 4 + 4 + 4 + 4 + 96 + 1 + 1 + 4 + 8 + 64;
        capacity.saturating_mul(per_node).saturating_add(128)
    }

    /// The most nodes the tree can hold; ids are below it.
    #[inline]
    #[must_use]
    pub const fn capacity(&self) -> usize {
        self.capacity
    }

    /// The number of nodes.
    #[inline]
    #[must_use]
    pub fn len(&self) -> usize {
        self.id_at.len()
    }

    /// Whether the tree has no nodes.
    #[inline]
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.id_at.is_empty()
    }

    /// One more than the largest id handed out so far (ids are handed out lowest first, and
    /// removed ids are reused before new ones): every node's id is below it.
    #[inline]
    #[must_use]
    pub const fn id_limit(&self) -> u32 {
        self.id_limit
    }

    /// Whether `id` is a node of the tree.
    #[inline]
    #[must_use]
    pub fn contains(&self, id: u32) -> bool {
        self.slot_of.get(id as usize).is_some_and(|&s| s != NONE)
    }

    /// The slot of node `id`, or [`Error::UnknownNode`] naming `arg`.
    #[inline]
    fn slot(&self, arg: &'static str, id: u32) -> Result<usize> {
        match self.slot_of.get(id as usize) {
            Some(&s) if s != NONE => Ok(s as usize),
            _ => Err(Error::UnknownNode { arg, id }),
        }
    }

    /// Adds a node under `parent` (`None` for a root) and returns its id.
    ///
    /// # Errors
    ///
    /// - [`Error::UnknownNode`] (`parent`) if `parent` is not a node.
    /// - The errors of [`NodeTrs::check`] for `local`.
    /// - [`Error::TreeFull`] if the tree holds `capacity` nodes.
    #[inline(never)]
    pub fn add(&mut self, parent: Option<u32>, local: NodeTrs) -> Result<u32> {
        let parent_pos = match parent {
            None => 0,
            Some(p) => self.slot("parent", p)? + 1,
        };
        local.check()?;
        let id = match self.free_ids.pop() {
            Some(id) => id,
            None if (self.id_limit as usize) < self.capacity => {
                self.id_limit += 1;
                self.id_limit - 1
            }
            None => {
                return Err(Error::TreeFull {
                    capacity: self.capacity,
                });
            }
        };
        self.write_local(id as usize, &local);
        let slot = self.id_at.len();
        // Capacity was reserved in `new`: none of these pushes allocates.
        self.id_at.push(id);
        #[allow(clippy::cast_possible_truncation)]
        self.parent_at.push(parent_pos as u32);
        self.world.push(IDENTITY_WORLD);
        self.flags.push(0);
        #[allow(clippy::cast_possible_truncation)]
        {
            self.slot_of[id as usize] = slot as u32;
        }
        self.mark_pos(slot + 1);
        Ok(id)
    }

    fn write_local(&mut self, i: usize, l: &NodeTrs) {
        self.translations[3 * i..3 * i + 3].copy_from_slice(&l.translation.to_array());
        self.rotations[4 * i..4 * i + 4].copy_from_slice(&l.rotation.to_array());
        self.scales[3 * i..3 * i + 3].copy_from_slice(&l.scale.to_array());
    }

    #[inline]
    fn mark_pos(&mut self, pos: usize) {
        self.flags[pos] = 1;
        self.dirty = true;
        self.first_dirty = self.first_dirty.min(pos);
    }

    /// The parent of node `id` (`None` for a root).
    ///
    /// # Errors
    ///
    /// [`Error::UnknownNode`] (`id`).
    pub fn parent(&self, id: u32) -> Result<Option<u32>> {
        let s = self.slot("id", id)?;
        Ok(match self.parent_at[s] {
            0 => None,
            p => Some(self.id_at[p as usize - 1]),
        })
    }

    /// The local transform of node `id`.
    ///
    /// # Errors
    ///
    /// [`Error::UnknownNode`] (`id`).
    pub fn local(&self, id: u32) -> Result<NodeTrs> {
        self.slot("id", id)?;
        let i = id as usize;
        let t = &self.translations[3 * i..3 * i + 3];
        let q = &self.rotations[4 * i..4 * i + 4];
        let s = &self.scales[3 * i..3 * i + 3];
        Ok(NodeTrs::new(
            DVec3::new(t[0], t[1], t[2]),
            Quat::from_xyzw(q[0], q[1], q[2], q[3]),
            Vec3::new(s[0], s[1], s[2]),
        ))
    }

    /// Sets the local transform of node `id` and marks it.
    ///
    /// # Errors
    ///
    /// [`Error::UnknownNode`] (`id`), or those of [`NodeTrs::check`]; nothing changes then.
    pub fn set_local(&mut self, id: u32, local: NodeTrs) -> Result<()> {
        let s = self.slot("id", id)?;
        local.check()?;
        self.write_local(id as usize, &local);
        self.mark_pos(s + 1);
        Ok(())
    }

    /// Sets the translation of node `id` and marks it; rotation and scale are not touched.
    ///
    /// # Errors
    ///
    /// As [`TransformTree::set_local`].
    pub fn set_translation(&mut self, id: u32, translation: DVec3) -> Result<()> {
        let s = self.slot("id", id)?;
        check_translation(translation.to_array(), "translation")?;
        let i = id as usize;
        self.translations[3 * i..3 * i + 3].copy_from_slice(&translation.to_array());
        self.mark_pos(s + 1);
        Ok(())
    }

    /// Sets the rotation of node `id` and marks it. The scale is not read or written, so it
    /// stays exactly as it was: the drift-free set-rotation, for a whole hierarchy.
    ///
    /// # Errors
    ///
    /// As [`TransformTree::set_local`].
    pub fn set_rotation(&mut self, id: u32, rotation: Quat) -> Result<()> {
        let s = self.slot("id", id)?;
        check_rotation(rotation.to_array(), "rotation")?;
        let i = id as usize;
        self.rotations[4 * i..4 * i + 4].copy_from_slice(&rotation.to_array());
        self.mark_pos(s + 1);
        Ok(())
    }

    /// Sets the scale of node `id` and marks it.
    ///
    /// # Errors
    ///
    /// As [`TransformTree::set_local`].
    pub fn set_scale(&mut self, id: u32, scale: Vec3) -> Result<()> {
        let s = self.slot("id", id)?;
        check_scale(scale.to_array(), "scale")?;
        let i = id as usize;
        self.scales[3 * i..3 * i + 3].copy_from_slice(&scale.to_array());
        self.mark_pos(s + 1);
        Ok(())
    }

    /// The local translations, `3 * capacity` numbers `x y z`, indexed by id.
    #[inline]
    #[must_use]
    pub fn local_translations(&self) -> &[f64] {
        &self.translations
    }

    /// The local rotations, `4 * capacity` numbers `x y z w`, indexed by id.
    #[inline]
    #[must_use]
    pub fn local_rotations(&self) -> &[f32] {
        &self.rotations
    }

    /// The local scales, `3 * capacity` numbers, indexed by id.
    #[inline]
    #[must_use]
    pub fn local_scales(&self) -> &[f32] {
        &self.scales
    }

    /// The local translations for writing in bulk; call [`TransformTree::mark_changed`] for the
    /// ids written (nothing is checked or recomputed until then).
    #[inline]
    #[must_use]
    pub fn local_translations_mut(&mut self) -> &mut [f64] {
        &mut self.translations
    }

    /// The local rotations for writing in bulk; see [`TransformTree::local_translations_mut`].
    #[inline]
    #[must_use]
    pub fn local_rotations_mut(&mut self) -> &mut [f32] {
        &mut self.rotations
    }

    /// The local scales for writing in bulk; see [`TransformTree::local_translations_mut`].
    #[inline]
    #[must_use]
    pub fn local_scales_mut(&mut self) -> &mut [f32] {
        &mut self.scales
    }

    /// Marks the nodes with ids `first..first + count` as changed, after their locals were
    /// written in bulk. Ids in the range that are not nodes are skipped. The locals of the range
    /// are checked first, as the setters check them; on an error nothing is marked.
    ///
    /// # Errors
    ///
    /// - [`Error::OutOfRange`] (`count`) if the range goes beyond [`TransformTree::capacity`].
    /// - [`Error::NonFinite`], [`Error::OutOfRange`] or [`Error::ZeroLength`] naming
    ///   `localTranslations`, `localRotations` or `localScales` for a bad value; see
    ///   [`TransformTree::first_bad_local`] for which node.
    pub fn mark_changed(&mut self, first: u32, count: u32) -> Result<()> {
        // Saturating: on 32-bit targets (wasm32) the sum of two u32 can overflow usize.
        let (a, b) = (
            first as usize,
            (first as usize).saturating_add(count as usize),
        );
        if b > self.capacity {
            return Err(Error::OutOfRange {
                arg: "count",
                expected: "first + count at most the tree's capacity",
            });
        }
        self.check_range(a, b).map_err(|(_, e)| e)?;
        for id in a..b {
            let s = self.slot_of[id];
            if s != NONE {
                self.mark_pos(s as usize + 1);
            }
        }
        Ok(())
    }

    /// Marks every node as changed (checked as [`TransformTree::mark_changed`] does).
    ///
    /// # Errors
    ///
    /// As [`TransformTree::mark_changed`].
    pub fn mark_all_changed(&mut self) -> Result<()> {
        self.check_range(0, self.id_limit as usize)
            .map_err(|(_, e)| e)?;
        if !self.is_empty() {
            self.all_dirty = true;
            self.dirty = true;
        }
        Ok(())
    }

    /// The id of the first node in `first..first + count` whose local fails the checks of
    /// [`TransformTree::mark_changed`], and its error.
    #[must_use]
    pub fn first_bad_local(&self, first: u32, count: u32) -> Option<(u32, Error)> {
        let b = (first as usize)
            .saturating_add(count as usize)
            .min(self.capacity);
        self.check_range((first as usize).min(b), b).err()
    }

    #[inline(never)]
    fn check_range(&self, a: usize, b: usize) -> core::result::Result<(), (u32, Error)> {
        // One branch-free pass over the whole range first (free ids hold the identity unless a
        // caller wrote into them); only when it finds something is each node checked in turn.
        let max = f64::from(f32::MAX);
        let t_bad = self.translations[3 * a..3 * b]
            .iter()
            .fold(false, |bad, v| bad | (v.is_nan() || v.abs() > max));
        let q_bad = self.rotations[4 * a..4 * b]
            .chunks_exact(4)
            .fold(false, |bad, q| {
                let n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
                bad | !(n.is_finite() && n > 1e-30)
            });
        let s_bad = self.scales[3 * a..3 * b]
            .iter()
            .fold(false, |bad, v| bad | !v.is_finite());
        if !(t_bad | q_bad | s_bad) {
            return Ok(());
        }
        for id in a..b {
            if self.slot_of[id] == NONE {
                continue;
            }
            let t = &self.translations[3 * id..3 * id + 3];
            let q = &self.rotations[4 * id..4 * id + 4];
            let s = &self.scales[3 * id..3 * id + 3];
            #[allow(clippy::cast_possible_truncation)]
            check_parts(
                [t[0], t[1], t[2]],
                [q[0], q[1], q[2], q[3]],
                [s[0], s[1], s[2]],
                ["localTranslations", "localRotations", "localScales"],
            )
            .map_err(|e| (id as u32, e))?;
        }
        Ok(())
    }

    /// Whether some node is marked, so that [`TransformTree::update`] has work to do.
    #[inline]
    #[must_use]
    pub const fn needs_update(&self) -> bool {
        self.dirty
    }

    /// Recomputes the world transforms of the marked nodes and all their descendants, and
    /// only those; returns immediately when nothing is marked.
    // Not inlined: the bodies are large and the wasm surface calls them from many exports;
    // inlined into each (opt-level 3), they cost about 10 KiB gzip for no measurable speed.
    #[inline(never)]
    pub fn update(&mut self) {
        if !self.dirty {
            return;
        }
        let n = self.id_at.len();
        let (tr, ro, sc) = (&self.translations, &self.rotations, &self.scales);
        let world = &mut self.world[..=n];
        // The f32 matrices, when kept: written in the same pass, while the world is at hand.
        let mut cache = self
            .matrices_live
            .then_some((&mut self.matrices, Anchor::new(self.matrices_anchor)));
        let mut acc = Vec4::ZERO;
        let mut put = |id: usize, w: WorldLanes, world: &mut World| {
            *world = w.to_world();
            if let Some((m, a)) = &mut cache
                && let Some(Ok(c)) = m
                    .get_mut(16 * id..16 * id + 16)
                    .map(<&mut [f32; 16]>::try_from)
            {
                acc += w.write_f32(a, c);
            }
        };
        if self.all_dirty {
            for (i, (&id, &p)) in self.id_at.iter().zip(&self.parent_at).enumerate() {
                let (done, rest) = world.split_at_mut(i + 1);
                let w = compose(&done[p as usize], id as usize, tr, ro, sc);
                put(id as usize, w, &mut rest[0]);
            }
        } else {
            let flags = &mut self.flags[..=n];
            let start = self.first_dirty.max(1) - 1;
            for i in start..n {
                let p = self.parent_at[i] as usize;
                if flags[i + 1] | flags[p] != 0 {
                    flags[i + 1] = 1;
                    let (done, rest) = world.split_at_mut(i + 1);
                    let id = self.id_at[i] as usize;
                    let w = compose(&done[p], id, tr, ro, sc);
                    put(id, w, &mut rest[0]);
                }
            }
        }
        if !acc.is_finite() {
            self.matrices_bad = true;
        }
        self.flags.fill(0);
        self.dirty = false;
        self.all_dirty = false;
        self.first_dirty = usize::MAX;
    }

    /// All world matrices in `f32`, column-major, relative to `anchor`, indexed by id
    /// (`16 * capacity` numbers; zeros for ids that are not nodes), brought up to date first.
    ///
    /// The tree keeps them: after the first call, [`TransformTree::update`] rewrites the
    /// matrices of the nodes it recomputes in the same pass, so with the same anchor a call costs
    /// only the nodes that changed. A different anchor rewrites all of them.
    ///
    /// # Errors
    ///
    /// [`Error::NonFinite`] (`anchor`); [`Error::OutOfRange`] (`world`) if a matrix does not fit
    /// in `f32`.
    pub fn world_matrices(&mut self, anchor: DVec3) -> Result<&[f32]> {
        if !anchor.is_finite() {
            return Err(Error::NonFinite { arg: "anchor" });
        }
        self.refresh_matrices(anchor)?;
        Ok(&self.matrices)
    }

    /// Brings the kept matrices up to date for `anchor`.
    #[inline(never)]
    fn refresh_matrices(&mut self, anchor: DVec3) -> Result<()> {
        if !self.matrices_live || anchor != self.matrices_anchor {
            self.matrices_live = false;
            self.update();
            self.matrices_bad = true;
            self.matrices_anchor = anchor;
            self.matrices_live = true;
        } else {
            self.update();
        }
        if self.matrices_bad {
            let a = Anchor::new(anchor);
            let mut acc = Vec4::ZERO;
            for (m, &s) in self.matrices.chunks_exact_mut(16).zip(&self.slot_of) {
                let world = if s == NONE {
                    None
                } else {
                    self.world.get(s as usize + 1)
                };
                match (<&mut [f32; 16]>::try_from(m), world) {
                    (Ok(m), Some(w)) => acc += to_f32_matrix(w, &a, m),
                    (Ok(m), None) => m.fill(0.0),
                    (Err(_), _) => {}
                }
            }
            self.matrices_bad = !acc.is_finite();
        }
        if self.matrices_bad {
            Err(Error::OutOfRange {
                arg: "world",
                expected: "world matrices that fit in f32 (below about 3.4e38)",
            })
        } else {
            Ok(())
        }
    }

    /// The world transform of node `id` in `f64` (brought up to date first).
    ///
    /// # Errors
    ///
    /// [`Error::UnknownNode`] (`id`).
    pub fn world_affine(&mut self, id: u32) -> Result<DAffine3> {
        let s = self.slot("id", id)?;
        self.update();
        Ok(DAffine3::from_cols_array(&self.world[s + 1]))
    }

    /// The world matrix of node `id` relative to `anchor` (subtracted from the translation in
    /// `f64`, then rounded once): `f32`, column-major. Pass [`DVec3::ZERO`] for the plain world matrix.
    ///
    /// # Errors
    ///
    /// - [`Error::UnknownNode`] (`id`); [`Error::NonFinite`] (`anchor`).
    /// - [`Error::OutOfRange`] (`world`) if the matrix does not fit in `f32`.
    pub fn world_matrix(&mut self, id: u32, anchor: DVec3) -> Result<Mat4> {
        let mut m = [0.0; 16];
        self.write_world_matrices(&mut m, Some(&[id]), anchor)?;
        Ok(Mat4::from_cols_array(&m))
    }

    /// Writes `f32` column-major world matrices (brought up to date first), relative to
    /// `anchor`: the anchor is subtracted from each translation in `f64` before rounding, so
    /// the numbers sent to the GPU are small and exact near the anchor.
    ///
    /// With `ids`, `out` holds `16 * ids.len()` numbers, matrix `k` for node `ids[k]`. Without,
    /// `out` holds `16 * k` numbers for some `k` from [`TransformTree::id_limit`] to
    /// [`TransformTree::capacity`]: matrix `i` for id `i`, and zeros for ids that are not nodes
    /// (a zero matrix draws nothing, which suits an instanced mesh).
    ///
    /// # Errors
    ///
    /// - [`Error::WrongLength`] (`out`) for a length that does not fit.
    /// - [`Error::UnknownNode`] (`ids`) for an id that is not a node (checked before anything
    ///   is written); [`Error::NonFinite`] (`anchor`).
    /// - [`Error::OutOfRange`] (`world`) if a matrix does not fit in `f32` (extreme scales); the
    ///   matrices are written then, and some hold infinities.
    #[inline(never)]
    pub fn write_world_matrices(
        &mut self,
        out: &mut [f32],
        ids: Option<&[u32]>,
        anchor: DVec3,
    ) -> Result<()> {
        if !anchor.is_finite() {
            return Err(Error::NonFinite { arg: "anchor" });
        }
        let a = Anchor::new(anchor);
        let mut acc = Vec4::ZERO;
        match ids {
            Some(ids) => {
                if out.len() != ids.len().saturating_mul(16) {
                    return Err(Error::WrongLength {
                        arg: "out",
                        expected: ids.len().saturating_mul(16),
                        given: out.len(),
                    });
                }
                for &id in ids {
                    self.slot("ids", id)?;
                }
                self.update();
                for (m, &id) in out.chunks_exact_mut(16).zip(ids) {
                    let s = self.slot_of[id as usize] as usize;
                    if let Ok(m) = <&mut [f32; 16]>::try_from(m) {
                        acc += to_f32_matrix(&self.world[s + 1], &a, m);
                    }
                }
            }
            None => {
                let k = out.len() / 16;
                if !out.len().is_multiple_of(16) || k < self.id_limit as usize || k > self.capacity
                {
                    return Err(Error::WrongLength {
                        arg: "out",
                        expected: 16 * k.clamp(self.id_limit as usize, self.capacity),
                        given: out.len(),
                    });
                }
                let r = self.refresh_matrices(anchor);
                out.copy_from_slice(&self.matrices[..out.len()]);
                return r;
            }
        }
        if acc.is_finite() {
            Ok(())
        } else {
            Err(Error::OutOfRange {
                arg: "world",
                expected: "world matrices that fit in f32 (below about 3.4e38)",
            })
        }
    }

    /// The world transform of node `id` as translation, rotation and scale (brought up to date
    /// first), when it is one.
    ///
    /// # Errors
    ///
    /// - [`Error::UnknownNode`] (`id`).
    /// - [`Error::ShearedMatrix`] when the world transform has shear (a non-uniformly scaled
    ///   ancestor and a rotation below it): no TRS equals it, and none is returned. The world
    ///   matrix is still exact ([`TransformTree::world_affine`]).
    /// - [`Error::SingularMatrix`] for a zero scale on the way; [`Error::OutOfRange`] when the
    ///   scale does not fit in `f32`.
    #[inline(never)]
    pub fn world_trs(&mut self, id: u32) -> Result<NodeTrs> {
        let w = self.world_affine(id)?;
        let t = trs::Trs::from_mat4(&linear_part(&w))?;
        Ok(NodeTrs::new(w.translation, t.rotation, t.scale))
    }

    /// Moves node `id` (with its subtree) under `parent` (`None`: make it a root).
    ///
    /// With `keep_world`, the local transform is solved so that the world transform stays as it
    /// was: `L = P^-1 W` in `f64`, decomposed into the nearest TRS ([`trs::decompose_polar`]).
    /// When the new parent's scale is non-uniform and the node is rotated against it, no TRS
    /// keeps the world exactly; the returned residual says how much of the local 3x3 could not
    /// be kept (Frobenius norm, rounding-sized when nothing was lost). Without `keep_world` the
    /// local is kept and the residual is 0.
    ///
    /// # Errors
    ///
    /// - [`Error::UnknownNode`] (`id` or `parent`).
    /// - [`Error::OutOfRange`] (`parent`) if `parent` is `id` or one of its descendants.
    /// - With `keep_world`: [`Error::SingularMatrix`] if the new parent's or the node's world
    ///   transform is singular (a zero scale), and the errors of [`NodeTrs::check`] if the
    ///   solved local does not fit. Nothing changes on an error.
    #[inline(never)]
    pub fn reparent(&mut self, id: u32, parent: Option<u32>, keep_world: bool) -> Result<f32> {
        let s = self.slot("id", id)?;
        let new_parent_pos = match parent {
            None => 0,
            Some(p) => self.slot("parent", p)? + 1,
        };
        if new_parent_pos > s {
            // Only a node after `id` can be in its subtree (parents come first).
            self.mark_subtree(s);
            let inside = self.mark[new_parent_pos] != 0;
            self.mark[..=self.id_at.len()].fill(0);
            if inside {
                return Err(Error::OutOfRange {
                    arg: "parent",
                    expected: "a node outside the subtree of `id` (a node cannot be its own ancestor)",
                });
            }
        }
        let mut residual = 0.0;
        if keep_world {
            self.update();
            let w = DAffine3::from_cols_array(&self.world[s + 1]);
            let p = DAffine3::from_cols_array(&self.world[new_parent_pos]);
            let det = p.matrix3.determinant();
            if det == 0.0 || !det.is_finite() {
                #[allow(clippy::cast_possible_truncation)]
                return Err(Error::SingularMatrix {
                    determinant: det as f32,
                });
            }
            let l = p.inverse() * w;
            let polar = trs::decompose_polar(&linear_part(&l))?;
            let local = NodeTrs::new(l.translation, polar.rotation, polar.scale);
            local.check()?;
            self.write_local(id as usize, &local);
            residual = polar.residual;
        }
        if new_parent_pos > s {
            self.move_subtree_after(s, new_parent_pos);
        } else {
            #[allow(clippy::cast_possible_truncation)]
            {
                self.parent_at[s] = new_parent_pos as u32;
            }
            self.mark_pos(s + 1);
        }
        Ok(residual)
    }

    /// Removes node `id` and its whole subtree; returns how many nodes were removed. Their ids
    /// become free (reused by later `add`s) and their locals are reset to the identity.
    ///
    /// # Errors
    ///
    /// [`Error::UnknownNode`] (`id`).
    #[inline(never)]
    pub fn remove(&mut self, id: u32) -> Result<usize> {
        let s = self.slot("id", id)?;
        self.mark_subtree(s);
        let n = self.id_at.len();
        let mut w = 0;
        let mut removed = 0;
        self.remap[0] = 0;
        for r in 0..n {
            let rid = self.id_at[r];
            if self.mark[r + 1] == 0 {
                self.remap[r + 1] = (w + 1) as u32;
                self.id_at[w] = rid;
                self.parent_at[w] = self.remap[self.parent_at[r] as usize];
                self.world[w + 1] = self.world[r + 1];
                self.flags[w + 1] = self.flags[r + 1];
                self.slot_of[rid as usize] = w as u32;
                w += 1;
            } else {
                self.slot_of[rid as usize] = NONE;
                self.write_local(rid as usize, &NodeTrs::IDENTITY);
                let m = 16 * rid as usize;
                self.matrices[m..m + 16].fill(0.0);
                self.free_ids.push(rid);
                removed += 1;
            }
        }
        self.mark[..=n].fill(0);
        self.id_at.truncate(w);
        self.parent_at.truncate(w);
        self.world.truncate(w + 1);
        self.flags.truncate(w + 1);
        if self.dirty {
            // Positions moved: recompute from the first that could have.
            self.first_dirty = self.first_dirty.min(s + 1);
        }
        Ok(removed)
    }

    /// Sets `mark` for slot `s` and every slot below it (one forward pass: parents come first).
    fn mark_subtree(&mut self, s: usize) {
        let n = self.id_at.len();
        self.mark[s + 1] = 1;
        for j in s + 1..n {
            self.mark[j + 1] = self.mark[self.parent_at[j] as usize];
        }
    }

    /// Moves the subtree of slot `s` to the end, under the node at position `new_parent_pos`
    /// (which is after `s` and outside the subtree), keeping both orders parent-before-child.
    #[inline(never)]
    fn move_subtree_after(&mut self, s: usize, new_parent_pos: usize) {
        self.mark_subtree(s);
        let n = self.id_at.len();
        self.moved.clear();
        let mut w = 0;
        self.remap[0] = 0;
        for r in 0..n {
            let rid = self.id_at[r];
            if self.mark[r + 1] == 0 {
                self.remap[r + 1] = (w + 1) as u32;
                self.id_at[w] = rid;
                self.parent_at[w] = self.remap[self.parent_at[r] as usize];
                self.world[w + 1] = self.world[r + 1];
                self.flags[w + 1] = self.flags[r + 1];
                self.slot_of[rid as usize] = w as u32;
                w += 1;
            } else {
                // `moved` had `capacity` reserved: no allocation.
                self.moved.push((rid, self.parent_at[r]));
                self.remap[r + 1] = 0;
            }
        }
        // Old positions of the moved nodes, in order, to remap their parents.
        let mut k = 0;
        for r in 0..n {
            if self.mark[r + 1] != 0 {
                self.remap[r + 1] = (w + k + 1) as u32;
                k += 1;
            }
        }
        let new_parent = self.remap[new_parent_pos];
        for (k, &(rid, old_parent)) in self.moved.iter().enumerate() {
            let slot = w + k;
            self.id_at[slot] = rid;
            self.parent_at[slot] = if k == 0 {
                new_parent
            } else {
                self.remap[old_parent as usize]
            };
            self.flags[slot + 1] = u8::from(k == 0);
            self.slot_of[rid as usize] = slot as u32;
        }
        self.mark[..=n].fill(0);
        self.dirty = true;
        self.first_dirty = self.first_dirty.min(s + 1);
    }
}

/// The 3x3 of `w` as an `f32` matrix with no translation (for the decompositions).
#[allow(clippy::cast_possible_truncation)]
fn linear_part(w: &DAffine3) -> Mat4 {
    let c = |v: glam::DVec3| Vec4::new(v.x as f32, v.y as f32, v.z as f32, 0.0);
    Mat4::from_cols(
        c(w.matrix3.x_axis),
        c(w.matrix3.y_axis),
        c(w.matrix3.z_axis),
        Vec4::W,
    )
}

/// A world transform as [`compose`] leaves it: the x and y rows of each column side by side
/// in two lanes, the z row apart; the columns of the 3x3, then the translation.
#[derive(Clone, Copy)]
struct WorldLanes {
    xy: [F64x2; 4],
    z: [f64; 4],
}

impl WorldLanes {
    #[inline(always)]
    fn load(w: &World) -> Self {
        Self {
            xy: core::array::from_fn(|j| F64x2::new(w[3 * j], w[3 * j + 1])),
            z: [w[2], w[5], w[8], w[11]],
        }
    }

    #[inline(always)]
    fn to_world(self) -> World {
        let [[x0, y0], [x1, y1], [x2, y2], [x3, y3]] = self.xy.map(F64x2::to_array);
        let [z0, z1, z2, z3] = self.z;
        [x0, y0, z0, x1, y1, z1, x2, y2, z2, x3, y3, z3]
    }

    /// Writes the transform as an `f32` column-major matrix relative to `anchor` (subtracted
    /// in `f64`, then each value rounded once); returns four lanes that are all zero exactly
    /// when every written value is finite (each value times zero, summed in columns:
    /// independent lanes, no long chain of additions).
    #[inline(always)]
    fn write_f32(self, anchor: &Anchor, m: &mut [f32; 16]) -> Vec4 {
        let Self {
            xy: [xy0, xy1, xy2, xy3],
            z: [z0, z1, z2, z3],
        } = self;
        let c0 = xy0.to_vec4(z0, 0.0);
        let c1 = xy1.to_vec4(z1, 0.0);
        let c2 = xy2.to_vec4(z2, 0.0);
        let c3 = (xy3 - anchor.xy).to_vec4(z3 - anchor.z, 1.0);
        m[0..4].copy_from_slice(&c0.to_array());
        m[4..8].copy_from_slice(&c1.to_array());
        m[8..12].copy_from_slice(&c2.to_array());
        m[12..16].copy_from_slice(&c3.to_array());
        (c0 * 0.0 + c1 * 0.0) + (c2 * 0.0 + c3 * 0.0)
    }
}

/// A point subtracted from every world translation before rounding to `f32`, laid out like
/// [`WorldLanes`].
#[derive(Clone, Copy)]
struct Anchor {
    xy: F64x2,
    z: f64,
}

impl Anchor {
    #[inline]
    fn new(a: DVec3) -> Self {
        Self {
            xy: F64x2::new(a.x, a.y),
            z: a.z,
        }
    }
}

/// Writes `w` as an `f32` column-major matrix relative to `anchor` (see
/// [`WorldLanes::write_f32`]).
#[inline(always)]
fn to_f32_matrix(w: &World, anchor: &Anchor, m: &mut [f32; 16]) -> Vec4 {
    WorldLanes::load(w).write_f32(anchor, m)
}

/// The world transform of node `id` under the world `p`: `P * (T R S)`, in `f64`. The rotation
/// is normalized on the way (the factor `2 / |q|^2`, no square root).
#[inline(always)]
fn compose(p: &World, id: usize, tr: &[f64], ro: &[f32], sc: &[f32]) -> WorldLanes {
    let t = &tr[3 * id..3 * id + 3];
    let q = &ro[4 * id..4 * id + 4];
    let s = &sc[3 * id..3 * id + 3];
    let (x, y, z, w) = (
        f64::from(q[0]),
        f64::from(q[1]),
        f64::from(q[2]),
        f64::from(q[3]),
    );
    let f = 2.0 / (x * x + y * y + z * z + w * w);
    // The local 3x3, column by column: R * S.
    let r = crate::batch::rotation_columns([x, y, z, w], f, 1.0);
    let l: [[f64; 3]; 3] = core::array::from_fn(|j| r[j].map(|v| v * f64::from(s[j])));
    // `P * L` and `P * t`: rows x and y side by side in two lanes, row z alone; each entry
    // the same sum in the same order as one row at a time.
    let p = WorldLanes::load(p);
    let [p0, p1, p2, p3] = p.xy;
    let row_xy =
        |c: [f64; 3]| p0 * F64x2::splat(c[0]) + p1 * F64x2::splat(c[1]) + p2 * F64x2::splat(c[2]);
    let [pz0, pz1, pz2, pz3] = p.z;
    let row_z = |c: [f64; 3]| pz0 * c[0] + pz1 * c[1] + pz2 * c[2];
    let t = [t[0], t[1], t[2]];
    WorldLanes {
        xy: [row_xy(l[0]), row_xy(l[1]), row_xy(l[2]), row_xy(t) + p3],
        z: [row_z(l[0]), row_z(l[1]), row_z(l[2]), row_z(t) + pz3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[wasm_bindgen_test::wasm_bindgen_test(unsupported = test)]
    fn ids_are_reused_and_errors_name_the_argument() {
        let mut t = TransformTree::new(3).unwrap_or_else(|e| panic!("{e}"));
        let a = t
            .add(None, NodeTrs::IDENTITY)
            .unwrap_or_else(|e| panic!("{e}"));
        let b = t
            .add(Some(a), NodeTrs::IDENTITY)
            .unwrap_or_else(|e| panic!("{e}"));
        let c = t
            .add(Some(b), NodeTrs::IDENTITY)
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((a, b, c), (0, 1, 2));
        assert_eq!(
            t.add(None, NodeTrs::IDENTITY),
            Err(Error::TreeFull { capacity: 3 })
        );
        assert_eq!(t.remove(b), Ok(2));
        assert_eq!(t.len(), 1);
        assert!(!t.contains(c));
        assert_eq!(
            t.set_rotation(c, Quat::IDENTITY),
            Err(Error::UnknownNode { arg: "id", id: 2 })
        );
        assert_eq!(t.add(Some(a), NodeTrs::IDENTITY), Ok(c));
        assert_eq!(t.id_limit(), 3);
        assert_eq!(
            t.reparent(a, Some(c), false),
            Err(Error::OutOfRange {
                arg: "parent",
                expected: "a node outside the subtree of `id` (a node cannot be its own ancestor)"
            })
        );
        assert_eq!(
            t.set_rotation(a, Quat::from_xyzw(0.0, 0.0, 0.0, 0.0)),
            Err(Error::ZeroLength { arg: "rotation" })
        );
    }
}
