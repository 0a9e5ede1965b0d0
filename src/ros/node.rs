//! The ROS 2 node: one publisher per published topic of the topic table
//! (names, types and QoS from there), the `joint_commands` subscription,
//! the pause / step / reset services and the parameter services, all owned
//! by one thread that the physics feeds through a bounded queue
//! ([`super::sink::RosSink`]).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use ros2_client::{Context, Node, NodeName, NodeOptions, Publisher, Server, Subscription};

use super::args::RosArgs;
use super::endpoints::{profile, raw_publisher, server, type_name, NodeNames};
use super::error::RosError;
use super::inputs::{lock, CommandFields, CommandTable, Requests};
use super::messages::{SetBoolRequest, SetBoolResponse, TriggerRequest};
use super::parameter_services::ParameterServices;
use super::raw::RawCdr;
use super::sim_services::SimServices;
use crate::model::Model;
use crate::msgs::sensor_msgs::JointState;
use crate::output::OwnedFrame;
use crate::scene::Scene;
use crate::topics::{
    Delivery, Durability, Encoded, Publication, Qos, Reliability, JOINT_COMMANDS, PUBLISHED,
};

/// How often the thread looks at subscriptions and services when no sample
/// arrives.
const POLL: Duration = Duration::from_millis(5);
/// How long the node stays up after the last sample so reliable readers can
/// fetch (and acknowledge) the final messages.
const LINGER: Duration = Duration::from_millis(500);
/// How long a reliable write may wait for a full send window before the
/// message counts as dropped (only the publishing thread waits).
pub(super) const WRITE_WAIT: Duration = Duration::from_millis(20);
/// The pause / step / reset services: reliable, volatile, keep last 10.
const SERVICE_QOS: Qos = Qos {
    reliability: Reliability::Reliable,
    durability: Durability::Volatile,
    depth: 10,
};

/// A message the node could not publish.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{topic}: {reason}")]
struct PublishFailure {
    topic: &'static str,
    reason: String,
}

/// Node identity after scene settings and `-r` remaps.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NodeIdentity {
    pub name: String,
    /// Absolute (`/` for the root namespace).
    pub namespace: String,
}

impl NodeIdentity {
    /// `--ros-args -r` first, then the scene's `ros.node_name` / `ros.namespace`.
    pub fn resolve(args: &RosArgs, scene_name: &str, scene_namespace: &str) -> Self {
        let name = args
            .node_name
            .clone()
            .unwrap_or_else(|| scene_name.to_string());
        let ns = args
            .namespace
            .clone()
            .unwrap_or_else(|| scene_namespace.to_string());
        NodeIdentity {
            name,
            namespace: crate::scene::absolute_namespace(&ns),
        }
    }

    /// `/ns/name`.
    pub fn fully_qualified(&self) -> String {
        match self.namespace.as_str() {
            "/" => format!("/{}", self.name),
            ns => format!("{ns}/{}", self.name),
        }
    }
}

/// A publisher of the topic table, by table position.
struct TopicPublisher {
    table_name: &'static str,
    writer: Publisher<RawCdr>,
}

/// Everything the publishing thread owns.
pub struct RosNode {
    // The node must outlive its endpoints' use; it is kept for that.
    _node: Node,
    publishers: Vec<TopicPublisher>,
    publication: Publication,
    commands: Subscription<JointState>,
    pause: Server<SetBoolRequest, SetBoolResponse>,
    step: Server<TriggerRequest, SetBoolResponse>,
    reset: Server<TriggerRequest, SetBoolResponse>,
    parameters: ParameterServices,
    simulator: SimServices,
    table: CommandTable,
    requests: Arc<Mutex<Requests>>,
    dropped: Arc<AtomicU64>,
    publish_errors_reported: bool,
}

/// What [`RosNode::create`] needs besides the context.
pub struct NodeSetup<'a> {
    pub identity: &'a NodeIdentity,
    /// The scene as run: the parameters' values.
    pub scene: &'a Scene,
    pub args: &'a RosArgs,
    /// The URDF without extensions.
    pub robot_description: &'a str,
    pub model: Model,
    pub requests: Arc<Mutex<Requests>>,
    pub dropped: Arc<AtomicU64>,
}

