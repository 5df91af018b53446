//! Where the OpenLimbTT shapes are, for the tests and tools that use them.
//!
//! Looked for, in order: `$TOMOLIMB_OPENLIMB` (a folder holding
//! `version-2025-04/`), `shared/data/openlimb` beside the repository (where
//! CI puts the shared data: `../shared/data` from the repository root), and
//! `/work/shared/data/openlimb` (the workplace's own copy, which a worktree
//! elsewhere also sees). Missing data is a skip with a note on a developer's
//! machine and a failure under `CI=true`, so a test cannot pass in CI by
//! never running.

use std::path::PathBuf;

/// The meshes the tests use.
pub const VERSION: &str = "version-2025-04";

/// Candidate data folders, in the order they are tried.
pub fn candidates() -> Vec<PathBuf> {
    let mut c = Vec::new();
    if let Some(d) = std::env::var_os("TOMOLIMB_OPENLIMB") {
        c.push(PathBuf::from(d));
    }
    // CARGO_MANIFEST_DIR is wasm-core/testkit: the repository root is two up.
    c.push(PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/openlimb")));
    c.push(PathBuf::from("/work/shared/data/openlimb"));
    c
}

/// The OpenLimbTT data folder (holding `version-2025-04/` and the licence), if any.
pub fn dir() -> Option<PathBuf> {
    candidates().into_iter().find(|d| d.join(VERSION).is_dir())
}

/// Whether this run must not skip missing data.
pub fn required() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// `version-2025-04/<name>` for a test: None (with a note) when the data
/// is absent on a developer's machine; a panic naming where it was looked
/// for when it is absent under `CI=true`.
pub fn mesh_file(name: &str) -> Option<PathBuf> {
    if let Some(p) = dir().map(|d| d.join(VERSION).join(name)).filter(|p| p.is_file()) {
        return Some(p);
    }
    let looked: Vec<String> = candidates().iter().map(|d| d.join(VERSION).join(name).display().to_string()).collect();
    if required() {
        panic!("OpenLimbTT {name} not found (looked in {}); CI must run the OpenLimb tests", looked.join(", "));
    }
    eprintln!("note: OpenLimbTT {name} not found (looked in {}); skipping this test", looked.join(", "));
    None
}
