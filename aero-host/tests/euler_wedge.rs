//! Planar oblique shock on a 2-D wedge (slab between symmetry planes).
//! Reference: exact oblique-shock relations (aero_host::exact, checked
//! against verification-cases.md: M = 2, 10 deg -> 39.3139 deg, 1.70658;
//! M = 2, 15 deg -> 45.3436 deg, 2.19465; M = 5, 15 deg -> 24.3217 deg,
//! 4.78083).

mod euler_common;
use aero_host::euler::EulerSettings;
use aero_host::exact;
use aero_host::mesh::structured::WedgeSlab;
use euler_common::*;

struct WedgeResult {
    shock_angle_deg: f64,
    pressure_ratio: f64,
}

fn wedge(nx: usize, nz: usize, settings: &EulerSettings) -> WedgeResult {
    wedge_case(2.0, 10.0, nx, nz, settings)
}

fn wedge_case(
    mach: f64,
    wedge_angle_deg: f64,
    nx: usize,
    nz: usize,
    settings: &EulerSettings,
) -> WedgeResult {
    let geometry = WedgeSlab {
        wedge_angle: wedge_angle_deg.to_radians(),
        upstream_length: 0.3,
        ramp_length: 1.0,
        height: 1.2,
        thickness: 0.02,
        nx,
        nz,
    };
    let mesh = geometry.mesh().unwrap();
    let fs = freestream(mach);
    let solution = run(&mesh, &fs, settings);
    let p_inf = fs.pressure;
    let exact = exact::oblique_shock(mach, wedge_angle_deg.to_radians(), GAMMA).unwrap();
    // Node numbering of the block: i + nx * (j + 2 k); use the j = 0 plane.
    let id = |i: usize, k: usize| i + nx * (2 * k);
    let p_mid = 0.5 * (1.0 + exact.pressure_ratio);
    let mut crossings = Vec::new();
    for i in 0..nx {
        let x = mesh.nodes[id(i, 0)][0];
        if !(0.3..=0.95).contains(&x) {
            continue;
        }
        // Scan down from the top: the first crossing of the mid pressure.
        for k in (1..nz).rev() {
            let (a, b) = (id(i, k), id(i, k - 1));
            let (pa, pb) = (solution.pressure[a] / p_inf, solution.pressure[b] / p_inf);
            if pa < p_mid && pb >= p_mid {
                let t = (p_mid - pa) / (pb - pa);
                let z = mesh.nodes[a][2] + t * (mesh.nodes[b][2] - mesh.nodes[a][2]);
                crossings.push((x, z));
                break;
            }
        }
    }
    let n = crossings.len() as f64;
    let (mx, mz) = crossings
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, z)| (a + x / n, b + z / n));
    let (sxz, sxx) = crossings.iter().fold((0.0, 0.0), |(a, b), (x, z)| {
        (a + (x - mx) * (z - mz), b + (x - mx) * (x - mx))
    });
    let shock_angle_deg = (sxz / sxx).atan().to_degrees();
    let wall: Vec<f64> = (0..nx)
        .filter(|&i| (0.3..=0.9).contains(&mesh.nodes[id(i, 0)][0]))
        .map(|i| solution.pressure[id(i, 0)] / p_inf)
        .collect();
    let pressure_ratio = wall.iter().sum::<f64>() / wall.len() as f64;
    WedgeResult {
        shock_angle_deg,
        pressure_ratio,
    }
}

#[test]
fn wedge_mach2_10deg_shock_angle_and_pressure() {
    let result = wedge(66, 49, &EulerSettings::default());
    let exact = exact::oblique_shock(2.0, 10f64.to_radians(), GAMMA).unwrap();
    let beta = exact.shock_angle.to_degrees();
    eprintln!(
        "wedge: shock {:.4} deg (exact {beta:.4}), p2/p1 {:.5} (exact {:.5})",
        result.shock_angle_deg, result.pressure_ratio, exact.pressure_ratio
    );
    // Tolerance 1 % (issue 4) on both.
    assert!((result.shock_angle_deg - beta).abs() / beta < 0.01);
    assert!((result.pressure_ratio - exact.pressure_ratio).abs() / exact.pressure_ratio < 0.01);
}

#[test]
fn wedge_spot_cases_shock_angle_and_pressure() {
    // At M5 the shock lies 9.3 deg off the ramp, so the shock layer is a few
    // cells thick on the 66 x 49 slab (measured there: p2/p1 -2.7 %, shock
    // -0.9 %); that case runs on the slab refined twice in each direction.
    for (mach, wedge_angle_deg, nx, nz) in [(2.0, 15.0, 66, 49), (5.0, 15.0, 131, 97)] {
        let result = wedge_case(mach, wedge_angle_deg, nx, nz, &EulerSettings::default());
        let exact = exact::oblique_shock(mach, wedge_angle_deg.to_radians(), GAMMA).unwrap();
        let beta = exact.shock_angle.to_degrees();
        eprintln!(
            "wedge M{mach} / {wedge_angle_deg} deg ({nx} x {nz}): shock {:.4} deg (exact {beta:.4}), p2/p1 {:.5} (exact {:.5})",
            result.shock_angle_deg, result.pressure_ratio, exact.pressure_ratio
        );
        // Tolerance 1 % (issue 4) on both, as for the M2 / 10 deg case.
        assert!(
            (result.shock_angle_deg - beta).abs() / beta < 0.01,
            "M{mach} / {wedge_angle_deg} deg"
        );
        assert!(
            (result.pressure_ratio - exact.pressure_ratio).abs() / exact.pressure_ratio < 0.01,
            "M{mach} / {wedge_angle_deg} deg"
        );
    }
}

#[test]
fn wedge_mach2_10deg_hllc_and_ausm() {
    let exact = exact::oblique_shock(2.0, 10f64.to_radians(), GAMMA).unwrap();
    let beta = exact.shock_angle.to_degrees();
    for flux in [
        aero_host::euler::FluxScheme::Hllc,
        aero_host::euler::FluxScheme::AusmPlusUp,
    ] {
        let settings = EulerSettings {
            flux,
            ..EulerSettings::default()
        };
        let result = wedge(66, 49, &settings);
        eprintln!(
            "wedge {flux:?}: shock {:.4} deg, p2/p1 {:.5}",
            result.shock_angle_deg, result.pressure_ratio
        );
        // Tolerance 1 % (issue 4), as for Roe.
        assert!(
            (result.shock_angle_deg - beta).abs() / beta < 0.01,
            "{flux:?}"
        );
        assert!(
            (result.pressure_ratio - exact.pressure_ratio).abs() / exact.pressure_ratio < 0.01,
            "{flux:?}"
        );
    }
}
