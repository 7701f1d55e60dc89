//! One host per board per machine: an exclusive lock on the board's device, taken before the
//! Hello and held for the whole session. The lock is a file in `/run/lock` (the temporary
//! directory when that does not exist) locked with flock(2): the kernel releases it when the
//! holder exits or crashes, so it never goes stale, and a second open of the file, in another
//! process or in the same one (a second copy of the library, as two extractions of one FMU
//! give), is refused. The file holds the holder's process id, in the UUCP lock-file format
//! (ten digits and a newline), for the refusal's message, and is removed when the lock is
//! released.
//!
//! Serial lines use the UUCP name `LCK..<device>` (`/dev/ttyACM0` -> `LCK..ttyACM0`,
//! `/dev/pts/7` -> `LCK..pts_7`, symbolic links resolved), on top of the terminal's exclusive
//! mode (TIOCEXCL); UDP boards `softfinger-hil-udp-<address>.lock`, keyed by the resolved
//! address (`udp:localhost:7000` and `udp:127.0.0.1:7000` are the same board).
//!
//! flock(2) is Unix's: elsewhere (Windows) taking the lock fails with the reason, so the HIL unit
//! refuses to start there.
// Unsafe code allowed: flock(2) through `libc` on the lock file's descriptor.
#![allow(unsafe_code)]

use std::fs::{File, OpenOptions};
use std::io::{self, Read, Seek, Write};
use std::net::ToSocketAddrs;
use std::path::{Path, PathBuf};

use crate::transport::Device;

/// Why the lock was not taken.
#[derive(Debug, thiserror::Error)]
pub enum LockError {
    #[error(
        "{device} is in use by process {holder} on this machine (lock {path}): one host per \
         board; end that session first"
    )]
    /// Another process holds the lock.
    Held {
        /// The board's device string.
        device: String,
        /// The holding process's id, as the lock file states it.
        holder: String,
        /// The lock file.
        path: PathBuf,
    },
    /// The lock file cannot be opened, locked or written.
    #[error("{device}: cannot take the lock {path}: {source}")]
    Io {
        /// The board's device string.
        device: String,
        /// The lock file.
        path: PathBuf,
        /// The underlying error.
        source: io::Error,
    },
}

/// The lock on one board, released when dropped.
#[derive(Debug)]
pub struct HostLock {
    /// Open while the lock is held: closing it releases the flock.
    _file: File,
    path: PathBuf,
}

/// Where the lock files are.
fn lock_directory() -> PathBuf {
    let run_lock = Path::new("/run/lock");
    if run_lock.is_dir() {
        run_lock.to_path_buf()
    } else {
        std::env::temp_dir()
    }
}

/// Takes flock(2)'s exclusive lock on `file` without waiting: Ok(false) when another holds it.
#[cfg(unix)]
fn lock_exclusively(file: &File) -> io::Result<bool> {
    use std::os::fd::AsRawFd;
    // SAFETY: flock on a descriptor the caller owns for the duration of the call.
    if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } == 0 {
        return Ok(true);
    }
    let error = io::Error::last_os_error();
    match error.kind() {
        io::ErrorKind::WouldBlock => Ok(false),
        _ => Err(error),
    }
}

/// Refused: the board lock is flock(2)'s, which only Unix has.
#[cfg(not(unix))]
fn lock_exclusively(_file: &File) -> io::Result<bool> {
    Err(io::Error::new(
        io::ErrorKind::Unsupported,
        "the board lock is flock(2)'s, which Unix has; the HIL links need Linux",
    ))
}

/// Creates the lock file readable and writable by every user, so that users take turns on one
/// board (the umask may take write access from the others, hence the explicit permissions).
#[cfg(unix)]
fn create_shared(path: &Path) -> io::Result<File> {
    use std::os::unix::fs::{OpenOptionsExt, PermissionsExt};
    let file = OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .mode(0o666)
        .open(path)?;
    file.set_permissions(std::fs::Permissions::from_mode(0o666))?;
    Ok(file)
}

