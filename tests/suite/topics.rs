//! The topic layer: every message built from a real run's output, its
//! frame conventions, and a CDR round trip of each.

use std::path::Path;

use flexdyn::load::{load_file, Loaded};
use flexdyn::msgs::diagnostic_msgs::DiagnosticArray;
use flexdyn::msgs::{from_cdr, to_cdr, RosMessage};
use flexdyn::output::{Frame, RunState, RunStatus, SinkHealth, Snapshot};
use flexdyn::sim::{Controls, Simulation};
use flexdyn::topics::{self, Publication};
use serde::de::DeserializeOwned;

pub(crate) fn simulate(loaded: &Loaded, steps: usize) -> (Simulation, Snapshot) {
    let config = loaded.scene.solver.config();
    let mut sim =
        Simulation::new(loaded.model.clone(), config, &loaded.initial_conditions()).unwrap();
    let controls = Controls::new(&sim.model);
    for _ in 0..steps {
        sim.step(&controls).unwrap();
    }
    let snap = sim.observe(&controls).unwrap();
    (sim, snap)
}

pub(crate) fn run_status() -> RunStatus {
    RunStatus {
        integrator: "rk4",
        stabilization: "projection",
        step_size: 1e-4,
        state: RunState::Running,
        resets: 0,
        realtime_factor_target: 2.0,
        realtime_factor: 2.0,
        step_wall_time: 1e-5,
        deadline_misses: 0,
        worst_lateness: 0.0,
        ticks: 0,
        sinks: vec![SinkHealth {
            name: "recorder",
            target: "x.mcap".into(),
            dropped: 3,
        }],
        commands: None,
    }
}

fn round_trip<T: RosMessage + PartialEq + std::fmt::Debug + DeserializeOwned>(msg: &T) {
    let back: T = from_cdr(&to_cdr(msg)).unwrap();
    assert_eq!(&back, msg, "{}", T::TYPE_NAME);
}

#[test]
fn flexible_pendulum_messages() {
    let loaded = load_file(Path::new("config/scenes/flexible_pendulum.yaml"), &[]).unwrap();
    let (sim, snap) = simulate(&loaded, 100);
    let status = run_status();
    let frame = Frame {
        snapshot: &snap,
        stats: &sim.stats,
        status: &status,
    };
    let t_ns = topics::sim_time_nanos(snap.time);
    assert_eq!(t_ns, 10_000_000);

    let clock = topics::clock(&snap);
    assert_eq!((clock.clock.sec, clock.clock.nanosec), (0, 10_000_000));
    round_trip(&clock);

    let js = topics::joint_states(&snap);
    assert_eq!(js.name, ["pivot"]);
    assert_eq!(js.position[0], snap.joints[0].position);
    assert_eq!(js.header.stamp, clock.clock);
    round_trip(&js);

    let tf = topics::tf(&sim.model, &snap);
    assert_eq!(tf.transforms.len(), 1);
    assert_eq!(tf.transforms[0].header.frame_id, "world");
    assert_eq!(tf.transforms[0].child_frame_id, "beam");
    round_trip(&tf);
    assert!(topics::tf_static(&sim.model, 0.0).transforms.is_empty());

    let d = topics::deformations(&snap);
    assert_eq!(d.links.len(), 1);
    assert_eq!(d.links[0].link, "beam");
    assert_eq!(
        d.links[0].node_positions.len(),
        snap.deformations[0].node_positions.len()
    );
    assert!(d.links[0].tip_displacement.y.abs() > 0.0);
    round_trip(&d);

    let tubes = topics::Tubes::new(&sim.model, topics::DEFAULT_STRAIN_SCALE);
    let m = topics::markers(&snap, &tubes);
    assert_eq!(m.markers.len(), 2);
    let beam = &m.markers[0];
    assert_eq!((beam.ns.as_str(), beam.id), (topics::BEAM_MARKER_NS, 0));
    assert_eq!(beam.r#type, 4);
    assert!(beam.frame_locked);
    assert_eq!(beam.header.frame_id, "beam");
    assert_eq!(beam.points, d.links[0].node_positions);
    round_trip(&m);

    let r = topics::constraint_residuals(&frame);
    assert_eq!(r.names, ["pivot"]);
    assert_eq!(r.stabilization, "projection");
    round_trip(&r);

    let s = topics::status(&frame);
    assert_eq!(
        (s.steps, s.dropped_messages, s.state.as_str()),
        (100, 3, "running")
    );
    assert_eq!(s.elastic_energy, snap.energy.elastic);
    round_trip(&s);

    let diag = topics::diagnostics(&frame, &sim.model.name);
    let names: Vec<&str> = diag.status.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "flexdyn: integrator",
            "flexdyn: constraints",
            "flexdyn: timing",
            "flexdyn: recorder"
        ]
    );
    assert_eq!(diag.status[3].level, 1);
    round_trip(&diag);

    let desc = topics::robot_description(&loaded.robot_description);
    assert!(desc.data.contains("<robot") && !desc.data.contains("<flexible"));
    round_trip(&desc);
}

