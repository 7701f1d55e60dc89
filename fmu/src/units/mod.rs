//! The four simulation units and the parameter groups they share. Every group is declared once
//! here and used by each unit that has those parameters, so a name, unit or default exists in
//! one place only. Defaults are the paper's case A ([`Parameters::paper_case_a`]).

use softfinger::{GammaMode, ParameterError, Parameters};

use crate::declaration::{Builder, Integer, PerFinger, Real, Values, FINGERS};

pub mod controller;
pub mod erased;
pub mod general;
pub mod hand;
pub mod hand_hil;
pub mod manipulation;
pub mod trajectory;

/// The most control periods one fmi2DoStep of a planar unit may span: 200 s at the paper's
/// T_c = 2 ms: 22 ms of work for the closed loop, 7 ms for the hand on a quiet machine (a
/// million periods took 0.9 s and 0.4 s on a loaded one).
pub const MAX_PERIODS_PER_STEP: u64 = 100_000;

/// The integer fields of the planar plant's state that change as it runs: the contact set (a
/// bit per finger) and the count of contact events.
pub const PLANT_COUNTERS: [(&str, u64); 2] =
    [("contact_set", 1 << FINGERS), ("contact_events", u64::MAX)];

/// Fingertip stiffness and damping and the object mass: what the plant and the controller's
/// model of it share.
#[derive(Debug)]
pub struct ContactParameters {
    /// K[i], normal stiffness (N/m).
    stiffness: PerFinger<Real>,
    /// B[i], normal damping (N s/m).
    damping: PerFinger<Real>,
    /// m_o, object mass (kg).
    object_mass: Real,
}

impl ContactParameters {
    /// Declares `K[i]`, `B[i]` and `m_o`.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        ContactParameters {
            stiffness: builder.per_finger(|b, i| {
                b.real(format!("K[{i}]"), "N/m")
                    .describe(format!("Normal stiffness of fingertip {i}, eq. (2)"))
                    .parameter(defaults.fingertips[i.index].normal_stiffness())
            }),
            damping: builder.per_finger(|b, i| {
                b.real(format!("B[{i}]"), "N.s/m")
                    .describe(format!("Normal damping of fingertip {i}, eq. (2)"))
                    .parameter(defaults.fingertips[i.index].normal_damping())
            }),
            object_mass: builder
                .real("m_o", "kg")
                .describe("Mass of the grasped object, eq. (35)")
                .parameter(defaults.object.mass),
        }
    }

    /// Writes the values into `parameters`.
    pub fn apply(&self, values: &Values, parameters: &mut Parameters) {
        for (i, tip) in parameters.fingertips.iter_mut().enumerate() {
            tip.set_normal_stiffness(values.real(self.stiffness[i]));
            tip.set_normal_damping(values.real(self.damping[i]));
        }
        parameters.object.mass = values.real(self.object_mass);
    }
}

/// Finger masses, motor inertias and transmissions, eqs. (15), (16), (38).
#[derive(Debug)]
pub struct FingerParameters {
    /// m_f[i], moving finger mass (kg).
    mass: PerFinger<Real>,
    /// I_m[i], motor rotor inertia (kg m^2).
    motor_inertia: PerFinger<Real>,
    /// D[i], transmission, fingertip travel per motor angle (m/rad).
    transmission: PerFinger<Real>,
}