impl RosNode {
    /// Create the node and its endpoints; publish the latched topics.
    pub fn create(context: &Context, s: NodeSetup) -> Result<Self, RosError> {
        let node_name = NodeName::new(&s.identity.namespace, &s.identity.name).map_err(|e| {
            RosError::create(
                format!("node `{}`", s.identity.fully_qualified()),
                format!("{e:?}"),
            )
        })?;
        let mut node = context
            .new_node(node_name, NodeOptions::new().enable_rosout(true))
            .map_err(|e| RosError::create("the node", e))?;
        let names = NodeNames {
            args: s.args,
            identity: s.identity,
        };
        let mut publishers = Vec::new();
        for topic in PUBLISHED.iter().filter(|t| t.delivery != Delivery::Input) {
            let name = names.topic(topic.name)?;
            let writer = raw_publisher(
                &mut node,
                &name,
                topic.type_name,
                &profile(&topic.qos, WRITE_WAIT),
            )?;
            publishers.push(TopicPublisher {
                table_name: topic.name,
                writer,
            });
        }
        let qos = profile(&JOINT_COMMANDS.qos, WRITE_WAIT);
        let commands_topic = node
            .create_topic(
                &names.topic(JOINT_COMMANDS.name)?,
                type_name(JOINT_COMMANDS.type_name),
                &qos,
            )
            .map_err(|e| RosError::create("topic `joint_commands`", e))?;
        let commands = node
            .create_subscription(&commands_topic, Some(qos))
            .map_err(|e| RosError::create("the `joint_commands` subscription", e))?;
        let srv_qos = profile(&SERVICE_QOS, WRITE_WAIT);
        let n = &mut node;
        let ros = RosNode {
            pause: server(n, &names, "pause", "std_srvs", "SetBool", &srv_qos)?,
            step: server(n, &names, "step", "std_srvs", "Trigger", &srv_qos)?,
            reset: server(n, &names, "reset", "std_srvs", "Trigger", &srv_qos)?,
            parameters: ParameterServices::create(context, n, &names, s.scene)?,
            simulator: SimServices::create(n, &names, &srv_qos)?,
            commands,
            publishers,
            publication: Publication::new(s.model.clone())
                .with_frame_prefix(&s.scene.ros.frame_prefix)
                .with_strain_scale(s.scene.ros.marker_strain_scale),
            table: CommandTable::new(&s.model),
            _node: node,
            requests: s.requests,
            dropped: s.dropped,
            publish_errors_reported: false,
        };
        // Latched: written once, kept by the writers for late joiners.
        for message in ros.publication.latched(s.robot_description) {
            if let Err(e) = ros.send(&message) {
                return Err(RosError::create(
                    format!("the {} message", message.topic.name),
                    e,
                ));
            }
        }
        Ok(ros)
    }

    /// The publishing thread's loop: publish each frame, serve inputs, and
    /// end (after [`LINGER`]) when the queue closes.
    pub fn serve(mut self, frames: Receiver<OwnedFrame>) {
        loop {
            match frames.recv_timeout(POLL) {
                Ok(frame) => self.publish(&frame),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => break,
            }
            self.poll_inputs();
        }
        std::thread::sleep(LINGER);
    }

    /// Publish one encoded message on its table topic.
    fn send(&self, message: &Encoded) -> Result<(), PublishFailure> {
        let failure = |reason: String| PublishFailure {
            topic: message.topic.name,
            reason,
        };
        let publisher = self
            .publishers
            .iter()
            .find(|p| p.table_name == message.topic.name)
            .ok_or_else(|| failure("no publisher".into()))?;
        let raw = RawCdr::from_recorded(&message.data).map_err(|e| failure(e.to_string()))?;
        publisher
            .writer
            .publish(raw)
            .map_err(|e| failure(format!("{e:?}")))
    }

    /// Publish every message of one frame ([`Publication`], the step the
    /// recorder writes from).
    fn publish(&mut self, owned: &OwnedFrame) {
        let messages = self.publication.frame(&owned.frame());
        let failed: Vec<String> = messages
            .iter()
            .filter_map(|m| self.send(m).err())
            .map(|e| e.to_string())
            .collect();
        if !failed.is_empty() {
            self.dropped
                .fetch_add(failed.len() as u64, Ordering::Relaxed);
            if !self.publish_errors_reported {
                self.publish_errors_reported = true;
                eprintln!(
                    "flexdyn: warning: publishing failed ({}); counted as dropped, further failures only counted",
                    failed.join("; ")
                );
            }
        }
    }

    /// Take every pending `joint_commands` message and service request
    /// (parameter services included).
    fn poll_inputs(&mut self) {
        while let Ok(Some((msg, _info))) = self.commands.take() {
            let mut r = lock(&self.requests);
            let fields = CommandFields {
                names: &msg.name,
                position: &msg.position,
                velocity: &msg.velocity,
                effort: &msg.effort,
            };
            self.table.accept(fields, &mut r);
            drop(r);
            self.table.write_log();
        }
        while let Ok(Some((id, req))) = self.pause.receive_request() {
            let mut r = lock(&self.requests);
            r.paused = req.data;
            r.stopped = false;
            if !req.data {
                // Steps asked for while paused do not carry over a resume.
                r.single_steps = 0;
            }
            drop(r);
            let message = if req.data { "paused" } else { "running" };
            respond(&self.pause, id, true, message);
        }
        while let Ok(Some((id, _))) = self.step.receive_request() {
            let mut r = lock(&self.requests);
            let (success, message) = if r.paused {
                r.single_steps += 1;
                (true, "one step taken")
            } else {
                (false, "not paused: call pause first")
            };
            drop(r);
            respond(&self.step, id, success, message);
        }
        while let Ok(Some((id, _))) = self.reset.receive_request() {
            lock(&self.requests).reset = true;
            respond(&self.reset, id, true, "reset to the initial state");
        }
        self.parameters.poll(&self.requests);
        self.simulator.poll(&self.requests);
    }
}

fn respond<Req: ros2_client::Message + Clone + 'static>(
    server: &Server<Req, SetBoolResponse>,
    id: ros2_client::RmwRequestId,
    success: bool,
    message: &str,
) {
    let response = SetBoolResponse {
        success,
        message: message.to_string(),
    };
    if let Err(e) = server.send_response(id, response) {
        eprintln!("flexdyn: warning: service response failed: {e:?}");
    }
}
