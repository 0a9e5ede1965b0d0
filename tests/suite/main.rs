//! The integration tests, linked into one binary (one link of all the
//! dependencies instead of one per file: less disk and link time).
//! `cargo test --test suite <module>::` runs one file's tests.
//! `no_alloc` stays a binary of its own: its counting global allocator
//! must not sit under the other tests.

#[path = "../common/mod.rs"]
mod common;
mod msgs_support;

mod beam_modes;
mod cli_bench;
mod cli_check;
mod cli_play;
mod cli_run;
mod compiled_topology;
mod dense_output;
mod dynamics_articulated_body;
mod dynamics_divergence;
mod dynamics_double_pendulum;
mod dynamics_drift;
mod dynamics_energy;
mod dynamics_flexible_pendulum;
mod dynamics_force_elements;
mod dynamics_hard_cases;
mod dynamics_initial_conditions;
mod dynamics_joint_coordinates;
mod dynamics_limits;
mod dynamics_n_four_bar;
mod effects_accelerated_base_stiffening;
mod effects_joint_friction;
mod effects_modal_damping;
mod effects_selection;
mod effects_spin_up;
mod effects_tip_mass_stiffening;
mod free_body_3d;
mod free_free_modes;
mod fuzz_inputs;
mod genalpha_flexible;
mod generalized_alpha;
mod hostile_input;
mod integrators;
mod layering;
mod load_errors;
mod load_models;
mod load_urdf_tools;
mod long_runs;
mod msgs_cdr;
mod msgs_definitions;
mod msgs_schema;
mod run_panic;
mod runner_pacing;
mod servo;
mod shape_integrals;
mod slider_crank_flexible;
mod state_snapshot;
mod tf_tree;
mod topics;
mod topics_tube;
