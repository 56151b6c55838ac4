//! Monte Carlo: zero-width sampling reproduces the deterministic analysis,
//! sampled derivatives follow the uniform / Gaussian models, sigma
//! write-back round-trips.

#[path = "reports_fixture/mod.rs"]
mod reports_fixture;

use aero_host::montecarlo::{
    derivative_fields, mean_std, perturb_clean_modes, perturb_nodes, run, sample_between,
    sigma_between_tables, MonteCarloSettings, OwnedTable, SampleRng, SamplingModel,
};
use reports_fixture::{condition, table, Options};
use stab_core::model::{AeroDerivatives, ModelFidelity, Vehicle};
use stab_core::table::{DomainPolicy, GridId, Table};

/// Exact textual form of a sample: Debug prints the shortest decimal that
/// reads back to the same f64, and NaN (neutral roots' damping) as "NaN",
/// so equal strings mean bit-equal values.
fn exact(modes: &[aero_host::montecarlo::ModeSample]) -> String {
    format!("{modes:?}")
}

fn settings(samples: usize) -> MonteCarloSettings {
    MonteCarloSettings {
        samples,
        seed: 42,
        bins: 20,
        policy: DomainPolicy::Error,
        fidelity: ModelFidelity::Thesis,
    }
}

/// Identical tables: every sample is a + u (a - a) = a exactly, so every
/// sample's modes equal the nominal (deterministic) analysis bit for bit.
#[test]
fn zero_width_sampling_reproduces_the_deterministic_analysis() {
    let bytes = table(&Options::default());
    let results = run(
        &bytes,
        SamplingModel::BetweenTables(&bytes),
        &Vehicle::HORUS_2B,
        &[condition("M2.5")],
        &settings(16),
    )
    .unwrap();
    let r = &results[0];
    assert_eq!(r.failed_samples, 0);
    assert_eq!(r.samples.len(), 16);
    assert!(!r.nominal.is_empty());
    for sample in &r.samples {
        assert_eq!(exact(sample), exact(&r.nominal));
    }
    for stats in &r.modes {
        if stats.damping_ratio.count > 0 {
            assert_eq!(stats.damping_ratio.std, 0.0, "{}", stats.name());
        }
        if stats.half_time_s.count > 0 {
            assert_eq!(stats.half_time_s.std, 0.0, "{}", stats.name());
        }
        let nominal = r
            .nominal
            .iter()
            .filter(|m| m.label == stats.label)
            .nth(stats.ordinal)
            .unwrap();
        if nominal.damping_ratio.is_finite() {
            assert_eq!(stats.damping_ratio.mean, nominal.damping_ratio);
        } else {
            assert_eq!(stats.damping_ratio.count, 0, "neutral roots left out");
        }
        assert_eq!(stats.samples_with_mode, 16);
        let share = if nominal.unstable() { 1.0 } else { 0.0 };
        assert_eq!(stats.unstable_share, share, "{}", stats.name());
    }
}

/// Results do not depend on the thread count: a one-thread pool gives the
/// same samples as the default pool.
#[test]
fn results_are_independent_of_thread_count() {
    let a = table(&Options::default());
    let b = table(&Options {
        scale: 1.3,
        ..Options::default()
    });
    let go = || {
        run(
            &a,
            SamplingModel::BetweenTables(&b),
            &Vehicle::HORUS_2B,
            &[condition("M2.5")],
            &settings(24),
        )
        .unwrap()
    };
    let many = go();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(go);
    for (x, y) in many[0].samples.iter().zip(&one[0].samples) {
        assert_eq!(exact(x), exact(y));
    }
    // Different tables do spread the modes.
    assert!(many[0].modes.iter().any(|m| m.natural_frequency.std > 0.0));
}

