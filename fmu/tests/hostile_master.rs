//! Masters that misuse the units (issue 15): damaged and forged serialized states, steps far
//! too long or too short, communication points that do not continue the last step. Every unit
//! with FMU states is tried, the paper's and those of the shipped hand files, through the
//! exported C functions. A case that does not return within a generous time fails the test
//! naming the case (a hang), and a panic would answer fmi2Fatal, which every case refuses.

#[path = "support/units.rs"]
mod support;

use std::sync::mpsc;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use softfinger_fmu::ffi::*;
use support::{units_with_states, Component, UnitUnderTest};

/// The byte masks every byte is flipped with.
const MASKS: [u8; 3] = [0x01, 0x80, 0xff];
/// Forged flips tried per unit at most (spread evenly over the blob).
const FORGED_FLIPS: usize = 400;
/// Longer than any case takes on a loaded machine: past it the case hangs.
const HANG: Duration = Duration::from_secs(60);

/// Runs `body` on its own thread; `body` names the case it is in through the `Case` it gets.
/// Fails when the whole body has not returned within `HANG` of the last case it started.
fn without_hang(body: impl FnOnce(&Case) + Send + 'static) {
    let case = Case(Arc::new(Mutex::new((
        String::from("start"),
        Instant::now(),
    ))));
    let (done, finished) = mpsc::channel();
    let watched = case.clone();
    let worker = std::thread::spawn(move || {
        body(&watched);
        let _ = done.send(());
    });
    loop {
        match finished.recv_timeout(Duration::from_secs(1)) {
            Ok(()) => break,
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
            Err(mpsc::RecvTimeoutError::Timeout) => {
                let (name, since) = case.0.lock().expect("not poisoned").clone();
                assert!(since.elapsed() < HANG, "hangs in case {name}");
            }
        }
    }
    if let Err(panic) = worker.join() {
        std::panic::resume_unwind(panic);
    }
}

#[derive(Clone)]
struct Case(Arc<Mutex<(String, Instant)>>);

impl Case {
    fn enter(&self, name: String) {
        *self.0.lock().expect("not poisoned") = (name, Instant::now());
    }
}

/// An instance of `unit` stepped a few periods, and between two samples for the paper's units
/// (which take any step).
fn stepped(unit: &UnitUnderTest) -> Component {
    let component = Component::initialized(unit);
    let period = unit.period();
    let mut time = 0.0;
    let mut steps = vec![period; 5];
    if !unit.generated {
        steps.push(period / 2.0);
    }
    for step in steps {
        assert_eq!(component.step(time, step), FMI2_OK, "{}", unit.name());
        time += step;
    }
    component
}

/// The blob with a valid CRC-32 again after a change.
fn reseal(bytes: &mut [u8]) {
    let body = bytes.len() - 4;
    let checksum = crc32fast::hash(&bytes[..body]);
    bytes[body..].copy_from_slice(&checksum.to_le_bytes());
}

#[test]
fn every_byte_flip_of_every_units_state_is_refused() {
    without_hang(|case| {
        for unit in units_with_states() {
            let component = stepped(&unit);
            let mut bytes = component.serialized_state();
            let (status, state) = component.deserialize(&bytes);
            assert_eq!(status, FMI2_OK, "{}: the intact state", unit.name());
            assert_eq!(component.free_state(state), FMI2_OK);
            for index in 0..bytes.len() {
                for mask in MASKS {
                    case.enter(format!("{} byte {index} ^ {mask:#04x}", unit.name()));
                    bytes[index] ^= mask;
                    let (status, state) = component.deserialize(&bytes);
                    assert!(
                        status == FMI2_ERROR && state.is_null(),
                        "{}: byte {index} of {} ^ {mask:#04x} is accepted ({status})",
                        unit.name(),
                        bytes.len()
                    );
                    bytes[index] ^= mask;
                }
            }
            println!(
                "{}: {} flips of a {}-byte state refused",
                unit.name(),
                MASKS.len() * bytes.len(),
                bytes.len()
            );
        }
    });
}

