//! A bare-metal image for `thumbv7em-none-eabihf` that runs the scheduled skyhook controller.
//!
//! It builds the configuration from the offline-designed tables in [`tables`] (generated from the
//! quarter-car model by `crates/design/tests/controller_firmware_tables.rs`), then loops over the
//! car's four corners (one shared `Config`, one `State` per corner): read each corner's
//! relative-displacement and body-acceleration "sensors" and the shared speed and timer (volatile
//! reads of fake memory-mapped registers, so nothing can be optimised away), call `step`, write the
//! corner's PWM duty and status flags to fake output registers. It is never run; `build.sh` builds
//! it and prints the footprint.
#![no_std]
#![no_main]

use core::panic::PanicInfo;
use core::ptr::{read_volatile, write_volatile};

use semiactive_controller::{Config, Measurement, PaperSchedule, Settings, State};

/// The embedded offline design (generated; see the file's header).
#[rustfmt::skip]
mod tables;

/// The corners the image controls (front left, front right, rear left, rear right).
const CORNERS: usize = 4;
/// Fake peripheral registers (an unused region of the Cortex-M peripheral space): the shared
/// speed and timer, then one bank of 0x10 bytes per corner.
const SPEED_SENSOR: *const u32 = 0x4001_0000 as *const u32;
const TIMER_US: *const u32 = 0x4001_0004 as *const u32;
const STATUS: *mut u32 = 0x4001_0008 as *mut u32;
const CORNER_BANK: usize = 0x4001_0100;
/// Corner `k`'s relative displacement (`um`), body acceleration (`mm/s^2`), PWM duty and status.
const fn corner_registers(k: usize) -> (*const i32, *const i32, *mut u32, *mut u32) {
    let base = CORNER_BANK + 0x10 * k;
    (base as *const i32, (base + 4) as *const i32, (base + 8) as *mut u32, (base + 12) as *mut u32)
}

const _: () = assert!(core::mem::size_of::<State<4>>() <= 512);
const _: () = assert!(core::mem::size_of::<Config<3, 4>>() <= 6144);

/// The schedule embedded by the exporter (`Schedule::to_rust_source`).
const SCHEDULE: PaperSchedule = tables::SCHEDULE;

#[panic_handler]
fn panic(_: &PanicInfo) -> ! {
    // the controller has no panicking path; this only satisfies `no_std`
    loop {
        core::hint::spin_loop();
    }
}

/// The reset handler: configuration, then the control loop.
#[unsafe(no_mangle)]
pub extern "C" fn Reset() -> ! {
    let mut settings =
        Settings::new(SCHEDULE, tables::KALMAN, tables::ROAD_RMS).with_inertial(tables::INERTIAL);
    settings.add_crossover_hz = tables::ADD_CROSSOVER_HZ;
    settings.add_damping = tables::ADD_DAMPING;
    let Ok(config) = Config::new(&settings) else {
        // an invalid embedded design: signal it and stop (a real product would use the damper's
        // fail-safe current in hardware)
        // SAFETY: STATUS is a (fake) memory-mapped register, valid for a volatile write.
        unsafe { write_volatile(STATUS, u32::MAX) };
        loop {
            core::hint::spin_loop();
        }
    };
    let mut states = [State::new(); CORNERS];
    loop {
        // SAFETY: the sensor registers are (fake) memory-mapped registers, valid for volatile reads.
        let (raw_v, t) = unsafe { (read_volatile(SPEED_SENSOR), read_volatile(TIMER_US)) };
        for (k, state) in states.iter_mut().enumerate() {
            let (x_reg, a_reg, duty_reg, status_reg) = corner_registers(k);
            // SAFETY: as above, for the corner's bank.
            let (raw_x, raw_a) = unsafe { (read_volatile(x_reg), read_volatile(a_reg)) };
            let m = Measurement {
                rel_displacement: raw_x as f32 * 1.0e-6, // um -> m
                speed: raw_v as f32 * 0.01,              // cm/s -> m/s
                timestamp_us: t,
                body_accel: Some(raw_a as f32 * 1.0e-3), // mm/s^2 -> m/s^2
            };
            let out = config.step(state, &m);
            // SAFETY: the output registers are (fake) memory-mapped registers, valid for volatile
            // writes.
            unsafe {
                write_volatile(duty_reg, (out.duty * 65_535.0) as u32);
                write_volatile(
                    status_reg,
                    u32::from(out.flags.0)
                        | (u32::from(out.road) << 16)
                        | (u32::from(out.band) << 24),
                );
            }
        }
    }
}

/// The reset vector, placed right after the initial stack pointer by `link.x`.
#[unsafe(link_section = ".vector_table.reset_vector")]
#[unsafe(no_mangle)]
pub static RESET_VECTOR: extern "C" fn() -> ! = Reset;
