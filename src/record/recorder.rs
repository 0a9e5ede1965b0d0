//! The recorder as an [`OutputSink`]: the run loop hands it frames at
//! `record.rate`; it queues them to the writer thread without ever
//! blocking (a full queue drops the frame and counts it) and finishes the
//! file — and the bag's `metadata.yaml` — on every exit path.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{sync_channel, SyncSender, TrySendError};
use std::sync::Arc;
use std::thread::JoinHandle;

use crate::load::Loaded;
use crate::output::{Frame, OutputSink, OwnedFrame, SinkError, SinkHealth};
use crate::topics::{messages_per_frame, Publication};

use super::bag::write_bag_metadata;
use super::error::{Failure, RecordError};
use super::file::{FileSummary, McapFile};
use super::options::{Destination, RecordOptions};
use super::worker::{self, Shared};

/// How the recorder is named in errors and diagnostics.
const NAME: &str = "recorder";

/// A running recording.
pub struct Recorder {
    period: f64,
    destination: Destination,
    /// The `.mcap` file (for diagnostics).
    path: std::path::PathBuf,
    sender: Option<SyncSender<Box<OwnedFrame>>>,
    worker: Option<JoinHandle<Result<FileSummary, RecordError>>>,
    shared: Arc<Shared>,
    summary: Option<FileSummary>,
}

impl Recorder {
    /// Create the file (for a bag, its directory), write everything known
    /// before the run (schemas, channels, metadata, attachments,
    /// `robot_description` and `/tf_static` at t = 0) and start the writer
    /// thread. Errors name what could not be created.
    pub fn start(options: &RecordOptions, loaded: &Loaded) -> Result<Self, RecordError> {
        let path = options.mcap_path();
        if !(options.rate > 0.0 && options.rate.is_finite()) {
            return Err(RecordError::new(&path, Failure::Rate(options.rate)));
        }
        if let Destination::Bag(dir) = &options.destination {
            prepare_bag_dir(dir)?;
        }
        let mut file = McapFile::create(options, loaded)?;
        if let Destination::Bag(dir) = &options.destination {
            // Now, so that a bag cut by SIGKILL still opens (rewritten at the end).
            write_bag_metadata(dir, &file.progress())?;
        }
        let ros = &loaded.scene.ros;
        let publication = Publication::new(loaded.model.clone())
            .with_frame_prefix(&ros.frame_prefix)
            .with_strain_scale(ros.marker_strain_scale);
        for message in publication.latched(&loaded.robot_description) {
            file.write(&message)?;
        }
        let (sender, receiver) = sync_channel(options.queue_frames.max(1));
        let shared = Arc::new(Shared {
            dropped_messages: AtomicU64::new(0),
            failed: AtomicBool::new(false),
        });
        let thread_shared = shared.clone();
        let worker = std::thread::Builder::new()
            .name("flexdyn-recorder".into())
            .spawn(move || worker::run(file, publication, receiver, thread_shared))
            .map_err(|e| RecordError::new(&path, Failure::Thread(e)))?;
        Ok(Recorder {
            period: 1.0 / options.rate,
            destination: options.destination.clone(),
            path,
            sender: Some(sender),
            worker: Some(worker),
            shared,
            summary: None,
        })
    }

    /// A handle that reads the drop count after the recorder has been
    /// handed to the run loop.
    pub fn drops(&self) -> Drops {
        Drops(self.shared.clone())
    }

    /// What the file holds, once [`OutputSink::finish`] succeeded.
    pub fn summary(&self) -> Option<&FileSummary> {
        self.summary.as_ref()
    }
}

impl OutputSink for Recorder {
    fn period(&self) -> f64 {
        self.period
    }

    fn health(&self) -> SinkHealth {
        SinkHealth {
            name: NAME,
            target: self.path.display().to_string(),
            dropped: self.shared.dropped_messages.load(Ordering::Relaxed),
        }
    }

    fn write(&mut self, frame: &Frame) -> Result<(), SinkError> {
        let failed = |f: Failure| SinkError::new(NAME, f.to_string());
        if self.shared.failed.load(Ordering::Relaxed) {
            return Err(failed(Failure::Failed));
        }
        let Some(sender) = &self.sender else {
            return Err(failed(Failure::Closed));
        };
        match sender.try_send(Box::new(OwnedFrame::new(frame))) {
            Ok(()) => Ok(()),
            Err(TrySendError::Full(_)) => {
                self.shared
                    .dropped_messages
                    .fetch_add(messages_per_frame(), Ordering::Relaxed);
                Ok(())
            }
            Err(TrySendError::Disconnected(_)) => Err(failed(Failure::Stopped)),
        }
    }

    fn finish(&mut self) -> Result<(), SinkError> {
        let failed = |e: RecordError| SinkError::new(NAME, e.to_string());
        // Closing the queue lets the thread write what is queued and finish the file.
        self.sender = None;
        let Some(worker) = self.worker.take() else {
            return Ok(());
        };
        let summary = worker
            .join()
            .map_err(|_| failed(RecordError::new(&self.path, Failure::Panicked)))?
            .map_err(failed)?;
        if let Destination::Bag(dir) = &self.destination {
            write_bag_metadata(dir, &summary).map_err(failed)?;
        }
        self.summary = Some(summary);
        Ok(())
    }
}

/// Messages the queue refused (the writer fell behind); they are missing
/// from the file and counted in `status.dropped_messages` and `/diagnostics`.
#[derive(Clone)]
pub struct Drops(Arc<Shared>);

impl Drops {
    /// Frames lost.
    pub fn frames(&self) -> u64 {
        self.0.dropped_messages.load(Ordering::Relaxed) / messages_per_frame()
    }
}

/// A bag directory must be new or empty (like `ros2 bag record -o`).
fn prepare_bag_dir(dir: &std::path::Path) -> Result<(), RecordError> {
    let in_dir = |f: Failure| RecordError::new(dir, f);
    if dir.exists() {
        let mut entries = std::fs::read_dir(dir).map_err(|e| in_dir(Failure::BagDirectory(e)))?;
        if entries.next().is_some() {
            return Err(in_dir(Failure::BagNotEmpty));
        }
        Ok(())
    } else {
        std::fs::create_dir_all(dir).map_err(|e| in_dir(Failure::BagDirectory(e)))
    }
}
