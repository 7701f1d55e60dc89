//! An independent reference integration of the two-finger plant, shared by the plant tests and
//! the benchmark's baseline.

use softfinger::plant::PlantModel;

/// Eqs. (2), (3), (15), (16), (35), (38) written again, independently of the plant, with the
/// unilateral law as max/min of the spring-damper force.
pub struct Reference {
    effective_mass: [f64; 2],
    stiffness: f64,
    damping: f64,
    offset: [f64; 2],
    object_mass: f64,
}

impl Reference {
    /// Derivative of [x_1, x_2, v_1, v_2, x_o, v_o] with fingertip forces u (N).
    pub fn derivative(&self, y: &[f64; 6], u: &[f64; 2]) -> [f64; 6] {
        let mut force = [0.0; 2];
        for i in 0..2 {
            let d = y[i] - y[4] - self.offset[i];
            let spring = self.stiffness * d + self.damping * (y[2 + i] - y[5]);
            force[i] = if i == 0 {
                if d > 0.0 {
                    spring.max(0.0)
                } else {
                    0.0
                }
            } else if d < 0.0 {
                spring.min(0.0)
            } else {
                0.0
            };
        }
        [
            y[2],
            y[3],
            (u[0] - force[0]) / self.effective_mass[0],
            (u[1] - force[1]) / self.effective_mass[1],
            y[5],
            (force[0] + force[1]) / self.object_mass,
        ]
    }

    pub fn rk4(&self, y: &mut [f64; 6], u: &[f64; 2], h: f64) {
        let shifted = |y: &[f64; 6], k: &[f64; 6], scale: f64| {
            let mut out = *y;
            for j in 0..6 {
                out[j] += scale * k[j];
            }
            out
        };
        let k1 = self.derivative(y, u);
        let k2 = self.derivative(&shifted(y, &k1, h / 2.0), u);
        let k3 = self.derivative(&shifted(y, &k2, h / 2.0), u);
        let k4 = self.derivative(&shifted(y, &k3, h), u);
        for j in 0..6 {
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
    }
}

impl Reference {
    /// The reference for a two-finger plant with equal fingertips.
    pub fn of(plant: &PlantModel) -> Reference {
        Reference {
            effective_mass: [plant.effective_mass(0), plant.effective_mass(1)],
            stiffness: plant.contact_constants(0).0,
            damping: plant.contact_constants(0).1,
            offset: [plant.offset(0), plant.offset(1)],
            object_mass: plant.object_mass(),
        }
    }
}
