//! Files written atomically: into a temporary file beside the target, renamed over it
//! when complete, so that a reader never sees half a file and a failure loses nothing.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

/// The folder a file at `path` lives in ("." for a bare name).
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A temporary file beside `path`, renamed over it by [`AtomicFile::commit`]; dropped
/// uncommitted, it is removed. So a failed or interrupted write never leaves a
/// half-written file nor clobbers the old one (`tempfile::NamedTempFile::persist`):
/// `path` holds the old file or the new one, never a torn one.
///
/// The temporary file is hidden, `.NAME.tmp-XXXXXX` beside `NAME`. A process killed
/// outright (SIGKILL, a power cut) cannot remove it, so one may remain then, whole or
/// partial, beside an intact `NAME`; it is safe to delete. Every error names `path`.
pub struct AtomicFile {
    path: std::path::PathBuf,
    // (declared before `tmp`: closed before the temporary file is removed)
    file: std::io::BufWriter<std::fs::File>,
    // removed when dropped uncommitted
    tmp: tempfile::TempPath,
}

impl AtomicFile {
    /// Starts writing `path`.
    pub fn create(path: &Path) -> Result<Self> {
        if path.is_dir() {
            anyhow::bail!("cannot write {}: it is a folder", path.display());
        }
        if path.file_name().is_none() {
            anyhow::bail!("cannot write {}: it names no file", path.display());
        }
        let dir = parent_dir(path);
        let mut builder = tempfile::Builder::new();
        // the permissions a plain write would give: the replaced file's, or 0666 less
        // the umask for a new one (a temporary file alone would be 0600)
        #[cfg(unix)]
        builder.permissions(std::fs::metadata(path).map_or_else(
            |_| std::os::unix::fs::PermissionsExt::from_mode(0o666),
            |m| m.permissions(),
        ));
        let tmp = builder
            .prefix(&format!(
                ".{}.tmp-",
                path.file_name().unwrap_or_default().to_string_lossy()
            ))
            .tempfile_in(dir)
            .map_err(|e| {
                // the system's reason, without tempfile's "at path <the temporary name>"
                // (a file that was never made)
                let mut why = e.to_string();
                if let Some(at) = why.find(" at path \"") {
                    why.truncate(at);
                }
                anyhow::anyhow!(
                    "cannot write {}: cannot create a file in {}: {why}",
                    path.display(),
                    dir.display()
                )
            })?;
        // the file and its path apart, so that write errors are the system's own
        // (naming `path` in their context), not the temporary file's
        let (file, tmp) = tmp.into_parts();
        Ok(Self {
            path: path.to_path_buf(),
            file: std::io::BufWriter::with_capacity(1 << 16, file),
            tmp,
        })
    }

    /// Flushes, syncs and renames the file over `path`.
    pub fn commit(self) -> Result<()> {
        let Self { path, file, tmp } = self;
        let file = file
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?;
        file.sync_all()
            .with_context(|| format!("cannot write {}", path.display()))?;
        drop(file);
        tmp.persist(&path)
            .map_err(|e| e.error)
            .with_context(|| format!("cannot move the new file to {}", path.display()))?;
        // the rename itself survives a power cut once the folder is synced (best effort:
        // not every file system can sync a folder)
        if let Ok(dir) = std::fs::File::open(parent_dir(&path)) {
            let _ = dir.sync_all();
        }
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

/// Writes `bytes` to `path` atomically (see [`AtomicFile`]).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    f.commit()
}
