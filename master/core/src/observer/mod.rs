//! Observers (libcosim: "observer"): they receive the recorded variables after
//! initialisation (step 0, t0) and after every base step k (t = t0 + k·h). Each row is
//! `[t, v1, v2, …]` in the order of the recorded names; the execution reads the values in
//! batches from its output caches, observers never call the FMUs.
//!
//! - [`CsvObserver`]: fmpy-style CSV ([`crate::io::CsvWriter`], round-trip precision), every
//!   `decimate`-th row (the last row always);
//! - [`TimeSeries`]: every row in memory, column-wise;
//! - [`LastValue`]: the latest row only.
//!
//! The progress bar and the FMU log lines (prefixed `[instance]`) go to stderr from the
//! execution and the logger callback.

use crate::error::{Error, Result};
use crate::io::CsvWriter;
use std::io::Write;

/// Receives the recorded rows of a run.
pub trait Observer {
    /// Called once before the first row with `time` and the recorded names.
    fn start(&mut self, columns: &[String]) -> Result<()> {
        let _ = columns;
        Ok(())
    }
    /// Row after base step `step` (0: after initialisation); `last` on the final row.
    fn sample(&mut self, step: u64, row: &[f64], last: bool) -> Result<()>;
    /// Called once after the last row.
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Writes every `decimate`-th row (and the last) as fmpy-style CSV. The rows are formatted
/// and written on a separate thread: the stepping loop only copies each row into a batch
/// buffer of [`CSV_BATCH`] rows, and full batches go through a channel to the writer, which
/// sends the emptied buffers back for reuse (no allocation per row once a few buffers
/// exist).
pub struct CsvObserver<W: Write + Send + 'static> {
    out: Option<W>,
    tx: Option<std::sync::mpsc::SyncSender<Vec<f64>>>,
    back: Option<std::sync::mpsc::Receiver<Vec<f64>>>,
    batch: Vec<f64>,
    width: usize,
    worker: Option<std::thread::JoinHandle<Result<()>>>,
    decimate: u64,
}

/// Rows per batch handed to the CSV writer thread.
pub const CSV_BATCH: usize = 256;

impl<W: Write + Send + 'static> CsvObserver<W> {
    /// A CSV observer writing to `out`, keeping rows with `step % decimate == 0`.
    pub fn new(out: W, decimate: u64) -> Self {
        CsvObserver {
            out: Some(out),
            tx: None,
            back: None,
            batch: Vec::new(),
            width: 0,
            worker: None,
            decimate: decimate.max(1),
        }
    }

    /// Hand the current batch to the writer (a recycled buffer replaces it).
    fn flush_batch(&mut self) -> Result<()> {
        if self.batch.is_empty() {
            return Ok(());
        }
        let tx = self
            .tx
            .as_ref()
            .ok_or_else(|| Error::config("CSV observer not started"))?;
        let next = match self.back.as_ref().map(|b| b.try_recv()) {
            Some(Ok(v)) => v,
            _ => Vec::with_capacity(self.width * CSV_BATCH),
        };
        let full = std::mem::replace(&mut self.batch, next);
        if tx.send(full).is_err() {
            // the writer stopped: report its error
            self.tx = None;
            return self
                .finish()
                .and(Err(Error::config("the CSV writer stopped")));
        }
        Ok(())
    }
}

impl<W: Write + Send + 'static> Observer for CsvObserver<W> {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        let out = self
            .out
            .take()
            .ok_or_else(|| Error::config("CSV observer started twice"))?;
        let names = columns.to_vec();
        let width = names.len();
        // Room for up to ~32 MB of queued rows, so that a writer thread that is briefly
        // descheduled (a loaded machine) does not stall the stepping loop.
        let batches = ((32 << 20) / (8 * CSV_BATCH * width.max(1))).max(16);
        let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<f64>>(batches);
        let (back_tx, back) = std::sync::mpsc::channel::<Vec<f64>>();
        self.worker = Some(std::thread::spawn(move || {
            lower_this_threads_priority();
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            let e = |source| Error::Io {
                path: None,
                action: "writing CSV",
                source,
            };
            let mut w = CsvWriter::new(std::io::BufWriter::with_capacity(1 << 16, out), &names)
                .map_err(e)?;
            for mut batch in rx {
                for row in batch.chunks_exact(width) {
                    w.row(row).map_err(e)?;
                }
                batch.clear();
                let _ = back_tx.send(batch);
            }
            w.finish().map_err(e)?;
            Ok(())
        }));
        self.width = width;
        self.batch = Vec::with_capacity(width * CSV_BATCH);
        self.tx = Some(tx);
        self.back = Some(back);
        Ok(())
    }
    fn sample(&mut self, step: u64, row: &[f64], last: bool) -> Result<()> {
        if step.is_multiple_of(self.decimate) || last {
            if self.tx.is_none() {
                return Err(Error::config("CSV observer not started"));
            }
            self.batch.extend_from_slice(row);
            if self.batch.len() >= self.width * CSV_BATCH || last {
                self.flush_batch()?;
            }
        }
        Ok(())
    }
    fn finish(&mut self) -> Result<()> {
        if self.tx.is_some() {
            self.flush_batch()?;
        }
        self.tx = None;
        match self.worker.take() {
            Some(h) => h
                .join()
                .map_err(|_| Error::config("the CSV writer panicked"))?,
            None => Ok(()),
        }
    }
}

