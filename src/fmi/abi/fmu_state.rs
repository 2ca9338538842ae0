//! FMU states, alike in both versions: the registry of the states handed
//! out, and the get, set, free and (de)serialize calls over it.

use super::{guarded, slice, slice_mut};
use crate::fmi::calls::{Call, Version};
use crate::fmi::instance::{refuse, Outcome};
use crate::fmi::snapshot::Snapshot;
use std::collections::BTreeMap;
use std::ffi::{c_int, c_void};
use std::sync::{Mutex, MutexGuard};

/// The FMU states handed out, each with the component that made it: a state
/// pointer is only dereferenced once found here, and only under the lock (a
/// state may be restored into any instance of this FMU, from any thread).
/// Freeing an instance frees the states it made.
static STATES: Mutex<BTreeMap<usize, usize>> = Mutex::new(BTreeMap::new());

fn states() -> MutexGuard<'static, BTreeMap<usize, usize>> {
    STATES.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// A new state made by `owner`.
fn add_state(owner: *mut c_void, snapshot: Snapshot) -> *mut c_void {
    let p = Box::into_raw(Box::new(snapshot));
    states().insert(p as usize, owner as usize);
    p as *mut c_void
}

/// Runs `f` on the live state `p`, holding the registry lock.
fn with_state<R>(p: *mut c_void, f: impl FnOnce(&mut Snapshot) -> Outcome<R>) -> Outcome<R> {
    let registry = states();
    if p.is_null() {
        return refuse("FMU state is NULL");
    }
    if !registry.contains_key(&(p as usize)) {
        return refuse(format!("{p:?} is not a live FMU state of this FMU"));
    }
    // SAFETY: registered by `add_state`, not yet freed, and the lock is held.
    f(unsafe { &mut *(p as *mut Snapshot) })
}

fn free_state(p: *mut c_void) -> Outcome {
    if states().remove(&(p as usize)).is_none() {
        return refuse(format!("{p:?} is not a live FMU state of this FMU"));
    }
    // SAFETY: allocated by `add_state`, now unregistered: freed exactly once.
    drop(unsafe { Box::from_raw(p as *mut Snapshot) });
    Ok(())
}

/// Frees the states `owner` made and the master did not free.
pub(super) fn free_states_of(owner: *mut c_void) {
    let mut registry = states();
    let owned: Vec<usize> = registry.iter().filter(|(_, o)| **o == owner as usize).map(|(p, _)| *p).collect();
    for p in owned {
        registry.remove(&p);
        // SAFETY: allocated by `add_state`, now unregistered.
        drop(unsafe { Box::from_raw(p as *mut Snapshot) });
    }
}

/// GetFMUState: a new state in `*slot` when it is NULL, else overwrites it.
pub(super) unsafe fn get(c: *mut c_void, version: Version, slot: *mut *mut c_void) -> c_int {
    guarded(c, version, Call::GetFmuState, |inst| {
        // SAFETY: NULL is checked; the master owns the slot.
        let Some(slot) = (unsafe { slot.as_mut() }) else { return refuse("FMUstate argument is NULL") };
        if slot.is_null() {
            *slot = add_state(c, inst.snapshot());
            Ok(())
        } else {
            with_state(*slot, |s| Ok(*s = inst.snapshot()))
        }
    })
}

pub(super) unsafe fn set(c: *mut c_void, version: Version, state: *mut c_void) -> c_int {
    guarded(c, version, Call::SetFmuState, |inst| with_state(state, |s| inst.restore(s)))
}

pub(super) unsafe fn free(c: *mut c_void, version: Version, slot: *mut *mut c_void) -> c_int {
    guarded(c, version, Call::FreeFmuState, |_| {
        // SAFETY: NULL is checked; the master owns the slot.
        match unsafe { slot.as_mut() } {
            Some(slot) if !slot.is_null() => {
                free_state(*slot)?;
                *slot = std::ptr::null_mut();
                Ok(())
            }
            _ => Ok(()), // freeing nothing is allowed
        }
    })
}

pub(super) unsafe fn size(c: *mut c_void, version: Version, state: *mut c_void, size: *mut usize) -> c_int {
    guarded(c, version, Call::SerializedFmuStateSize, |inst| {
        let bytes = with_state(state, |s| Ok(s.to_bytes(inst.model())))?;
        // SAFETY: NULL is checked.
        match unsafe { size.as_mut() } {
            Some(s) => Ok(*s = bytes.len()),
            None => refuse("size is NULL"),
        }
    })
}

pub(super) unsafe fn serialize(
    c: *mut c_void,
    version: Version,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> c_int {
    guarded(c, version, Call::SerializeFmuState, |inst| {
        let bytes = with_state(state, |s| Ok(s.to_bytes(inst.model())))?;
        if size < bytes.len() {
            return refuse(format!("buffer of {size} bytes is too small for the {}-byte state", bytes.len()));
        }
        // SAFETY: the master provides `size` writable bytes.
        let out = unsafe { slice_mut(out, size, "serializedState") }?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(())
    })
}

pub(super) unsafe fn deserialize(
    c: *mut c_void,
    version: Version,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> c_int {
    guarded(c, version, Call::DeserializeFmuState, |inst| {
        // SAFETY: the master provides `size` readable bytes.
        let bytes = unsafe { slice(bytes, size, "serializedState") }?;
        // SAFETY: NULL is checked; the master owns the slot.
        let Some(slot) = (unsafe { slot.as_mut() }) else { return refuse("FMUstate argument is NULL") };
        let snapshot = Snapshot::from_bytes(bytes, inst.model()).or_else(refuse)?;
        if with_state(*slot, |existing| Ok(*existing = snapshot.clone())).is_err() {
            *slot = add_state(c, snapshot);
        }
        Ok(())
    })
}
