//! The real-time path of SoftFingerHandHIL allocates nothing after initialisation: a counting
//! global allocator around 500 master cycles through the C ABI (set the torques, fmi2DoStep
//! paced in real time, get every output) against the emulator binary in lockstep over UDP. The
//! emulator runs in its own process, and this file holds a single test, so nothing else
//! allocates while it counts.
// Unsafe code allowed: a counting global allocator and the library's C functions.
#![allow(unsafe_code)]

#[path = "../../tests/support/counting_allocator.rs"]
mod counting_allocator;
#[path = "support/hil.rs"]
mod support;

use softfinger_fmu::abi::{fmi2GetBoolean, fmi2GetInteger, fmi2GetReal, fmi2SetReal};
use softfinger_fmu::declaration::{Causality, Kind};
use softfinger_fmu::ffi::FMI2_OK;

use counting_allocator::allocations;
use support::{hil_unit, Emulator};

#[test]
fn real_time_steps_do_not_allocate() {
    let emulator = Emulator::start(&["--udp", "127.0.0.1:0", "--mode", "lockstep"]);
    let mut unit = hil_unit("no allocation", &emulator.device);
    assert_eq!(unit.set("realtime", 1.0), FMI2_OK);
    // A loaded test machine must not turn a late step into a fault (which allocates its text).
    assert_eq!(unit.set("late_tolerance", 1.0), FMI2_OK);
    assert_eq!(unit.initialize(), FMI2_OK, "{:?}", unit.log());
    let outputs = |kind| -> Vec<u32> {
        (0..unit.declaration.variables.len() as u32)
            .filter(|&r| {
                let variable = &unit.declaration.variables[r as usize];
                variable.causality == Causality::Output && variable.kind == kind
            })
            .collect()
    };
    let (reals, integers, booleans) = (
        outputs(Kind::Real),
        outputs(Kind::Integer),
        outputs(Kind::Boolean),
    );
    let torques = [unit.reference("tau[1]"), unit.reference("tau[2]")];
    let mut real_values = vec![0.0; reals.len()];
    let mut integer_values = vec![0; integers.len()];
    let mut boolean_values = vec![0; booleans.len()];
    let grasp = [6.36e-4, -6.36e-4];
    let mut cycle = |step: usize| {
        // SAFETY: a live component and arrays of the stated lengths.
        unsafe {
            assert_eq!(
                fmi2SetReal(unit.component, torques.as_ptr(), 2, grasp.as_ptr()),
                FMI2_OK
            );
            assert_eq!(unit.step(step as f64 * 0.002, 0.002), FMI2_OK);
            let component = unit.component;
            assert_eq!(
                fmi2GetReal(
                    component,
                    reals.as_ptr(),
                    reals.len(),
                    real_values.as_mut_ptr()
                ),
                FMI2_OK
            );
            assert_eq!(
                fmi2GetInteger(
                    component,
                    integers.as_ptr(),
                    integers.len(),
                    integer_values.as_mut_ptr()
                ),
                FMI2_OK
            );
            assert_eq!(
                fmi2GetBoolean(
                    component,
                    booleans.as_ptr(),
                    booleans.len(),
                    boolean_values.as_mut_ptr()
                ),
                FMI2_OK
            );
        }
    };
    for step in 0..10 {
        cycle(step);
    }
    let before = allocations();
    for step in 10..510 {
        cycle(step);
    }
    let counted = allocations() - before;
    assert_eq!(counted, 0, "500 real-time cycles allocated {counted} times");
    assert_eq!(unit.get("hil_fault"), 0.0, "{:?}", unit.log());
}
