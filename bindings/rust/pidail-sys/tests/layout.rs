//! Every public struct of pidail-sys has the C compiler's layout: size,
//! alignment, and each field's offset and size, as the struct_layout helper
//! (tests/bindings/struct_layout.c) prints them. A struct or field the helper
//! reports that this file does not check fails the test, and so does one
//! checked here that the helper does not know, so neither side can grow alone.
//! The Rust side is bindgen's, generated from the headers; the C side is the C
//! compiler's, on the machine that runs the test.
//!
//! The helper is the program named by PIDAIL_STRUCT_LAYOUT, or, without it,
//! compiled here from the repository's source with `cc` (or $CC).

use pidail_sys::*;
use std::collections::BTreeMap;
use std::mem::{align_of, size_of, MaybeUninit};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Size and alignment of a struct, and (offset, size) of each field by name.
#[derive(Debug, PartialEq)]
struct Layout {
    size: usize,
    align: usize,
    fields: BTreeMap<String, (usize, usize)>,
}

fn size_of_pointee<T>(_: *const T) -> usize {
    size_of::<T>()
}

/// The Rust layout of `$t`, listing its fields. The destructuring pattern
/// does not compile unless it names every field of the struct, so the list
/// cannot fall behind the struct it measures.
macro_rules! rust_layout {
    ($t:ident { $($f:ident),* $(,)? }) => {{
        #[allow(dead_code)]
        fn every_field_listed(v: $t) {
            let $t { $($f: _),* } = v;
        }
        let value = MaybeUninit::<$t>::uninit();
        let base = value.as_ptr();
        let mut fields = BTreeMap::new();
        $(
            // SAFETY: addr_of! computes the field's address without reading
            // or referencing the uninitialised value.
            let field = unsafe { std::ptr::addr_of!((*base).$f) };
            fields.insert(
                stringify!($f).to_string(),
                (field as usize - base as usize, size_of_pointee(field)),
            );
        )*
        (stringify!($t).to_string(), Layout { size: size_of::<$t>(), align: align_of::<$t>(), fields })
    }};
}

/// The layouts of the structs listed, by name.
macro_rules! rust_layouts {
    ($($t:ident { $($f:ident),* $(,)? }),* $(,)?) => {
        vec![$(rust_layout!($t { $($f),* })),*].into_iter().collect::<BTreeMap<String, Layout>>()
    };
}

/// Every struct of pidail-sys with every field: the list comes from the
/// generator (bindings/generate/emit_rust.py), which writes it beside the
/// bindings, so a struct the headers gain is measured without editing this file.
fn rust_layouts() -> BTreeMap<String, Layout> {
    include!("generated/structs.rs")
}

/// The repository root: this crate is bindings/rust/pidail-sys.
fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

/// The helper to run: $PIDAIL_STRUCT_LAYOUT, or one compiled now.
fn helper() -> PathBuf {
    if let Some(path) = std::env::var_os("PIDAIL_STRUCT_LAYOUT").filter(|p| !p.is_empty()) {
        return PathBuf::from(path);
    }
    let source = repository().join("tests/bindings/struct_layout.c");
    let include = repository().join("include");
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("struct_layout");
    let compiler = std::env::var_os("CC").unwrap_or_else(|| "cc".into());
    let status = Command::new(&compiler)
        .arg("-std=c99")
        .arg("-I")
        .arg(&include)
        .arg(&source)
        .arg("-o")
        .arg(&out)
        .status()
        .unwrap_or_else(|e| panic!("cannot run {:?} to compile {}: {}", compiler, source.display(), e));
    assert!(status.success(), "compiling {} failed ({})", source.display(), status);
    out
}

/// Parses the helper's "struct NAME SIZE ALIGN" and "field NAME FIELD OFFSET SIZE" lines.
fn c_layouts() -> BTreeMap<String, Layout> {
    let tool = helper();
    let output = Command::new(&tool).output().unwrap_or_else(|e| panic!("cannot run {}: {}", tool.display(), e));
    assert!(output.status.success(), "{} failed: {}", tool.display(), output.status);
    let text = String::from_utf8(output.stdout).expect("the helper prints ASCII");
    let mut layouts = BTreeMap::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let parts: Vec<&str> = line.split_whitespace().collect();
        let number = |i: usize| -> usize {
            parts.get(i).and_then(|p| p.parse().ok()).unwrap_or_else(|| panic!("malformed helper line: {}", line))
        };
        match parts[0] {
            "struct" => {
                layouts.insert(
                    parts[1].to_string(),
                    Layout { size: number(2), align: number(3), fields: BTreeMap::new() },
                );
            }
            "field" => {
                let layout: &mut Layout = layouts
                    .get_mut(parts[1])
                    .unwrap_or_else(|| panic!("field before its struct in the helper's output: {}", line));
                layout.fields.insert(parts[2].to_string(), (number(3), number(4)));
            }
            _ => panic!("unexpected helper line: {}", line),
        }
    }
    layouts
}

