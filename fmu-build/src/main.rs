//! `cargo run --release -p fmu-build`: builds the shared library and writes every unit's FMU
//! and the SSP packages into `<target>/fmu` (the FMI 3.0 ones into `<target>/fmu/fmi3`), and the
//! FMI cross-check reference results into `<target>/cross-check` (`<target>` is
//! `CARGO_TARGET_DIR` or `<workspace>/target`).
//! `-- --hand FILE` writes the units of that hand file instead (see `docs/general-model.md`).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;

/// Packages the softfinger FMUs.
#[derive(Parser)]
#[command(about, long_about = None)]
struct Arguments {
    /// Hand description file (TOML): write its Hand, Controller, Task and Manipulation units
    /// instead of the paper's units. May be given more than once.
    #[arg(long = "hand", value_name = "FILE")]
    hands: Vec<PathBuf>,
}

fn main() -> ExitCode {
    let arguments = Arguments::parse();
    let written = if arguments.hands.is_empty() {
        fmu_build::build_all()
    } else {
        fmu_build::build_hands(&arguments.hands)
    };
    match written {
        Ok(written) => {
            for path in written {
                println!("{}", path.display());
            }
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("fmu-build: {error}");
            ExitCode::FAILURE
        }
    }
}
