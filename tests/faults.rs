//! Faults that lose nothing: writing through the real code paths (`export::write_atomically`,
//! `export::run_to_files` with a CSV, and the `gaitlab run --csv/--summary` binary) to a
//! read-only folder, a missing folder, a path that is a folder, a file where a folder
//! is expected, a full disk and a file-size limit, and a kill during a long export.
//! Each gives a clear message naming the path and a non-zero exit code, never a panic;
//! the previous file stays byte-identical and nothing partial is left beside it.
//!
//! After a SIGKILL nothing can clean up: the hidden temporary file `.NAME.tmp-XXXXXX`
//! the export was writing may remain beside `NAME`, which is never torn (it is the
//! old file until the temporary one is complete and renamed over it).
//!
//! These tests may run as root (CI containers), where permissions do not stop writes:
//! there a read-only folder is a read-only tmpfs where mounting is allowed, else a
//! folder under /proc (where not even root can create files); a full disk is a tiny
//! tmpfs, and where mounting is not allowed that case is skipped, loudly. The
//! file-size limit (`ulimit -f`) needs no privilege and always runs.
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

mod common;
use common::gaitlab;

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use gaitlab::export;
use gaitlab::sim::Config;

const BIN: &str = env!("CARGO_BIN_EXE_gaitlab");
const OLD: &[u8] = b"the previous file, which must survive\n";

/// The entries of `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

/// A failed command: exit code 1 (2 is for usage errors and divergences), stderr
/// names `shown`, no panic.
fn assert_clean_failure(out: &Output, shown: &str) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains(shown),
        "the message names {shown}: {stderr}"
    );
    assert!(stderr.starts_with("error: "), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// A failed in-process write: its message names `shown`.
fn assert_names(e: &anyhow::Error, shown: &str) {
    let msg = format!("{e:#}");
    assert!(msg.contains(shown), "the message names {shown}: {msg}");
}

fn case1_one_step() -> gaitlab::sim::ValidConfig {
    Config::preset("case1").unwrap().validated().unwrap()
}

/// Every way to write `path` fails, naming `shown`, and leaves `dir` as it was.
fn every_writer_fails(dir: &Path, path: &Path, shown: &str) {
    let before = entries(dir);
    let old = std::fs::read(path).ok();
    let e = export::write_atomically(path, b"new contents").unwrap_err();
    assert_names(&e, shown);
    let e = export::run_to_files(&case1_one_step(), Some(path), false).unwrap_err();
    assert_names(&e, shown);
    let p = path.to_str().unwrap();
    assert_clean_failure(&gaitlab(&["run", "--preset", "case1", "--csv", p]), shown);
    assert_clean_failure(
        &gaitlab(&["run", "--preset", "case1", "--summary", p]),
        shown,
    );
    assert_eq!(
        entries(dir),
        before,
        "nothing left behind in {}",
        dir.display()
    );
    assert_eq!(std::fs::read(path).ok(), old, "the previous file is intact");
}

/// A tmpfs mounted on a temporary folder, unmounted when dropped.
struct Tmpfs {
    dir: tempfile::TempDir,
}

impl Tmpfs {
    /// Needs the right to mount (root with CAP_SYS_ADMIN); `None` without it.
    fn mount(size: &str) -> Option<Self> {
        let dir = tempfile::tempdir().ok()?;
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size},mode=0755")])
            .arg("gaitlab-faults")
            .arg(dir.path())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        ok.then_some(Self { dir })
    }

    fn path(&self) -> &Path {
        self.dir.path()
    }

    fn remount_read_only(&self) -> bool {
        Command::new("mount")
            .args(["-o", "remount,ro"])
            .arg(self.path())
            .status()
            .is_ok_and(|s| s.success())
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.dir.path()).status();
    }
}

/// A folder that cannot be written, with the previous file in it when possible.
enum ReadOnly {
    /// chmod 555 (a normal user).
    Chmod(tempfile::TempDir),
    /// A read-only tmpfs (root, where mounting is allowed).
    Mount(Tmpfs),
    /// /proc/self, where not even root creates files (root, no mount); no previous file.
    Proc,
}

impl ReadOnly {
    fn new() -> Self {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("out.csv"), OLD).unwrap();
        std::fs::set_permissions(dir.path(), std::fs::Permissions::from_mode(0o555)).unwrap();
        if std::fs::write(dir.path().join("probe"), b"").is_err() {
            return Self::Chmod(dir);
        }
        // root: permissions do not stop writes
        std::fs::set_permissions(dir.path(), std::fs::Permissions::from_mode(0o755)).unwrap();
        if let Some(fs) = Tmpfs::mount("1m") {
            std::fs::write(fs.path().join("out.csv"), OLD).unwrap();
            if fs.remount_read_only() {
                return Self::Mount(fs);
            }
        }
        Self::Proc
    }

    fn dir(&self) -> &Path {
        match self {
            Self::Chmod(d) => d.path(),
            Self::Mount(m) => m.path(),
            Self::Proc => Path::new("/proc/self"),
        }
    }
}