impl FingerParameters {
    /// Declares `m_f[i]`, `I_m[i]` and `D[i]`.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        FingerParameters {
            mass: builder.per_finger(|b, i| {
                b.real(format!("m_f[{i}]"), "kg")
                    .describe(format!("Moving mass of finger {i}, eq. (38)"))
                    .parameter(defaults.fingers[i.index].mass)
            }),
            motor_inertia: builder.per_finger(|b, i| {
                b.real(format!("I_m[{i}]"), "kg.m2")
                    .describe(format!(
                        "Rotor inertia of the motor of finger {i}, eq. (38)"
                    ))
                    .parameter(defaults.fingers[i.index].motor_inertia)
            }),
            transmission: builder.per_finger(|b, i| {
                b.real(format!("D[{i}]"), "m/rad")
                    .describe(format!(
                        "Transmission of finger {i}: fingertip travel per motor angle, x = D phi"
                    ))
                    .parameter(defaults.fingers[i.index].transmission)
            }),
        }
    }

    /// Writes the values into `parameters`.
    pub fn apply(&self, values: &Values, parameters: &mut Parameters) {
        for (i, finger) in parameters.fingers.iter_mut().enumerate() {
            finger.mass = values.real(self.mass[i]);
            finger.motor_inertia = values.real(self.motor_inertia[i]);
            finger.transmission = values.real(self.transmission[i]);
        }
    }
}

/// Object half-widths, fingertip radius and initial deformations, eq. (3).
#[derive(Debug)]
pub struct GeometryParameters {
    /// l[i], distance from the object's origin to its surface at contact i (m).
    half_width: PerFinger<Real>,
    /// r_tip, fingertip radius (m), the same for every fingertip.
    tip_radius: Real,
    /// d0[i], deformation of fingertip i at t = 0 (m).
    initial_deformation: PerFinger<Real>,
}

impl GeometryParameters {
    /// Declares `l[i]`, `r_tip` and `d0[i]`.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        GeometryParameters {
            half_width: builder.per_finger(|b, i| {
                b.real(format!("l[{i}]"), "m")
                    .describe(format!(
                        "Distance from the object's origin to its surface at contact {i}, eq. (3)"
                    ))
                    .parameter(defaults.object.contacts[i.index].half_width)
            }),
            tip_radius: builder
                .real("r_tip", "m")
                .describe("Radius of the hemispherical soft fingertips, eq. (3)")
                .parameter(defaults.fingertips[0].radius),
            initial_deformation: builder.per_finger(|b, i| {
                b.real(format!("d0[{i}]"), "m")
                    .describe(format!(
                        "Deformation of fingertip {i} at t = 0 (> 0 on the left, < 0 on the right), eq. (34)"
                    ))
                    .parameter(defaults.fingertips[i.index].initial_deformation[0])
            }),
        }
    }

    /// Writes the values into `parameters`.
    pub fn apply(&self, values: &Values, parameters: &mut Parameters) {
        let radius = values.real(self.tip_radius);
        for (i, tip) in parameters.fingertips.iter_mut().enumerate() {
            tip.radius = radius;
            tip.initial_deformation[0] = values.real(self.initial_deformation[i]);
        }
        for (i, contact) in parameters.object.contacts.iter_mut().enumerate() {
            contact.half_width = values.real(self.half_width[i]);
        }
    }
}

/// The planar plant's parameters as one group, in declaration order: contact (`K[i]`, `B[i]`, `m_o`),
/// fingers (`m_f[i]`, `I_m[i]`, `D[i]`) and geometry (`l[i]`, `r_tip`, `d0[i]`). The units that contain
/// the plant declare and apply it whole.
#[derive(Debug)]
pub struct PlantParameters {
    contact: ContactParameters,
    fingers: FingerParameters,
    geometry: GeometryParameters,
}

impl PlantParameters {
    /// Declares the contact, finger and geometry parameters.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        PlantParameters {
            contact: ContactParameters::declare(builder, defaults),
            fingers: FingerParameters::declare(builder, defaults),
            geometry: GeometryParameters::declare(builder, defaults),
        }
    }

    /// Writes the values into `parameters`.
    pub fn apply(&self, values: &Values, parameters: &mut Parameters) {
        self.contact.apply(values, parameters);
        self.fingers.apply(values, parameters);
        self.geometry.apply(values, parameters);
    }
}

