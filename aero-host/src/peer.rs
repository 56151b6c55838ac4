//! Peer-code comparison on one shared mesh (issue #4: OpenFOAM's
//! rhoCentralFoam on the M = 2, 10 deg cone, `scripts/openfoam-cone-benchmark.sh`):
//! the monitored quantity (area-weighted mean wall pressure over part of the
//! wall), the convergence criterion applied identically to the histories of
//! both codes, and readers of the two history formats.

use crate::mesh::{BoundaryKind, VolumeMesh};
use std::fmt::Write as _;

/// Wall triangles of a region with their areas, by mesh node index.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WallRegion {
    triangles: Vec<[u32; 3]>,
    areas: Vec<f64>,
}

fn triangle_area(p: [[f64; 3]; 3]) -> f64 {
    let a = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
    let b = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
    let c = [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ];
    0.5 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt()
}

impl WallRegion {
    /// Wall triangles (patch kind [`BoundaryKind::Wall`]) whose centroid lies
    /// at x >= `x_min`. OpenFOAM's `boxToFace` selects boundary faces by the
    /// same centroid test, so both codes average over the same triangles.
    pub fn downstream_of(mesh: &VolumeMesh, x_min: f64) -> Self {
        let mut region = Self::default();
        for face in &mesh.boundary_faces {
            let is_wall = mesh
                .patches
                .get(face.patch as usize)
                .is_some_and(|p| p.kind == BoundaryKind::Wall);
            let p = face.nodes.map(|n| mesh.nodes[n as usize]);
            let centroid_x = (p[0][0] + p[1][0] + p[2][0]) / 3.0;
            if is_wall && centroid_x >= x_min {
                region.triangles.push(face.nodes);
                region.areas.push(triangle_area(p));
            }
        }
        region
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.triangles.len()
    }

    /// True if the region has no triangle.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// Total area, m^2.
    pub fn area(&self) -> f64 {
        self.areas.iter().sum()
    }

    /// Area-weighted mean of a nodal field: the exact integral of its
    /// piecewise-linear interpolant divided by the area.
    pub fn mean(&self, nodal: impl Fn(usize) -> f64) -> f64 {
        let integral: f64 = self
            .triangles
            .iter()
            .zip(&self.areas)
            .map(|(t, a)| a * t.iter().map(|&n| nodal(n as usize)).sum::<f64>() / 3.0)
            .sum();
        integral / self.area()
    }
}

/// One point of a convergence history: wall-clock and CPU seconds since
/// the process started, and the monitored value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Wall-clock time, s.
    pub wall_seconds: f64,
    /// CPU time of all threads or ranks, s (on a shared machine the better
    /// measure of the work done).
    pub cpu_seconds: f64,
    /// Monitored value.
    pub value: f64,
}

/// The convergence criterion of the comparison: the first sample from
/// which on every later sample stays within `band` of the last sample
/// (None for an empty history). Being a-posteriori it needs no window
/// length, so it means the same for a time-accurate solver with thousands
/// of small steps and for an implicit pseudo-time solver; the run must go
/// on well past it for the last value to stand for the converged one.
pub fn settled_sample(samples: &[Sample], band: f64) -> Option<Sample> {
    let last = samples.last()?.value;
    let first_outside_from_end = samples.iter().rposition(|s| (s.value - last).abs() > band);
    samples
        .get(first_outside_from_end.map_or(0, |k| k + 1))
        .copied()
}

/// CPU seconds (user + system, all threads) of this process so far, from
/// `/proc/self/stat`; None where that is not readable (not Linux).
pub fn process_cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // utime and stime are the 14th and 15th fields, the 12th and 13th after
    // the parenthesised command name; in clock ticks.
    let after_name = stat.rsplit_once(')')?.1;
    let mut fields = after_name.split_whitespace().skip(11);
    let user: f64 = fields.next()?.parse().ok()?;
    let system: f64 = fields.next()?.parse().ok()?;
    // USER_HZ, fixed at 100 on Linux for all user-visible tick counts.
    Some((user + system) / 100.0)
}

/// Samples as CSV (`wall_seconds,cpu_seconds,value`).
pub fn samples_csv(samples: &[Sample]) -> String {
    let mut csv = String::from("wall_seconds,cpu_seconds,value\n");
    for s in samples {
        let _ = writeln!(csv, "{},{},{}", s.wall_seconds, s.cpu_seconds, s.value);
    }
    csv
}

