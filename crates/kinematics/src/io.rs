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
/// let _ = std::fs::remove_file(&f);
/// hardpoint_kinematics::write_atomic(&f, b"hello")?;
/// assert_eq!(std::fs::read(&f)?, b"hello");
/// #[cfg(unix)]
/// {
///     use std::os::unix::fs::PermissionsExt;
///     assert_eq!(std::fs::metadata(&f)?.permissions().mode() & 0o777, 0o644);
/// }
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_atomic(path: impl AsRef<Path>, bytes: &[u8]) -> std::io::Result<()> {
    let path = path.as_ref();
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut builder = tempfile::Builder::new();
    builder.prefix(".hardpoint-").suffix(".tmp");
    // A temporary file is private (0600); the result should not be. Keep the permissions of
    // the file being replaced, or give a new one the usual 0644.
    match std::fs::metadata(path) {
        Ok(m) => {
            builder.permissions(m.permissions());
        }
        Err(_) => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::PermissionsExt;
                builder.permissions(std::fs::Permissions::from_mode(0o644));
            }
        }
    }
    let mut tmp = builder.tempfile_in(dir)?;
    tmp.write_all(bytes)?;
    tmp.as_file().sync_all()?;
    tmp.persist(path).map_err(|e| e.error)?;
    Ok(())
}
