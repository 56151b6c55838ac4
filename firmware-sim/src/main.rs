//! # firmware-sim
//!
//! stab-core on a Cortex-M4F (QEMU `mps2-an386`): walks the TAEM reference
//! trajectory of `taem-trajectory` with the embedded coefficient table and,
//! per point, evaluates the coefficients, builds the linear model, runs the
//! eigen-decomposition and names the modes. Results go out as defmt frames
//! over semihosting; the host test decodes them and compares them with the
//! host build of stab-core.
//!
//! Exit status (semihosting): 0 when every point was analysed; non-zero on a
//! table, analysis or measurement error, on a panic and on any fault.
//!
//! ## Cost measurement
//! QEMU does not model the DWT cycle counter (the firmware checks and logs
//! it). The runner starts QEMU with `-icount shift=0`: virtual time then
//! advances exactly 1 ns per executed instruction, and SysTick, clocked from
//! the board's 25 MHz system clock, ticks once per 40 ns. So SysTick ticks
//! times 40 is the number of instructions executed (resolution 40). A
//! calibration loop of known length is measured first and logged, so the
//! host test can check the conversion. Instructions are not cycles: a real
//! M4 spends 1 cycle on most integer and f32 FPU instructions, 2 on loads,
//! 1-3 more on taken branches and 14 on VDIV/VSQRT.
//!
//! ## Stack
//! Before the walk the free stack (from `_stack_end` up to just below the
//! current stack pointer) is painted with a pattern; afterwards the lowest
//! overwritten word gives the peak stack depth of the whole run, logging and
//! semihosting included.
#![no_std]
#![no_main]

use core::ptr::{addr_of, addr_of_mut};
use core::sync::atomic::{AtomicBool, Ordering};
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::{DCB, DWT, SYST};
use cortex_m_rt::{entry, exception, ExceptionFrame};
use defmt_semihosting as _;
use stab_core::analysis::PointAnalysis;
use stab_core::table::Table;
#[cfg(feature = "profile-steps")]
use taem_trajectory::TrajectoryPoint;
use taem_trajectory::{Stage, TrajectoryAnalysis, TRAJECTORY};

/// The scalar type of the whole analysis (cargo feature `f64`, default f32).
#[cfg(not(feature = "f64"))]
type Real = f32;
#[cfg(not(feature = "f64"))]
use taem_trajectory::analyse_trajectory_point_f32 as analyse_point_in_real;
#[cfg(feature = "f64")]
type Real = f64;
#[cfg(feature = "f64")]
use taem_trajectory::analyse_trajectory_point_f64 as analyse_point_in_real;

#[cfg(not(feature = "f64"))]
const SCALAR_NAME: &str = "f32";
#[cfg(feature = "f64")]
const SCALAR_NAME: &str = "f64";

/// The coefficient table: HORUS-2B from the built-in plan (Mach 0.8 to 2.0;
/// trajectory points beyond are clamped to its edge and reported).
static TABLE: &[u8] = include_bytes!("../../tables/horus-2b-thesis.stab");

/// Instructions per SysTick tick under `-icount shift=0` (1 ns each) with
/// the mps2 board's 25 MHz SysTick clock.
const INSTRUCTIONS_PER_TICK: u32 = 40;
/// SysTick is a 24-bit down-counter.
const SYSTICK_RELOAD: u32 = 0x00FF_FFFF;
/// Iterations of the calibration loop (two instructions each).
const CALIBRATION_ITERATIONS: u32 = 100_000;
/// Word painted over the free stack.
const STACK_PAINT: u32 = 0xDEAD_BEEF;
/// Bytes below the stack pointer left unpainted for the painting code itself.
const PAINT_MARGIN: usize = 256;

/// Exit codes: which stage failed.
mod exit_code {
    pub const TABLE: i32 = 2;
    pub const POINT: i32 = 3;
    pub const PERIPHERALS: i32 = 4;
    pub const PANIC: i32 = 101;
    pub const HARD_FAULT: i32 = 102;
}

extern "C" {
    /// Lowest address of the stack (cortex-m-rt: end of .bss / .uninit).
    static mut _stack_end: u32;
    /// Initial stack pointer (top of RAM).
    static _stack_start: u32;
}

/// Instruction counter built on SysTick (see the crate docs).
struct InstructionCounter {
    /// Owned so nothing else reprograms SysTick while it counts.
    _syst: SYST,
}

impl InstructionCounter {
    fn start(mut syst: SYST) -> Self {
        syst.set_clock_source(SystClkSource::Core);
        syst.set_reload(SYSTICK_RELOAD);
        syst.clear_current();
        syst.enable_counter();
        Self { _syst: syst }
    }

    fn ticks(&self) -> u32 {
        SYST::get_current()
    }

