//! `cargo run --release -p fmu-build`: builds the shared library and writes every unit's FMU
//! and `SoftFingerSystem.ssp` into `<target>/fmu`, and the FMI cross-check reference results
//! into `<target>/cross-check` (`<target>` is `CARGO_TARGET_DIR` or `<workspace>/target`).

use std::process::ExitCode;

fn main() -> ExitCode {
    if std::env::args().len() > 1 {
        eprintln!(
            "fmu-build takes no arguments; it writes into {}",
            fmu_build::output_directory().display()
        );
        return ExitCode::FAILURE;
    }
    match fmu_build::build_all() {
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
