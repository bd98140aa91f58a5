//! Tells the linker where libpidail.so is.
//!
//! The library is looked for, in order:
//! 1. in the directory named by the `PIDAIL_LIB_DIR` environment variable;
//! 2. through the installed `pidail.pc`, by running `pkg-config --libs-only-L pidail`
//!    (so `PKG_CONFIG_PATH` finds an install under a non-standard prefix; `PKG_CONFIG`
//!    names another pkg-config program).
//!
//! If neither finds it the build stops with a message saying what to set. The
//! directory found is also written into the binaries as an rpath, so tests and
//! examples run without `LD_LIBRARY_PATH`, and handed to crates that depend on
//! this one as `DEP_PIDAIL_RPATH` (the `pidail` crate adds the same rpath to its
//! own tests and examples: a build script's link arguments only reach the
//! targets of its own package).

use std::env;
use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// File names the linker accepts for `-lpidail` as a shared library.
const LIBRARY_FILES: [&str; 3] = ["libpidail.so", "libpidail.dylib", "pidail.lib"];

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    for var in ["PIDAIL_LIB_DIR", "PKG_CONFIG", "PKG_CONFIG_PATH", "PKG_CONFIG_LIBDIR", "PKG_CONFIG_SYSROOT_DIR"] {
        println!("cargo:rerun-if-env-changed={}", var);
    }
    match library_dirs() {
        Ok(dirs) => emit(&dirs),
        Err(message) => {
            eprintln!("error: pidail-sys cannot find libpidail: {}", message);
            eprintln!(
                "help: set PIDAIL_LIB_DIR to the directory holding libpidail.so, or set PKG_CONFIG_PATH to \
                 the directory holding pidail.pc (PREFIX/lib/pkgconfig of an installed pidail)"
            );
            std::process::exit(1);
        }
    }
}

/// The directories to search: empty when pkg-config reports pidail in a
/// directory the linker searches anyway (it leaves system paths out).
fn library_dirs() -> Result<Vec<PathBuf>, String> {
    if let Some(dir) = env::var_os("PIDAIL_LIB_DIR").filter(|d| !d.is_empty()) {
        let dir = PathBuf::from(dir);
        if !holds_library(&dir) {
            return Err(format!("PIDAIL_LIB_DIR is {} but it holds no libpidail.so", dir.display()));
        }
        return Ok(vec![absolute(dir)]);
    }
    from_pkg_config()
}

fn from_pkg_config() -> Result<Vec<PathBuf>, String> {
    let program = env::var_os("PKG_CONFIG").unwrap_or_else(|| OsString::from("pkg-config"));
    let output = Command::new(&program)
        .args(["--libs-only-L", "pidail"])
        .output()
        .map_err(|e| format!("PIDAIL_LIB_DIR is not set and `{:?}` could not be run ({})", program, e))?;
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        return Err(format!(
            "PIDAIL_LIB_DIR is not set and `pkg-config --libs-only-L pidail` failed: {}",
            stderr.trim()
        ));
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    Ok(stdout
        .split_whitespace()
        .filter_map(|flag| flag.strip_prefix("-L"))
        .map(|dir| absolute(PathBuf::from(dir)))
        .collect())
}

fn holds_library(dir: &Path) -> bool {
    LIBRARY_FILES.iter().any(|name| dir.join(name).exists())
}

/// The canonical path when there is one: pidail.pc is relocatable and reports
/// `PREFIX/lib/pkgconfig/../../lib`, which makes a poor rpath.
fn absolute(dir: PathBuf) -> PathBuf {
    std::fs::canonicalize(&dir).unwrap_or(dir)
}

fn emit(dirs: &[PathBuf]) {
    let rpath = env::var("CARGO_CFG_TARGET_OS").map(|os| os != "windows").unwrap_or(false);
    for dir in dirs {
        println!("cargo:rustc-link-search=native={}", dir.display());
        if rpath {
            println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
        }
    }
    println!("cargo:rustc-link-lib=dylib=pidail");
    if rpath && !dirs.is_empty() {
        let joined = env::join_paths(dirs).expect("library directories contain no path separator");
        println!("cargo:rpath={}", joined.to_string_lossy());
    }
}
