//! pidail-sys declares exactly what the library it links exports.
//!
//! The declarations are bindgen's, generated from the headers, and
//! `generate.py --check` (a ctest) proves the committed file is what the
//! headers give today. What is left to pin is the other side: every
//! `pidail_*` function the loaded libpidail.so exports (`nm -D
//! --defined-only`) is declared here, and every function declared here is
//! exported, so a header and a library that drift apart fail this test
//! instead of a user's link or `dlsym`. The constants that the generator takes
//! from the C compiler rather than from bindgen are checked against the
//! library too.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The file this process loaded libpidail from, as the dynamic loader reports
/// it: the library the test links, whichever way build.rs found it.
fn loaded_library() -> PathBuf {
    // SAFETY: no arguments, no preconditions; the call makes sure the library
    // is loaded (not dropped as unneeded) before the maps are read.
    let abi = unsafe { pidail_sys::pidail_abi_version() };
    assert!(abi > 0);
    let maps = fs::read_to_string("/proc/self/maps").expect("the test reads /proc/self/maps (Linux)");
    maps.lines()
        .filter_map(|line| line.split_whitespace().nth(5))
        .find(|path| Path::new(path).file_name().map_or(false, |n| n.to_string_lossy().starts_with("libpidail.so")))
        .map(PathBuf::from)
        .unwrap_or_else(|| panic!("no libpidail.so among this process's mappings:\n{}", maps))
}

/// The `pidail_*` functions a shared library exports.
fn exported_functions(library: &Path) -> BTreeSet<String> {
    let output = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(library)
        .output()
        .unwrap_or_else(|e| panic!("cannot run nm (binutils) on {}: {}", library.display(), e));
    assert!(output.status.success(), "nm -D {} failed: {}", library.display(), String::from_utf8_lossy(&output.stderr));
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| match line.split_whitespace().collect::<Vec<_>>()[..] {
            [_, "T", name] if name.starts_with("pidail_") => Some(name.to_string()),
            _ => None,
        })
        .collect()
}

/// The functions src/bindings.rs declares: each as `pub fn pidail_name(` on a
/// line of its own, as the generator writes them.
fn declared_functions() -> BTreeSet<String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/bindings.rs");
    let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("cannot read {}: {}", path.display(), e));
    text.lines()
        .filter_map(|line| line.trim_start().strip_prefix("pub fn "))
        .filter_map(|rest| rest.split('(').next())
        .map(str::to_string)
        .collect()
}

#[test]
fn every_exported_function_is_declared_and_every_declared_one_exported() {
    let library = loaded_library();
    let exported = exported_functions(&library);
    let declared = declared_functions();
    // A parse that lost most names would pass the comparison vacuously.
    assert!(exported.len() >= 80, "{} exports only {} pidail_ functions", library.display(), exported.len());
    assert!(declared.len() >= 80, "src/bindings.rs declares only {} functions", declared.len());
    let mut problems: Vec<String> = exported
        .difference(&declared)
        .map(|name| format!("{}: exported by {} but not declared in pidail-sys", name, library.display()))
        .collect();
    problems.extend(
        declared.difference(&exported).map(|name| format!("{}: declared in pidail-sys but not exported", name)),
    );
    assert!(problems.is_empty(), "declaration mismatches:\n  {}", problems.join("\n  "));
}

#[test]
fn version_constants_match_the_library() {
    // SAFETY: no arguments, no preconditions; the string is static.
    let (abi, number, text) = unsafe {
        let text = std::ffi::CStr::from_ptr(pidail_sys::pidail_version_string());
        (pidail_sys::pidail_abi_version(), pidail_sys::pidail_version_number(), text.to_bytes_with_nul().to_vec())
    };
    assert_eq!(abi, pidail_sys::PIDAIL_ABI_VERSION);
    assert_eq!(number, pidail_sys::PIDAIL_VERSION_NUMBER);
    assert_eq!(text, pidail_sys::PIDAIL_VERSION_STRING);
    let (major, minor, patch) =
        (pidail_sys::PIDAIL_VERSION_MAJOR, pidail_sys::PIDAIL_VERSION_MINOR, pidail_sys::PIDAIL_VERSION_PATCH);
    assert_eq!(pidail_sys::PIDAIL_VERSION_NUMBER, major * 10000 + minor * 100 + patch);
    // version.h's rule, restated: the generator took this value from the C compiler.
    assert_eq!(pidail_sys::PIDAIL_ABI_VERSION, major * 65536 + if major == 0 { minor } else { 0 });
    // UINT64_MAX, which bindgen cannot evaluate.
    assert_eq!(pidail_sys::PIDAIL_SEED_NONE, u64::MAX);
}
