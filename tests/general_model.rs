//! The general model against itself and against finite differences, for every shipped hand:
//! eq. (20) is an identity along the plant's own trajectory (accelerations from the
//! dynamics, so the residual is round-off); G, G_dot (the Hessian term of eq. 14), I*, P*, A
//! and A_dot (the paper's W R and W R') agree with central differences; gamma1..3 equal a
//! direct computation from the simulated deformation.

use nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3, Vector4};
use softfinger::general::*;

const HANDS: [&str; 3] = [
    "kim-two-finger",
    "planar-three-finger",
    "spatial-three-finger",
];

fn hand(name: &str) -> HandModel {
    let path = format!("{}/examples/hands/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    HandModel::new(&HandDescription::load(std::path::Path::new(&path)).unwrap()).unwrap()
}

/// A plant in motion: the closed loop for `periods`, then joint velocities and the active
/// object twist perturbed so that every velocity-product term is exercised.
fn moving_plant(hand: &HandModel, periods: usize, seed: u64) -> HandData {
    let mut closed_loop = GeneralClosedLoop::new(hand).unwrap();
    for _ in 0..periods {
        closed_loop.step().unwrap();
    }
    let mut plant = closed_loop.plant().clone();
    let mut values = plant.state_values().to_vec();
    let n = hand.joint_count();
    let mut random = seed;
    let mut next = move || {
        random = random
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((random >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for k in 0..n {
        values[n + k] += 0.05 * next();
    }
    let twist_start = 2 * n + 7;
    for dof in hand.object_degrees_of_freedom() {
        let scale = if dof.is_rotation() { 0.5 } else { 0.02 };
        values[twist_start + dof.twist_index()] += scale * next();
    }
    plant.set_state_values(hand, &values).unwrap();
    plant
}

#[test]
fn equation_20_is_an_identity_along_the_trajectory() {
    for name in HANDS {
        let hand = hand(name);
        let mut closed_loop = GeneralClosedLoop::new(&hand).unwrap();
        let mut worst: f64 = 0.0;
        for period in 0..300 {
            closed_loop.step().unwrap();
            if period % 10 == 0 {
                let terms = model_terms(&hand, closed_loop.plant());
                worst = worst.max(terms.residual().amax() / terms.scale());
            }
        }
        for seed in 1..=5 {
            let plant = moving_plant(&hand, 50, seed);
            let terms = model_terms(&hand, &plant);
            // Hands with revolute joints or a rotating object have velocity-product terms; the
            // paper's prismatic hand has none (constant I*, G and A).
            if name != "kim-two-finger" {
                assert!(
                    terms.gamma2.amax() > 0.0
                        && terms.gamma3.amax() > 0.0
                        && terms.beta.amax() > 0.0,
                    "{name}: no velocity terms"
                );
            }
            worst = worst.max(terms.residual().amax() / terms.scale());
        }
        println!("{name}: eq. (20) relative residual {worst:.2e}");
        assert!(worst < 1e-12, "{name}: {worst:e}");
    }
}

/// The rotation vector of a small rotation from its skew part (sin(angle) axis; the acos of
/// the trace would lose half the digits at these angles).
fn rotation_vector(rotation: &Matrix3<f64>) -> Vector3<f64> {
    let skew = (rotation - rotation.transpose()) * 0.5;
    Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)])
}

#[test]
fn kinematics_and_inertia_agree_with_finite_differences() {
    // Central differences with h = 1e-6 (rad or m): truncation ~ h^2 = 1e-12, round-off
    // ~ 1e-16 / h = 1e-10 relative; the bound 1e-7 relative leaves margin for both.
    let h = 1e-6;
    for name in HANDS {
        let hand = hand(name);
        let plant = moving_plant(&hand, 20, 7);
        let pose = plant.object_pose();
        let mut worst = [0.0f64; 4];
        for finger in 0..hand.finger_count() {
            let range = hand.finger_joint_range(finger);
            let q: Vec<f64> = plant.joint_positions()[range.clone()].to_vec();
            let qd: Vec<f64> = plant.joint_velocities()[range.clone()].to_vec();
            let n = q.len();
            let at = |q: &[f64], qd: &[f64]| hand.finger_kinematics(finger, q, qd, &pose);
            let here = at(&q, &qd);
            let shifted = |k: usize, sign: f64| {
                let mut p = q.clone();
                p[k] += sign * h;
                at(&p, &qd)
            };
            // G: position rows and the rotation about the tip axis.
            let g_scale = here.jacobian.amax();
            for k in 0..n {
                let (plus, minus) = (shifted(k, 1.0), shifted(k, -1.0));
                let linear = (plus.tip_position - minus.tip_position) / (2.0 * h);
                let omega = rotation_vector(&(plus.tip_rotation * minus.tip_rotation.transpose()))
                    / (2.0 * h);
                let column = Vector4::new(linear.x, linear.y, linear.z, here.tip_axis.dot(&omega));
                let error = (column - here.jacobian.column(k)).amax() / g_scale;
                worst[0] = worst[0].max(error);
            }
            // G_dot phi_dot (the Hessian of eq. 14 applied twice): d/ds G(q + s qd) qd.
            let along = |sign: f64| {
                let p: Vec<f64> = q.iter().zip(&qd).map(|(a, b)| a + sign * h * b).collect();
                at(&p, &qd).jacobian * DVector::from_column_slice(&qd)
            };
            let bias = (along(1.0) - along(-1.0)) / (2.0 * h);
            let bias_scale = here.tip_bias_acceleration.amax().max(1e-12);
            let error = (bias - DVector::from_column_slice(here.tip_bias_acceleration.as_slice()))
                .amax()
                / bias_scale;
            worst[1] = worst[1].max(error);
            // P*: phi_dot^T P* phi_dot = sum_ij (dM_kj/dq_i - 1/2 dM_ij/dq_k) qd_i qd_j.
            let derivative: Vec<_> = (0..n)
                .map(|i| (shifted(i, 1.0).mass_matrix - shifted(i, -1.0).mass_matrix) / (2.0 * h))
                .collect();
            let mut christoffel = DVector::zeros(n);
            for k in 0..n {
                for i in 0..n {
                    for j in 0..n {
                        christoffel[k] +=
                            (derivative[i][(k, j)] - 0.5 * derivative[k][(i, j)]) * qd[i] * qd[j];
                    }
                }
            }
            let scale = here.coriolis.amax().max(1e-12);
            worst[2] = worst[2].max((christoffel - &here.coriolis).amax() / scale);
            // I*: symmetric positive definite, and for the paper's prismatic finger the
            // closed form m_f + I_m / D^2 of eq. (38) divided by D^2.
            let mass = &here.mass_matrix;
            assert!(
                (mass - mass.transpose()).amax() <= 1e-15 * mass.amax(),
                "{name}"
            );
            assert!(mass.clone().cholesky().is_some(), "{name}");
            if name == "kim-two-finger" {
                let expected = 0.1025 + 7.83e-7 / (1.59e-4f64 * 1.59e-4);
                assert!((mass[(0, 0)] / expected - 1.0).abs() < 1e-15);
            }
            if name == "planar-three-finger" {
                // Two-link planar arm: links 0.05 m, COM at 0.025 m, m = 0.03 kg, I_zz =
                // 7e-6 kg m^2, reflected motor inertia 1e-6 / 0.01^2 = 0.01 kg m^2.
                let (m, l, c, i, motor) = (0.03, 0.05, 0.025, 7e-6, 0.01);
                let cos = q[1].cos();
                let m11 = 2.0 * i + m * c * c + m * (l * l + c * c + 2.0 * l * c * cos) + motor;
                let m12 = i + m * (c * c + l * c * cos);
                let m22 = i + m * c * c + motor;
                for (value, expected) in [
                    (mass[(0, 0)], m11),
                    (mass[(0, 1)], m12),
                    (mass[(1, 1)], m22),
                ] {
                    worst[3] = worst[3].max((value - expected).abs() / expected);
                }
            }
        }
        // A = W R: the velocity of the object's point at the fingertip centre, moving the pose
        // along the twist; A_dot (W R') along the plant's own motion.
        let twist = plant.object_twist();
        let linear = Vector3::new(twist[0], twist[1], twist[2]);
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        let moved = |s: f64| {
            let rotation = UnitQuaternion::from_scaled_axis(omega * s) * pose.rotation();
            ObjectPose::new(Vector3::from(pose.position) + linear * s, rotation)
        };
        let mut map_error: f64 = 0.0;
        for finger in 0..hand.finger_count() {
            let range = hand.finger_joint_range(finger);
            let kinematics = hand.finger_kinematics(
                finger,
                &plant.joint_positions()[range.clone()],
                &plant.joint_velocities()[range],
                &pose,
            );
            let tip = kinematics.tip_position;
            let point = |s: f64| {
                let p = moved(s);
                Vector3::from(p.position)
                    + p.rotation()
                        * pose.rotation().inverse()
                        * (tip - Vector3::from(pose.position))
            };
            let velocity = (point(h) - point(-h)) / (2.0 * h);
            let map = hand.contact_map(finger, &tip, &pose);
            let mapped = map * nalgebra::SMatrix::<f64, 6, 1>::from_column_slice(&twist);
            let normal = hand.contact_frame(finger, &pose).column(0).into_owned();
            let expected = Vector4::new(velocity.x, velocity.y, velocity.z, normal.dot(&omega));
            map_error = map_error.max((mapped - expected).amax() / expected.amax().max(1e-12));
        }
        println!(
            "{name}: FD relative errors G {:.1e}, G_dot phi_dot {:.1e}, P* {:.1e}, I* (closed form) {:.1e}, A {:.1e}",
            worst[0], worst[1], worst[2], worst[3], map_error
        );
        assert!(worst.iter().all(|&e| e < 1e-7), "{name}: {worst:?}");
        assert!(map_error < 1e-7, "{name}: {map_error}");
    }
}

/// The plant at t0, t0 + h, t0 + 2h under the held torques.
fn three_instants(plant: &HandData, hand: &HandModel, h: f64) -> [HandData; 3] {
    let torques = plant.joint_torques().to_vec();
    let mut middle = plant.clone();
    middle.advance(hand, &torques, h).unwrap();
    let mut last = middle.clone();
    last.advance(hand, &torques, h).unwrap();
    [plant.clone(), middle, last]
}

#[test]
fn contact_map_rate_and_gammas_agree_with_the_simulated_deformation() {
    // Central differences of the plant's own trajectory with h = 1e-4 s (integrated in RK4
    // substeps of at most T_c / substeps, whose error is far below the differences'):
    // truncation ~ (w h)^2 / 12 < 1e-4 for contact frequencies w below 100 rad/s, round-off
    // ~ 1e-16 x 0.1 m / h^2 = 1e-9 m/s^2.
    let h = 1e-4;
    for name in HANDS {
        let hand = hand(name);
        let mut worst = [0.0f64; 4];
        for seed in 1..=3 {
            let start = moving_plant(&hand, 40, seed);
            let [before, middle, after] = three_instants(&start, &hand, h);
            let terms = model_terms(&hand, &middle);
            let pose = middle.object_pose();
            let twist = middle.object_twist();
            let omega = Vector3::new(twist[3], twist[4], twist[5]);
            let (mut gamma1, mut gamma2, mut gamma3) = (
                DVector::zeros(hand.joint_count()),
                DVector::zeros(hand.joint_count()),
                DVector::zeros(hand.joint_count()),
            );
            for finger in 0..hand.finger_count() {
                let range = hand.finger_joint_range(finger);
                let q: Vec<f64> = middle.joint_positions()[range.clone()].to_vec();
                let qd: Vec<f64> = middle.joint_velocities()[range.clone()].to_vec();
                let kinematics = hand.finger_kinematics(finger, &q, &qd, &pose);
                let tip = |p: &HandData| {
                    hand.finger_kinematics(
                        finger,
                        &p.joint_positions()[range.clone()],
                        &qd,
                        &p.object_pose(),
                    )
                    .tip_position
                };
                // A_dot against the difference of A along the trajectory.
                let map = |p: &HandData| hand.contact_map(finger, &tip(p), &p.object_pose());
                let rate_fd = (map(&after) - map(&before)) / (2.0 * h);
                let tip_velocity = kinematics.tip_velocity.fixed_rows::<3>(0).into_owned();
                let rate = hand.contact_map_rate(finger, &tip_velocity, &twist, &pose);
                worst[0] = worst[0].max((rate_fd - rate).amax() / rate.amax().max(1e-9));
                // The deformation in the contact frame, differenced; its world rates.
                let d = |p: &HandData| Vector4::from(p.deformation(finger));
                let rate_local = (d(&after) - d(&before)) / (2.0 * h);
                let acceleration_local = (d(&after) - 2.0 * d(&middle) + d(&before)) / (h * h);
                let frame = hand.contact_frame(finger, &pose);
                let world = |v: &Vector4<f64>| {
                    let linear = frame * v.fixed_rows::<3>(0);
                    Vector4::new(linear.x, linear.y, linear.z, v[3])
                };
                let rate_world = world(&rate_local);
                let spin = omega.cross(&rate_world.fixed_rows::<3>(0).into_owned());
                let acceleration_world =
                    world(&acceleration_local) + Vector4::new(spin.x, spin.y, spin.z, 0.0);
                // Direct gamma1 = I* G^+ d_ddot; gamma2 = Q(d_dot); gamma3 = Q(A nu + d_dot) -
                // Q(A nu) - Q(d_dot) + I* G^+ [omega x d_dot; 0], with
                // Q(x) = C(G^+ x) - I* G^+ G_dot(G^+ x) G^+ x, from the public pieces.
                let inverse =
                    |x: &Vector4<f64>| hand.fingertip_pseudo_inverse(finger, &q, &pose, x);
                let inertia = &kinematics.mass_matrix;
                let quadratic = |x: &Vector4<f64>| {
                    let velocity = inverse(x);
                    let k = hand.finger_kinematics(finger, &q, velocity.as_slice(), &pose);
                    &k.coriolis - inertia * inverse(&k.tip_bias_acceleration)
                };
                let rigid = hand.contact_map(finger, &kinematics.tip_position, &pose)
                    * nalgebra::SMatrix::<f64, 6, 1>::from_column_slice(&twist);
                gamma1
                    .rows_mut(range.start, q.len())
                    .copy_from(&(inertia * inverse(&acceleration_world)));
                let q2 = quadratic(&rate_world);
                gamma2.rows_mut(range.start, q.len()).copy_from(&q2);
                let cross = quadratic(&(rigid + rate_world)) - quadratic(&rigid) - &q2
                    + inertia * inverse(&Vector4::new(spin.x, spin.y, spin.z, 0.0));
                gamma3.rows_mut(range.start, q.len()).copy_from(&cross);
            }
            for (slot, (direct, model)) in [
                (&gamma1, &terms.gamma1),
                (&gamma2, &terms.gamma2),
                (&gamma3, &terms.gamma3),
            ]
            .into_iter()
            .enumerate()
            {
                let scale = model.amax().max(1e-3 * terms.scale());
                worst[slot + 1] = worst[slot + 1].max((direct - model).amax() / scale);
            }
        }
        println!(
            "{name}: A_dot vs FD {:.1e}; gamma1 {:.1e}, gamma2 {:.1e}, gamma3 {:.1e} (relative, vs the differenced deformation)",
            worst[0], worst[1], worst[2], worst[3]
        );
        // The central-difference truncation (w h)^2 / 12 is 1e-6 to 4e-5 here (w^2 = K / m up
        // to 1e4 1/s^2); a wrong term would be off by order one.
        assert!(
            worst.iter().all(|&e| e < 2e-4),
            "{name}: A_dot, gammas {worst:?}"
        );
    }
}
