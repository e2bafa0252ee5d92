//! Handles for the objects that own wasm memory (`TransformPool`, `DriftSimulator`).
//!
//! JS never sees a pointer: it holds a handle (a slot index plus one) in a private field, so
//! a forged or stale handle finds an empty slot and gets an error, never another object's
//! memory.

use nodrift::Error;

/// Objects of one kind, addressed by handle (0 is never a handle).
pub(crate) struct Slab<T> {
    slots: Vec<Option<T>>,
    free: Vec<usize>,
}

impl<T> Slab<T> {
    pub(crate) const fn new() -> Self {
        Self {
            slots: Vec::new(),
            free: Vec::new(),
        }
    }

    /// Stores `item` and returns its handle, or `OutOfMemory`.
    pub(crate) fn insert(&mut self, item: T) -> nodrift::Result<u32> {
        let oom = || Error::OutOfMemory {
            bytes: core::mem::size_of::<Option<T>>(),
        };
        let i = if let Some(i) = self.free.pop() {
            self.slots[i] = Some(item);
            i
        } else {
            self.slots.try_reserve(1).map_err(|_| oom())?;
            // Reserve the free-list entry now, so that `remove` never allocates.
            self.free
                .try_reserve(self.slots.len() + 1)
                .map_err(|_| oom())?;
            self.slots.push(Some(item));
            self.slots.len() - 1
        };
        u32::try_from(i + 1).map_err(|_| oom())
    }

    fn index(handle: u32) -> Option<usize> {
        (handle as usize).checked_sub(1)
    }

    pub(crate) fn get(&self, handle: u32) -> nodrift::Result<&T> {
        Self::index(handle)
            .and_then(|i| self.slots.get(i))
            .and_then(Option::as_ref)
            .ok_or_else(stale)
    }

    pub(crate) fn get_mut(&mut self, handle: u32) -> nodrift::Result<&mut T> {
        Self::index(handle)
            .and_then(|i| self.slots.get_mut(i))
            .and_then(Option::as_mut)
            .ok_or_else(stale)
    }

    /// Drops the object of `handle`; nothing for a handle already removed.
    pub(crate) fn remove(&mut self, handle: u32) {
        if let Some(i) = Self::index(handle)
            && let Some(slot) = self.slots.get_mut(i)
            && slot.take().is_some()
        {
            self.free.push(i);
        }
    }
}

fn stale() -> Error {
    Error::OutOfRange {
        arg: "this",
        expected: "an object that has not been freed",
    }
}
