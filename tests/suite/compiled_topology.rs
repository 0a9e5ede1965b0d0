//! The compiled topology (`dynamics::Compiled`): one constraint block per
//! joint with equations, in joint order with consecutive rows, none for a
//! floating joint; and the solver path decided once, from the model's
//! structure (docs/design.md "Architecture").

use std::path::Path;

use flexdyn::dynamics::{Compiled, SolverPath};
use flexdyn::model::{Drive, DriveKind, Linear, Model, Profile};

use crate::common;

/// Every joint's block holds exactly its equations (URDF kind, a
/// prescribed drive's row, a friction lock row: counted here from the
/// model, not from the blocks), at consecutive rows in joint order.
fn assert_blocks_match_joints(model: &Model, compiled: &Compiled, extra_rows: &[usize]) {
    let mut row0 = 0;
    for (ji, joint) in model.joints.iter().enumerate() {
        let rows = joint.kind.equation_count() + extra_rows[ji];
        match compiled.joint_block[ji] {
            None => assert_eq!(rows, 0, "joint {} has equations but no block", joint.name),
            Some(i) => {
                let blk = &compiled.blocks[i];
                assert_eq!(blk.joint, ji, "block {i} belongs to joint {}", joint.name);
                assert_eq!((blk.row0, blk.rows), (row0, rows), "rows of {}", joint.name);
                row0 += rows;
            }
        }
    }
    assert_eq!(
        compiled.blocks.len(),
        compiled.joint_block.iter().flatten().count()
    );
    assert_eq!(compiled.rows, row0);
}

fn drive_rows(model: &Model) -> Vec<usize> {
    (0..model.joints.len())
        .map(|ji| {
            usize::from(
                model
                    .drives
                    .iter()
                    .any(|d| d.joint == ji && matches!(d.kind, DriveKind::Position(_))),
            )
        })
        .collect()
}

/// A floating joint has no equation: no block, no row (the snapshot and
/// the Schur structure see only blocks with equations).
#[test]
fn compiled_floating_joint_has_no_block() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/free_beam_3d.yaml");
    let sim = common::scenes::simulation_at(&path, &[]);
    assert_eq!(sim.compiled.joint_block, vec![None]);
    assert!(sim.compiled.blocks.is_empty());
    assert_eq!(sim.compiled.rows, 0);
    assert!(sim.compiled.pairs.is_empty());
    // A flexible body: the saddle-point path.
    assert_eq!(sim.compiled.path, SolverPath::SaddlePoint);
}

/// A rigid open chain takes the articulated-body recursion; a closed loop,
/// a flexible link or a prescribed joint the saddle-point solve; a hold
/// of the initial assembly adds its row and leaves the recursion.
#[test]
fn compiled_solver_path_and_rows_follow_the_structure() {
    for (scene, path) in [
        ("double_pendulum", SolverPath::ArticulatedBody),
        ("four_bar", SolverPath::SaddlePoint),
        ("flexible_pendulum", SolverPath::SaddlePoint),
        ("spin_up_beam", SolverPath::SaddlePoint),
    ] {
        let sim = common::scenes::simulation(scene, &[]);
        assert_eq!(sim.compiled.path, path, "{scene}");
        assert_eq!(
            sim.compiled.articulated_body(),
            path == SolverPath::ArticulatedBody
        );
        assert_blocks_match_joints(&sim.model, &sim.compiled, &drive_rows(&sim.model));
        assert_eq!(
            sim.ws.lambda.len(),
            sim.compiled.rows,
            "{scene}: λ sized by the topology"
        );
    }
    let sim = common::scenes::simulation("double_pendulum", &[]);
    let hold = Drive {
        joint: 1,
        kind: DriveKind::Position(Profile::Linear(Linear {
            position: 0.3,
            velocity: 0.0,
        })),
    };
    let held = Compiled::with_holds(&sim.model, &[hold]);
    assert_eq!(held.path, SolverPath::SaddlePoint);
    let mut extra = drive_rows(&sim.model);
    extra[1] += 1;
    assert_blocks_match_joints(&sim.model, &held, &extra);
    assert_eq!(held.rows, sim.compiled.rows + 1);
}