/// Reads [`samples_csv`] output.
pub fn read_samples_csv(text: &str) -> Result<Vec<Sample>, String> {
    text.lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, line)| {
            let parts: Result<Vec<f64>, _> = line.split(',').map(|t| t.trim().parse()).collect();
            match parts.as_deref() {
                Ok(&[wall_seconds, cpu_seconds, value]) => Ok(Sample {
                    wall_seconds,
                    cpu_seconds,
                    value,
                }),
                _ => Err(format!(
                    "line {}: expected 'wall_seconds,cpu_seconds,value': '{line}'",
                    i + 1
                )),
            }
        })
        .collect()
}

/// What a rhoCentralFoam log says about one `surfaceFieldValue` monitor.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OpenFoamLog {
    /// Monitored value per time step at the step's `ClockTime` (wall clock
    /// since the solver started; OpenFOAM prints it in whole seconds) and
    /// `ExecutionTime` times the number of ranks (the master rank's CPU
    /// time; the ranks hold equal cell counts).
    pub samples: Vec<Sample>,
    /// Time steps run.
    pub steps: usize,
    /// Last simulated time.
    pub end_time: f64,
    /// Last `ExecutionTime` (CPU seconds of the master process).
    pub execution_seconds: f64,
}

impl OpenFoamLog {
    /// Appends the log of a restarted run (`startFrom latestTime`), whose
    /// clocks start again from zero: its samples are shifted to follow this
    /// log's last sample (the restart's start-up time is not counted).
    pub fn append_restart(&mut self, next: OpenFoamLog) {
        let (wall, cpu) = self
            .samples
            .last()
            .map_or((0.0, 0.0), |s| (s.wall_seconds, s.cpu_seconds));
        self.samples
            .extend(next.samples.into_iter().map(|s| Sample {
                wall_seconds: s.wall_seconds + wall,
                cpu_seconds: s.cpu_seconds + cpu,
                value: s.value,
            }));
        self.steps += next.steps;
        self.end_time = next.end_time;
        self.execution_seconds += next.execution_seconds;
    }
}