/// The node and the recorder publish from one frame → messages step: the
/// per-frame topics of the table with every frame, `/diagnostics` at 1 Hz
/// of simulated time from t = 0, and again at once after a reset.
#[test]
fn publication_follows_the_table_and_the_diagnostics_schedule() {
    let loaded = load_file(Path::new("config/scenes/flexible_pendulum.yaml"), &[]).unwrap();
    let (sim, snap) = simulate(&loaded, 0);
    let mut publication = Publication::new(sim.model.clone());
    let mut status = run_status();
    let mut diagnostics_at = Vec::new();
    let mut frames = 0;
    // Frames every 0.1 s (step 1e-4) up to 2.5 s, a reset after 1.55 s.
    let times: Vec<(f64, u64)> = (0..=25)
        .map(|k| (k as f64 * 0.1, 0))
        .chain((0..=5).map(|k| (k as f64 * 0.1, 1)))
        .collect();
    for (t, resets) in times {
        let mut snapshot = snap.clone();
        snapshot.time = t;
        status.resets = resets;
        let frame = Frame {
            snapshot: &snapshot,
            stats: &sim.stats,
            status: &status,
        };
        let messages = publication.frame(&frame);
        frames += 1;
        let names: Vec<&str> = messages.iter().map(|m| m.topic.name).collect();
        assert_eq!(
            &names[..7],
            [
                "/clock",
                "joint_states",
                "/tf",
                "deformations",
                "constraint_residuals",
                "status",
                "markers"
            ]
        );
        if let Some(d) = messages.iter().find(|m| m.topic.name == "/diagnostics") {
            let decoded: DiagnosticArray = from_cdr(&d.data).unwrap();
            assert_eq!(decoded.header.stamp, topics::stamp(t));
            diagnostics_at.push((t, resets));
        }
        assert!(messages.iter().all(|m| m.time == t));
    }
    assert_eq!(frames, 32);
    let t: Vec<(f64, u64)> = diagnostics_at;
    assert_eq!(t.len(), 4, "{t:?}");
    assert_eq!((t[0], t[1], t[3]), ((0.0, 0), (t[1].0, 0), (0.0, 1)));
    assert!(
        (t[1].0 - 1.0).abs() < 1e-9 && (t[2].0 - 2.0).abs() < 1e-9,
        "{t:?}"
    );
    let latched: Vec<&str> = publication
        .latched(&loaded.robot_description)
        .iter()
        .map(|m| m.topic.name)
        .collect();
    assert_eq!(latched, ["robot_description", "/tf_static"]);
}

/// A root link other than `world` and a fixed joint between rigid links:
/// `world → base` and `link → tool` on `/tf_static`, `tool` not on `/tf`.
#[test]
fn fixed_joints_go_to_tf_static() {
    let dir = std::env::temp_dir().join(format!("flexdyn_topics_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("fixed.urdf");
    let inertial = r#"<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>"#;
    std::fs::write(
        &urdf,
        format!(
            r#"<robot name="fixed">
  <link name="base"/>
  <link name="link">{inertial}</link>
  <link name="tool">{inertial}</link>
  <joint name="j" type="continuous"><parent link="base"/><child link="link"/><axis xyz="0 0 1"/></joint>
  <joint name="mount" type="fixed"><origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/><parent link="link"/><child link="tool"/></joint>
</robot>
"#
        ),
    )
    .unwrap();
    let loaded = load_file(&urdf, &[]).unwrap();
    let (sim, snap) = simulate(&loaded, 10);
    let st = topics::tf_static(&sim.model, 0.0);
    let pairs: Vec<(&str, &str)> = st
        .transforms
        .iter()
        .map(|t| (t.header.frame_id.as_str(), t.child_frame_id.as_str()))
        .collect();
    assert_eq!(pairs, [("world", "base"), ("link", "tool")]);
    let mount = &st.transforms[1].transform;
    assert!((mount.translation.x - 0.5).abs() < 1e-12);
    assert!((mount.rotation.z - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
    let tf = topics::tf(&sim.model, &snap);
    let children: Vec<&str> = tf
        .transforms
        .iter()
        .map(|t| t.child_frame_id.as_str())
        .collect();
    assert_eq!(children, ["link"]);
    assert_eq!(tf.transforms[0].header.frame_id, "base");
    let js = topics::joint_states(&snap);
    assert_eq!(js.name, ["j"]);
    std::fs::remove_dir_all(&dir).unwrap();
}
