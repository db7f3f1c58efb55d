//! The campaign: integer-coded NSGA-II over the layouts of `devices` devices as an ask/tell
//! loop whose state ([`super::state`]) is on disk after every generation.
//!
//! Generation 0 samples `pop` chromosomes uniformly (each gene a storey 1…20); generation g ≥ 1
//! asks [`nsga2::offspring`] for `pop` offspring (binary tournament, Laplace crossover with
//! p_c, power mutation with p_m per gene, truncation of the integer genes) drawn from the
//! generator of `generation_seed(seed, g)`, tells their objectives, and keeps the best `pop`
//! of parents ∪ offspring ([`nsga2::reduce`]). Objectives come from the memo when the layout
//! (devices per storey) has been evaluated before; the rest go to the backend. A kill loses at
//! most the generation in flight, and the resumed campaign ends with the same state, bit for
//! bit, as one that was never stopped.

use super::backend::Backend;
use super::chromosome::{self, Layout};
use super::evaluate::{Evaluator, Kind, Outcome};
use super::state::{generation_seed, Counters, State};
use nsga2::{offspring, reduce, Config, Individual, OperatorParams, Rng};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The optimiser's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Actuators or MR dampers.
    pub kind: Kind,
    /// Devices (chromosome length).
    pub devices: usize,
    /// Population size.
    pub pop: usize,
    /// Generations after the initial population.
    pub generations: usize,
    /// Crossover probability per pair.
    pub pc: f64,
    /// Mutation probability per gene.
    pub pm: f64,
    /// Laplace location a.
    pub a: f64,
    /// Laplace scale b for integer genes.
    pub b: f64,
    /// Power-mutation index p for integer genes.
    pub p: f64,
    /// Seed of the whole campaign.
    pub seed: u64,
}

impl Settings {
    /// The defaults: actuators population 60, 100 generations; MR dampers 30, 50; both
    /// p_c 0.8, p_m 0.1, a 0, b 0.35, p 4.
    pub fn defaults(kind: Kind, devices: usize) -> Settings {
        let (pop, generations) = match kind {
            Kind::Active => (60, 100),
            Kind::SemiActive => (30, 50),
        };
        Settings {
            kind,
            devices,
            pop,
            generations,
            pc: 0.8,
            pm: 0.1,
            a: 0.0,
            b: 0.35,
            p: 4.0,
            seed: 1,
        }
    }

    fn config(&self) -> Config {
        Config {
            pop_size: self.pop,
            generations: self.generations,
            crossover_prob: self.pc,
            mutation_prob: self.pm,
            op: OperatorParams {
                a: self.a,
                b_int: self.b,
                p_int: self.p,
                ..OperatorParams::default()
            },
            seed: self.seed,
            threads: 1,
            initial: Vec::new(),
        }
    }

    /// The settings as (name, value) pairs, with what the evaluation depends on.
    pub fn pairs(&self, ev: &Evaluator) -> Vec<(String, String)> {
        let mut v: Vec<(String, String)> = [
            // the system that evaluates, like the cases, step and exchange below: a resume
            // is then checked against it with the other settings
            ("kind", ev.kind.name().to_string()),
            ("devices", self.devices.to_string()),
            ("population", self.pop.to_string()),
            ("generations", self.generations.to_string()),
            ("pc", format!("{}", self.pc)),
            ("pm", format!("{}", self.pm)),
            ("a", format!("{}", self.a)),
            ("b", format!("{}", self.b)),
            ("p", format!("{}", self.p)),
            ("seed", self.seed.to_string()),
        ]
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect();
        let cases: Vec<&str> = ev.cases.iter().map(|c| c.id.as_str()).collect();
        v.push(("cases".into(), cases.join(",")));
        v.push(("step".into(), format!("{}", ev.step)));
        v.push(("exchange".into(), ev.algorithm.describe()));
        v.push(("normalisers".into(), ev.normalisers_key()));
        if let Some(x) = ev.yield_scale {
            // the benchmark frame records nothing: the states written before it was a setting
            v.push(("yield_scale".into(), format!("{x}")));
        }
        v
    }

