//! The observer of a hand without pads allocates nothing per period: a counting global
//! allocator around 500 updates of the estimate, the fingers moving and the contacts opening
//! and closing. This file holds a single test, so nothing else allocates while it counts.

use std::time::Duration;

use softfinger::Parameters;
use softfinger_hil::calibration::XM430_CALIBRATION;
use softfinger_hil::driver::FingerMeasurement;
use softfinger_hil::estimate::Estimator;
use softfinger_hil::protocol::{BoardStatus, FaultFlags};
use softfinger_hil::{Calibration, HandReading};

#[path = "../../tests/support/counting_allocator.rs"]
mod counting_allocator;
use counting_allocator::allocations;

fn reading(k: u32) -> HandReading {
    // Both fingers swing 4 mm in and out of the object (contacts close and open).
    let swing = 0.004 * (f64::from(k) * 0.02).sin();
    let fingers = [
        FingerMeasurement {
            position: -0.0425 + swing,
            velocity: Some(0.0),
            motor_torque: Some(6e-4),
            ..FingerMeasurement::default()
        },
        FingerMeasurement {
            position: 0.0425 - swing,
            velocity: Some(0.0),
            motor_torque: Some(-6e-4),
            ..FingerMeasurement::default()
        },
    ];
    HandReading::new(
        k,
        f64::from(k) * 0.002,
        FaultFlags(0),
        BoardStatus(0),
        Duration::ZERO,
        &fingers,
    )
}

#[test]
fn observer_updates_do_not_allocate() {
    let calibration = Calibration::parse(XM430_CALIBRATION, "xm430-w350-pair.toml").unwrap();
    let estimator = Estimator::new(&Parameters::paper_case_a(), &calibration, 0.002).unwrap();
    let mut estimate = estimator.first(&reading(0)).unwrap();
    let readings: Vec<HandReading> = (1..=510).map(reading).collect();
    for reading in &readings[..10] {
        estimator.update(&mut estimate, reading).unwrap();
    }
    let (mut opened, mut closed) = (false, false);
    let before = allocations();
    for reading in &readings[10..] {
        estimator.update(&mut estimate, reading).unwrap();
        opened |= !estimate.contact[0];
        closed |= estimate.contact[0];
    }
    let after = allocations();
    assert_eq!(
        after - before,
        0,
        "500 updates allocated {} times",
        after - before
    );
    assert!(opened && closed, "the contacts opened and closed");
}
