//! The MJCF and URDF importer (`softfinger::general::import`): every element a hand file
//! cannot represent is refused with a message that names it and its line, one test each;
//! what it ignores is summarised in one line; and a small model's chain comes out in the
//! hand file's form. The comparison with MuJoCo itself is tests/python/test_import.py.

use softfinger::general::import::{
    default_controller, import_text, FingertipChoice, ImportError, ImportSettings, ImportedHand,
};
use softfinger::general::HandModel;

/// Two fingers of two hinges each on a fixed palm; `extra` goes into the first finger's
/// distal body, `sections` after the worldbody.
fn mjcf(extra: &str, sections: &str) -> String {
    format!(
        r#"<mujoco model="pair">
  <compiler angle="radian"/>
  <worldbody>
    <body name="palm" pos="0 0 0.1">
      <body name="a1" pos="0.05 0 0">
        <joint name="a_yaw" axis="0 0 1"/>
        <inertial pos="0.02 0 0" mass="0.02" diaginertia="1e-6 2e-6 2e-6"/>
        <body name="a2" pos="0.04 0 0">
          <joint name="a_pitch" axis="0 1 0"/>
          <geom name="a_tip" type="sphere" size="0.01" pos="0.04 0 0" mass="0.01"/>
          {extra}
        </body>
      </body>
      <body name="b1" pos="-0.05 0 0" euler="0 0 3.141592653589793">
        <joint name="b_yaw" axis="0 0 1"/>
        <inertial pos="0.02 0 0" mass="0.02" diaginertia="1e-6 2e-6 2e-6"/>
        <body name="b2" pos="0.04 0 0">
          <joint name="b_pitch" axis="0 1 0"/>
          <geom name="b_tip" type="sphere" size="0.01" pos="0.04 0 0" mass="0.01"/>
        </body>
      </body>
    </body>
  </worldbody>
  {sections}
</mujoco>
"#
    )
}

/// Equal to round-off (1e-15 m).
fn assert_close(actual: [f64; 3], expected: [f64; 3]) {
    let distance = (0..3)
        .map(|i| (actual[i] - expected[i]).abs())
        .fold(0.0, f64::max);
    assert!(distance < 1e-15, "{actual:?} != {expected:?}");
}

fn tips(names: &[&str]) -> Vec<FingertipChoice> {
    names.iter().map(|name| name.parse().unwrap()).collect()
}

/// Neither gravity nor internal forces: the tips start undeformed where they are, so that any
/// chain compiles (these tests are about the model, not the grasp).
fn kinematics_only() -> ImportSettings {
    let mut controller = default_controller(6);
    controller.internal_force = 0.0;
    ImportSettings {
        gravity: false,
        controller: Some(controller),
        ..ImportSettings::default()
    }
}

fn import_with(
    text: &str,
    fingertips: &[&str],
    settings: &ImportSettings,
) -> Result<ImportedHand, ImportError> {
    import_text(text, "model.xml", "model", &tips(fingertips), settings)
}

fn import(text: &str, fingertips: &[&str]) -> Result<ImportedHand, ImportError> {
    import_with(text, fingertips, &kinematics_only())
}

/// The refusal of `text`: its message, which must name `element` and the line it is on.
fn refusal(text: &str, fingertips: &[&str], element: &str, line_of: &str) -> String {
    let error = import(text, fingertips).expect_err("the import must be refused");
    let message = error.to_string();
    let line = text
        .lines()
        .position(|line| line.contains(line_of))
        .unwrap()
        + 1;
    assert!(
        message.starts_with(&format!("model.xml:{line}: {element}")),
        "expected line {line} and {element}: {message}"
    );
    message
}