#[test]
fn every_struct_matches_the_c_layout() {
    let c = c_layouts();
    let rust = rust_layouts();
    assert!(c.len() >= 21, "the helper reported only {} structs", c.len());
    let mut problems = Vec::new();
    for (name, c_layout) in &c {
        let r = match rust.get(name) {
            Some(r) => r,
            None => {
                problems.push(format!("{}: in the C headers but not checked here (or missing from pidail-sys)", name));
                continue;
            }
        };
        if (r.size, r.align) != (c_layout.size, c_layout.align) {
            problems.push(format!(
                "{}: Rust size {} align {}, C size {} align {}",
                name, r.size, r.align, c_layout.size, c_layout.align
            ));
        }
        for (field, c_field) in &c_layout.fields {
            match r.fields.get(field) {
                None => problems.push(format!("{}.{}: a C field the Rust struct does not have", name, field)),
                Some(r_field) if r_field != c_field => problems.push(format!(
                    "{}.{}: Rust offset {} size {}, C offset {} size {}",
                    name, field, r_field.0, r_field.1, c_field.0, c_field.1
                )),
                Some(_) => {}
            }
        }
        for field in r.fields.keys().filter(|f| !c_layout.fields.contains_key(*f)) {
            problems.push(format!("{}.{}: a Rust field the C struct does not have", name, field));
        }
    }
    for name in rust.keys().filter(|n| !c.contains_key(*n)) {
        problems.push(format!("{}: checked here but unknown to the helper", name));
    }
    assert!(problems.is_empty(), "layout mismatches:\n  {}", problems.join("\n  "));
}

#[test]
fn c_bool_and_enums_have_the_sizes_the_bindings_assume() {
    // The helper's field sizes already cover these; this states the
    // assumptions the type aliases rest on.
    assert_eq!(size_of::<bool>(), 1);
    assert_eq!(size_of::<pidail_action_kind>(), 4);
    assert_eq!(size_of::<pidail_progress_fn>(), size_of::<*const u8>());
}

/// What a type implements, as a constant: an inherent associated constant,
/// which exists only where the bound holds, takes precedence over the trait's
/// default, which exists for every type.
struct Probe<T: ?Sized>(std::marker::PhantomData<T>);
trait Fallback {
    const SEND: bool = false;
    const SYNC: bool = false;
    const UNPIN: bool = false;
}
impl<T: ?Sized> Fallback for Probe<T> {}
#[allow(dead_code)]
impl<T: ?Sized + Send> Probe<T> {
    const SEND: bool = true;
}
#[allow(dead_code)]
impl<T: ?Sized + Sync> Probe<T> {
    const SYNC: bool = true;
}
#[allow(dead_code)]
impl<T: ?Sized + Unpin> Probe<T> {
    const UNPIN: bool = true;
}

// The probe itself tells a type that is all three.
const _: () = assert!(Probe::<u8>::SEND && Probe::<u8>::SYNC && Probe::<u8>::UNPIN);

/// (name, size, Send, Sync, Unpin) of each handle listed.
macro_rules! opaque_handles {
    ($($t:ident),* $(,)?) => {
        vec![$((stringify!($t), size_of::<$t>(), Probe::<$t>::SEND, Probe::<$t>::SYNC, Probe::<$t>::UNPIN)),*]
    };
}

#[test]
fn opaque_handles_are_only_ever_used_behind_pointers() {
    // The generator adds the markers bindgen 0.60 cannot: a handle's thread
    // rules are the C API's (base.h), which the safe crate states per type,
    // and the library may keep pointers into it, so Rust must not move it.
    let handles = include!("generated/handles.rs");
    assert!(handles.len() >= 6, "only {} handles listed", handles.len());
    for (name, size, send, sync, unpin) in handles {
        assert_eq!((size, send, sync, unpin), (0, false, false, false), "{}: (size, Send, Sync, Unpin)", name);
    }
}
