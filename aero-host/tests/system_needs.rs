//! A machine without gmsh (issue #20): the shared system-needs script and the
//! main command stop before any work with one message that names the
//! missing package and the command installing it. The machine is simulated
//! by a PATH holding only the basic tools (no gmsh, no apt-get) and
//! STAB_NO_INSTALL=1, so nothing is installed on the machine running the
//! test. Reference: the script's documented contract (scripts/system-needs.sh).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A directory of symlinks to the tools the script and aero-host need,
/// without gmsh.
fn bare_path(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("stab-bare-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for tool in ["bash", "id", "sort", "printf", "grep", "cat", "env"] {
        let found = ["/usr/bin", "/bin"]
            .iter()
            .map(|d| Path::new(d).join(tool))
            .find(|p| p.exists())
            .unwrap_or_else(|| panic!("{tool} not found"));
        std::os::unix::fs::symlink(found, dir.join(tool)).unwrap();
    }
    dir
}

fn script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/system-needs.sh")
}

#[test]
fn script_names_the_missing_package_and_its_install_command() {
    let path = bare_path("script");
    let out = Command::new(path.join("bash"))
        .arg(script())
        .arg("run")
        .env_clear()
        .env("PATH", &path)
        .env("STAB_NO_INSTALL", "1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("gmsh (Debian package): sudo apt-get install gmsh"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(path);
}

#[test]
fn sweep_stops_before_any_case_without_gmsh() {
    let path = bare_path("sweep");
    let out_dir = std::env::temp_dir().join(format!("stab-nogmsh-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out_dir);
    let out = Command::new(env!("CARGO_BIN_EXE_aero-host"))
        .args(["sweep", "--quiet", "--out"])
        .arg(&out_dir)
        .env_clear()
        .env("PATH", &path)
        .env("STAB_NO_INSTALL", "1")
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{stderr}");
    assert!(stderr.contains("sudo apt-get install gmsh"), "{stderr}");
    assert!(stderr.contains("nothing was started"), "{stderr}");
    assert!(!stderr.contains("FAILED"), "{stderr}");
    // No case was attempted: no failure log, no case entry.
    for sub in ["cache/failed", "cache/cases"] {
        let entries = std::fs::read_dir(out_dir.join(sub))
            .map(|d| d.count())
            .unwrap_or(0);
        assert_eq!(entries, 0, "{sub}");
    }
    let _ = std::fs::remove_dir_all(path);
    let _ = std::fs::remove_dir_all(out_dir);
}
