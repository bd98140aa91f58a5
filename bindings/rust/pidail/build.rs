//! Gives this crate's tests and examples the rpath to libpidail.so that
//! pidail-sys found.
//!
//! pidail-sys's build script writes the rpath into its own test binaries, but
//! a build script's link arguments only reach the targets of its own package;
//! the directory comes here as `DEP_PIDAIL_RPATH` (from `links = "pidail"`).
//! Programs that depend on this crate add the same argument in their own
//! build script, or set `LD_LIBRARY_PATH`, or use an install in a directory
//! the dynamic loader searches.

use std::env;

fn main() {
    println!("cargo:rerun-if-env-changed=DEP_PIDAIL_RPATH");
    if let Some(dirs) = env::var_os("DEP_PIDAIL_RPATH") {
        for dir in env::split_paths(&dirs) {
            println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir.display());
        }
    }
}
