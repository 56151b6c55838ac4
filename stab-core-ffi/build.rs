//! Generates `include/stab_core.h` (workspace root) with cbindgen. The file
//! is only rewritten when its content changes, so an unchanged header keeps
//! its timestamp; CI checks that the committed header is current with
//! `git diff --exit-code include/`.

use std::path::PathBuf;

fn main() {
    let crate_dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default());
    println!("cargo:rerun-if-changed=src/lib.rs");
    println!("cargo:rerun-if-changed=cbindgen.toml");
    let config = match cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")) {
        Ok(config) => config,
        Err(e) => {
            println!("cargo:warning=cbindgen.toml: {e}");
            std::process::exit(1);
        }
    };
    let header = crate_dir.join("..").join("include").join("stab_core.h");
    match cbindgen::generate_with_config(&crate_dir, config) {
        Ok(bindings) => {
            // write_to_file skips the write when the content is unchanged.
            bindings.write_to_file(&header);
        }
        Err(e) => {
            println!("cargo:warning=cbindgen failed: {e}");
            std::process::exit(1);
        }
    }
}