/// Checksums guard against damage, not against a master that recomputes them: a flip with a
/// valid CRC-32 is refused by the field checks, or restores a state that steps and reads
/// without a panic (fmi2Fatal) or a hang.
#[test]
fn forged_states_with_a_valid_checksum_never_panic_or_hang() {
    without_hang(|case| {
        for unit in units_with_states() {
            let component = stepped(&unit);
            let original = component.serialized_state();
            let flips = original.len() * MASKS.len();
            let stride = flips.div_ceil(FORGED_FLIPS);
            let (mut refused, mut restored) = (0, 0);
            for flip in (0..flips).step_by(stride) {
                let (index, mask) = (flip / MASKS.len(), MASKS[flip % MASKS.len()]);
                // The checksum itself is not forged.
                if index >= original.len() - 4 {
                    continue;
                }
                case.enter(format!("{} forged byte {index} ^ {mask:#04x}", unit.name()));
                let mut bytes = original.clone();
                bytes[index] ^= mask;
                reseal(&mut bytes);
                let (status, state) = component.deserialize(&bytes);
                assert_ne!(status, FMI2_FATAL, "{}: byte {index}", unit.name());
                if status != FMI2_OK {
                    refused += 1;
                    continue;
                }
                let status = component.set_state(state);
                assert_ne!(status, FMI2_FATAL, "{}: byte {index}", unit.name());
                if status == FMI2_OK {
                    restored += 1;
                    if let Some(time) = component.time() {
                        let status = component.step(time, unit.period());
                        assert_ne!(status, FMI2_FATAL, "{}: byte {index}", unit.name());
                    }
                    assert_ne!(component.read_outputs(), FMI2_FATAL, "{}", unit.name());
                } else {
                    refused += 1;
                }
                assert_eq!(component.free_state(state), FMI2_OK);
            }
            println!(
                "{}: of {} forged flips, {refused} refused, {restored} restored and stepped",
                unit.name(),
                refused + restored
            );
        }
    });
}

#[test]
fn steps_far_too_long_or_too_short_are_refused_naming_the_bound() {
    without_hang(|case| {
        for unit in units_with_states() {
            for step in [1e9, 1e300, 1e-300] {
                case.enter(format!("{} step {step:e}", unit.name()));
                let component = Component::initialized(&unit);
                let started = Instant::now();
                let status = component.step(0.0, step);
                let elapsed = started.elapsed();
                // Only the pure functions of time take a step of any length, up to 2^52 periods.
                let unbounded =
                    unit.name().ends_with("Task") || unit.name() == "TrapezoidalTrajectory";
                let expected = if unbounded && step == 1e9 {
                    FMI2_OK
                } else {
                    FMI2_ERROR
                };
                assert_eq!(status, expected, "{} step {step:e}", unit.name());
                println!(
                    "{}: fmi2DoStep(0, {step:e}) answered {status} in {:.1} us",
                    unit.name(),
                    elapsed.as_secs_f64() * 1e6
                );
            }
        }
    });
}

#[test]
fn a_communication_point_continues_the_last_step_within_a_share_of_the_period() {
    // Far from the start the tolerance stays a share of the period, not of the time.
    let start = 1e9;
    for unit in units_with_states()
        .into_iter()
        .filter(|unit| !unit.generated)
    {
        let period = unit.period();
        let component = Component::initialized_at(&unit, start);
        assert_eq!(
            component.step(start + 0.5, period),
            FMI2_ERROR,
            "{}",
            unit.name()
        );
        let component = Component::initialized_at(&unit, start);
        assert_eq!(component.step(start, period), FMI2_OK, "{}", unit.name());
        assert_eq!(
            component.step(start + period, period),
            FMI2_OK,
            "{}",
            unit.name()
        );
    }
}
