//! The system programs a command needs, checked before any work starts.
//!
//! The check and the installation live in one shell script,
//! `scripts/system-needs.sh`, which `./test.sh` and `.ci/run` run too; the
//! binary carries a copy of it, so an installed `aero-host` sets up a fresh
//! machine the same way. A missing program that cannot be installed stops
//! the command with one message naming each missing piece and the command
//! that installs it, instead of every case failing for the same reason.

use crate::mesh::gmsh::gmsh_available;
use std::io::Write;
use std::process::{Command, Stdio};

/// The shared script (see the module docs).
pub const SYSTEM_NEEDS_SCRIPT: &str = include_str!("../../../scripts/system-needs.sh");

/// Why the system is not ready.
#[derive(Debug, thiserror::Error)]
pub enum SystemNeedsError {
    /// The script said what is missing (its message went to stderr).
    #[error("missing system needs (listed above, with the command to install each); nothing was started")]
    Missing,
    /// The script could not be run at all.
    #[error("cannot run the system-needs check with bash: {0}")]
    Shell(String),
}

/// Makes sure gmsh runs, installing it when the machine allows (root and
/// Debian's archive); otherwise fails before any work.
///
/// A gmsh named by `STAB_GMSH` is the user's choice and is not probed here
/// (it may be a wrapper that only meshes); its failures are reported by the
/// mesher, which bounds its time and memory.
pub fn ensure_gmsh() -> Result<(), SystemNeedsError> {
    if std::env::var_os("STAB_GMSH").is_some() || gmsh_available() {
        return Ok(());
    }
    run_script("run")?;
    if gmsh_available() {
        Ok(())
    } else {
        Err(SystemNeedsError::Missing)
    }
}

/// Runs the embedded script for `purpose` (`run` or `test`), its messages
/// going to this process's stderr.
fn run_script(purpose: &str) -> Result<(), SystemNeedsError> {
    let mut child = Command::new("bash")
        .args(["-s", "--", purpose])
        .stdin(Stdio::piped())
        .stdout(Stdio::inherit())
        .stderr(Stdio::inherit())
        .spawn()
        .map_err(|e| SystemNeedsError::Shell(e.to_string()))?;
    if let Some(mut stdin) = child.stdin.take() {
        stdin
            .write_all(SYSTEM_NEEDS_SCRIPT.as_bytes())
            .map_err(|e| SystemNeedsError::Shell(e.to_string()))?;
    }
    let status = child
        .wait()
        .map_err(|e| SystemNeedsError::Shell(e.to_string()))?;
    if status.success() {
        Ok(())
    } else {
        Err(SystemNeedsError::Missing)
    }
}
