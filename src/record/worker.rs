//! The writer thread: turns queued frames into messages
//! ([`Publication`], the same step the ROS node publishes from) and writes
//! them, so conversion, CDR encoding and compression all happen off the
//! physics thread.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::Receiver;
use std::sync::Arc;

use crate::output::OwnedFrame;
use crate::topics::Publication;

use super::error::{Failure, RecordError};
use super::file::{FileSummary, McapFile};

/// State shared between the recorder (physics side) and its thread.
pub struct Shared {
    /// Messages lost: frames the queue refused, times the messages of a frame.
    pub dropped_messages: AtomicU64,
    /// Set when a write failed; the thread then only drains the queue.
    pub failed: AtomicBool,
}

/// Write every frame from `frames` until the sender is dropped, then finish
/// the file, with the node's `publication` (frame prefix, marker colours),
/// so it holds what the node sends. The first write error stops writing and is returned.
pub fn run(
    mut file: McapFile,
    mut publication: Publication,
    frames: Receiver<Box<OwnedFrame>>,
    shared: Arc<Shared>,
) -> Result<FileSummary, RecordError> {
    crate::thread_priority::yield_to_physics();
    let mut error: Option<RecordError> = None;
    for owned in frames {
        if error.is_some() {
            continue;
        }
        for message in publication.frame(&owned.frame()) {
            if let Err(e) = file.write(&message) {
                shared.failed.store(true, Ordering::Relaxed);
                error = Some(e);
                break;
            }
        }
    }
    match error {
        // Still close the file so what was written stays readable.
        Some(e) => Err(match file.finish() {
            Ok(_) => e,
            Err(f) => RecordError::new(
                e.path,
                Failure::AndClosing(Box::new(e.failure), Box::new(f.failure)),
            ),
        }),
        None => file.finish(),
    }
}
