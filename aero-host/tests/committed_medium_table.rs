//! The committed production (medium-mesh) HORUS-2B table against the
//! committed case entries it was assembled from.
//!
//! Reference: the committed files themselves. The sweep, seeded with
//! `tables/horus-2b-thesis-medium-cases`, must compute nothing and assemble
//! a table whose every stored node equals the committed table's bit for bit,
//! and the plan's case time must equal the committed provenance's
//! `case_time_s` (a sum of the same stored wall times; tolerance 1e-9 s).
//! The plan is the built-in one as it stands (rate cases, flux and limiter
//! settings included) and only entries of today's chain are reused, so the
//! committed table is what the current code would assemble.
//! A change in the chain's key material, the derivative assembly or the
//! table writer that the committed table does not reflect fails here.

use aero_host::exports::{grid_nodes, grids, rate_nodes};
use aero_host::mesh::job::MeshLevel;
use aero_host::pipeline::{run_job, JobOptions};
use aero_host::plan::{Plan, BUILTIN_HORUS_PLAN};
use stab_core::table::Table;
use std::path::{Path, PathBuf};

fn tables_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tables")
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn committed_medium_table_is_reassembled_from_its_cases() {
    let mut plan = Plan::builtin_horus().unwrap();
    plan.mesh.level = MeshLevel::Medium;
    let out = std::env::temp_dir().join(format!("stab-medium-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let report = run_job(
        &plan,
        BUILTIN_HORUS_PLAN,
        &JobOptions {
            out_dir: out.clone(),
            jobs: 1,
            seed_caches: vec![tables_dir().join("horus-2b-thesis-medium-cases")],
            reuse_older_code: false,
            show_progress: false,
            executor: Default::default(),
        },
    )
    .unwrap();
    assert_eq!(report.counts.computed, 0, "every case is a committed one");
    assert_eq!(report.counts.failed, 0);
    assert_eq!(report.counts.reused, plan.cases().len());

    let fresh_bytes = read(&report.table_path);
    let committed_bytes = read(&tables_dir().join("horus-2b-thesis-medium.stab"));
    let fresh = Table::parse(&fresh_bytes).unwrap();
    let committed = Table::parse(&committed_bytes).unwrap();
    let fresh_grids = grids(&fresh);
    let committed_grids = grids(&committed);
    assert_eq!(
        fresh_grids.iter().map(|(id, _)| *id).collect::<Vec<_>>(),
        committed_grids
            .iter()
            .map(|(id, _)| *id)
            .collect::<Vec<_>>()
    );
    let mut compared = 0;
    for (grid, _) in &committed_grids {
        let expected = grid_nodes(&committed, *grid).unwrap();
        let actual = grid_nodes(&fresh, *grid).unwrap();
        assert_eq!(actual.len(), expected.len(), "{grid:?} node count");
        for (a, e) in actual.iter().zip(&expected) {
            assert_eq!(a, e, "{grid:?} node {:?}", e.indices);
            compared += usize::from(e.values.is_some());
        }
    }
    assert!(compared > 0, "the committed table holds valid nodes");

    let (committed_rate_axes, committed_rates) = rate_nodes(&committed)
        .unwrap()
        .expect("the committed medium table has a rate grid");
    let (fresh_rate_axes, fresh_rates) = rate_nodes(&fresh)
        .unwrap()
        .expect("the reassembled table has a rate grid");
    assert_eq!(fresh_rate_axes, committed_rate_axes, "rate-grid axes");
    assert_eq!(fresh_rates, committed_rates, "rate-grid nodes");
    assert!(
        committed_rates.iter().any(|node| node.values.is_some()),
        "the committed rate grid holds valid nodes"
    );

    let provenance: serde_json::Value = serde_json::from_slice(&read(
        &tables_dir().join("horus-2b-thesis-medium.provenance.json"),
    ))
    .unwrap();
    let committed_case_seconds = provenance["case_time_s"].as_f64().unwrap();
    assert!(
        (report.case_seconds - committed_case_seconds).abs() < 1e-9,
        "case time {} s against committed {} s",
        report.case_seconds,
        committed_case_seconds
    );
    let _ = std::fs::remove_dir_all(&out);
}
