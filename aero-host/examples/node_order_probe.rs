//! How much the Euler residual's speed depends on the order of the mesh
//! nodes (issue #17, docs/euler.md "Speed"): reads a gmsh volume mesh
//! (`aero-host mesh --out DIR` writes `DIR/mesh.msh`), and times the
//! second-order residual (Roe + HLLE, Venkatakrishnan) on the nodes in
//! gmsh's order, in reverse Cuthill-McKee order and in a shuffled order.
//!
//! The three orders hold the same mesh, so the residual sums agree to
//! round-off (printed); only the memory traffic of the edge loop differs.
//! A measurement, not a solver option: the solver still takes gmsh's order.
//!
//! `cargo run --release -p aero-host --example node_order_probe -- DIR/mesh.msh [repetitions]`
//! (`RAYON_NUM_THREADS` sets the threads).

use aero_host::euler::dual::DualMesh;
use aero_host::euler::gas::{Gas, Primitive};
use aero_host::euler::gradient::Limiter;
use aero_host::euler::residual::{Accuracy, Discretisation};
use aero_host::euler::FluxScheme;
use aero_host::mesh::gmsh::read_volume_msh;
use aero_host::mesh::types::VolumeMesh;
use aero_host::montecarlo::SampleRng;
use anyhow::{Context, Result};
use std::collections::VecDeque;
use std::path::Path;
use std::time::Instant;

/// New index of every node in reverse Cuthill-McKee order: breadth-first
/// from a node of least degree, neighbours by increasing degree, reversed.
/// The adjacency is the dual mesh's (its edges).
fn reverse_cuthill_mckee(dual: &DualMesh) -> Vec<u32> {
    let n = dual.node_count();
    let degree = |v: u32| dual.neighbours_of(v as usize).len();
    let mut order = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut queue = VecDeque::new();
    let start = (0..n as u32).min_by_key(|&v| degree(v));
    for root in start.into_iter().chain(0..n as u32) {
        if std::mem::replace(&mut seen[root as usize], true) {
            continue;
        }
        queue.push_back(root);
        while let Some(v) = queue.pop_front() {
            order.push(v);
            let mut next: Vec<u32> = dual
                .neighbours_of(v as usize)
                .iter()
                .map(|nb| nb.node)
                .filter(|&w| !seen[w as usize])
                .collect();
            next.sort_by_key(|&w| degree(w));
            for w in next {
                seen[w as usize] = true;
                queue.push_back(w);
            }
        }
    }
    order.reverse();
    new_indices(&order)
}

/// New index of every node in a fixed pseudo-random order (a worst case).
fn shuffled(n: usize) -> Vec<u32> {
    let mut order: Vec<u32> = (0..n as u32).collect();
    let mut rng = SampleRng::for_sample(1, 0);
    for i in (1..n).rev() {
        order.swap(i, (rng.next_u64() % (i as u64 + 1)) as usize);
    }
    new_indices(&order)
}

/// Inverts "position -> old node" into "old node -> new index".
fn new_indices(order: &[u32]) -> Vec<u32> {
    let mut new_index = vec![0u32; order.len()];
    for (new, &old) in order.iter().enumerate() {
        new_index[old as usize] = new as u32;
    }
    new_index
}

fn renumbered(mesh: &VolumeMesh, new_index: &[u32]) -> VolumeMesh {
    let mut out = mesh.clone();
    for (old, &new) in new_index.iter().enumerate() {
        out.nodes[new as usize] = mesh.nodes[old];
    }
    let map = |v: u32| new_index[v as usize];
    for tet in &mut out.tetrahedra {
        *tet = tet.map(map);
    }
    for face in &mut out.boundary_faces {
        face.nodes = face.nodes.map(map);
    }
    out
}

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

fn time_residual(label: &str, dual: &DualMesh, repetitions: usize) -> Result<()> {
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
    let spread = dual
        .edges
        .iter()
        .map(|[a, b]| f64::from(b.abs_diff(*a)))
        .sum::<f64>()
        / dual.edges.len() as f64;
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
    let dual_of = |mesh: &VolumeMesh| DualMesh::new(mesh).context("dual mesh");
    let gmsh_dual = dual_of(&mesh)?;
    time_residual("gmsh order", &gmsh_dual, repetitions)?;
    let rcm = reverse_cuthill_mckee(&gmsh_dual);
    time_residual(
        "reverse CM",
        &dual_of(&renumbered(&mesh, &rcm))?,
        repetitions,
    )?;
    let random = shuffled(mesh.nodes.len());
    time_residual(
        "shuffled",
        &dual_of(&renumbered(&mesh, &random))?,
        repetitions,
    )?;
    Ok(())
}