#[test]
fn the_small_hand_imports_and_compiles_with_its_joint_names() {
    let imported = import(&mjcf("", ""), &["a_tip", "b_tip"]).unwrap();
    let description = &imported.description;
    assert_eq!(description.fingers.len(), 2);
    let finger = &description.fingers[0];
    let names: Vec<_> = finger
        .joints
        .iter()
        .map(|j| j.name.clone().unwrap())
        .collect();
    assert_eq!(names, ["a_yaw", "a_pitch"]);
    // The chain in the base frame (the body of the first joint): the second joint 0.04 m
    // along x, the tip sphere (the geom's centre and radius) 0.04 m beyond it.
    assert_close(finger.base_position, [0.05, 0.0, 0.1]);
    assert_close(finger.joints[1].offset, [0.04, 0.0, 0.0]);
    assert_close(finger.fingertip.offset, [0.04, 0.0, 0.0]);
    assert_eq!(finger.fingertip.radius, 0.01);
    // The sphere geom's own mass (0.01 kg, 2/5 m r^2) is the distal link's.
    assert_eq!(finger.joints[1].link_mass, 0.01);
    assert!((finger.joints[1].link_inertia[0][0] - 0.4 * 0.01 * 1e-4).abs() < 1e-18);
    // Two opposed fingertips: the default object sits midway, touching both.
    assert_close(description.object.position, [0.0, 0.0, 0.1]);
    HandModel::new(description).unwrap();
    let reparsed = softfinger::general::HandDescription::parse(&imported.text, "text").unwrap();
    assert_eq!(&reparsed, description);
}

#[test]
fn actuators_sensors_and_contact_filters_are_summarised_in_one_line() {
    let sections = r#"<actuator><motor joint="a_yaw"/><motor joint="b_yaw"/></actuator>
  <sensor><jointpos joint="a_yaw"/></sensor>
  <contact><exclude body1="a1" body2="b1"/></contact>"#;
    let imported = import(&mjcf("", sections), &["a_tip", "b_tip"]).unwrap();
    let summary = imported.notes.last().unwrap();
    assert_eq!(
        summary,
        "ignored (no part of the hand file): 2 <motor>, 1 <jointpos>, 1 <exclude>"
    );
    assert!(imported.text.contains(&format!("# {summary}\n")));
}

#[test]
fn a_tendon_is_refused() {
    let sections = r#"<tendon>
    <fixed name="couple"><joint joint="a_yaw" coef="1"/><joint joint="b_yaw" coef="1"/></fixed>
  </tendon>"#;
    let message = refusal(
        &mjcf("", sections),
        &["a_tip", "b_tip"],
        "<fixed name=\"couple\">",
        "<fixed",
    );
    assert!(message.contains("tendons couple joints"), "{message}");
}

#[test]
fn an_equality_connect_closed_loop_is_refused() {
    let sections = r#"<equality>
    <connect name="loop" body1="a2" body2="b2" anchor="0 0 0"/>
  </equality>"#;
    let message = refusal(
        &mjcf("", sections),
        &["a_tip", "b_tip"],
        "<connect name=\"loop\">",
        "<connect",
    );
    assert!(message.contains("close kinematic loops"), "{message}");
}

#[test]
fn an_equality_joint_coupling_is_refused() {
    let sections = r#"<equality>
    <joint name="coupled" joint1="a_yaw" joint2="b_yaw"/>
  </equality>"#;
    let message = refusal(
        &mjcf("", sections),
        &["a_tip", "b_tip"],
        "<joint name=\"coupled\">",
        "name=\"coupled\"",
    );
    assert!(message.contains("couple joints"), "{message}");
}

#[test]
fn a_free_floating_palm_is_refused() {
    let text = mjcf("", "").replace(
        r#"<body name="palm" pos="0 0 0.1">"#,
        "<body name=\"palm\" pos=\"0 0 0.1\">\n      <freejoint name=\"float\"/>",
    );
    let message = refusal(
        &text,
        &["a_tip", "b_tip"],
        "<freejoint name=\"float\">",
        "<freejoint",
    );
    assert!(message.contains("free-floating"), "{message}");
}

