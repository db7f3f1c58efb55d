//! The process-wide FMU cache: an archive already unpacked and loaded in this process is
//! handed out again as the same [`Arc<Fmu>`] instead of being unpacked and `dlopen`ed anew.
//!
//! Studies run many cases per process (the placement search: ten cases per layout, thousands
//! of layouts) and every case loads every FMU of its system; without the cache each load
//! unzips the archive into a fresh temp folder and loads its binary again.
//!
//! # Key: which archive is "the same"
//! Entries are keyed by the archive's canonical path (symlinks and `..` resolved). A hit also
//! needs the same *fingerprint*: the file's size and modification time, and, for every entry
//! of its zip central directory, the name, CRC-32, compressed and uncompressed size. The
//! CRC-32s cover the content of every file in the archive (binary, modelDescription.xml,
//! resources), so an archive rewritten within the file system's time resolution, or with its
//! old mtime restored, is still seen as changed; reading the central directory costs a few
//! hundred bytes instead of hashing the whole archive. A changed fingerprint evicts the old
//! entry and loads the archive again: instances already running keep the old [`Fmu`] (they
//! hold its `Arc`), and its folder is removed and its binary unloaded when the last one
//! drops.
//!
//! # FMI 2.0 rules
//! Several instances of one loaded binary are allowed by FMI 2.0 (§4.3.1) unless the
//! modelDescription says `canBeInstantiatedOnlyOncePerProcess="true"`. Such an FMU is never
//! cached: each load unpacks and loads its own copy (its own `dlopen` of its own file, so its
//! own globals), exactly as without the cache, and [`super::Instance::new`] refuses a second
//! live instance of one copy.
//!
//! # Threads
//! The map is behind a `Mutex`, held only to find or create the slot of a path; each slot has
//! its own `Mutex`, held while that archive is loaded, so two threads asking for the same FMU
//! at once load it once (the second waits and gets the same `Arc`), while different FMUs load
//! in parallel. A failed load caches nothing: the next caller tries again and gets the error.
//!
//! # Lifetime and memory
//! At most one entry per canonical path, so memory stays flat however many cases a process
//! runs. A cached FMU's temp folder lives as long as its entry: it is removed on eviction,
//! by [`clear`], and at process exit (an `atexit` handler clears the cache; instances still
//! alive then keep their FMU).
//!
//! # Switching it off
//! `COSIM_FMU_CACHE=0` (or `off`, `false`, `no`) in the environment, read once, disables the
//! cache; [`set_enabled`] overrides that for the process. [`super::Fmu::load_uncached`]
//! always loads a fresh copy.

use super::Fmu;
use crate::error::Result;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, Once, OnceLock};
use std::time::SystemTime;

/// The environment variable that disables the cache when `0`, `off`, `false` or `no`.
pub const CACHE_ENV: &str = "COSIM_FMU_CACHE";

/// 0: follow the environment; 1: on; 2: off.
static OVERRIDE: AtomicU8 = AtomicU8::new(0);

/// Whether [`super::Fmu::load`] uses the cache.
pub fn enabled() -> bool {
    match OVERRIDE.load(Ordering::Relaxed) {
        1 => true,
        2 => false,
        _ => {
            static FROM_ENV: OnceLock<bool> = OnceLock::new();
            *FROM_ENV.get_or_init(|| match std::env::var(CACHE_ENV) {
                Ok(v) => !matches!(
                    v.trim().to_ascii_lowercase().as_str(),
                    "0" | "off" | "false" | "no"
                ),
                Err(_) => true,
            })
        }
    }
}

/// Switch the cache on or off for this process (overrides `COSIM_FMU_CACHE`). Switching it
/// off does not evict what is cached; [`clear`] does.
pub fn set_enabled(on: bool) {
    OVERRIDE.store(if on { 1 } else { 2 }, Ordering::Relaxed);
}

/// What must match for a cached archive to be reused (see the module docs).
#[derive(Debug, PartialEq, Eq)]
struct Fingerprint {
    len: u64,
    modified: Option<SystemTime>,
    /// (name, CRC-32, compressed size, size) of every central-directory entry, in order.
    entries: Vec<(Vec<u8>, u32, u64, u64)>,
}

