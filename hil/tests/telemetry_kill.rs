//! The telemetry guarantee on kill -9 (docs/hil-protocol.md, section 7): a child process (this
//! test binary, re-run as `child`) exchanges with an in-process emulator and prints each
//! sequence number whose exchange returned; the parent kills it with SIGKILL mid-run and finds
//! every such exchange's command and state rows in the file, in whole rows.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::Instant;

use common::{grasp_torques, lockstep_config, test_driver_config, LinkKind, RunningEmulator};
use softfinger_hil::telemetry::Telemetry;
use softfinger_hil::{BoardDriver, Calibration, HandDriver};

const CHILD_ENVIRONMENT: &str = "SOFTFINGER_HIL_TELEMETRY_CHILD";
/// Exchanges the parent waits for before it kills the child.
const BEFORE_KILL: u32 = 200;
/// The child stops by itself after this many (it is killed long before).
const CHILD_LIMIT: u32 = 1_000_000;

/// Runs only as the child: exchanges until killed.
#[test]
fn child() {
    let Some(path) = std::env::var_os(CHILD_ENVIRONMENT) else {
        return;
    };
    let emulator = RunningEmulator::start(lockstep_config(), LinkKind::Udp);
    let telemetry = Telemetry::create(&PathBuf::from(path), 2, Instant::now()).unwrap();
    let mut driver = BoardDriver::connect(
        &emulator.device,
        Calibration::shipped().unwrap(),
        test_driver_config(),
        Some(telemetry),
    )
    .unwrap();
    let mut stdout = std::io::stdout();
    for _ in 0..CHILD_LIMIT {
        let reading = driver.exchange(&grasp_torques()).unwrap();
        writeln!(stdout, "exchanged {}", reading.sequence).unwrap();
        stdout.flush().unwrap();
    }
}

#[test]
fn kill_9_loses_no_row_of_a_returned_exchange() {
    let directory =
        std::env::temp_dir().join(format!("softfinger-hil-kill-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let path = directory.join("telemetry.csv");
    let mut child = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "child", "--nocapture", "--test-threads", "1"])
        .env(CHILD_ENVIRONMENT, &path)
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut last_returned = 0;
    for line in BufReader::new(child.stdout.take().unwrap())
        .lines()
        .map_while(Result::ok)
    {
        if let Some(sequence) = line.strip_prefix("exchanged ") {
            last_returned = sequence.parse().unwrap();
            if last_returned >= BEFORE_KILL {
                // std's Child::kill sends SIGKILL.
                child.kill().unwrap();
                break;
            }
        }
    }
    child.wait().unwrap();
    assert!(last_returned >= BEFORE_KILL, "the child stopped early");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let columns = lines.next().unwrap().split(',').count();
    let mut commands = Vec::new();
    let mut states = Vec::new();
    for line in lines {
        let row: Vec<&str> = line.split(',').collect();
        assert_eq!(row.len(), columns, "a partial row: {line:?}");
        let sequence = row[3].parse::<u32>().ok();
        match (row[1], row[2]) {
            ("sent", "command") => commands.extend(sequence),
            ("received", "state") => states.extend(sequence),
            _ => {}
        }
    }
    for sequence in 1..=last_returned {
        assert!(commands.contains(&sequence), "command {sequence} lost");
        assert!(states.contains(&sequence), "state {sequence} lost");
    }
    std::fs::remove_dir_all(&directory).unwrap();
}