    /// Settings from a state file's pairs (`cosim place resume`).
    pub fn from_state(st: &State) -> Result<Settings, String> {
        let get = |k: &str| {
            st.setting(k)
                .ok_or_else(|| format!("state file: no setting {k}"))
        };
        let num = |k: &str| -> Result<f64, String> {
            get(k)?.parse().map_err(|e| format!("setting {k}: {e}"))
        };
        let int = |k: &str| -> Result<usize, String> {
            get(k)?.parse().map_err(|e| format!("setting {k}: {e}"))
        };
        Ok(Settings {
            kind: Kind::parse(get("kind")?)?,
            devices: int("devices")?,
            pop: int("population")?,
            generations: int("generations")?,
            pc: num("pc")?,
            pm: num("pm")?,
            a: num("a")?,
            b: num("b")?,
            p: num("p")?,
            seed: get("seed")?
                .parse()
                .map_err(|e| format!("setting seed: {e}"))?,
        })
    }
}

/// The files of a campaign folder.
pub struct Files {
    /// The folder.
    pub dir: PathBuf,
}

impl Files {
    /// `state.txt`.
    pub fn state(&self) -> PathBuf {
        self.dir.join("state.txt")
    }
    /// `fronts/gen-NNNN.csv`.
    pub fn front(&self, g: usize) -> PathBuf {
        self.dir.join("fronts").join(format!("gen-{g:04}.csv"))
    }
}

/// CSV header of a front: the objectives, then the devices of storeys 1…20.
pub fn front_header() -> String {
    let storeys: Vec<String> = (1..=20).map(|i| format!("s{i}")).collect();
    format!("generation,J1,J2,J3,status,{}\n", storeys.join(","))
}

/// The distinct layouts of the first front of `pop`, in population order.
pub fn first_front(pop: &[Individual]) -> Vec<(Layout, [f64; 3])> {
    let mut seen: Vec<(Layout, [f64; 3])> = Vec::new();
    for m in pop.iter().filter(|m| m.rank == 0) {
        let Ok(l) = chromosome::layout(&m.x) else {
            continue;
        };
        if !seen.iter().any(|(k, _)| *k == l) {
            seen.push((l, [m.f[0], m.f[1], m.f[2]]));
        }
    }
    seen
}

fn front_csv(g: usize, pop: &[Individual], memo: &BTreeMap<Layout, Outcome>) -> String {
    let mut s = front_header();
    for (l, f) in first_front(pop) {
        let status = match memo.get(&l) {
            Some(Outcome::Failed(_)) => "failed",
            _ => "ok",
        };
        s += &format!(
            "{g},{},{},{},{status},{}\n",
            f[0],
            f[1],
            f[2],
            chromosome::key(&l)
        );
    }
    s
}

/// A campaign in progress.
pub struct Campaign<'a> {
    /// Settings.
    pub settings: Settings,
    /// The evaluator.
    pub ev: &'a Evaluator,
    /// Its folder.
    pub files: Files,
    /// The state (last finished generation).
    pub state: State,
}

impl<'a> Campaign<'a> {
    /// A new campaign in `dir` (refuses a folder that already holds a state file unless
    /// `overwrite`).
    pub fn create(
        settings: Settings,
        ev: &'a Evaluator,
        dir: &Path,
        overwrite: bool,
    ) -> Result<Self, String> {
        if settings.devices == 0 || settings.pop < 2 {
            return Err("--devices must be >= 1 and --population >= 2".into());
        }
        if settings.kind != ev.kind {
            return Err(format!(
                "settings for {} devices, evaluator for {}",
                settings.kind.name(),
                ev.kind.name()
            ));
        }
        let files = Files {
            dir: dir.to_path_buf(),
        };
        if files.state().exists() && !overwrite {
            return Err(format!(
                "{} already holds a campaign: `cosim place resume --out {}` continues it, \
                 --overwrite starts again",
                dir.display(),
                dir.display()
            ));
        }
        std::fs::create_dir_all(dir.join("fronts"))
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        if overwrite {
            if files.state().exists() {
                std::fs::remove_file(files.state())
                    .map_err(|e| format!("{}: {e}", files.state().display()))?;
            }
            for e in std::fs::read_dir(dir.join("fronts"))
                .map_err(|e| e.to_string())?
                .flatten()
            {
                std::fs::remove_file(e.path()).ok();
            }
        }
        let state = State {
            settings: settings.pairs(ev),
            generation: 0,
            counters: Counters::default(),
            population: Vec::new(),
            memo: BTreeMap::new(),
        };
        Ok(Campaign {
            settings,
            ev,
            files,
            state,
        })
    }

