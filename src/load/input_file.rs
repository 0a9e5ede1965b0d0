//! Reading an input file with bounded work (issue 16 item 2,
//! docs/interface.md §1): only regular files, and at most a fixed number of
//! bytes, so `robot: /dev/zero` or a FIFO is a clear error at once instead
//! of reading until memory runs out or blocking forever; and paths are
//! shortened in messages, so a 50 MB path is not echoed back.

use std::io::Read;
use std::os::unix::fs::FileTypeExt;
use std::path::Path;

/// The largest scene file read (a scene is a page of YAML).
pub const MAX_SCENE_BYTES: u64 = 1 << 20;
/// The largest URDF read (a URDF names its meshes, it does not hold them;
/// the largest the project has met is a 200 KB `robot_description`).
pub const MAX_ROBOT_BYTES: u64 = 32 << 20;
/// Paths longer than this many bytes are shortened in messages.
const MAX_SHOWN_PATH: usize = 200;

/// Why an input file could not be read; shown as "cannot read: REASON".
#[derive(Debug, thiserror::Error)]
#[error("cannot read: {0}")]
pub struct ReadError(pub ReadFailure);

/// The reason of a [`ReadError`].
#[derive(Debug, thiserror::Error)]
pub enum ReadFailure {
    #[error("{0}")]
    Io(#[from] std::io::Error),
    #[error("{0}, not a regular file")]
    NotRegular(&'static str),
    #[error("the file has {size} bytes or more, more than the limit of {limit} bytes")]
    TooLarge { size: u64, limit: u64 },
    #[error("not UTF-8 text ({0})")]
    NotUtf8(#[from] std::string::FromUtf8Error),
}

/// The text of the regular file `path`, at most `limit` bytes of UTF-8; the
/// error says what is wrong (the caller names the file or the key).
pub fn read_bounded(path: &Path, limit: u64) -> Result<String, ReadError> {
    read(path, limit).map_err(ReadError)
}

fn read(path: &Path, limit: u64) -> Result<String, ReadFailure> {
    // stat before open: opening a FIFO would block until a writer comes.
    let meta = std::fs::metadata(path)?;
    let kind = meta.file_type();
    let not_regular = if kind.is_dir() {
        Some("a directory")
    } else if kind.is_fifo() {
        Some("a FIFO")
    } else if kind.is_char_device() {
        Some("a character device")
    } else if kind.is_block_device() {
        Some("a block device")
    } else if kind.is_socket() {
        Some("a socket")
    } else if !kind.is_file() {
        Some("not a file")
    } else {
        None
    };
    if let Some(what) = not_regular {
        return Err(ReadFailure::NotRegular(what));
    }
    if meta.len() > limit {
        return Err(ReadFailure::TooLarge {
            size: meta.len(),
            limit,
        });
    }
    let file = std::fs::File::open(path)?;
    // The file may have grown since the stat: read one byte past the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limit + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(ReadFailure::TooLarge {
            size: bytes.len() as u64,
            limit,
        });
    }
    Ok(String::from_utf8(bytes)?)
}

/// `path` for a message: as written when short, else its start and end
/// around the number of bytes left out.
pub fn shown(path: &Path) -> String {
    let text = path.to_string_lossy();
    if text.len() <= MAX_SHOWN_PATH {
        return text.into_owned();
    }
    let head = floor_char_boundary(&text, MAX_SHOWN_PATH / 2);
    let tail = ceil_char_boundary(&text, text.len() - MAX_SHOWN_PATH / 4);
    format!(
        "{}…({} bytes left out)…{}",
        &text[..head],
        tail - head,
        &text[tail..]
    )
}

fn floor_char_boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn ceil_char_boundary(text: &str, mut i: usize) -> usize {
    while !text.is_char_boundary(i) {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_directories_and_fifos_are_refused_without_reading() {
        let e = read_bounded(Path::new("/dev/zero"), MAX_ROBOT_BYTES)
            .unwrap_err()
            .to_string();
        assert!(e.contains("a character device, not a regular file"), "{e}");
        let e = read_bounded(Path::new("/"), MAX_ROBOT_BYTES)
            .unwrap_err()
            .to_string();
        assert!(e.contains("a directory"), "{e}");
    }

    #[test]
    fn a_file_over_the_limit_is_refused() {
        let dir = std::env::temp_dir().join(format!("flexdyn-input-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("big.urdf");
        std::fs::write(&path, vec![b' '; 101]).unwrap();
        let e = read_bounded(&path, 100).unwrap_err().to_string();
        assert!(
            e.contains("101 bytes") && e.contains("limit of 100 bytes"),
            "{e}"
        );
        assert_eq!(read_bounded(&path, 101).unwrap().len(), 101);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn long_paths_are_shortened_short_ones_kept() {
        assert_eq!(shown(Path::new("a/b.urdf")), "a/b.urdf");
        let long = format!("{}.urdf", "é".repeat(100_000));
        let s = shown(Path::new(&long));
        assert!(s.len() < 400, "{}", s.len());
        assert!(s.ends_with(".urdf") && s.contains("bytes left out"), "{s}");
    }
}