/// Controller gains, gamma mode and control period, eq. (33).
#[derive(Debug)]
pub struct ControlParameters {
    /// Kp, position gain (1/s^2).
    position_gain: Real,
    /// Kv, velocity gain (1/s).
    velocity_gain: Real,
    /// gamma_mode, 0 none, 1 model, 2 planned, 3 delayed.
    gamma_mode: Integer,
    /// T_c, control period (s).
    period: Real,
}

impl ControlParameters {
    /// Declares Kp, Kv, gamma_mode and T_c.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        let controller = &defaults.controller;
        ControlParameters {
            position_gain: builder
                .real("Kp", "1/s2")
                .describe("Position gain of the object-space controller, eq. (33)")
                .parameter(controller.position_gain),
            velocity_gain: builder
                .real("Kv", "1/s")
                .describe("Velocity gain of the object-space controller, eq. (33)")
                .parameter(controller.velocity_gain),
            gamma_mode: builder
                .integer("gamma_mode")
                .describe(
                    "Treatment of the deformation effect gamma: 0 none, 1 model (index reduction \
                     of the contact constraint), 2 planned (feed-forward), 3 delayed (previous \
                     sample; unstable)",
                )
                .range(
                    GammaMode::ALL[0].code(),
                    GammaMode::ALL[GammaMode::ALL.len() - 1].code(),
                )
                .parameter(controller.gamma_mode.code()),
            period: builder
                .real("T_c", "s")
                .describe(
                    "Control period: the controller samples at k T_c and holds tau in between",
                )
                .parameter(controller.period),
        }
    }

    /// Writes the values into `parameters`; an unknown gamma_mode is the core's error.
    pub fn apply(
        &self,
        values: &Values,
        parameters: &mut Parameters,
    ) -> Result<(), ParameterError> {
        let controller = &mut parameters.controller;
        controller.position_gain = values.real(self.position_gain);
        controller.velocity_gain = values.real(self.velocity_gain);
        controller.gamma_mode = GammaMode::from_code(values.integer(self.gamma_mode))?;
        controller.period = values.real(self.period);
        Ok(())
    }
}

/// The trapezoidal desired motion of the task planner (Sec. 4.1).
#[derive(Debug)]
pub struct TrajectoryParameters {
    /// x_travel, distance of the move (m).
    travel: Real,
    /// t_move, duration of the move (s).
    duration: Real,
    /// accel_fraction, share of the move spent accelerating, in (0, 0.5].
    accel_fraction: Real,
    /// t_start, start of the move (s).
    start_time: Real,
    /// x_start, desired position before the move (m).
    start_position: Real,
}

impl TrajectoryParameters {
    /// Declares x_travel, t_move, accel_fraction, t_start and x_start.
    pub fn declare(builder: &mut Builder, defaults: &Parameters) -> Self {
        let trajectory = &defaults.trajectory;
        TrajectoryParameters {
            travel: builder
                .real("x_travel", "m")
                .describe("Distance of the desired object move (negative towards -x)")
                .parameter(trajectory.x_travel),
            duration: builder
                .real("t_move", "s")
                .describe("Duration of the desired object move")
                .parameter(trajectory.t_move),
            accel_fraction: builder
                .real("accel_fraction", "1")
                .describe(
                    "Share of t_move spent accelerating (and the same share braking), in (0, 0.5]",
                )
                .parameter(trajectory.accel_fraction),
            start_time: builder
                .real("t_start", "s")
                .describe("Time at which the desired move starts, from the experiment's start time")
                .parameter(trajectory.t_start),
            start_position: builder
                .real("x_start", "m")
                .describe("Desired object position before the move")
                .parameter(trajectory.x_start),
        }
    }

    /// Writes the values into `parameters`.
    pub fn apply(&self, values: &Values, parameters: &mut Parameters) {
        let trajectory = &mut parameters.trajectory;
        trajectory.x_travel = values.real(self.travel);
        trajectory.t_move = values.real(self.duration);
        trajectory.accel_fraction = values.real(self.accel_fraction);
        trajectory.t_start = values.real(self.start_time);
        trajectory.x_start = values.real(self.start_position);
    }
}