impl Fingerprint {
    /// The fingerprint of the archive at `path`; `None` when it cannot be read as a zip (the
    /// uncached load then reports why).
    fn of(path: &Path) -> Option<Fingerprint> {
        let file = std::fs::File::open(path).ok()?;
        let meta = file.metadata().ok()?;
        let mut zip = zip::ZipArchive::new(file).ok()?;
        let mut entries = Vec::with_capacity(zip.len());
        for i in 0..zip.len() {
            let e = zip.by_index_raw(i).ok()?;
            entries.push((
                e.name_raw().to_vec(),
                e.crc32(),
                e.compressed_size(),
                e.size(),
            ));
        }
        Some(Fingerprint {
            len: meta.len(),
            modified: meta.modified().ok(),
            entries,
        })
    }
}

struct Entry {
    fingerprint: Fingerprint,
    fmu: Arc<Fmu>,
}

type Slot = Arc<Mutex<Option<Entry>>>;

static MAP: OnceLock<Mutex<HashMap<PathBuf, Slot>>> = OnceLock::new();

fn map() -> MutexGuard<'static, HashMap<PathBuf, Slot>> {
    MAP.get_or_init(Default::default)
        .lock()
        .unwrap_or_else(|e| e.into_inner())
}

fn lock(slot: &Slot) -> MutexGuard<'_, Option<Entry>> {
    slot.lock().unwrap_or_else(|e| e.into_inner())
}

/// The cached [`Fmu`] of the archive at `path`, loading (and caching) it on a miss.
pub(super) fn load(path: &Path) -> Result<Arc<Fmu>> {
    let (Ok(key), Some(fingerprint)) = (std::fs::canonicalize(path), Fingerprint::of(path)) else {
        return Fmu::load_uncached(path);
    };
    let slot = map().entry(key).or_default().clone();
    let mut entry = lock(&slot);
    if let Some(e) = entry.as_ref() {
        if e.fingerprint == fingerprint {
            return Ok(e.fmu.clone());
        }
    }
    // A miss or a changed archive: the old entry (if any) is evicted either way.
    *entry = None;
    let fmu = Fmu::load_uncached(path)?;
    if !fmu.once_per_process() {
        register_exit_handler();
        *entry = Some(Entry {
            fingerprint,
            fmu: fmu.clone(),
        });
    }
    Ok(fmu)
}

/// Whether the archive at `path` (as it is on disk now) is cached.
pub fn is_cached(path: &Path) -> bool {
    let (Ok(key), Some(fingerprint)) = (std::fs::canonicalize(path), Fingerprint::of(path)) else {
        return false;
    };
    let Some(slot) = map().get(&key).cloned() else {
        return false;
    };
    let entry = lock(&slot);
    entry.as_ref().is_some_and(|e| e.fingerprint == fingerprint)
}

/// Evict every entry. FMUs still in use stay loaded until their last instance drops; the
/// others are unloaded and their temp folders removed now.
pub fn clear() {
    let slots: Vec<Slot> = map().drain().map(|(_, s)| s).collect();
    for s in slots {
        let old = lock(&s).take();
        drop(old);
    }
}

extern "C" {
    fn atexit(f: extern "C" fn()) -> std::ffi::c_int;
}

extern "C" fn clear_at_exit() {
    // Never block at exit: skip the map if another thread holds it.
    let Some(slots) = MAP
        .get()
        .and_then(|m| m.try_lock().ok())
        .map(|mut m| m.drain().map(|(_, s)| s).collect::<Vec<_>>())
    else {
        return;
    };
    for s in slots {
        if let Ok(mut e) = s.try_lock() {
            drop(e.take());
        }
    }
}

fn register_exit_handler() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // SAFETY: `atexit` is the C library's; the handler is a plain function that never
        // unwinds (it only drops cache entries, and skips locks it cannot take at once).
        unsafe {
            atexit(clear_at_exit);
        }
    });
}