impl Drop for ReadOnly {
    fn drop(&mut self) {
        use std::os::unix::fs::PermissionsExt;
        if let Self::Chmod(d) = self {
            let _ = std::fs::set_permissions(d.path(), std::fs::Permissions::from_mode(0o755));
        }
    }
}

#[test]
fn a_read_only_folder_is_refused_and_the_old_file_kept() {
    let ro = ReadOnly::new();
    let how = match &ro {
        ReadOnly::Chmod(_) => "chmod 555",
        ReadOnly::Mount(_) => "a read-only tmpfs",
        ReadOnly::Proc => "/proc/self (root, and no right to mount)",
    };
    common::say(&format!("faults: a read-only folder is {how}"));
    let path = ro.dir().join("out.csv");
    every_writer_fails(ro.dir(), &path, &path.display().to_string());
    if !matches!(ro, ReadOnly::Proc) {
        assert_eq!(std::fs::read(&path).unwrap(), OLD);
    }
}

#[test]
fn a_missing_folder_is_refused_and_not_created() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missing").join("sub").join("out.csv");
    every_writer_fails(dir.path(), &path, &path.display().to_string());
    assert!(!dir.path().join("missing").exists());
}

#[test]
fn a_path_that_is_a_folder_is_refused_and_the_folder_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    std::fs::create_dir(&path).unwrap();
    std::fs::write(path.join("inside"), OLD).unwrap();
    every_writer_fails(
        dir.path(),
        &path,
        &format!("{}: it is a folder", path.display()),
    );
    assert_eq!(entries(&path), ["inside"]);
    assert_eq!(std::fs::read(path.join("inside")).unwrap(), OLD);
}

#[test]
fn a_file_where_a_folder_is_expected_is_refused_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("notes");
    std::fs::write(&file, OLD).unwrap();
    let path = file.join("out.csv");
    every_writer_fails(dir.path(), &path, &path.display().to_string());
    assert_eq!(std::fs::read(&file).unwrap(), OLD);
}

/// A full disk: a 64 kB tmpfs (a one-step CSV is about 900 kB).
#[test]
fn a_full_disk_fails_the_write_and_keeps_the_old_file() {
    let Some(fs) = Tmpfs::mount("64k") else {
        common::skip(
            "faults::a_full_disk_fails_the_write_and_keeps_the_old_file",
            common::Need::Other,
            "cannot mount a tmpfs (needs root with CAP_SYS_ADMIN)",
            "run the tests as root, or see the file-size-limit test, which covers the CLI",
        );
        return;
    };
    let path = fs.path().join("out.csv");
    std::fs::write(&path, OLD).unwrap();
    let e = export::write_atomically(&path, &vec![b'x'; 1 << 20]).unwrap_err();
    assert_names(&e, &path.display().to_string());
    assert!(format!("{e:#}").contains("No space left"), "{e:#}");
    let e = export::run_to_files(&case1_one_step(), Some(&path), false).unwrap_err();
    assert_names(&e, &path.display().to_string());
    let p = path.to_str().unwrap();
    let out = gaitlab(&["run", "--preset", "case1", "--csv", p]);
    assert_clean_failure(&out, p);
    assert!(String::from_utf8_lossy(&out.stderr).contains("No space left"));
    assert_eq!(entries(fs.path()), ["out.csv"], "no partial file left");
    assert_eq!(std::fs::read(&path).unwrap(), OLD);
}

/// A file-size limit (`ulimit -f`, no privilege needed): gaitlab ignores SIGXFSZ, so
/// the write fails with EFBIG, reported like a full disk, instead of the signal
/// killing the process in the middle of the file.
#[test]
fn a_file_size_limit_fails_the_write_cleanly_not_by_a_signal() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    let summary = dir.path().join("summary.json");
    std::fs::write(&csv, OLD).unwrap();
    // 100 blocks of 512 B: a one-step CSV is about 900 kB
    let out = Command::new("sh")
        .args(["-c", "ulimit -f 100 && exec \"$0\" \"$@\"", BIN])
        .args(["run", "--preset", "case1", "--csv"])
        .arg(&csv)
        .arg("--summary")
        .arg(&summary)
        .output()
        .unwrap();
    {
        use std::os::unix::process::ExitStatusExt;
        assert_eq!(
            out.status.signal(),
            None,
            "killed by a signal: {:?}",
            out.status
        );
    }
    assert_clean_failure(&out, &csv.display().to_string());
    assert!(String::from_utf8_lossy(&out.stderr).contains("File too large"));
    assert_eq!(entries(dir.path()), ["out.csv"], "no partial file left");
    assert_eq!(std::fs::read(&csv).unwrap(), OLD);
}

