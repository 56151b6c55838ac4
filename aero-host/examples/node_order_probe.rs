//! How much the Euler residual's speed depends on the order of the mesh
//! nodes (issue #17, docs/euler.md "Speed"): reads a gmsh volume mesh
//! (`aero-host mesh --out DIR` writes `DIR/mesh.msh`), and times the
//! second-order residual (Roe + HLLE, Venkatakrishnan) on the nodes in
//! gmsh's order, in reverse Cuthill-McKee order and in a shuffled order.
//!
//! The three orders hold the same mesh, so the residual sums agree to
//! round-off (printed); only the memory traffic of the edge loop differs.
//! The solver takes the reverse Cuthill-McKee order with `[solver]
//! node_order = "reverse_cuthill_mckee"` (`aero_host::mesh::ordering`).
//!
//! `cargo run --release -p aero-host --example node_order_probe -- DIR/mesh.msh [repetitions]`
//! (`RAYON_NUM_THREADS` sets the threads).

use aero_host::euler::dual::DualMesh;
use aero_host::euler::gas::{Gas, Primitive};
use aero_host::euler::gradient::Limiter;
use aero_host::euler::residual::{Accuracy, Discretisation};
use aero_host::euler::FluxScheme;
use aero_host::mesh::gmsh::read_volume_msh;
use aero_host::mesh::ordering::{reverse_cuthill_mckee, shuffled};
use aero_host::mesh::types::VolumeMesh;
use anyhow::{Context, Result};
use std::path::Path;
use std::time::Instant;

/// A smooth, non-uniform supersonic state, so that the limiter and the
/// flux do real work (a uniform field would make every difference zero).
fn test_state(dual: &DualMesh) -> Vec<Primitive> {
    dual.nodes
        .iter()
        .map(|x| {
            [
                1.0 + 0.01 * x[0].sin(),
                1.2,
                0.05 + 0.01 * x[1].cos(),
                0.1,
                1.0 / 1.4 + 0.01 * x[2].sin(),
            ]
        })
        .collect()
}

fn time_residual(label: &str, mesh: &VolumeMesh, repetitions: usize) -> Result<()> {
    let dual = &DualMesh::new(mesh).context("dual mesh")?;
    let prim = test_state(dual);
    let free = [1.0, 1.2, 0.05, 0.1, 1.0 / 1.4];
    let mut discretisation = Discretisation::new(
        dual,
        Gas { gamma: 1.4 },
        FluxScheme::RoeHlle { entropy_fix: 0.1 },
        Limiter::Venkatakrishnan { k: 0.05 },
        free,
        1.2,
    );
    let n = dual.node_count();
    let mut residual = vec![[0.0; 5]; n];
    let mut spectral = vec![0.0; n];
    discretisation.evaluate(&prim, Accuracy::SecondOrder, &mut residual, &mut spectral);
    let start = Instant::now();
    for _ in 0..repetitions {
        discretisation.evaluate(&prim, Accuracy::SecondOrder, &mut residual, &mut spectral);
    }
    let seconds = start.elapsed().as_secs_f64() / repetitions as f64;
    let spread = mesh.mean_edge_span();
    let mass_sum: f64 = residual.iter().map(|r| r[0].abs()).sum();
    println!(
        "{label:>14}: {n} nodes, {} edges, mean |a - b| {spread:.0}, residual {:.2} ms ({:.3} us per node), sum |R_rho| {mass_sum:.12e}",
        dual.edges.len(),
        seconds * 1e3,
        seconds * 1e6 / n as f64
    );
    Ok(())
}

fn main() -> Result<()> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .context("usage: node_order_probe MESH.msh [repetitions]")?;
    let repetitions: usize = match args.next() {
        Some(text) => text.parse().context("repetitions: a positive integer")?,
        None => 40,
    };
    let bytes = std::fs::read(&path).with_context(|| format!("reading {path}"))?;
    let mesh = read_volume_msh(&bytes, Path::new(&path))?;
    time_residual("gmsh order", &mesh, repetitions)?;
    time_residual(
        "reverse CM",
        &mesh.renumbered(&reverse_cuthill_mckee(&mesh)),
        repetitions,
    )?;
    time_residual(
        "shuffled",
        &mesh.renumbered(&shuffled(mesh.nodes.len())),
        repetitions,
    )?;
    Ok(())
}
