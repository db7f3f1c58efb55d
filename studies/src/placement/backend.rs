//! Where a generation's new layouts are evaluated.
//!
//! - [`Backend::Threads`]: in this process, the (layout, case) pairs shared dynamically by N
//!   threads; a layout's LQG is designed once, by the first of its cases to start (the
//!   others wait for it), and its design file removed after its last case; each layout's
//!   objectives are the case maximum ([`super::evaluate::combine`]), assembled in case
//!   order, so the result does not depend on N.
//! - [`Backend::Dask`]: a Dask distributed cluster (a scheduler address, or a `LocalCluster`
//!   the driver starts). The embedded Python driver ([`DRIVER`]) receives shards of layouts
//!   and runs `cosim place eval --layouts …` on the workers as a subprocess of this same
//!   binary; each shard is a pure function of its arguments, so a shard lost with a dead
//!   worker is simply run again (Dask reschedules it, plus `retries` on errors). The output
//!   lines carry the objectives as hex bits, so both backends give the same numbers.
//!
//! Protocol with the driver (one line each way per generation): this process writes a
//! request file (first line: the `cosim place eval` command, tab-separated; then one shard
//! per line, layouts separated by `;`), sends `RUN <request> <folder>` on the driver's stdin;
//! the driver writes `<folder>/shard-<k>.txt` (the eval output) or `shard-<k>.err` and
//! answers `DONE`.

use super::chromosome::{key, parse_layout, Layout};
use super::design::LayoutDesign;
use super::evaluate::{combine, Evaluator, Outcome};
use super::state::parse_outcome;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The Dask driver, embedded in the binary and written next to the campaign at run time.
pub const DRIVER: &str = include_str!("place_dask.py");

/// How to reach the cluster.
#[derive(Debug, Clone)]
pub enum Cluster {
    /// `--dask-scheduler ADDR` (e.g. tcp://host:8786).
    Scheduler(String),
    /// `--dask-local N`: a LocalCluster of N single-threaded worker processes.
    Local(usize),
}

/// The Dask settings.
#[derive(Debug, Clone)]
pub struct DaskOptions {
    /// The cluster.
    pub cluster: Cluster,
    /// Python interpreter with `dask` and `distributed`.
    pub python: String,
    /// The `cosim` the workers run (default: this executable).
    pub worker_cosim: PathBuf,
    /// Layouts per shard.
    pub shard_size: usize,
    /// Retries of a failed shard.
    pub retries: usize,
}

/// A running driver process.
#[derive(Debug)]
pub struct Driver {
    child: Child,
    stdin: ChildStdin,
    stdout: BufReader<ChildStdout>,
    opts: DaskOptions,
    dir: PathBuf,
    calls: usize,
}

/// The evaluation backend.
#[derive(Debug)]
pub enum Backend {
    /// Local threads.
    Threads(usize),
    /// Dask.
    Dask(Box<Driver>),
}

impl Backend {
    /// Evaluate `layouts`; `progress(done, total)` after each finished layout.
    pub fn evaluate(
        &mut self,
        ev: &Evaluator,
        layouts: &[Layout],
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Vec<Outcome>, String> {
        match self {
            Backend::Threads(n) => Ok(evaluate_threads(ev, layouts, *n, progress)),
            Backend::Dask(d) => d.evaluate(ev, layouts, progress),
        }
    }

    /// Workers (threads or Dask shards in flight at most, for the ETA only).
    pub fn describe(&self) -> String {
        match self {
            Backend::Threads(n) => format!("{n} local thread(s)"),
            Backend::Dask(d) => match &d.opts.cluster {
                Cluster::Scheduler(a) => format!("Dask scheduler {a}"),
                Cluster::Local(n) => format!("Dask LocalCluster of {n} worker(s)"),
            },
        }
    }
}

/// Every (layout, case) pair of `layouts` on `jobs` threads.
pub fn evaluate_threads(
    ev: &Evaluator,
    layouts: &[Layout],
    jobs: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<Outcome> {
    let nc = ev.cases.len();
    let total = layouts.len() * nc;
    let next = AtomicUsize::new(0);
    let left: Vec<AtomicUsize> = layouts.iter().map(|_| AtomicUsize::new(nc)).collect();
    let done = AtomicUsize::new(0);
    type Slot = Option<Result<[f64; 3], String>>;
    let slots: Mutex<Vec<Slot>> = Mutex::new((0..total).map(|_| None).collect());
    type Design = Option<Arc<Result<LayoutDesign, String>>>;
    let designs: Vec<Mutex<Design>> = layouts.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|s| {
        for _ in 0..jobs.clamp(1, total.max(1)) {
            s.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::SeqCst);
                if k >= total {
                    break;
                }
                let (l, c) = (k / nc, k % nc);
                let design = {
                    let mut d = designs[l].lock().expect("no panic while holding");
                    d.get_or_insert_with(|| Arc::new(ev.design(&layouts[l])))
                        .clone()
                };
                let r = match design.as_ref() {
                    Ok(d) => ev.case_objectives_with(&layouts[l], c, d),
                    Err(e) => Err(e.clone()),
                };
                drop(design);
                slots.lock().expect("no panic while holding")[k] = Some(r);
                if left[l].fetch_sub(1, Ordering::SeqCst) == 1 {
                    // the last case of the layout: its design file goes
                    *designs[l].lock().expect("no panic while holding") = None;
                    progress(done.fetch_add(1, Ordering::SeqCst) + 1, layouts.len());
                }
            });
        }
    });
    let slots = slots.into_inner().expect("no panic while holding");
    slots
        .chunks(nc.max(1))
        .map(|ch| {
            combine(
                ch.iter()
                    .map(|r| r.clone().expect("every pair ran"))
                    .collect(),
            )
        })
        .collect()
}