    /// Instructions since `earlier` (a value of [`Self::ticks`]); valid for
    /// spans shorter than one SysTick period (2^24 ticks, 671 M instructions).
    fn instructions_since(&self, earlier: u32) -> u32 {
        let elapsed = earlier.wrapping_sub(self.ticks()) & SYSTICK_RELOAD;
        elapsed * INSTRUCTIONS_PER_TICK
    }
}

/// Whether QEMU models the DWT cycle counter: enable it and see if it moves.
fn dwt_cycle_counter_runs(dcb: &mut DCB, dwt: &mut DWT) -> bool {
    dcb.enable_trace();
    dwt.enable_cycle_counter();
    let before = DWT::cycle_count();
    busy_loop(1_000);
    DWT::cycle_count() != before
}

/// Exactly `2 * iterations` instructions (plus a constant few around it).
fn busy_loop(iterations: u32) {
    // SAFETY: register-only loop, no memory access, no stack use.
    unsafe {
        core::arch::asm!(
            "2:",
            "subs {n}, {n}, #1",
            "bne 2b",
            n = inout(reg) iterations.max(1) => _,
            options(nomem, nostack),
        );
    }
}

/// Paints the free stack and returns the painted range [bottom, top).
fn paint_stack() -> (usize, usize) {
    let bottom = addr_of_mut!(_stack_end) as usize;
    let top = (cortex_m::register::msp::read() as usize).saturating_sub(PAINT_MARGIN) & !3;
    let mut address = bottom;
    while address < top {
        // SAFETY: [bottom, top) lies between the end of static RAM and the
        // live stack frames, so nothing lives there yet.
        unsafe { core::ptr::write_volatile(address as *mut u32, STACK_PAINT) };
        address += 4;
    }
    (bottom, top)
}

/// Peak stack depth in bytes: from the top of RAM down to the lowest word
/// no longer holding the paint.
fn peak_stack_bytes(painted: (usize, usize)) -> u32 {
    let (bottom, top) = painted;
    let mut address = bottom;
    // SAFETY: reads of the range painted above.
    while address < top && unsafe { core::ptr::read_volatile(address as *const u32) } == STACK_PAINT
    {
        address += 4;
    }
    let stack_top = addr_of!(_stack_start) as usize;
    u32::try_from(stack_top - address).unwrap_or(u32::MAX)
}

fn log_analysis(index: u8, analysis: &PointAnalysis<Real>) {
    for (k, lambda) in analysis.decomposition.values.iter().enumerate() {
        defmt::info!(
            "eig point={=u8} index={=u8} re={} im={}",
            index,
            k as u8,
            lambda.re,
            lambda.im
        );
    }
    for mode in &analysis.modes {
        let c = &mode.characteristics;
        defmt::info!(
            "mode point={=u8} eigen={=u8} label={=str} re={} im={} stable={=bool} rating={}",
            index,
            mode.eigen_index as u8,
            mode.label.abbreviation(),
            c.re,
            c.im,
            mode.stable,
            mode.rating
        );
    }
}

/// (Cargo feature `profile-steps`.) Instruction cost of each step of the pipeline at one point, for finding
/// where the time goes. It calls the stab-core steps one by one, which is
/// what `analyse_point` does inside; the results are discarded (the
/// analysis that is checked and logged is the one above).
#[cfg(feature = "profile-steps")]
fn profile_point(
    table: &Table<'_>,
    point: &TrajectoryPoint,
    counter: &InstructionCounter,
) -> Result<[u32; 5], taem_trajectory::PointError> {
    use stab_core::{earth::Planet, eigen, model, modes};
    use taem_trajectory::PointError;
    let mut spent = [0u32; 5];
    let mut start = counter.ticks();
    let lap = |slot: &mut u32, start: &mut u32| {
        *slot = counter.instructions_since(*start);
        *start = counter.ticks();
    };
    let reference = taem_trajectory::reference_state::<Real>(point)?;
    lap(&mut spent[0], &mut start);
    let (aero, _) = taem_trajectory::derivatives::<Real>(table, point)?;
    lap(&mut spent[1], &mut start);
    let vehicle = model::Vehicle::<Real>::from_f64(&model::Vehicle::HORUS_2B);
    let linear = model::linearise(&vehicle, &reference, &aero, &Planet::earth())
        .map_err(|e| PointError::Analysis(e.into()))?;
    lap(&mut spent[2], &mut start);
    let decomposition = eigen::decompose(&linear.a, &eigen::EigenOptions::default())
        .map_err(|e| PointError::Analysis(e.into()))?;
    lap(&mut spent[3], &mut start);
    let named = modes::analyse_modes(&decomposition, reference.velocity);
    lap(&mut spent[4], &mut start);
    core::hint::black_box(named);
    Ok(spent)
}

/// Faults or panics on purpose in the `inject-*` builds (host test of the
/// failure paths); does nothing otherwise.
fn inject_failure() {
    #[cfg(feature = "inject-hard-fault")]
    cortex_m::asm::udf();
    #[cfg(feature = "inject-panic")]
    panic!("injected panic");
}