/// Parses a (parallel or serial) rhoCentralFoam log for the
/// `<operation>(<region>) of <field> = value` lines of a `surfaceFieldValue`
/// function object with `log true` (e.g. `areaAverage(coneAft) of p`), each
/// taken at the `ClockTime` of the step that precedes it. Lines before the
/// first step (the start-up evaluation) are skipped. `ranks`: MPI processes.
pub fn read_openfoam_log(text: &str, monitor: &str, ranks: usize) -> OpenFoamLog {
    let mut log = OpenFoamLog::default();
    let mut clock: Option<(f64, f64)> = None;
    let prefix = format!("{monitor} = ");
    for line in text.lines().map(str::trim) {
        if let Some(t) = line.strip_prefix("Time = ") {
            if let Ok(t) = t.trim().parse() {
                log.end_time = t;
                log.steps += 1;
            }
        } else if let Some(rest) = line.strip_prefix("ExecutionTime = ") {
            let mut words = rest.split_whitespace();
            let execution = words.next().and_then(|w| w.parse().ok());
            let clock_time = words
                .skip_while(|w| *w != "ClockTime")
                .nth(2)
                .and_then(|w| w.parse().ok());
            if let (Some(e), Some(c)) = (execution, clock_time) {
                log.execution_seconds = e;
                clock = Some((c, e * ranks as f64));
            }
        } else if let (Some(value), Some((wall_seconds, cpu_seconds))) =
            (line.strip_prefix(&prefix), clock)
        {
            if let Ok(value) = value.trim().parse() {
                log.samples.push(Sample {
                    wall_seconds,
                    cpu_seconds,
                    value,
                });
            }
        }
    }
    log
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::structured::ConeSector;

    fn samples(values: &[f64]) -> Vec<Sample> {
        values
            .iter()
            .enumerate()
            .map(|(i, &value)| Sample {
                wall_seconds: i as f64,
                cpu_seconds: 2.0 * i as f64,
                value,
            })
            .collect()
    }

    #[test]
    fn settling_is_the_last_entry_into_the_band() {
        // Reference: the definition, on hand-made histories.
        let h = samples(&[0.0, 1.2, 0.9, 1.05, 0.99, 1.001, 1.0]);
        let at = |band| settled_sample(&h, band).map(|s| s.wall_seconds);
        assert_eq!(at(0.02), Some(4.0));
        assert_eq!(at(0.5), Some(1.0));
        assert_eq!(at(0.0), Some(6.0));
        assert_eq!(settled_sample(&[], 1.0), None);
    }

    #[test]
    fn process_cpu_time_grows_with_work() {
        // Reference: busy work on one thread is CPU time. Spin until 0.1 s of
        // it is counted, giving up after 30 s of wall time (a loaded machine
        // slows the spinning down but cannot stop the clock counting it).
        let before = process_cpu_seconds().unwrap();
        let mut x = 0.0f64;
        let start = std::time::Instant::now();
        let mut counted = 0.0;
        while counted < 0.1 && start.elapsed().as_secs_f64() < 30.0 {
            for _ in 0..100_000 {
                x = (x + 1.0).sqrt();
            }
            counted = process_cpu_seconds().unwrap() - before;
        }
        assert!(x > 0.0);
        assert!(
            counted >= 0.1,
            "{counted} s of CPU time counted in 30 s of spinning"
        );
    }

    #[test]
    fn wall_mean_of_a_linear_field_is_its_centroid_value() {
        // Reference: exact integral. On the cone wall with a field linear in
        // x, the area mean over a region is the field at the region's area
        // centroid; for the full structured cone (x from 0 to L cos(theta)
        // along the generator, area growing with x) that is 2/3 L cos(theta).
        let half = 10f64.to_radians();
        let mesh = ConeSector {
            half_angle: half,
            outer_angle: 36f64.to_radians(),
            length: 1.0,
            n_radial: 9,
            n_polar: 4,
            n_azimuth: 5,
        }
        .mesh()
        .unwrap();
        let wall = WallRegion::downstream_of(&mesh, f64::NEG_INFINITY);
        assert!(!wall.is_empty());
        let mean_x = wall.mean(|n| mesh.nodes[n][0]);
        let expected = 2.0 / 3.0 * half.cos();
        // Tolerance: the polyhedral wall (5 azimuthal cells per 90 deg)
        // shifts the centroid by well under 1 %.
        assert!(
            (mean_x / expected - 1.0).abs() < 0.01,
            "{mean_x} vs {expected}"
        );
        let aft = WallRegion::downstream_of(&mesh, 0.5);
        assert!(aft.len() < wall.len() && aft.area() < wall.area());
    }

    #[test]
    fn reads_clock_time_and_monitor_values() {
        let log = "\
areaAverage(coneAft) of p = 1
Time = 0.001
ExecutionTime = 0.5 s  ClockTime = 1 s

surfaceFieldValue coneAftPressure write:
    areaAverage(coneAft) of p = 1.25
Time = 0.002
ExecutionTime = 0.9 s  ClockTime = 2 s

surfaceFieldValue coneAftPressure write:
    areaAverage(coneAft) of p = 1.3
End
";
        let parsed = read_openfoam_log(log, "areaAverage(coneAft) of p", 2);
        assert_eq!(parsed.steps, 2);
        assert_eq!(parsed.end_time, 0.002);
        assert_eq!(parsed.execution_seconds, 0.9);
        let at = |wall_seconds, cpu_seconds, value| Sample {
            wall_seconds,
            cpu_seconds,
            value,
        };
        assert_eq!(parsed.samples, vec![at(1.0, 1.0, 1.25), at(2.0, 1.8, 1.3)]);
    }

    #[test]
    fn restarted_logs_continue_the_clocks() {
        let first = "Time = 1\nExecutionTime = 5 s  ClockTime = 9 s\nareaAverage(a) of p = 1.5\n";
        let second = "Time = 2\nExecutionTime = 1 s  ClockTime = 2 s\nareaAverage(a) of p = 1.4\n";
        let mut log = read_openfoam_log(first, "areaAverage(a) of p", 1);
        log.append_restart(read_openfoam_log(second, "areaAverage(a) of p", 1));
        assert_eq!(log.steps, 2);
        assert_eq!(log.end_time, 2.0);
        assert_eq!(log.execution_seconds, 6.0);
        let last = log.samples[1];
        assert_eq!(
            (last.wall_seconds, last.cpu_seconds, last.value),
            (11.0, 6.0, 1.4)
        );
    }

    #[test]
    fn samples_round_trip_through_csv() {
        let h = samples(&[1.0, 1.5, 1.2925]);
        assert_eq!(read_samples_csv(&samples_csv(&h)).unwrap(), h);
        assert!(read_samples_csv("wall_seconds,cpu_seconds,value\n1,2,x\n").is_err());
        assert!(read_samples_csv("wall_seconds,cpu_seconds,value\n1,2\n").is_err());
    }
}