    /// Resume the campaign in `dir`; `generations` (if given) replaces the planned number.
    /// The evaluator must match the one the campaign was started with.
    pub fn resume(
        ev: &'a Evaluator,
        dir: &Path,
        generations: Option<usize>,
    ) -> Result<Self, String> {
        let files = Files {
            dir: dir.to_path_buf(),
        };
        let state = State::read(&files.state())?;
        let mut settings = Settings::from_state(&state)?;
        // a folder copied with its state file only still takes the next fronts
        std::fs::create_dir_all(dir.join("fronts"))
            .map_err(|e| format!("{}: {e}", dir.join("fronts").display()))?;
        if let Some(g) = generations {
            settings.generations = g;
        }
        // the frame first: another one also changes the normalisers, but this names it
        let was = state.setting("yield_scale").unwrap_or("1");
        let now = ev.yield_scale.map_or("1".to_string(), |x| format!("{x}"));
        if was != now {
            return Err(format!(
                "{}: the campaign was started with yield_scale = {was}, this run has \
                 yield_scale = {now} ({})",
                files.state().display(),
                if was == "1" {
                    "leave --yield-scale out".to_string()
                } else {
                    format!("pass --yield-scale {was}")
                }
            ));
        }
        for (k, v) in settings.pairs(ev) {
            if k == "generations" {
                continue;
            }
            // a state written before the normalisers were a setting: not checked (its
            // objectives may have been made with other normalisers; the next state written
            // records this run's)
            if k == "normalisers" && state.setting(&k).is_none() {
                eprintln!(
                    "place: {} does not record its normalisers; resumed with {v}",
                    files.state().display()
                );
                continue;
            }
            // a state written before the exchange was a setting ran plain Gauss–Seidel
            // and one without a yield scale the benchmark frame
            let was = state.setting(&k).unwrap_or(match k.as_str() {
                "exchange" => "gauss-seidel",
                "yield_scale" => "1",
                _ => "",
            });
            if was != v {
                return Err(format!(
                    "{}: the campaign was started with {k} = {was}, this run has {k} = {v}",
                    files.state().display()
                ));
            }
        }
        Ok(Campaign {
            settings,
            ev,
            files,
            state,
        })
    }

    /// The kind (actuators or MR dampers) of the campaign in `dir`, from its state file: what
    /// `cosim place resume` evaluates when no kind is given.
    pub fn kind_of(dir: &Path) -> Result<Kind, String> {
        let files = Files {
            dir: dir.to_path_buf(),
        };
        Ok(Settings::from_state(&State::read(&files.state())?)?.kind)
    }

    /// The state of a campaign not yet started has no population.
    fn started(&self) -> bool {
        !self.state.population.is_empty()
    }