/// Uniform model: for U(a, b) the mean is (a + b)/2 and the std
/// |b - a|/sqrt(12). With N = 20000 the standard error of the mean is
/// sigma/sqrt(N) = 0.7 % of sigma; we allow 4 standard errors. The sample
/// std has relative standard error sqrt((kurtosis - 1)/(4N)) = 0.32 % for
/// the uniform (kurtosis 1.8); we allow 1.5 % (4.7 standard errors).
#[test]
fn uniform_samples_match_the_model() {
    let a = AeroDerivatives {
        lift_alpha: 1.9,
        pitch_alpha: -0.05,
        ..AeroDerivatives::default()
    };
    let b = AeroDerivatives {
        lift_alpha: 2.4,
        pitch_alpha: 0.02,
        ..AeroDerivatives::default()
    };
    let n = 20_000;
    let draws: Vec<[f64; aero_host::montecarlo::DERIVATIVE_COUNT]> = (0..n)
        .map(|i| derivative_fields(&sample_between(&a, &b, &mut SampleRng::for_sample(7, i))))
        .collect();
    for field in [3usize, 5] {
        let (lo, hi) = (derivative_fields(&a)[field], derivative_fields(&b)[field]);
        let values: Vec<f64> = draws.iter().map(|d| d[field]).collect();
        let (mean, std, _) = mean_std(&values);
        let sigma = (hi - lo).abs() / 12f64.sqrt();
        assert!(
            (mean - 0.5 * (lo + hi)).abs() < 4.0 * sigma / (n as f64).sqrt(),
            "field {field}: mean {mean}"
        );
        assert!(
            (std / sigma - 1.0).abs() < 0.015,
            "field {field}: std {std} vs {sigma}"
        );
        assert!(values.iter().all(|v| *v >= lo.min(hi) && *v <= lo.max(hi)));
    }
    // Untouched (equal) fields stay exact.
    assert!(draws.iter().all(|d| d[0] == 0.0));
}

/// Gaussian node model: one node's C_L over N = 4000 perturbations has
/// mean = stored value (tolerance 4 standard errors, 4 sigma/sqrt(N)) and
/// std = stored sigma (relative standard error 1/sqrt(2N) = 1.1 %; we
/// allow 5 %). f32 storage rounds by ~1e-7, far below these tolerances.
#[test]
fn node_sigma_perturbation_matches_the_gaussian_model() {
    let sigma = 0.01f32;
    let bytes = table(&Options {
        sigma: Some(sigma),
        ..Options::default()
    });
    let parsed = Table::parse(&bytes).unwrap();
    let owned = OwnedTable::from_table(&parsed).unwrap();
    let node = 2 * 15 + 3 * 3 + 1; // [2, 3, 1]
    let stored = f64::from(owned.clean.values[node].lift);
    let n = 4000;
    let values: Vec<f64> = (0..n)
        .map(|i| {
            let mut copy = owned.clone();
            perturb_nodes(&mut copy, &mut SampleRng::for_sample(3, i)).unwrap();
            f64::from(copy.clean.values[node].lift)
        })
        .collect();
    let (mean, std, _) = mean_std(&values);
    let s = f64::from(sigma);
    assert!(
        (mean - stored).abs() < 4.0 * s / (n as f64).sqrt(),
        "mean {mean} vs {stored}"
    );
    assert!((std / s - 1.0).abs() < 0.05, "std {std} vs {s}");
}

/// Correlated modes: one N(0, 1) weight per mode and sample moves every
/// clean node together, so (perturbed - stored) / mode is the same at every
/// node (the weight); over many samples that weight has mean 0 and standard
/// deviation 1 (Gaussian model, 4000 samples: 5 % on the deviation).
#[test]
fn clean_modes_move_every_node_by_one_weight_per_sample() {
    let bytes = table(&Options::default());
    let parsed = Table::parse(&bytes).unwrap();
    let owned = OwnedTable::from_table(&parsed).unwrap();
    let nodes = owned.clean.values.len();
    let mode: Vec<[f64; 6]> = (0..nodes)
        .map(|n| {
            [
                0.0,
                0.01 * (1.0 + n as f64 / nodes as f64),
                0.0,
                0.0,
                0.0,
                0.0,
            ]
        })
        .collect();
    let modes = vec![mode.clone()];
    let weights: Vec<f64> = (0..4000)
        .map(|i| {
            let mut copy = owned.clone();
            perturb_clean_modes(&mut copy, &modes, &mut SampleRng::for_sample(9, i)).unwrap();
            let ratios: Vec<f64> = (0..nodes)
                .filter(|&n| owned.clean.valid[n])
                .map(|n| {
                    let change = f64::from(copy.clean.values[n].lift)
                        - f64::from(owned.clean.values[n].lift);
                    change / mode[n][1]
                })
                .collect();
            let first = ratios[0];
            // f32 storage: the ratio agrees to the f32 resolution of the values.
            assert!(
                ratios
                    .iter()
                    .all(|r| (r - first).abs() < 1e-3 * first.abs().max(1.0)),
                "sample {i}: nodes moved by different weights"
            );
            first
        })
        .collect();
    let (mean, std, _) = mean_std(&weights);
    assert!(mean.abs() < 4.0 / (4000f64).sqrt(), "mean weight {mean}");
    assert!((std - 1.0).abs() < 0.05, "weight deviation {std}");
    let wrong = vec![vec![[0.0; 6]; nodes - 1]];
    let mut copy = owned.clone();
    assert!(perturb_clean_modes(&mut copy, &wrong, &mut SampleRng::for_sample(9, 0)).is_err());
}

