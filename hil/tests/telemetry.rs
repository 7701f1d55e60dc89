//! Telemetry: every frame sent and received is a CSV row with host and board times, and the
//! rows are in the file (not in a user-space buffer) as soon as the exchange returns.

mod common;

use std::time::Instant;

use common::{grasp_torques, lockstep_config, test_driver_config, LinkKind, RunningEmulator};
use softfinger_hil::emulator::EmulatorEvent;
use softfinger_hil::telemetry::Telemetry;
use softfinger_hil::{BoardDriver, Calibration, HandDriver, SafeStopReason};

fn rows(path: &std::path::Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|line| line.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn every_frame_is_a_row_on_disk_before_the_exchange_returns() {
    let mut config = lockstep_config();
    config.faults.corrupt_crc_every = Some(4);
    let emulator = RunningEmulator::start(config, LinkKind::PseudoTerminal);
    let directory =
        std::env::temp_dir().join(format!("softfinger-hil-telemetry-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let path = directory.join("telemetry.csv");
    let telemetry = Telemetry::create(&path, 2, Instant::now()).unwrap();
    let mut driver = BoardDriver::connect(
        &emulator.device,
        Calibration::shipped().unwrap(),
        test_driver_config(),
        Some(telemetry),
    )
    .unwrap();
    let mut answered = 0;
    for _ in 0..5 {
        if driver.exchange(&grasp_torques()).is_ok() {
            answered += 1;
        }
    }
    assert_eq!(answered, 4, "the 4th answer has a corrupted CRC");
    driver.safe_stop(SafeStopReason::SessionEnd).unwrap();
    // Read while the driver (and its file) is still open: nothing waits in a buffer.
    let table = rows(&path);
    let header = &table[0];
    assert_eq!(
        header.join(","),
        "host_time_us,direction,message,sequence,command_flags,board_time_us,fault_flags,status,\
         current[1],current[2],encoder_counts[1],encoder_counts[2],tactile_force_counts[1],\
         tactile_force_counts[2],centroid_u_counts[1],centroid_u_counts[2],centroid_v_counts[1],\
         centroid_v_counts[2],note"
    );
    for row in &table {
        assert_eq!(row.len(), header.len(), "{row:?}");
    }
    let kinds: Vec<String> = table[1..]
        .iter()
        .map(|row| format!("{} {}", row[1], row[2]))
        .collect();
    let mut expected = vec!["sent hello", "received board_info"];
    for exchange in 1..=5 {
        expected.push("sent command");
        expected.push(if exchange == 4 {
            "received rejected"
        } else {
            "received state"
        });
    }
    expected.push("sent command");
    assert_eq!(kinds, expected);
    // The 5th state echoes command 5 at board time 5 periods, with both encoders and pads.
    let state = &table[12];
    assert_eq!((state[3].as_str(), state[5].as_str()), ("5", "10000"));
    assert!(state[10].parse::<i64>().unwrap() > 0);
    assert!(state[12].parse::<i64>().unwrap() > 3000);
    assert_eq!(table[10][18], "crc");
    // The safe stop: STOP (2) without ENABLE, zero currents.
    let safe_stop = table.last().unwrap();
    assert_eq!(
        (
            safe_stop[3].as_str(),
            safe_stop[4].as_str(),
            safe_stop[8].as_str()
        ),
        ("6", "2", "0")
    );
    let host_times: Vec<u128> = table[1..]
        .iter()
        .map(|row| row[0].parse().unwrap())
        .collect();
    assert!(host_times.windows(2).all(|pair| pair[0] <= pair[1]));
    emulator.wait_for(|event| matches!(event, EmulatorEvent::SafeStopReceived { .. }));
    drop(driver);
    std::fs::remove_dir_all(&directory).unwrap();
}