/// The output of `cosim place eval`: one line `<layout> <outcome>` per layout.
pub fn eval_lines(layouts: &[Layout], out: &[Outcome]) -> String {
    layouts
        .iter()
        .zip(out)
        .map(|(l, o)| format!("{} {}\n", key(l), super::state::outcome_text(o)))
        .collect()
}

/// Parse [`eval_lines`].
pub fn parse_eval_lines(text: &str, origin: &str) -> Result<Vec<(Layout, Outcome)>, String> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, line)| {
            let at = |e: String| format!("{origin}:{}: {e}", i + 1);
            let (l, o) = line
                .split_once(' ')
                .ok_or_else(|| at("expected `<layout> <outcome>`".into()))?;
            Ok((parse_layout(l).map_err(at)?, parse_outcome(o).map_err(at)?))
        })
        .collect()
}

impl Driver {
    /// Write the driver into `dir`, start it and wait for its `READY` line.
    pub fn start(opts: DaskOptions, dir: &Path) -> Result<Driver, String> {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let script = dir.join("place_dask.py");
        std::fs::write(&script, DRIVER)
            .map_err(|e| format!("cannot write {}: {e}", script.display()))?;
        let mut cmd = Command::new(&opts.python);
        cmd.arg(&script);
        match &opts.cluster {
            Cluster::Scheduler(a) => cmd.args(["--scheduler", a]),
            Cluster::Local(n) => cmd.args(["--local", &n.to_string()]),
        };
        cmd.args(["--retries", &opts.retries.to_string()]);
        let mut child = cmd
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start the Dask driver with {:?}: {e}", opts.python))?;
        let stdin = child.stdin.take().ok_or("driver: no stdin")?;
        let stdout = BufReader::new(child.stdout.take().ok_or("driver: no stdout")?);
        let mut d = Driver {
            child,
            stdin,
            stdout,
            opts,
            dir: dir.to_path_buf(),
            calls: 0,
        };
        let line = d.read_line()?;
        if line.trim() != "READY" {
            return Err(format!("Dask driver: expected READY, got {line:?}"));
        }
        Ok(d)
    }

    fn read_line(&mut self) -> Result<String, String> {
        let mut line = String::new();
        let n = self
            .stdout
            .read_line(&mut line)
            .map_err(|e| format!("Dask driver: {e}"))?;
        if n == 0 {
            let status = self.child.wait().map_err(|e| e.to_string())?;
            return Err(format!(
                "the Dask driver ended ({status}); its messages are above (is `dask` \
                 installed for {:?}?)",
                self.opts.python
            ));
        }
        Ok(line)
    }

    fn evaluate(
        &mut self,
        ev: &Evaluator,
        layouts: &[Layout],
        progress: &(dyn Fn(usize, usize) + Sync),
    ) -> Result<Vec<Outcome>, String> {
        if layouts.is_empty() {
            return Ok(Vec::new());
        }
        self.calls += 1;
        let folder = self.dir.join(format!("call-{:05}", self.calls));
        if folder.exists() {
            std::fs::remove_dir_all(&folder).map_err(|e| e.to_string())?;
        }
        std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        let mut argv = vec![
            self.opts.worker_cosim.display().to_string(),
            "place".into(),
            "eval".into(),
        ];
        argv.extend(ev.eval_args());
        argv.extend(["--jobs".into(), "1".into()]);
        let shards: Vec<&[Layout]> = layouts.chunks(self.opts.shard_size.max(1)).collect();
        let mut req = argv.join("\t") + "\n";
        for s in &shards {
            req += &s.iter().map(key).collect::<Vec<_>>().join(";");
            req += "\n";
        }
        let request = folder.join("request.txt");
        std::fs::write(&request, req).map_err(|e| format!("{}: {e}", request.display()))?;
        writeln!(
            self.stdin,
            "RUN {}\t{}",
            request.display(),
            folder.display()
        )
        .and_then(|()| self.stdin.flush())
        .map_err(|e| format!("Dask driver: {e}"))?;
        let line = self.read_line()?;
        if line.trim() != "DONE" {
            return Err(format!("Dask driver: expected DONE, got {line:?}"));
        }
        let mut out = Vec::with_capacity(layouts.len());
        for (k, s) in shards.iter().enumerate() {
            let ok = folder.join(format!("shard-{k}.txt"));
            let err = folder.join(format!("shard-{k}.err"));
            if ok.is_file() {
                let text =
                    std::fs::read_to_string(&ok).map_err(|e| format!("{}: {e}", ok.display()))?;
                let got = parse_eval_lines(&text, &ok.display().to_string())?;
                if got.len() != s.len() || got.iter().zip(s.iter()).any(|(g, l)| g.0 != *l) {
                    return Err(format!("{}: not the layouts of shard {k}", ok.display()));
                }
                out.extend(got.into_iter().map(|(_, o)| o));
            } else {
                let msg = std::fs::read_to_string(&err)
                    .unwrap_or_else(|_| "no output and no error file".into());
                let msg = format!("dask shard failed: {}", msg.trim());
                out.extend(s.iter().map(|_| Outcome::Failed(msg.clone())));
            }
            progress(out.len(), layouts.len());
        }
        std::fs::remove_dir_all(&folder).ok();
        Ok(out)
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = writeln!(self.stdin, "QUIT");
        let _ = self.stdin.flush();
        let _ = self.child.wait();
    }
}
