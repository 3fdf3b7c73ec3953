//! Writing files safely.

use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically: the data goes to a temporary file in the same folder,
/// is flushed to disk and then renamed over `path`. If anything fails, `path` keeps its
/// previous content and the temporary file is removed.
///
/// ```
/// let dir = std::env::temp_dir().join("hardpoint-doc-write-atomic");
/// std::fs::create_dir_all(&dir)?;
/// let f = dir.join("out.txt");
/// hardpoint_kinematics::write_atomic(&f, b"hello")?;
/// assert_eq!(std::fs::read(&f)?, b"hello");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> std::io::Result<()> {
    let path = path.as_ref();
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut tmp = tempfile::Builder::new()
        .prefix(".hardpoint-")
        .suffix(".tmp")
        .tempfile_in(dir)?;
    tmp.write_all(bytes)?;
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}