fn fail(code: i32) -> ! {
    semihosting::process::exit(code)
}

/// Set by the first panic or fault: a second one (say, the logger panicking
/// because the fault interrupted a frame) exits at once instead of recursing.
static FAILING: AtomicBool = AtomicBool::new(false);

/// Exits with `code` without logging if a failure is already being reported.
fn exit_if_already_failing(code: i32) {
    if FAILING.swap(true, Ordering::Relaxed) {
        fail(code)
    }
}

#[entry]
fn main() -> ! {
    let painted = paint_stack();
    let Some(mut core) = cortex_m::Peripherals::take() else {
        defmt::error!("core peripherals already taken");
        fail(exit_code::PERIPHERALS)
    };
    let dwt_runs = dwt_cycle_counter_runs(&mut core.DCB, &mut core.DWT);
    let counter = InstructionCounter::start(core.SYST);

    defmt::info!(
        "start scalar={=str} points={=u8} table_bytes={=u32}",
        SCALAR_NAME,
        TRAJECTORY.len() as u8,
        TABLE.len() as u32
    );
    defmt::info!("dwt cycle_counter_modelled={=bool}", dwt_runs);
    inject_failure();

    let before = counter.ticks();
    busy_loop(CALIBRATION_ITERATIONS);
    let measured = counter.instructions_since(before);
    defmt::info!(
        "calibration expected={=u32} measured={=u32} unit=instructions",
        2 * CALIBRATION_ITERATIONS,
        measured
    );

    let table = match Table::parse(TABLE) {
        Ok(table) => table,
        Err(e) => {
            defmt::error!("table rejected: {}", e);
            fail(exit_code::TABLE)
        }
    };

    // One result, filled in place at every point (no per-point copies).
    let mut result = TrajectoryAnalysis::<Real>::zeroed();
    for (index, point) in TRAJECTORY.iter().enumerate() {
        let index = index as u8;
        defmt::info!(
            "point {=u8} mach={=f64} altitude={=f64} alpha_deg={=f64} gamma_deg={=f64} bank_deg={=f64}",
            index,
            point.mach,
            point.altitude,
            point.alpha_deg,
            point.gamma_deg,
            point.bank_deg
        );
        let start = counter.ticks();
        let mut coefficients = 0;
        let mut modes = 0;
        let status = analyse_point_in_real(
            &table,
            point,
            &mut |stage| {
                let spent = counter.instructions_since(start);
                match stage {
                    Stage::Coefficients => coefficients = spent,
                    Stage::Modes => modes = spent - coefficients,
                }
            },
            &mut result,
        );
        match status {
            Ok(()) => {
                let TrajectoryAnalysis {
                    analysis,
                    out_of_domain,
                } = &result;
                if out_of_domain.any() {
                    defmt::warn!("clamped point={=u8} out_of_domain={}", index, out_of_domain);
                }
                defmt::info!(
                    "cost point={=u8} coefficients={=u32} analysis={=u32} total={=u32} eigen_iterations={=u32} unit=instructions",
                    index,
                    coefficients,
                    modes,
                    coefficients + modes,
                    analysis.decomposition.iterations
                );
                log_analysis(index, analysis);
            }
            Err(e) => {
                defmt::error!("point {=u8} failed: {}", index, e);
                fail(exit_code::POINT)
            }
        }
    }

    #[cfg(feature = "profile-steps")]
    for (index, point) in TRAJECTORY.iter().enumerate() {
        match profile_point(&table, point, &counter) {
            Ok([atmosphere, look_up, linearise, decompose, name_modes]) => defmt::info!(
                "profile point={=u8} atmosphere={=u32} table_lookup={=u32} linearise={=u32} eigen={=u32} modes={=u32} unit=instructions",
                index as u8,
                atmosphere,
                look_up,
                linearise,
                decompose,
                name_modes
            ),
            Err(e) => {
                defmt::error!("profile of point {=u8} failed: {}", index as u8, e);
                fail(exit_code::POINT)
            }
        }
    }

    defmt::info!(
        "stack peak_bytes={=u32} painted_bytes={=u32}",
        peak_stack_bytes(painted),
        (painted.1 - painted.0) as u32
    );
    defmt::info!("done");
    semihosting::process::exit(0)
}

#[exception]
unsafe fn HardFault(frame: &ExceptionFrame) -> ! {
    exit_if_already_failing(exit_code::HARD_FAULT);
    defmt::error!("hard fault at pc={=u32:#x}", frame.pc());
    fail(exit_code::HARD_FAULT)
}

#[panic_handler]
fn panic(info: &core::panic::PanicInfo) -> ! {
    exit_if_already_failing(exit_code::PANIC);
    if let Some(location) = info.location() {
        defmt::error!("panic at {=str}:{=u32}", location.file(), location.line());
    } else {
        defmt::error!("panic");
    }
    fail(exit_code::PANIC)
}
