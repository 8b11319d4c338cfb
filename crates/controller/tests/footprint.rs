//! Memory footprint of the controller's types, as `core::mem::size_of` reports it (the same on
//! `thumbv7em-none-eabihf`: every field is an `f32`, `u32`, `u16`, `u8` or `bool`, aligned to at
//! most 4 bytes on both targets). `firmware/build.sh` prints these lines; the bounds are
//! compile-time asserted in the firmware too.

use core::mem::size_of;

use semiactive_controller::{
    Config, DefaultDamperMap, KalmanTable, PaperSchedule, Settings, State,
};

#[test]
fn footprint() {
    let sizes = [
        ("State<4> (per wheel, RAM)", size_of::<State<4>>()),
        ("Config<3, 4> (RAM or flash)", size_of::<Config<3, 4>>()),
        ("Settings<3, 4> (construction only)", size_of::<Settings<3, 4>>()),
        ("PaperSchedule", size_of::<PaperSchedule>()),
        ("KalmanTable", size_of::<KalmanTable>()),
        ("DefaultDamperMap", size_of::<DefaultDamperMap>()),
    ];
    for (name, bytes) in sizes {
        println!("size_of {name}: {bytes} bytes");
    }
    assert!(size_of::<State<4>>() <= 512);
    assert!(size_of::<Config<3, 4>>() <= 4096);
}