#[test]
fn ball_and_free_joint_types_are_refused() {
    let ball = mjcf(r#"<joint name="wobble" type="ball"/>"#, "");
    let message = refusal(
        &ball,
        &["a_tip", "b_tip"],
        "<joint name=\"wobble\">",
        "wobble",
    );
    assert!(message.contains("type=\"ball\""), "{message}");
    let free = mjcf(r#"<joint name="loose" type="free"/>"#, "");
    let message = refusal(
        &free,
        &["a_tip", "b_tip"],
        "<joint name=\"loose\">",
        "loose",
    );
    assert!(message.contains("free-floating"), "{message}");
}

#[test]
fn a_body_whose_mass_would_come_from_a_mesh_is_refused() {
    let text = mjcf(
        r#"<body name="pad" pos="0.01 0 0"><geom name="pad_mesh" type="mesh" mesh="pad"/></body>"#,
        "",
    );
    let message = refusal(
        &text,
        &["a_tip", "b_tip"],
        "<geom name=\"pad_mesh\">",
        "pad_mesh",
    );
    assert!(
        message.contains("body `pad` has no <inertial>"),
        "{message}"
    );
    // With an inertial, or a massless mesh, the same body imports.
    let with_inertial = mjcf(
        r#"<body name="pad" pos="0.01 0 0"><inertial pos="0 0 0" mass="0.001" diaginertia="1e-9 1e-9 1e-9"/><geom type="mesh" mesh="pad"/></body>"#,
        "",
    );
    import(&with_inertial, &["a_tip", "b_tip"]).unwrap();
    let massless = mjcf(
        r#"<body name="pad" pos="0.01 0 0"><geom type="mesh" mesh="pad" density="0"/></body>"#,
        "",
    );
    import(&massless, &["a_tip", "b_tip"]).unwrap();
}

#[test]
fn a_wrist_joint_shared_by_the_fingers_is_refused() {
    let text = mjcf("", "").replace(
        r#"<body name="palm" pos="0 0 0.1">"#,
        "<body name=\"palm\" pos=\"0 0 0.1\">\n      <joint name=\"wrist\" axis=\"1 0 0\"/>",
    );
    let message = refusal(
        &text,
        &["a_tip", "b_tip"],
        "<joint name=\"wrist\">",
        "wrist",
    );
    assert!(
        message.contains("moves fingertips `a_tip` and `b_tip`"),
        "{message}"
    );
}

#[test]
fn a_joint_on_no_fingertip_chain_is_refused() {
    let message = refusal(&mjcf("", ""), &["a_tip"], "<joint name=\"b_yaw\">", "b_yaw");
    assert!(message.contains("moves no named fingertip"), "{message}");
}

#[test]
fn a_non_zero_joint_reference_is_refused() {
    let text = mjcf("", "").replace(
        r#"name="b_pitch" axis="0 1 0""#,
        r#"name="b_pitch" axis="0 1 0" ref="0.3""#,
    );
    let message = refusal(
        &text,
        &["a_tip", "b_tip"],
        "<joint name=\"b_pitch\">",
        "b_pitch",
    );
    assert!(message.contains("ref"), "{message}");
}

#[test]
fn an_include_is_refused() {
    let message = refusal(
        &mjcf("", r#"<include file="other.xml"/>"#),
        &["a_tip", "b_tip"],
        "<include>",
        "<include",
    );
    assert!(message.contains("merge them into one file"), "{message}");
}

#[test]
fn an_orientation_given_twice_is_refused() {
    let text = mjcf("", "").replace(
        r#"<body name="a2" pos="0.04 0 0">"#,
        r#"<body name="a2" pos="0.04 0 0" quat="1 0 0 0" euler="0 0 1">"#,
    );
    let message = refusal(
        &text,
        &["a_tip", "b_tip"],
        "<body name=\"a2\">",
        "name=\"a2\"",
    );
    assert!(message.contains("quat, euler"), "{message}");
}

#[test]
fn fingertip_mistakes_are_named() {
    let text = mjcf("", "");
    let unknown = import(&text, &["a_tip", "nowhere"])
        .unwrap_err()
        .to_string();
    assert!(
        unknown.contains("fingertip `nowhere` is no body, site or sphere geom"),
        "{unknown}"
    );
    let fixed = import(&text, &["palm", "a_tip", "b_tip"])
        .unwrap_err()
        .to_string();
    assert!(fixed.contains("fingertip `palm` does not move"), "{fixed}");
    assert!("a_tip@1,2".parse::<FingertipChoice>().is_err());
    let offset: FingertipChoice = "a2@0.04,0,0".parse().unwrap();
    assert_eq!(offset.offset, [0.04, 0.0, 0.0]);
}

#[test]
fn a_finger_of_more_than_four_joints_is_refused() {
    let hinges = (1..=4)
        .map(|k| format!(r#"<joint name="extra{k}" axis="0 1 0"/>"#))
        .collect::<String>();
    let text = mjcf(&hinges, "");
    let message = import(&text, &["a_tip", "b_tip"]).unwrap_err().to_string();
    assert!(
        message.contains("moves with 6 joints; a finger of the hand file has 1 to 4"),
        "{message}"
    );
}

/// A URDF pair of one-joint fingers; `extra` goes inside the robot.
fn urdf(extra: &str, finger_b_type: &str) -> String {
    format!(
        r#"<robot name="pair">
  <link name="palm"/>
  <link name="a">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.02"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <link name="b">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.02"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="2e-6"/></inertial>
  </link>
  <joint name="a_joint" type="revolute">
    <parent link="palm"/><child link="a"/><origin xyz="0.05 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="b_joint" type="{finger_b_type}">
    <parent link="palm"/><child link="b"/><origin xyz="-0.05 0 0" rpy="0 0 3.141592653589793"/><axis xyz="0 0 1"/>
    {extra}
  </joint>
</robot>
"#
    )
}

#[test]
fn a_urdf_pair_imports() {
    let imported = import(&urdf("", "revolute"), &["a@0.04,0,0", "b@0.04,0,0"]).unwrap();
    let finger = &imported.description.fingers[1];
    assert_eq!(finger.joints[0].name.as_deref(), Some("b_joint"));
    assert_eq!(finger.joints[0].link_center_of_mass, [0.02, 0.0, 0.0]);
}

#[test]
fn a_mimic_joint_is_refused() {
    let text = urdf(r#"<mimic joint="a_joint" multiplier="1"/>"#, "revolute");
    let message = refusal(&text, &["a", "b"], "<mimic>", "<mimic");
    assert!(message.contains("coupled to another joint"), "{message}");
}

#[test]
fn floating_and_planar_urdf_joints_are_refused() {
    let message = refusal(
        &urdf("", "floating"),
        &["a", "b"],
        "<joint name=\"b_joint\">",
        "b_joint",
    );
    assert!(message.contains("free-floating"), "{message}");
    let message = refusal(
        &urdf("", "planar"),
        &["a", "b"],
        "<joint name=\"b_joint\">",
        "b_joint",
    );
    assert!(message.contains("type=\"planar\""), "{message}");
}

#[test]
fn a_urdf_closed_loop_is_refused() {
    let text = urdf("", "revolute").replace(
        "</robot>",
        r#"  <joint name="closing" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>"#,
    );
    let message = refusal(&text, &["a", "b"], "<joint name=\"closing\">", "closing");
    assert!(message.contains("closed kinematic loop"), "{message}");
}

#[test]
fn a_model_of_neither_format_is_refused() {
    let message = import("<sdf version=\"1.6\"/>", &["a"])
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("neither MJCF (<mujoco>) nor URDF (<robot>)"),
        "{message}"
    );
}

/// The fingertips of examples/hands/leap-sphere.toml: the distal bodies' frames plus the
/// offsets to their pads (m).
const LEAP_FINGERTIPS: [&str; 4] = [
    "if_ds@0,-0.048,0.015",
    "mf_ds@0,-0.048,0.015",
    "rf_ds@0,-0.048,0.015",
    "th_ds@0,-0.06,-0.015",
];

#[test]
fn regenerating_the_leap_hand_files_gives_the_shipped_files() {
    // The hold and the lift (whose settings also set the integrator's tolerance). The header
    // names the model as given, relative to the repository (the test's directory).
    for (settings, hand) in [
        ("leap-sphere-settings.toml", "leap-sphere.toml"),
        ("leap-sphere-lift-settings.toml", "leap-sphere-lift.toml"),
    ] {
        let settings_text =
            std::fs::read_to_string(format!("examples/models/leap_hand/{settings}")).unwrap();
        let settings_parsed = ImportSettings::parse(&settings_text).unwrap();
        let imported = softfinger::general::import::import_file(
            std::path::Path::new("examples/models/leap_hand/right_hand.xml"),
            &tips(&LEAP_FINGERTIPS),
            &settings_parsed,
        )
        .unwrap();
        let shipped = std::fs::read_to_string(format!("examples/hands/{hand}")).unwrap();
        assert!(
            imported.text == shipped,
            "examples/hands/{hand} is not what the importer makes: regenerate it with \
             `softfinger hand import examples/models/leap_hand/right_hand.xml --fingertip ... \
             --settings examples/models/leap_hand/{settings} --out examples/hands/{hand}` \
             (docs/import.md)"
        );
    }
}

#[test]
fn the_leap_grasp_holds_the_sphere_without_slip_risk() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/hands/leap-sphere.toml");
    let run = softfinger::hand_run::HandRun::load(&path, None, None).unwrap();
    assert!(run.diverged_at.is_none());
    let last = run.rows.last().unwrap();
    assert!((last.time - 1.0).abs() < 1e-9);
    for row in &run.rows {
        for (finger, margin) in row.friction_margin.iter().enumerate() {
            assert!(
                *margin > 0.85,
                "fingertip {} margin {margin} at {} s",
                finger + 1,
                row.time
            );
        }
        assert!(row.slip_risk.iter().all(|risk| !risk));
        let translation_error = (0..3)
            .map(|k| (row.actual[k] - row.desired[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(
            translation_error < 1e-8,
            "{translation_error} m at {} s",
            row.time
        );
    }
}

#[test]
fn a_locked_joint_moves_the_links_below_it_as_the_free_joint_at_that_position() {
    use softfinger::general::import::hand_kinematics;
    let text = mjcf("", "");
    let free = import(&text, &["a_tip", "b_tip"]).unwrap();
    let mut settings = kinematics_only();
    settings.locked_joints.insert("a_pitch".into(), 0.3);
    let locked = import_with(&text, &["a_tip", "b_tip"], &settings).unwrap();
    assert_eq!(locked.description.fingers[0].joints.len(), 1);
    assert!(locked
        .notes
        .iter()
        .any(|note| note.contains("`a_pitch` locked at 0.3")));
    let free_hand = HandModel::new(&free.description).unwrap();
    let locked_hand = HandModel::new(&locked.description).unwrap();
    let q = [0.2, 0.3, -0.1, 0.25];
    let expected = hand_kinematics(&free_hand, &q).unwrap();
    let actual = hand_kinematics(&locked_hand, &[0.2, -0.1, 0.25]).unwrap();
    for (a, b) in actual
        .fingertip_positions
        .iter()
        .zip(&expected.fingertip_positions)
    {
        assert_close(*a, *b);
    }
    // The first joint's inertia: the locked link's mass turns with it, rigidly.
    let difference = (actual.mass_matrix[(0, 0)] - expected.mass_matrix[(0, 0)]).abs();
    assert!(difference < 1e-18, "{difference}");
    let unknown = ImportSettings {
        locked_joints: [("elbow".to_owned(), 0.0)].into_iter().collect(),
        ..settings.clone()
    };
    let message = import_with(&text, &["a_tip", "b_tip"], &unknown)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("`elbow` is no joint of the model"),
        "{message}"
    );
}