/// The node-sigma run works end to end and spreads the modes.
#[test]
fn node_sigma_run_spreads_the_modes() {
    let bytes = table(&Options {
        sigma: Some(0.002),
        ..Options::default()
    });
    let results = run(
        &bytes,
        SamplingModel::NodeSigma,
        &Vehicle::HORUS_2B,
        &[condition("M2.5")],
        &settings(32),
    )
    .unwrap();
    assert_eq!(results[0].samples.len() + results[0].failed_samples, 32);
    assert!(results[0].samples.len() >= 30);
    assert!(results[0].modes.iter().any(|m| m.damping_ratio.std > 0.0));
    // No sigma block: a typed error, not a panic.
    let plain = table(&Options::default());
    assert!(run(
        &plain,
        SamplingModel::NodeSigma,
        &Vehicle::HORUS_2B,
        &[condition("M2.5")],
        &settings(4)
    )
    .is_err());
}

/// sigma = |a - b|/sqrt(12) is encoded, decodes, and equals the f32 of
/// that expression at every node (exact: the same f32 rounding).
#[test]
fn sigma_write_back_round_trips() {
    let a_bytes = table(&Options::default());
    let b_bytes = table(&Options {
        scale: 1.2,
        invalid_node: true,
        ..Options::default()
    });
    let a = Table::parse(&a_bytes).unwrap();
    let b = Table::parse(&b_bytes).unwrap();
    let encoded = sigma_between_tables(&a, &b).unwrap().encode().unwrap();
    let back = Table::parse(&encoded).unwrap();
    for (grid, _) in aero_host::exports::grids(&back) {
        for node in aero_host::exports::grid_nodes(&back, grid).unwrap() {
            let va = a.node_values(grid, node.indices).unwrap().unwrap();
            match b.node_values(grid, node.indices).unwrap() {
                None => {
                    assert!(node.values.is_none() && node.sigma.is_none());
                    assert_eq!(grid, GridId::Clean);
                }
                Some(vb) => {
                    assert_eq!(node.values.unwrap(), va, "values of table A kept");
                    let sigma = node.sigma.unwrap().to_array();
                    let (xa, xb) = (va.to_array(), vb.to_array());
                    for ((s, x), y) in sigma.iter().zip(xa).zip(xb) {
                        let expected = ((f64::from(x) - f64::from(y)).abs() / 12f64.sqrt()) as f32;
                        assert_eq!(*s, expected);
                    }
                }
            }
        }
    }
}

