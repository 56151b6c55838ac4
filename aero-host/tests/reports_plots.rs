//! Plots: files are written and valid (PNG signature, SVG parses as XML),
//! and a rendered plot has drawn pixels inside its plot area.

#[path = "reports_fixture/mod.rs"]
mod reports_fixture;

use aero_host::montecarlo::{run, Histogram, ModeSample, MonteCarloSettings, SamplingModel};
use aero_host::plots::{
    coefficient_charts, coefficient_vs_alpha, coefficient_vs_beta, eigenvalue_map,
    mode_characteristic_charts, mode_characteristic_vs_mach, mode_histograms, render_rgb, save,
    BarChart, HistogramChart, LineChart, Plot, DEFAULT_SIZE,
};
use reports_fixture::{condition, table, Options};
use stab_core::model::{ModelFidelity, Vehicle};
use stab_core::table::{DomainPolicy, Table};
use std::path::{Path, PathBuf};

const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("reports-plots-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn check_files<P: Plot>(plot: &P, dir: &Path, stem: &str) {
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    save(plot, &png, DEFAULT_SIZE).unwrap();
    save(plot, &svg, DEFAULT_SIZE).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.len() > 1000, "{stem}.png has {} bytes", bytes.len());
    assert_eq!(bytes[..8], PNG_SIGNATURE, "{stem}.png signature");
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("SVG is well-formed XML");
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    assert!(
        doc.descendants().any(|n| n.has_tag_name("text")),
        "{stem}.svg has text"
    );
}

fn samples_along_mach() -> Vec<(f64, Vec<ModeSample>)> {
    let a = table(&Options::default());
    let b = table(&Options {
        scale: 1.2,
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
        &MonteCarloSettings {
            samples: 8,
            seed: 1,
            bins: 10,
            policy: DomainPolicy::Error,
            fidelity: ModelFidelity::Thesis,
        },
    )
    .unwrap();
    results
        .iter()
        .zip(&conditions)
        .map(|(r, c)| (c.query.mach, r.nominal.clone()))
        .collect()
}

#[test]
fn every_plot_kind_writes_valid_png_and_svg() {
    let dir = out_dir("all");
    let bytes = table(&Options {
        invalid_node: true,
        ..Options::default()
    });
    let t = Table::parse(&bytes).unwrap();
    let lift = LineChart {
        title: "C_L against alpha (clean, beta = 0)".into(),
        x_label: "alpha [deg]".into(),
        y_label: "C_L".into(),
        series: coefficient_vs_alpha(&t, 1, 0.0).unwrap(),
        y_range: None,
    };
    assert_eq!(lift.series.len(), 4, "one curve per Mach");
    check_files(&lift, &dir, "cl_alpha");
    let roll = LineChart {
        title: "C_l against beta".into(),
        x_label: "beta [deg]".into(),
        y_label: "C_l".into(),
        series: coefficient_vs_beta(&t, 3, 10f64.to_radians()).unwrap(),
        y_range: None,
    };
    check_files(&roll, &dir, "cl_beta");
    let along = samples_along_mach();
    let modes: Vec<Vec<ModeSample>> = along.iter().map(|(_, m)| m.clone()).collect();
    check_files(&eigenvalue_map("Eigenvalues", &modes), &dir, "eigenvalues");
    check_files(
        &mode_characteristic_vs_mach("Damping ratio", "zeta", &along, |m| m.damping_ratio),
        &dir,
        "damping",
    );
    let hist = HistogramChart {
        title: "Half time".into(),
        x_label: "t_1/2 [s]".into(),
        histogram: Histogram::of(&[1.0, 1.5, 1.7, 2.0, 2.1, 3.0], 5),
    };
    check_files(&hist, &dir, "histogram");
    let bars = BarChart {
        title: "Skin-friction share".into(),
        y_label: "share [-]".into(),
        bars: vec![
            ("C_D".into(), 0.31),
            ("C_L".into(), -0.02),
            ("C_m".into(), 0.05),
        ],
    };
    check_files(&bars, &dir, "friction");
    assert!(save(&bars, &dir.join("x.jpg"), DEFAULT_SIZE).is_err());
    let standard = coefficient_charts(&t, 10f64.to_radians()).unwrap();
    assert_eq!(standard.len(), 6);
    for (stem, chart) in &standard {
        assert_eq!(chart.series.len(), 4, "{stem}: one curve per Mach");
    }
    check_files(&standard[0].1, &dir, &standard[0].0);
    let characteristic = mode_characteristic_charts(&along);
    assert_eq!(characteristic.len(), 3);
    check_files(&characteristic[0].1, &dir, &characteristic[0].0);
    // Monte Carlo histograms straight from a run.
    let a = table(&Options::default());
    let b = table(&Options {
        scale: 1.2,
        ..Options::default()
    });
    let mc = run(
        &a,
        SamplingModel::BetweenTables(&b),
        &Vehicle::HORUS_2B,
        &[condition("M2.5")],
        &MonteCarloSettings {
            samples: 64,
            seed: 9,
            bins: 12,
            policy: DomainPolicy::Error,
            fidelity: ModelFidelity::Thesis,
        },
    )
    .unwrap();
    let charts = mode_histograms(&mc[0]);
    assert_eq!(charts.len(), 2 * mc[0].modes.len());
    let (stem, chart) = &charts[0];
    assert_eq!(chart.histogram.counts.iter().sum::<u64>(), 64);
    check_files(chart, &dir, stem);
    let summary = aero_host::montecarlo::results_json(&mc);
    assert_eq!(summary[0]["samples"], 64);
    let leftovers = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
        .count();
    assert_eq!(leftovers, 0);
    // Kept for a look by eye when PLOT_KEEP is set.
    if std::env::var_os("PLOT_KEEP").is_none() {
        std::fs::remove_dir_all(&dir).unwrap();
    } else {
        eprintln!("plots kept in {}", dir.display());
    }
}

/// A curve from (0, 0) to (1, 1) must colour pixels in the middle of the
/// plot area (the area inside the label margins), which is otherwise
/// white except for grid lines; the legend sits top right, outside the
/// sampled centre band.
#[test]
fn rendered_plot_area_is_not_blank() {
    let plot = LineChart {
        title: "diagonal".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![aero_host::plots::Series {
            label: "y = x".into(),
            points: (0..=20)
                .map(|i| (i as f64 / 20.0, i as f64 / 20.0))
                .collect(),
        }],
        y_range: None,
    };
    let (w, h) = (400u32, 300u32);
    let rgb = render_rgb(&plot, (w, h)).unwrap();
    let pixel = |x: u32, y: u32| {
        let i = 3 * (y * w + x) as usize;
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    // Central 40 % band of the image lies inside the plot area.
    let mut coloured = 0;
    for y in (h * 3 / 10)..(h * 7 / 10) {
        for x in (w * 3 / 10)..(w * 7 / 10) {
            let [r, g, b] = pixel(x, y);
            // Saturated (not grey grid, not white background).
            let spread = r.max(g).max(b) - r.min(g).min(b);
            if spread > 60 {
                coloured += 1;
            }
        }
    }
    assert!(
        coloured > 50,
        "only {coloured} coloured pixels in the centre"
    );
    // And an empty chart has none there.
    let empty = LineChart {
        series: vec![],
        ..plot
    };
    let rgb = render_rgb(&empty, (w, h)).unwrap();
    let saturated = rgb
        .chunks(3)
        .filter(|p| p.iter().max().unwrap() - p.iter().min().unwrap() > 60)
        .count();
    assert_eq!(saturated, 0);
}
