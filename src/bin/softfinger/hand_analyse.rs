//! `softfinger analyse HAND_FILE`: the linear analysis of a hand's sampled closed loop
//! (`softfinger::hand_analysis`) for every gamma mode, as text, and its pole plot.

use std::path::Path;

use softfinger::general::HandDescription;
use softfinger::hand_analysis::{self, HandAnalysis, LoopMode, Stability, DEFAULT_STEP};

use crate::error::{CliError, CliResult};
use crate::pole_plot::{self, ModePoles};
use crate::table::{significant, Table};

/// Eigenvalues listed per mode at least (one per conjugate pair); every growing one is listed.
const MODES_SHOWN: usize = 6;
/// Neutral coordinates named before the list is cut.
const NEUTRAL_SHOWN: usize = 6;

/// The `analyse` command on a hand file: returns the text for standard output; with `plot`,
/// writes the pole plot there.
pub fn command(path: &Path, plot: Option<&Path>) -> CliResult<String> {
    let origin = path.display();
    let description =
        HandDescription::load(path).map_err(|error| CliError::new(error.to_string()))?;
    let analyses = hand_analysis::analyse_all(&description, DEFAULT_STEP)
        .map_err(|error| CliError::new(format!("{origin}: {error}")))?;
    let own_mode = description.controller.gamma_mode;
    let mut text = format!(
        "{}: {}\n{}\n\n",
        description.name,
        description.description,
        setting_lines(&description)
    );
    for analysis in &analyses {
        let marker = if analysis.mode == own_mode {
            "   <- this file's mode"
        } else {
            ""
        };
        text += &format!(
            "gamma_mode = {} ({}){marker}\n",
            analysis.mode.name(),
            analysis.mode.code()
        );
        text += &report(analysis);
        text += "\n";
    }
    if let Some(file) = plot {
        let modes: Vec<ModePoles> = analyses
            .iter()
            .map(|analysis| ModePoles {
                mode: analysis.mode,
                poles: analysis.eigenvalues.clone(),
                period: analysis.period,
            })
            .collect();
        let title = format!("{}: poles of the sampled closed loop", description.name);
        pole_plot::draw(&title, &modes, file)?;
        text += &format!("{}\n", file.display());
    }
    Ok(text)
}

/// The hand's size and what the analysis is.
fn setting_lines(description: &HandDescription) -> String {
    let dofs: Vec<&str> = description
        .object
        .degrees_of_freedom
        .iter()
        .map(|dof| dof.name())
        .collect();
    let joints: usize = description.fingers.iter().map(|f| f.joints.len()).sum();
    let integrator = match description.integrator_substeps {
        Some(substeps) => format!("fixed RK4, {substeps} substeps"),
        None => format!(
            "adaptive, tolerance {}",
            brief(
                description
                    .integrator_tolerance
                    .unwrap_or(softfinger::general::DEFAULT_INTEGRATOR_TOLERANCE)
            )
        ),
    };
    format!(
        "n_f = {}, {joints} joints, object DOFs {}; T_c = {} s; integrator {integrator}\n\
         One-period map (sample, then the plant over T_c) linearised about the initial grasp \
         with the reference held there,\nby central differences of whole periods, step {} \
         (m and rad; rates times T_c, forces over the stiffest normal contact stiffness)",
        description.fingers.len(),
        dofs.join(", "),
        brief(description.control_period),
        brief(DEFAULT_STEP),
    )
}

/// One gamma mode's coordinates, hold point, modes and verdict.
fn report(analysis: &HandAnalysis) -> String {
    let mut text = format!(
        "  {} coordinates; hold point max |F(z) - z| = {}\n",
        analysis.coordinates.len(),
        brief(analysis.hold_residual)
    );
    if !analysis.neutral.is_empty() {
        let mut names: Vec<&str> = analysis
            .neutral
            .iter()
            .take(NEUTRAL_SHOWN)
            .map(String::as_str)
            .collect();
        if analysis.neutral.len() > NEUTRAL_SHOWN {
            names.push("...");
        }
        text += &format!(
            "  {} neutral values left out (read by nothing, eigenvalue 1 each): {}\n",
            analysis.neutral.len(),
            names.join(", ")
        );
    }
    let unstable = analysis.unstable().count();
    let mut table = Table::new([
        "z",
        "|z|",
        "growth (1/s)",
        "frequency (Hz)",
        "main coordinates (relative size)",
    ]);
    for mode in analysis.modes.iter().take(MODES_SHOWN.max(unstable)) {
        table.push([
            complex(mode),
            format!("{:.7}", mode.eigenvalue.norm()),
            brief(mode.growth_rate),
            brief(mode.frequency),
            components(mode),
        ]);
    }
    let verdict = match analysis.stability() {
        Stability::Grows => {
            let noun = if unstable == 1 {
                "eigenvalue or pair"
            } else {
                "eigenvalues or pairs"
            };
            format!("the sampled loop grows ({unstable} {noun} outside the unit circle)")
        }
        Stability::Marginal => "the sampled loop is marginal (largest |z| within 1e-6 of 1)".into(),
        Stability::Decays => "the sampled loop decays".into(),
    };
    text += &format!(
        "  the largest-modulus of {} eigenvalues (one per conjugate pair)\n{}  spectral radius {:.7}, growth rate {} 1/s: {verdict}\n",
        analysis.eigenvalues.len(),
        table.to_text("    "),
        analysis.spectral_radius,
        brief(analysis.growth_rate),
    );
    text
}

/// `re ± im i` for a pair, `re` for a real eigenvalue.
fn complex(mode: &LoopMode) -> String {
    let z = mode.eigenvalue;
    if z.im == 0.0 {
        format!("{:.7}", z.re)
    } else {
        format!("{:.7} ± {:.7}i", z.re, z.im.abs())
    }
}

/// The largest eigenvector components, `name size`.
fn components(mode: &LoopMode) -> String {
    mode.components
        .iter()
        .map(|(name, size)| format!("{name} {size:.2}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Six significant digits.
fn brief(value: f64) -> String {
    significant(value, 6)
}