/// SIGKILL in the middle of a long `run --csv`: the file keeps its previous, complete
/// contents, byte for byte; at most the hidden temporary file is left beside it.
#[test]
fn a_kill_during_an_export_leaves_the_old_file_whole() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("out.csv");
    // a complete export first: the file to keep
    let out = gaitlab(&["run", "--preset", "case1", "--csv", csv.to_str().unwrap()]);
    assert!(out.status.success());
    let previous = std::fs::read(&csv).unwrap();
    assert_eq!(String::from_utf8_lossy(&previous).lines().count(), 1002);
    // then a long one (2000 steps, about 1.8 GB), killed once it has written 1 MB
    let mut child = Command::new(BIN)
        .args(["run", "--preset", "case2-smc", "--steps", "2000", "--csv"])
        .arg(&csv)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    let temp = loop {
        let written = entries(dir.path())
            .into_iter()
            .filter(|n| n.starts_with(".out.csv.tmp-"))
            .find(|n| std::fs::metadata(dir.path().join(n)).is_ok_and(|m| m.len() > 1 << 20));
        if let Some(t) = written {
            break t;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the export never got going"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(Duration::from_millis(20));
    };
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(!status.success());
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(
        std::fs::read(&csv).unwrap(),
        previous,
        "the file is the old one, whole"
    );
    // what SIGKILL leaves: only the hidden temporary file, never a torn out.csv
    let left: Vec<String> = entries(dir.path())
        .into_iter()
        .filter(|n| n != "out.csv")
        .collect();
    assert!(
        left.iter().all(|n| n.starts_with(".out.csv.tmp-")),
        "only the hidden temporary file may remain: {left:?}"
    );
    assert!(left.contains(&temp), "{left:?}");
    // and the next export replaces the file as usual
    let out = gaitlab(&["run", "--preset", "case1", "--csv", csv.to_str().unwrap()]);
    assert!(out.status.success());
    assert_eq!(std::fs::read(&csv).unwrap(), previous);
}

/// A write that fails in the middle of a run stops the run with that error (not a
/// panic), and the file is always the old one or the new one, never a part.
#[test]
fn a_write_failing_inside_a_run_stops_it_and_keeps_the_previous_file() {
    /// Accepts `left` bytes, then fails like a disk that went away.
    struct Failing {
        left: usize,
    }
    impl std::io::Write for Failing {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            if self.left < buf.len() {
                return Err(std::io::Error::other("the disk went away"));
            }
            self.left -= buf.len();
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let mut sink = export::CsvSink::new(Failing { left: 100_000 }, false).unwrap();
    let e = gaitlab::sim::run_streaming(&case1_one_step(), &mut sink).unwrap_err();
    assert_eq!(e.to_string(), "the disk went away");
    // through a file: the old contents until the commit, then the new ones
    let dir = tempfile::tempdir().unwrap();
    let path: PathBuf = dir.path().join("out.json");
    std::fs::write(&path, OLD).unwrap();
    let mut f = export::AtomicFile::create(&path).unwrap();
    std::io::Write::write_all(&mut f, b"{\"new\": true}\n").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), OLD, "not yet committed");
    drop(f);
    assert_eq!(std::fs::read(&path).unwrap(), OLD, "dropped uncommitted");
    assert_eq!(
        entries(dir.path()),
        ["out.json"],
        "and its temporary file removed"
    );
    export::write_atomically(&path, b"{\"new\": true}\n").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"{\"new\": true}\n");
    assert_eq!(entries(dir.path()), ["out.json"]);
}

/// An export gets the permissions a plain write would: 0666 less the umask when new,
/// the replaced file's own when it replaces one (not the temporary file's 0600).
#[cfg(unix)]
#[test]
fn exports_keep_ordinary_permissions() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let fresh = dir.path().join("new.csv");
    export::write_atomically(&fresh, b"a\n").unwrap();
    // the umask of this process, as a plain create sees it
    let plain = dir.path().join("plain.txt");
    std::fs::write(&plain, b"x").unwrap();
    let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode(&fresh), mode(&plain));
    assert_ne!(mode(&fresh), 0o600, "a temporary file's mode leaked");
    let kept = dir.path().join("kept.csv");
    std::fs::write(&kept, b"old").unwrap();
    std::fs::set_permissions(&kept, std::fs::Permissions::from_mode(0o640)).unwrap();
    export::write_atomically(&kept, b"new").unwrap();
    assert_eq!(mode(&kept), 0o640);
    assert_eq!(std::fs::read(&kept).unwrap(), b"new");
}