/// Production-size run: 5000 samples at each of three Mach numbers with
/// the thesis's between-tables model (the reference table's slopes 30 %
/// larger). Run with
/// `cargo test -p aero-host --release --test reports_montecarlo -- --ignored --nocapture`.
/// Checks consistency of the aggregates (every sample analysed, shares in
/// [0, 1], means inside the histogram range) and prints the per-mode
/// statistics.
#[test]
#[ignore = "production-size Monte Carlo (15000 analyses)"]
fn production_size_between_tables_run() {
    let a = table(&Options::default());
    let b = table(&Options {
        scale: 1.3,
        ..Options::default()
    });
    let conditions: Vec<_> = [1.2, 2.0, 2.5]
        .iter()
        .map(|&m| {
            let mut c = condition(&format!("M{m}"));
            c.query.mach = m;
            c.reference.velocity = m * c.reference.speed_of_sound;
            c
        })
        .collect();
    let results = run(
        &a,
        SamplingModel::BetweenTables(&b),
        &Vehicle::HORUS_2B,
        &conditions,
        &settings(5000),
    )
    .unwrap();
    for r in &results {
        assert_eq!(r.failed_samples, 0, "{}", r.name);
        for m in &r.modes {
            assert!((0.0..=1.0).contains(&m.unstable_share));
            let h = &m.damping_ratio.histogram;
            if m.damping_ratio.count > 0 {
                assert!(m.damping_ratio.mean >= h.lower && m.damping_ratio.mean <= h.upper);
            }
            println!(
                "{} {:8} n={:5} unstable {:5.1} %  zeta {:+.4} +- {:.4}  t_half {:+9.3} +- {:.3} s",
                r.name,
                m.name(),
                m.samples_with_mode,
                100.0 * m.unstable_share,
                m.damping_ratio.mean,
                m.damping_ratio.std,
                m.half_time_s.mean,
                m.half_time_s.std
            );
        }
    }
}

/// A relative band b around a table's derivatives is the between-tables
/// model of the tables scaled by (1 - b) and (1 + b): the derivatives are
/// linear in the stored coefficients, so with the same seed both runs
/// draw the same derivatives and give the same modes. Reference: that
/// identity; tolerance 1e-4 of each eigenvalue's modulus plus 1e-8 of the
/// largest (numerically neutral roots are only known to that absolute
/// level, as eigenvalue errors scale with the matrix norm): f32 storage of
/// the scaled tables rounds each coefficient by up to 6e-8 relative, and a
/// derivative is a difference of neighbouring nodes, which amplifies that
/// by |C| / |delta C|;
/// the band itself moves the modes by several per cent (checked below).
#[test]
fn relative_band_equals_between_scaled_tables() {
    let band = 0.2;
    let nominal = table(&Options::default());
    let low = table(&Options {
        scale: 1.0 - band,
        scale_offsets: true,
        ..Options::default()
    });
    let high = table(&Options {
        scale: 1.0 + band,
        scale_offsets: true,
        ..Options::default()
    });
    let conditions = [condition("M2.5")];
    let banded = run(
        &nominal,
        SamplingModel::RelativeBand(band),
        &Vehicle::HORUS_2B,
        &conditions,
        &settings(64),
    )
    .unwrap();
    let between = run(
        &low,
        SamplingModel::BetweenTables(&high),
        &Vehicle::HORUS_2B,
        &conditions,
        &settings(64),
    )
    .unwrap();
    assert_eq!(banded[0].samples.len(), 64);
    assert_eq!(between[0].samples.len(), 64);
    let mut spread = 0.0f64;
    for (a, b) in banded[0].samples.iter().zip(&between[0].samples) {
        assert_eq!(a.len(), b.len());
        let largest = a.iter().map(|m| m.re.hypot(m.im)).fold(0.0, f64::max);
        for (x, y) in a.iter().zip(b) {
            assert_eq!(x.label, y.label);
            let tolerance = 1e-4 * x.re.hypot(x.im) + 1e-8 * largest;
            assert!(
                (x.re - y.re).abs() <= tolerance && (x.im - y.im).abs() <= tolerance,
                "{:?}: {} {} vs {} {}",
                x.label,
                x.re,
                x.im,
                y.re,
                y.im
            );
        }
        let nominal = banded[0].nominal[0].re;
        spread = spread.max((a[0].re - nominal).abs() / nominal.abs());
    }
    // The band does move the modes (the identity is not a tautology).
    assert!(spread > 1e-2, "relative spread {spread}");
}

#[test]
fn relative_band_must_be_a_non_negative_fraction() {
    let bytes = table(&Options::default());
    for band in [-0.1, f64::NAN] {
        let error = run(
            &bytes,
            SamplingModel::RelativeBand(band),
            &Vehicle::HORUS_2B,
            &[condition("M2.5")],
            &settings(4),
        )
        .unwrap_err();
        assert!(error.to_string().contains("relative band"), "{error}");
    }
}

