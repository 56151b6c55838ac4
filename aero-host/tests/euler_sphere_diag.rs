//! Diagnostic of the Mach-3 sphere stagnation-pressure gap (issue 4): prints
//! the stagnation-line profile (p, rho, velocity, Mach, entropy
//! p/rho^gamma against the free stream, total enthalpy H/H_inf and the local
//! total pressure) and a summary against the exact normal shock plus
//! isentropic compression (Rayleigh pitot 12.061, post-shock entropy ratio
//! 1.56124, H/H_inf = 1). Not a verification test: it asserts nothing and is
//! ignored. Environment: NR, NP, NA (polar grid counts, default 49 x 37 x 13)
//! or NS (> 0: axis-free grid with NS x NS cap nodes); FLUX (hllc, ausm);
//! LIMK (Venkatakrishnan K), BJ (Barth-Jespersen), NOFREEZE; FIRST (first
//! order); DROP (residual-drop target), MAXIT; JL, KL (polar grid: print the
//! radial line j, k instead of the axis).
//! `cargo test -p aero-host --release --test euler_sphere_diag -- --ignored --nocapture`
mod euler_common;
use aero_host::euler::{EulerSettings, FluxScheme};
use aero_host::exact;
use aero_host::mesh::structured::{SphereBluntBody, SphereBluntBodyAxisFree};
use euler_common::*;

fn env_usize(k: &str, d: usize) -> usize {
    std::env::var(k)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(d)
}