/// Creates the lock file.
#[cfg(not(unix))]
fn create_shared(path: &Path) -> io::Result<File> {
    OpenOptions::new()
        .read(true)
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
}

/// Whether `file` is still the file at `path` (its previous holder may have removed it).
#[cfg(unix)]
fn still_at(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    let current = std::fs::metadata(path).map(|metadata| metadata.ino()).ok();
    let ours = file.metadata().map(|metadata| metadata.ino()).ok();
    current.is_some() && current == ours
}

/// An open file cannot be removed here, so it is still there.
#[cfg(not(unix))]
fn still_at(_file: &File, _path: &Path) -> bool {
    true
}

/// The lock file's name for `device`.
fn lock_name(device: &Device) -> io::Result<String> {
    Ok(match device {
        Device::Serial { path, .. }
        | Device::Dynamixel { path, .. }
        | Device::CanopenSlcan { path, .. } => {
            let resolved = std::fs::canonicalize(path).unwrap_or_else(|_| PathBuf::from(path));
            let name = resolved.to_string_lossy();
            let name = name.strip_prefix("/dev/").unwrap_or(&name);
            format!("LCK..{}", name.trim_start_matches('/').replace('/', "_"))
        }
        Device::CanopenSocketcan { interface, .. } => {
            format!("softfinger-hil-can-{interface}.lock")
        }
        Device::Udp { address } => {
            let resolved = address.to_socket_addrs()?.next().ok_or_else(|| {
                io::Error::new(io::ErrorKind::NotFound, format!("{address}: no address"))
            })?;
            format!("softfinger-hil-udp-{resolved}.lock")
        }
    })
}

impl HostLock {
    /// Takes the lock on `device`, or names the process that holds it.
    pub fn acquire(device: &Device) -> Result<HostLock, LockError> {
        loop {
            if let Some(lock) = Self::try_acquire(device)? {
                return Ok(lock);
            }
        }
    }

    /// One attempt: None when the file was removed by its previous holder between our open and
    /// our flock (we then hold a lock on a file nobody else sees, and must open it afresh).
    fn try_acquire(device: &Device) -> Result<Option<HostLock>, LockError> {
        let io_error = |path: &Path, source| LockError::Io {
            device: device.to_string(),
            path: path.to_path_buf(),
            source,
        };
        let directory = lock_directory();
        let name = lock_name(device).map_err(|source| io_error(&directory, source))?;
        let path = directory.join(name);
        // Opened without O_CREAT when it exists (fs.protected_regular refuses O_CREAT on
        // another user's file in the sticky /run/lock), created shared otherwise.
        let mut file = match OpenOptions::new().read(true).write(true).open(&path) {
            Err(error) if error.kind() == io::ErrorKind::NotFound => create_shared(&path),
            opened => opened,
        }
        .map_err(|source| io_error(&path, source))?;
        if !lock_exclusively(&file).map_err(|source| io_error(&path, source))? {
            let mut contents = String::new();
            // The holder may be between its lock and its write: then its id is unknown.
            let _ = file.read_to_string(&mut contents);
            let holder = match contents.trim() {
                "" => "(not yet written)".to_owned(),
                pid if pid == std::process::id().to_string() => {
                    format!("{pid} (this process: another instance, e.g. from a second copy of the FMU)")
                }
                pid => pid.to_owned(),
            };
            return Err(LockError::Held {
                device: device.to_string(),
                holder,
                path,
            });
        }
        if !still_at(&file, &path) {
            return Ok(None);
        }
        let written = file
            .set_len(0)
            .and_then(|()| file.rewind())
            .and_then(|()| writeln!(file, "{:>10}", std::process::id()));
        written.map_err(|source| io_error(&path, source))?;
        Ok(Some(HostLock { _file: file, path }))
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for HostLock {
    fn drop(&mut self) {
        // Removed while still locked (closing the file releases the flock): a waiter that had
        // opened it sees that its inode is no longer the path's and opens afresh. A failure
        // leaves an unlocked file, which the next holder takes.
        let _ = std::fs::remove_file(&self.path);
    }
}
