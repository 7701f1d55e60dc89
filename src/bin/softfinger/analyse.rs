//! `softfinger analyse`: the linear analysis of a scenario's closed loop for every gamma mode
//! (a hand file goes to `hand_analyse.rs`).

use std::path::Path;

use nalgebra::Complex;
use softfinger::analysis::{self, ContinuousAnalysis, SampledAnalysis};
use softfinger::{GammaMode, Parameters, Scenario};

use crate::error::{CliError, CliResult};
use crate::hand_analyse;
use crate::pole_plot::{self, ModePoles};
use crate::table::{significant, Table};

/// How many of the largest-modulus sampled-data poles are listed.
const POLES_SHOWN: usize = 6;
/// Significant digits of the printed numbers.
const DIGITS: usize = 6;

/// The `analyse` command on a scenario or, when the file has fingers, a hand file: returns the
/// text for standard output; with `plot`, writes the pole plot there.
pub fn command(path: &Path, plot: Option<&Path>) -> CliResult<String> {
    if softfinger::hand_sweep::is_hand_file(path) {
        return hand_analyse::command(path, plot);
    }
    let scenario = Scenario::load(path)?;
    let parameters = &scenario.parameters;
    let own_mode = parameters.controller.gamma_mode;
    let mut text = format!(
        "{}: {}\n{}\n\n",
        scenario.name,
        scenario.description,
        parameter_line(parameters)
    );
    let mut poles = Vec::new();
    for mode in GammaMode::ALL {
        let sampled = analysis::sampled(parameters, mode)
            .map_err(|error| CliError::new(format!("{}: {error}", path.display())))?;
        let marker = if mode == own_mode {
            "   <- this scenario's mode"
        } else {
            ""
        };
        text += &format!("gamma_mode = {} ({}){marker}\n", mode.name(), mode.code());
        text += &continuous_report(&analysis::continuous(parameters, mode));
        text += &sampled_report(&sampled, parameters.controller.period);
        text += "\n";
        poles.push(ModePoles {
            mode,
            poles: sampled.poles,
            period: parameters.controller.period,
        });
    }
    if let Some(file) = plot {
        let title = format!("{}: poles of the sampled closed loop", scenario.name);
        pole_plot::draw(&title, &poles, file)?;
        text += &format!("{}\n", file.display());
    }
    Ok(text)
}

/// The parameters the analysis depends on, in one line.
fn parameter_line(parameters: &Parameters) -> String {
    let list = |values: Vec<f64>| {
        values
            .iter()
            .map(|v| brief(*v))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let tips = &parameters.fingertips;
    let controller = &parameters.controller;
    format!(
        "m_o = {} kg; K = {} N/m; B = {} N s/m; Kp = {} 1/s^2; Kv = {} 1/s; T_c = {} s",
        brief(parameters.object.mass),
        list(tips.iter().map(|t| t.normal_stiffness()).collect()),
        list(tips.iter().map(|t| t.normal_damping()).collect()),
        brief(controller.position_gain),
        brief(controller.velocity_gain),
        brief(controller.period),
    )
}

fn continuous_report(analysis: &ContinuousAnalysis) -> String {
    if analysis.coefficients.is_empty() {
        return format!("  continuous loop: {}\n", analysis.note);
    }
    let mut text = format!(
        "  continuous loop ({}):\n    {} = 0\n",
        analysis.note,
        polynomial(&analysis.coefficients)
    );
    let roots: Vec<String> = conjugate_pairs(&analysis.roots)
        .map(|root| complex(root, root.im != 0.0, brief))
        .collect();
    let rightmost = analysis
        .roots
        .iter()
        .map(|root| root.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let verdict = if rightmost < 0.0 {
        "Hurwitz (every root in the open left half-plane)"
    } else {
        "not Hurwitz"
    };
    text += &format!(
        "    roots (1/s): {}\n    largest real part {} 1/s: {verdict}\n",
        roots.join(", "),
        brief(rightmost)
    );
    text
}

fn sampled_report(analysis: &SampledAnalysis, period: f64) -> String {
    let mut table = Table::new(["z", "|z|", "s = ln(z)/T_c (1/s)"]);
    let mut shown = 0;
    for pole in conjugate_pairs(&analysis.poles) {
        if shown >= POLES_SHOWN {
            break;
        }
        let paired = pole.im != 0.0;
        shown += if paired { 2 } else { 1 };
        table.push([
            complex(pole, paired, near_one),
            near_one(pole.norm()),
            complex(pole.ln() / period, paired, brief),
        ]);
    }
    let trend = if analysis.spectral_radius > 1.0 {
        "grows"
    } else {
        "decays"
    };
    format!(
        "  sampled-data loop at T_c = {} s: the {shown} largest-modulus of {} poles\n{}    spectral radius {}, growth rate {} 1/s: the sampled loop {trend}\n",
        brief(period),
        analysis.poles.len(),
        table.to_text("    "),
        near_one(analysis.spectral_radius),
        brief(analysis.growth_rate),
    )
}

/// Each real value, and each conjugate pair once (the member with positive imaginary part), in
/// the given order. The values are the eigenvalues of a real matrix, so pairs are exact.
fn conjugate_pairs(values: &[Complex<f64>]) -> impl Iterator<Item = Complex<f64>> + '_ {
    values.iter().copied().filter(|value| value.im >= 0.0)
}

/// `re ± im i` for a conjugate pair, otherwise `re + im i` (or just `re` when real), each part
/// written by `number`.
fn complex(value: Complex<f64>, pair: bool, number: fn(f64) -> String) -> String {
    let real = number(value.re);
    if value.im == 0.0 {
        real
    } else if pair {
        format!("{real} ± {}i", number(value.im.abs()))
    } else {
        let sign = if value.im < 0.0 { '-' } else { '+' };
        format!("{real} {sign} {}i", number(value.im.abs()))
    }
}

/// [`DIGITS`] significant digits.
fn brief(value: f64) -> String {
    significant(value, DIGITS)
}

/// Seven decimals: enough to tell apart poles that crowd around z = 1.
fn near_one(value: f64) -> String {
    format!("{value:.7}")
}

/// A polynomial in s from its coefficients, highest power first; zero terms are left out.
fn polynomial(coefficients: &[f64]) -> String {
    let degree = coefficients.len().saturating_sub(1);
    let mut text = String::new();
    for (index, &coefficient) in coefficients.iter().enumerate() {
        if coefficient == 0.0 {
            continue;
        }
        let power = degree - index;
        let variable = match power {
            0 => String::new(),
            1 => "s".to_string(),
            _ => format!("s^{power}"),
        };
        let magnitude = coefficient.abs();
        let factor = if magnitude == 1.0 && power > 0 {
            String::new()
        } else if power > 0 {
            format!("{} ", brief(magnitude))
        } else {
            brief(magnitude)
        };
        let sign = if coefficient < 0.0 { "-" } else { "+" };
        if text.is_empty() {
            text = if coefficient < 0.0 {
                "-".into()
            } else {
                String::new()
            };
        } else {
            text += &format!(" {sign} ");
        }
        text += &factor;
        text += &variable;
    }
    if text.is_empty() {
        "0".into()
    } else {
        text
    }
}