#[test]
#[ignore]
fn diag() {
    let nr = env_usize("NR", 49);
    let np = env_usize("NP", 37);
    let na = env_usize("NA", 13);
    let ns = env_usize("NS", 0);
    let mesh = if ns > 0 {
        SphereBluntBodyAxisFree {
            radius: 1.0,
            outer_on_axis: 1.6,
            outer_at_shoulder: 3.2,
            n_radial: nr,
            n_side: ns,
        }
        .mesh()
        .unwrap()
    } else {
        SphereBluntBody {
            radius: 1.0,
            outer_on_axis: 1.6,
            outer_at_shoulder: 3.2,
            n_radial: nr,
            n_polar: np,
            n_azimuth: na,
        }
        .mesh()
        .unwrap()
    };
    eprintln!("{} nodes {} tets", mesh.nodes.len(), mesh.tetrahedra.len());
    let fs = freestream(3.0);
    let mut settings = EulerSettings::default();
    settings.cfl.initial = 1.0;
    settings.cfl.max = 50.0;
    settings.reference.area = std::f64::consts::PI / 4.0;
    match std::env::var("FLUX").as_deref() {
        Ok("hllc") => settings.flux = FluxScheme::Hllc,
        Ok("ausm") => settings.flux = FluxScheme::AusmPlusUp,
        _ => {}
    }
    if let Ok(k) = std::env::var("LIMK") {
        settings.limiter = aero_host::euler::Limiter::Venkatakrishnan {
            k: k.parse().unwrap(),
        };
    }
    if std::env::var_os("BJ").is_some() {
        settings.limiter = aero_host::euler::Limiter::BarthJespersen;
    }
    if std::env::var_os("NOFREEZE").is_some() {
        settings.freeze_limiter_drop_orders = None;
    }
    if std::env::var_os("FIRST").is_some() {
        settings.second_order = false;
    }
    if let Ok(d) = std::env::var("DROP") {
        settings.convergence.residual_drop_orders = Some(d.parse().unwrap());
        settings.convergence.coefficient_tolerance = None;
        settings.convergence.max_iterations = 5000;
    }
    if let Ok(m) = std::env::var("MAXIT") {
        settings.convergence.max_iterations = m.parse().unwrap();
    }
    let s = match aero_host::euler::solve(&mesh, &fs, &settings, &mut |_| {}) {
        Ok(s) => s,
        Err(aero_host::euler::EulerError::NotConverged {
            solution,
            drop_orders,
            ..
        }) => {
            eprintln!("NOT CONVERGED, drop {drop_orders:.2}");
            *solution
        }
        Err(e) => panic!("{e}"),
    };
    let last = s.history.reports.last().unwrap();
    eprintln!(
        "converged {:?} it {} drop {:.2}",
        s.converged_by, last.iteration, last.residual_drop_orders
    );
    let g = GAMMA;
    let rho_inf = fs.pressure / (fs.gas.gas_constant * fs.temperature);
    let s_inf = fs.pressure / rho_inf.powf(g);
    let pitot = exact::rayleigh_pitot_ratio(3.0, g).unwrap();
    let ns = exact::normal_shock(3.0, g).unwrap();
    eprintln!(
        "pitot {pitot:.4} p2 {:.4} ds_exact (s2/s1) {:.5}",
        ns.pressure_ratio,
        ns.pressure_ratio / ns.density_ratio.powf(g)
    );
    let h_inf = g / (g - 1.0) * fs.pressure / rho_inf
        + 0.5 * s.velocity[nr - 1].iter().map(|v| v * v).sum::<f64>();
    let line = |j: usize, k: usize| -> Vec<usize> {
        (0..nr)
            .map(|i| {
                if j == 0 {
                    i
                } else if k == 0 {
                    nr + (j - 1) * nr + i
                } else {
                    nr + (np - 1) * nr * k + (j - 1) * nr + i
                }
            })
            .collect()
    };
    let jl = env_usize("JL", 0);
    let kl = env_usize("KL", 0);
    for (i, idx) in line(jl, kl).into_iter().enumerate() {
        let h = g / (g - 1.0) * s.pressure[idx] / s.density[idx]
            + 0.5 * s.velocity[idx].iter().map(|v| v * v).sum::<f64>();
        eprintln!(
            "   {i:3} H/Hinf {:.5} r {:.4}",
            h / h_inf,
            mesh.nodes[idx].iter().map(|v| v * v).sum::<f64>().sqrt()
        );
        let i = idx;
        let p = s.pressure[i] / fs.pressure;
        let ent = s.pressure[i] / s.density[i].powf(g) / s_inf;
        let m = s.mach[i];
        let p0 = p * (1.0 + 0.5 * (g - 1.0) * m * m).powf(g / (g - 1.0));
        let v = s.velocity[i];
        eprintln!("{i:5} x {:8.4} p {:8.4} rho {:7.4} u {:9.3} v {:8.3} w {:8.3} M {:6.4} s/sinf {:7.4} p0loc {:8.4} ({:+.2} %)",
            mesh.nodes[i][0], p, s.density[i] / rho_inf, v[0], v[1], v[2], m, ent, p0, 100.0 * (p0 / pitot - 1.0));
    }
    let mean = |f: &dyn Fn(usize) -> f64| (2..12).map(f).sum::<f64>() / 10.0;
    let hm = mean(&|i| {
        (g / (g - 1.0) * s.pressure[i] / s.density[i]
            + 0.5 * s.velocity[i].iter().map(|v| v * v).sum::<f64>())
            / h_inf
    });
    let sm = mean(&|i| s.pressure[i] / s.density[i].powf(g) / s_inf);
    eprintln!(
        "SUMMARY p0wall {:+.2} % | axis 2..12: H {:+.3} % s {:+.3} % (exact s {:.4})",
        100.0 * (s.pressure[0] / fs.pressure / pitot - 1.0),
        100.0 * (hm - 1.0),
        100.0 * (sm / 1.56124 - 1.0),
        1.56124
    );
    let surf = s.surface_flow();
    let (imax, pmax) = surf
        .pressure
        .iter()
        .enumerate()
        .fold((0, 0.0), |a, (i, p)| if *p > a.1 { (i, *p) } else { a });
    eprintln!(
        "max wall p {:.4} at {:?}",
        pmax / fs.pressure,
        surf.nodes[imax]
    );
}
