//! The C ABI, the only `unsafe` in the crate: one thin front end per FMI
//! version (`fmi2`, `fmi3`) over the version-neutral [`Instance`], and the
//! plumbing both share. Every function checks its pointers and the state
//! machine, runs the body under `catch_unwind` (a panic becomes Fatal and
//! poisons the instance), reports through the logger callback, and
//! delegates. The FMU states handed out live in one registry, so a state
//! pointer is only dereferenced once known to be live.
#![allow(non_snake_case, non_camel_case_types, clippy::missing_safety_doc)]

use super::calls::{Call, Version};
use super::instance::{refuse, Instance, Outcome, Status};
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub mod fmi2;
pub mod fmi3;
mod fmu_state;

pub use fmi2::*;

const OK: c_int = Status::Ok as c_int;
const ERROR: c_int = Status::Error as c_int;
const FATAL: c_int = Status::Fatal as c_int;
/// Tags our heap objects so that a foreign or stale pointer is refused.
const INSTANCE_TAG: u64 = 0x5441_494c_424f_4f4d; // "TAILBOOM"

/// What an fmi2Component or fmi3Instance points to.
struct Component {
    tag: u64,
    instance: Instance,
}

/// A new component for the master, owning `instance`.
fn new_component(instance: Instance) -> *mut c_void {
    Box::into_raw(Box::new(Component { tag: INSTANCE_TAG, instance })) as *mut c_void
}

/// Frees component `c` (checked live by [`guarded`]) and the states it made.
unsafe fn free_component(c: *mut c_void) {
    fmu_state::free_states_of(c);
    // SAFETY: the caller's `guarded` call verified this is a live Component of ours.
    let mut component = unsafe { Box::from_raw(c as *mut Component) };
    component.tag = 0; // a second free is refused by the tag check
    drop(component);
}

/// A C string for the logger: interior NULs become '?'.
fn c_text(s: &str) -> CString {
    CString::new(s.replace('\0', "?")).expect("NULs replaced")
}

/// Runs `body` on the instance behind `c` if `call` is legal now, logging
/// a refusal under the call's name in `version`.
fn guarded(c: *mut c_void, version: Version, call: Call, body: impl FnOnce(&mut Instance) -> Outcome) -> c_int {
    guarded_as(c, version, call, None, body)
}

/// [`guarded`], logging under `name` where one Call serves several C
/// functions (FMI 3.0's integer types, its clock functions).
#[inline(always)]
fn guarded_as(
    c: *mut c_void,
    version: Version,
    call: Call,
    name: Option<&str>,
    body: impl FnOnce(&mut Instance) -> Outcome,
) -> c_int {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-null component is one we returned from an instantiate
    // function (the FMI contract); the tag check refuses most stale or foreign pointers.
    let component = unsafe { &mut *(c as *mut Component) };
    if component.tag != INSTANCE_TAG {
        return ERROR;
    }
    let inst = &mut component.instance;
    if inst.version() != version || !call.allows(inst.phase()) {
        return refused_call(inst, version, call, name);
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(())) => OK,
        failed => report(inst, version, call, name, failed),
    }
}

/// The name of `call` in `version`, or `name` where one Call serves several
/// C functions: formatted only for a log line, which costs more than a step.
fn call_name(version: Version, call: Call, name: Option<&str>) -> String {
    name.map_or_else(|| call.name(version), str::to_string)
}

/// A call made with the other version's instance, or in a phase that forbids it.
#[cold]
#[inline(never)]
fn refused_call(inst: &mut Instance, version: Version, call: Call, name: Option<&str>) -> c_int {
    let name = call_name(version, call, name);
    if inst.version() != version {
        inst.log(Status::Error, &format!("{name}: the instance was made by the other FMI version's functions"));
    } else {
        inst.log(Status::Error, &format!("{name} is not allowed in {}", inst.phase().name()));
    }
    ERROR
}

/// Logs a refusal, or a panic (which poisons the instance), and gives its status.
#[cold]
#[inline(never)]
fn report(
    inst: &mut Instance,
    version: Version,
    call: Call,
    name: Option<&str>,
    failed: std::thread::Result<Outcome>,
) -> c_int {
    let name = call_name(version, call, name);
    match failed {
        Ok(Ok(())) => OK,
        Ok(Err(refusal)) => {
            inst.log(refusal.status, &format!("{name}: {}", refusal.message));
            refusal.status as c_int
        }
        Err(panic) => {
            let what =
                panic.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| panic.downcast_ref::<String>().cloned());
            inst.poison();
            inst.log(
                Status::Fatal,
                &format!("{name}: internal failure ({}); instance unusable", what.unwrap_or_default()),
            );
            FATAL
        }
    }
}

/// SetDebugLogging, alike in both versions.
unsafe fn set_debug_logging(
    c: *mut c_void,
    version: Version,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> c_int {
    guarded(c, version, Call::SetDebugLogging, |inst| {
        // SAFETY: FMI passes `n` category strings.
        let list = unsafe { slice(categories, n, "categories") }?;
        let mut names = Vec::with_capacity(n);
        for &p in list {
            if p.is_null() {
                return refuse("a category is NULL");
            }
            // SAFETY: NUL-terminated, checked non-null.
            names.push(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        }
        inst.set_debug_logging(on, &names.iter().map(String::as_str).collect::<Vec<_>>())
    })
}

/// `n` elements at `p`, or a refusal naming `what` when `p` is NULL with n > 0.
unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        refuse(format!("{what} is NULL with {n} elements"))
    } else {
        // SAFETY: the caller guarantees `n` readable elements at non-null `p`.
        Ok(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// The String values a SetString passes, each checked: not NULL, and UTF-8.
unsafe fn texts(values: &[*const c_char], what: &str) -> Outcome<Vec<super::variables::Value>> {
    let text = |(i, p): (usize, &*const c_char)| {
        if p.is_null() {
            return refuse(format!("{what}[{i}] is NULL"));
        }
        // SAFETY: FMI strings are NUL-terminated; checked non-null.
        match unsafe { CStr::from_ptr(*p) }.to_str() {
            Ok(s) => Ok(super::variables::Value::String(s.into())),
            Err(_) => refuse(format!("{what}[{i}] is not UTF-8 text")),
        }
    };
    values.iter().enumerate().map(text).collect()
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        refuse(format!("{what} is NULL with {n} elements"))
    } else {
        // SAFETY: the caller guarantees `n` writable elements at non-null `p`.
        Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}