/// numpy.percentile's default (linear) method: for 1, 2, 3, 4 the median is
/// 2.5, the 5th percentile 1 + 0.15 = 1.15 and the 95th 4 - 0.15 = 3.85.
#[test]
fn percentiles_follow_the_linear_definition() {
    use aero_host::montecarlo::{percentile, Summary};
    let sorted = [1.0, 2.0, 3.0, 4.0];
    assert!((percentile(&sorted, 0.5) - 2.5).abs() < 1e-15);
    assert!((percentile(&sorted, 0.05) - 1.15).abs() < 1e-15);
    assert!((percentile(&sorted, 0.95) - 3.85).abs() < 1e-15);
    assert!(percentile(&[], 0.5).is_nan());
    let summary = Summary::of(&[4.0, f64::INFINITY, 1.0, 3.0, 2.0], 4);
    assert_eq!(summary.count, 4);
    assert!((summary.percentiles[1] - 2.5).abs() < 1e-15);
}

fn monte_carlo_args(
    table: &std::path::Path,
    out: &std::path::Path,
) -> aero_host::cli::MonteCarloArgs {
    aero_host::cli::MonteCarloArgs {
        table: table.to_path_buf(),
        reference: None,
        node_sigma: false,
        geometry_study: None,
        relative_band: None,
        trajectory: None,
        mach: vec![2.0, 1.2],
        center_of_mass: None,
        samples: 40,
        seed: 3,
        bins: 10,
        out: out.to_path_buf(),
        write_sigma: None,
        fidelity: aero_host::cli::FidelityArg::Thesis,
    }
}

/// The `montecarlo` command on the committed HORUS-2B table: a sampling
/// model must be chosen; a table without sigma is refused for node-sigma
/// sampling; the table against itself writes an all-zero sigma back, and
/// node-sigma sampling of that table reproduces the nominal modes (zero
/// spread, exact); a relative band writes the report files.
#[test]
fn monte_carlo_command_end_to_end() {
    let horus =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tables/horus-2b-thesis.stab");
    let dir = std::env::temp_dir().join(format!("mc-command-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let run_command = aero_host::cli::run_monte_carlo_command;

    let error = run_command(&monte_carlo_args(&horus, &dir)).unwrap_err();
    assert!(error.to_string().contains("--relative-band"), "{error}");
    let error = run_command(&aero_host::cli::MonteCarloArgs {
        node_sigma: true,
        ..monte_carlo_args(&horus, &dir)
    })
    .unwrap_err();
    assert!(error.to_string().contains("sigma"), "{error}");

    let with_sigma = dir.join("with-sigma.stab");
    run_command(&aero_host::cli::MonteCarloArgs {
        reference: Some(horus.clone()),
        write_sigma: Some(with_sigma.clone()),
        ..monte_carlo_args(&horus, &dir.join("self"))
    })
    .unwrap();
    let bytes = std::fs::read(&with_sigma).unwrap();
    let table = Table::parse(&bytes).unwrap();
    for (grid, _) in aero_host::exports::grids(&table) {
        for node in aero_host::exports::grid_nodes(&table, grid).unwrap() {
            if let Some(sigma) = node.sigma {
                assert!(sigma.to_array().iter().all(|s| *s == 0.0));
            }
        }
    }
    let text = run_command(&aero_host::cli::MonteCarloArgs {
        node_sigma: true,
        ..monte_carlo_args(&with_sigma, &dir.join("zero-sigma"))
    })
    .unwrap();
    assert!(text.contains("N(0, sigma)"), "{text}");
    let doc: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("zero-sigma/montecarlo.json")).unwrap())
            .unwrap();
    for condition in doc.as_array().unwrap() {
        assert_eq!(condition["samples"], 40);
        for mode in condition["modes"].as_array().unwrap() {
            let re = &mode["real_part_1_s"];
            assert_eq!(re["std"].as_f64(), Some(0.0), "{}", mode["mode"]);
        }
    }

    run_command(&aero_host::cli::MonteCarloArgs {
        relative_band: Some(0.1),
        ..monte_carlo_args(&horus, &dir.join("band"))
    })
    .unwrap();
    for file in [
        "README.md",
        "montecarlo.md",
        "montecarlo.json",
        "M2.00_half_time.svg",
        "M1.20_damping.svg",
    ] {
        assert!(dir.join("band").join(file).is_file(), "{file}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