    /// Objectives of `xs` through the memo and `backend`.
    fn tell(
        &mut self,
        g: usize,
        xs: Vec<Vec<f64>>,
        backend: &mut Backend,
    ) -> Result<Vec<Individual>, String> {
        let layouts: Vec<Result<Layout, String>> =
            xs.iter().map(|x| chromosome::layout(x)).collect();
        let mut todo: Vec<Layout> = Vec::new();
        let mut hits = 0;
        for l in layouts.iter().flatten() {
            if self.state.memo.contains_key(l) || todo.contains(l) {
                hits += 1;
            } else {
                todo.push(*l);
            }
        }
        let total = todo.len();
        let t0 = Instant::now();
        let progress = move |done: usize, total: usize| {
            let el = t0.elapsed().as_secs_f64();
            let eta = el / done as f64 * (total - done) as f64;
            eprintln!(
                "place: generation {g}: evaluations {done}/{total} ({el:.0} s, generation ETA {eta:.0} s)"
            );
        };
        let out = backend.evaluate(self.ev, &todo, &progress)?;
        let c = &mut self.state.counters;
        c.requested += xs.len() as u64;
        c.hits += hits;
        c.evaluated += total as u64;
        c.failed += out
            .iter()
            .filter(|o| matches!(o, Outcome::Failed(_)))
            .count() as u64;
        for (l, o) in todo.into_iter().zip(out) {
            if let Outcome::Failed(e) = &o {
                eprintln!("place: layout {} failed: {e}", chromosome::key(&l));
            }
            self.state.memo.insert(l, o);
        }
        Ok(xs
            .into_iter()
            .zip(layouts)
            .map(|(x, l)| {
                let f = match l {
                    Ok(l) => self.state.memo[&l].objectives(),
                    Err(_) => [super::evaluate::PENALTY; 3],
                };
                Individual {
                    x,
                    f: f.to_vec(),
                    rank: 0,
                    crowding: 0.0,
                }
            })
            .collect())
    }

    fn commit(&mut self, g: usize) -> Result<(), String> {
        let f = self.files.front(g);
        super::state::write_atomic(&f, &front_csv(g, &self.state.population, &self.state.memo))?;
        self.state.generation = g;
        self.state.settings = self.settings.pairs(self.ev);
        self.state.write(&self.files.state())
    }

    /// Run until the planned number of generations; progress on stderr.
    pub fn run(&mut self, backend: &mut Backend) -> Result<(), String> {
        let vars = chromosome::vars(self.settings.devices);
        let cfg = self.settings.config();
        let n = self.settings.pop;
        let gens = self.settings.generations;
        eprintln!(
            "place: {} devices ({}), population {n}, {gens} generations, {} case(s), on {}; folder {}",
            self.settings.devices,
            self.settings.kind.name(),
            self.ev.cases.len(),
            backend.describe(),
            self.files.dir.display()
        );
        let t0 = Instant::now();
        let first = if self.started() {
            eprintln!("place: resuming after generation {}", self.state.generation);
            self.state.generation + 1
        } else {
            let mut rng = Rng::new(generation_seed(self.settings.seed, 0));
            let xs: Vec<Vec<f64>> = (0..n)
                .map(|_| vars.iter().map(|v| v.sample(&mut rng)).collect())
                .collect();
            let pop = self.tell(0, xs, backend)?;
            self.state.population = reduce(pop, n);
            self.commit(0)?;
            self.report(0, gens, t0, 1);
            1
        };
        for g in first..=gens {
            let mut rng = Rng::new(generation_seed(self.settings.seed, g));
            let kids = offspring(&self.state.population, &vars, &cfg, &mut rng);
            let kids = self.tell(g, kids, backend)?;
            let mut all = std::mem::take(&mut self.state.population);
            all.extend(kids);
            self.state.population = reduce(all, n);
            self.commit(g)?;
            self.report(g, gens, t0, g + 1 - first);
        }
        Ok(())
    }

    fn report(&self, g: usize, gens: usize, t0: Instant, done_here: usize) {
        let c = self.state.counters;
        let el = t0.elapsed().as_secs_f64();
        let eta = el / done_here as f64 * (gens - g) as f64;
        eprintln!(
            "place: generation {g}/{gens} done: {} layouts evaluated ({} failed), cache hits {}/{} ({:.1} %), front {} layouts, {el:.0} s, ETA {eta:.0} s",
            c.evaluated,
            c.failed,
            c.hits,
            c.requested,
            100.0 * c.hit_rate(),
            first_front(&self.state.population).len()
        );
    }

    /// True once every planned generation is done.
    pub fn finished(&self) -> bool {
        self.started() && self.state.generation >= self.settings.generations
    }
}