/// The CSV writer thread runs at nice +10 (Linux: per-thread `setpriority`): on a machine
/// without a free core the scheduler then lets the stepping thread run rather than the
/// formatting, which catches up when a core is idle (at the latest after the last step).
fn lower_this_threads_priority() {
    #[cfg(target_os = "linux")]
    {
        extern "C" {
            fn gettid() -> i32;
            fn setpriority(which: i32, who: u32, prio: i32) -> i32;
        }
        const PRIO_PROCESS: i32 = 0;
        // SAFETY: plain system calls on the calling thread; failure only leaves the priority.
        unsafe {
            let tid = gettid();
            if tid > 0 {
                setpriority(PRIO_PROCESS, tid as u32, 10);
            }
        }
    }
}

/// Every row in memory: `time[i]` and `values[j][i]` for recorded variable j.
#[derive(Debug, Clone, Default)]
pub struct TimeSeries {
    /// The recorded names (without `time`).
    pub names: Vec<String>,
    /// Sample times.
    pub time: Vec<f64>,
    /// One column per recorded name.
    pub values: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// The column of `name` (`instance.variable`).
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.values[i])
    }
}

impl Observer for TimeSeries {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.names = columns[1..].to_vec();
        self.time.clear();
        self.values = vec![Vec::new(); self.names.len()];
        Ok(())
    }
    fn sample(&mut self, _step: u64, row: &[f64], _last: bool) -> Result<()> {
        self.time.push(row[0]);
        for (c, &x) in self.values.iter_mut().zip(&row[1..]) {
            c.push(x);
        }
        Ok(())
    }
}

/// The latest row only.
#[derive(Debug, Clone, Default)]
pub struct LastValue {
    /// The recorded names (without `time`).
    pub names: Vec<String>,
    /// The latest base step index.
    pub step: u64,
    /// The latest row `[t, v1, …]`.
    pub row: Vec<f64>,
}

impl LastValue {
    /// The latest value of `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        let i = self.names.iter().position(|n| n == name)?;
        self.row.get(i + 1).copied()
    }
}

impl Observer for LastValue {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.names = columns[1..].to_vec();
        Ok(())
    }
    fn sample(&mut self, step: u64, row: &[f64], _last: bool) -> Result<()> {
        self.step = step;
        self.row.clear();
        self.row.extend_from_slice(row);
        Ok(())
    }
}

/// A progress bar on stderr, redrawn at most every 1 % (only when stderr is a terminal).
pub struct Progress {
    total: u64,
    next: u64,
    enabled: bool,
}

impl Progress {
    /// A bar over `total` steps; shown when `enabled` and stderr is a terminal.
    pub fn new(total: u64, enabled: bool) -> Progress {
        use std::io::IsTerminal;
        Progress {
            total,
            next: 0,
            enabled: enabled && total >= 1000 && std::io::stderr().is_terminal(),
        }
    }

    /// Redraw if step `k` crossed the next percent.
    #[inline]
    pub fn update(&mut self, k: u64, t: f64) {
        if self.enabled && k >= self.next {
            let pct = k * 100 / self.total.max(1);
            let bar = "=".repeat((pct / 2) as usize);
            eprint!("\r[{bar:<50}] {pct:3}% t = {t:.3} s");
            self.next = (pct + 1) * self.total / 100;
            if k >= self.total {
                eprintln!();
                self.enabled = false;
            }
        }
    }
}
