//! Bad inputs through the library: each error names the file, the element
//! or key, and what is wrong (docs/interface.md §1). Fixtures: tests/data/bad/.

use std::path::{Path, PathBuf};

use flexdyn::load::load_file;
use flexdyn::Error;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/bad")
        .join(name)
}

/// Load `name` with `overrides`, expect an input error naming the file and
/// every one of `parts`; returns the error.
fn rejects(name: &str, overrides: &[&str], parts: &[&str]) -> Error {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let err = match load_file(&fixture(name), &overrides) {
        Ok(_) => panic!("{name} loaded without an error"),
        Err(e) => e,
    };
    assert_eq!(err.exit_code(), 1, "{err}");
    let message = err.to_string();
    assert!(
        message.contains(name),
        "the message does not name the file {name}: {message}"
    );
    for part in parts {
        assert!(message.contains(part), "expected {part:?} in: {message}");
    }
    err
}

macro_rules! bad_input {
    ($($test:ident: $file:literal $(with $overrides:expr)? => [$($part:literal),* $(,)?];)*) => {
        $(
            #[test]
            fn $test() {
                let overrides: &[&str] = &[$($overrides)?];
                rejects($file, overrides, &[$($part),*]);
            }
        )*
    };
}

bad_input! {
    malformed_xml_gives_the_line: "malformed_xml.urdf" => ["line 18", "malformed XML"];
    flexible_naming_a_missing_link: "flexible_missing_link.urdf"
        => ["<flexible link=\"arn\">", "line 11", "link 'arn' does not exist"];
    joint_naming_a_missing_link: "joint_missing_link.urdf"
        => ["<joint name=\"shoulder\">", "child link 'forearm' does not exist"];
    zero_youngs_modulus: "zero_youngs_modulus.urdf"
        => ["<flexible link=\"arm\">", "<material>", "youngs_modulus must be positive"];
    negative_density: "negative_density.urdf"
        => ["<flexible link=\"arm\">", "density must be positive, got -7800"];
    zero_length: "zero_length.urdf" => ["<flexible link=\"arm\">", "length must be positive"];
    negative_section_size: "negative_section_width.urdf"
        => ["<flexible link=\"arm\">", "<section>", "width must be positive"];
    tube_inner_radius_not_below_outer: "tube_inner_radius_too_large.urdf"
        => ["<section>", "inner_radius 0.03 must be smaller than outer_radius 0.02"];
    zero_elements: "zero_elements.urdf" => ["<beam>", "elements=\"0\""];
    unknown_section_shape: "unknown_section_shape.urdf"
        => ["<section>", "unknown section shape 'hexagon'"];
    unknown_attribute_of_an_extension_element: "unknown_attribute.urdf"
        => ["<flexible link=\"arm\"> <modes>", "unknown attribute 'damping_ration'"];
    unknown_modal_reference: "unknown_reference.urdf"
        => ["<modes>", "unknown reference 'pinned'"];
    unknown_modal_plane: "unknown_modal_plane.urdf"
        => ["<modes>", "unknown plane 'xq' (expected xy, xz or yz)"];
    modal_plane_without_the_beam_axis: "modal_plane_without_beam_axis.urdf"
        => ["<flexible link=\"arm\">", "modes plane yz does not contain the beam axis x"];
    joint_off_the_beam_centre_line: "joint_off_beam.urdf"
        => ["<joint name=\"elbow\">", "<flexible link=\"arm\">", "off the beam"];
    joint_beyond_the_beam_end: "joint_beyond_beam.urdf"
        => ["<joint name=\"elbow\">", "outside the beam"];
    cycle_in_the_tree: "cycle.urdf" => ["<joint name=\"j2\">", "cycle"];
    link_with_two_parents: "two_parents.urdf" => ["<joint name=\"j3\">", "link 'b' has two parents"];
    duplicate_link_name: "duplicate_link.urdf" => ["line 10", "duplicate link name 'a'"];
    duplicate_joint_name: "duplicate_joint.urdf" => ["line 22", "duplicate joint name 'j1'"];
    planar_joint_with_a_zero_axis: "planar_zero_axis.urdf"
        => ["<joint name=\"table\">", "zero length"];
    floating_start_not_finite: "floating_initial_nan.yaml"
        => ["initial.floating.free.position", "must be finite"];
    floating_start_not_a_unit_quaternion: "floating_initial_quaternion.yaml"
        => ["initial.floating.free.quaternion", "unit quaternion", "norm 0.8485"];
    floating_start_unknown_key: "floating_initial_unknown_key.yaml"
        => ["line 6, column 7", "angular_rate"];
    floating_start_on_a_fixed_joint: "floating_initial_on_fixed.yaml"
        => ["initial.floating.j2", "joint 'j2' is fixed, not floating"];
    massless_rigid_link: "massless_rigid_link.urdf" => ["<link name=\"b\">", "no mass"];
    zero_joint_axis: "zero_axis.urdf" => ["<joint name=\"j1\">", "zero length"];
    loop_joint_naming_a_missing_link: "loop_joint_missing_link.urdf"
        => ["<loop_joint name=\"close\">", "child link 'c' does not exist"];
    unknown_yaml_key: "unknown_key.yaml" => ["line 5, column 3", "stepsize"];
    wrong_yaml_type: "wrong_type.yaml" => ["line 2", "`duration`"];
    wrong_drive_form: "bad_drive_form.yaml" => ["line 3", "torque"];
    missing_robot_file: "missing_robot.yaml" => ["robot", "no_such_robot.urdf"];
    drive_on_a_missing_joint: "drive_missing_joint.yaml" => ["drives.elbow", "no joint named 'elbow'"];
    position_drive_on_a_fixed_joint: "position_drive_on_fixed.yaml"
        => ["drives.j2", "joint 'j2' is fixed"];
    initial_value_on_a_fixed_joint: "initial_on_fixed.yaml"
        => ["initial.positions.j2", "joint 'j2' is fixed"];
    unknown_effect: "unknown_effect.yaml" => ["effects", "unknown effect 'gravitation'"];
    override_naming_an_unknown_key: "drive_missing_joint.yaml" with "solver.stepp=1e-4"
        => ["--set solver.stepp=1e-4", "stepp"];
    missing_file: "no_such_file.urdf" => ["cannot read"];
    unknown_file_type: "no_such_file.txt" => ["unknown file type"];
}

/// The message comes from `modal::reduce_beam` (needs it merged): it must
/// name the modes, wrapped with the file and the element.
#[test]
fn too_many_modes() {
    let err = rejects(
        "too_many_modes.urdf",
        &[],
        &["<flexible link=\"arm\">", "line 11"],
    );
    let Error::Input { message, .. } = err else {
        panic!("not an input error: {err}");
    };
    assert!(
        message.contains("mode"),
        "expected the modes named in: {message}"
    );
}
