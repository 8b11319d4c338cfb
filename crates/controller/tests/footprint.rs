//! Memory footprint of the controller's types, as `core::mem::size_of` reports it (the same on
//! `thumbv7em-none-eabihf`: every field is an `f32`, `u32`, `u16`, `u8` or `bool`, aligned to at
//! most 4 bytes on both targets). `firmware/build.sh` prints these lines; the bounds are
//! compile-time asserted in the firmware too.

use core::mem::size_of;

use semiactive_controller::{
    Config, DefaultDamperMap, InertialTable, KalmanTable, PaperSchedule, Settings, State,
};

#[test]
fn footprint() {
    let sizes = [
        ("State<4> (per wheel, RAM)", size_of::<State<4>>()),
        ("Config<3, 4> (RAM or flash)", size_of::<Config<3, 4>>()),
        ("Settings<3, 4> (construction only)", size_of::<Settings<3, 4>>()),
        ("PaperSchedule", size_of::<PaperSchedule>()),
        ("KalmanTable", size_of::<KalmanTable>()),
        ("InertialTable", size_of::<InertialTable>()),
        ("DefaultDamperMap", size_of::<DefaultDamperMap>()),
    ];
    for (name, bytes) in sizes {
        println!("size_of {name}: {bytes} bytes");
    }
    assert!(size_of::<State<4>>() <= 512);
    // 4.3 kB since the inertial filter's table (8 speeds x 3 gains, 1.96 kB) joined the Kalman
    // one: one configuration serves every wheel, and it can live in flash
    assert!(size_of::<Config<3, 4>>() <= 6144);
}
