//! The campaign's state on disk (`state.txt`), written after every generation by writing a
//! temporary file, syncing it and renaming it over the old one, so that a kill at any point
//! leaves either the previous generation's state or the new one, never a torn file.
//!
//! The random state needs no bytes of its own: generation g draws its offspring from the
//! generator seeded with [`generation_seed`]`(seed, g)`, so (seed, g) is the random state.
//! Floating-point values are stored as the hexadecimal bits of the `f64`, so a resumed run
//! continues from exactly the numbers it stopped at.
//!
//! ```text
//! cosim-place-state 1
//! setting <name> <value>             the settings the campaign was started with
//! generation <g>                     last finished generation (0 = initial population)
//! counters <requested> <hits> <evaluated> <failed>
//! member <genes a,b,…> <J1> <J2> <J3> <rank> <crowding>     (hex bits)
//! memo <layout n1,…,n20> ok <J1> <J2> <J3>
//! memo <layout n1,…,n20> failed <message>
//! ```

use super::chromosome::{parse_layout, Layout};
use super::evaluate::Outcome;
use nsga2::Individual;
use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::Path;

/// Counters of the memo.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    /// Individuals whose objectives were asked for (initial population + offspring).
    pub requested: u64,
    /// Of those, answered from the memo (or by a duplicate in the same generation).
    pub hits: u64,
    /// Layouts simulated.
    pub evaluated: u64,
    /// Layouts whose evaluation failed.
    pub failed: u64,
}

impl Counters {
    /// hits / requested.
    pub fn hit_rate(&self) -> f64 {
        if self.requested == 0 {
            0.0
        } else {
            self.hits as f64 / self.requested as f64
        }
    }
}

/// Everything a campaign needs to continue.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// `(name, value)` settings in a fixed order.
    pub settings: Vec<(String, String)>,
    /// Last finished generation.
    pub generation: usize,
    /// Memo counters.
    pub counters: Counters,
    /// The population after the generation's reduction (ranked, crowded).
    pub population: Vec<Individual>,
    /// Every layout evaluated so far.
    pub memo: BTreeMap<Layout, Outcome>,
}

/// The seed of generation g's generator (SplitMix64-style mixing of seed and g).
pub fn generation_seed(seed: u64, g: usize) -> u64 {
    let mut z = seed ^ (g as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// `f64` as 16 hex digits of its bits.
pub fn hex(v: f64) -> String {
    format!("{:016x}", v.to_bits())
}

/// The inverse of [`hex`].
pub fn unhex(s: &str) -> Result<f64, String> {
    u64::from_str_radix(s, 16)
        .map(f64::from_bits)
        .map_err(|e| format!("{s:?} is not 16 hex digits: {e}"))
}

/// One memo entry as text after the layout (`ok h1 h2 h3` / `failed message`).
pub fn outcome_text(o: &Outcome) -> String {
    match o {
        Outcome::Ok(j) => format!("ok {} {} {}", hex(j[0]), hex(j[1]), hex(j[2])),
        Outcome::Failed(e) => format!("failed {}", e.replace(['\n', '\r', '\t'], " ")),
    }
}

/// Parse [`outcome_text`].
pub fn parse_outcome(s: &str) -> Result<Outcome, String> {
    if let Some(e) = s.strip_prefix("failed ") {
        return Ok(Outcome::Failed(e.to_string()));
    }
    let v: Vec<&str> = s.split_whitespace().collect();
    match v.as_slice() {
        ["ok", a, b, c] => Ok(Outcome::Ok([unhex(a)?, unhex(b)?, unhex(c)?])),
        _ => Err(format!(
            "expected `ok J1 J2 J3` or `failed MESSAGE`, got {s:?}"
        )),
    }
}

impl State {
    /// The file's text.
    pub fn to_text(&self) -> String {
        let mut s = String::from("cosim-place-state 1\n");
        for (k, v) in &self.settings {
            s += &format!("setting {k} {v}\n");
        }
        s += &format!("generation {}\n", self.generation);
        let c = self.counters;
        s += &format!(
            "counters {} {} {} {}\n",
            c.requested, c.hits, c.evaluated, c.failed
        );
        for m in &self.population {
            let genes: Vec<String> = m.x.iter().map(|g| format!("{g}")).collect();
            s += &format!(
                "member {} {} {} {} {} {}\n",
                genes.join(","),
                hex(m.f[0]),
                hex(m.f[1]),
                hex(m.f[2]),
                m.rank,
                hex(m.crowding)
            );
        }
        for (l, o) in &self.memo {
            s += &format!("memo {} {}\n", super::chromosome::key(l), outcome_text(o));
        }
        s
    }

    /// Parse the file's text; errors name the line.
    pub fn parse(text: &str, origin: &str) -> Result<State, String> {
        let mut lines = text.lines().enumerate();
        match lines.next() {
            Some((_, "cosim-place-state 1")) => {}
            _ => return Err(format!("{origin}:1: not a cosim place state file")),
        }
        let mut st = State {
            settings: Vec::new(),
            generation: 0,
            counters: Counters::default(),
            population: Vec::new(),
            memo: BTreeMap::new(),
        };
        for (i, line) in lines {
            let at = |e: String| format!("{origin}:{}: {e}", i + 1);
            let (tag, rest) = line.split_once(' ').unwrap_or((line, ""));
            match tag {
                "setting" => {
                    let (k, v) = rest.split_once(' ').unwrap_or((rest, ""));
                    st.settings.push((k.to_string(), v.to_string()));
                }
                "generation" => st.generation = rest.parse().map_err(|e| at(format!("{e}")))?,
                "counters" => {
                    let v: Vec<u64> = rest
                        .split_whitespace()
                        .map(str::parse)
                        .collect::<Result<_, _>>()
                        .map_err(|e| at(format!("{e}")))?;
                    let [requested, hits, evaluated, failed] = v[..] else {
                        return Err(at("counters needs 4 numbers".into()));
                    };
                    st.counters = Counters {
                        requested,
                        hits,
                        evaluated,
                        failed,
                    };
                }
                "member" => {
                    let v: Vec<&str> = rest.split_whitespace().collect();
                    let [genes, a, b, c, rank, cd] = v[..] else {
                        return Err(at("member needs 6 fields".into()));
                    };
                    let x = genes
                        .split(',')
                        .map(|g| g.parse::<f64>().map_err(|e| format!("gene {g:?}: {e}")))
                        .collect::<Result<Vec<_>, _>>()
                        .map_err(at)?;
                    st.population.push(Individual {
                        x,
                        f: vec![
                            unhex(a).map_err(at)?,
                            unhex(b).map_err(at)?,
                            unhex(c).map_err(at)?,
                        ],
                        rank: rank.parse().map_err(|e| at(format!("rank: {e}")))?,
                        crowding: unhex(cd).map_err(at)?,
                    });
                }
                "memo" => {
                    let (l, o) = rest
                        .split_once(' ')
                        .ok_or_else(|| at("memo needs a layout and an outcome".into()))?;
                    st.memo
                        .insert(parse_layout(l).map_err(at)?, parse_outcome(o).map_err(at)?);
                }
                "" => {}
                _ => return Err(at(format!("unknown line {tag:?}"))),
            }
        }
        Ok(st)
    }

    /// The value of setting `k`.
    pub fn setting(&self, k: &str) -> Option<&str> {
        self.settings
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.as_str())
    }

    /// Read `path`.
    pub fn read(path: &Path) -> Result<State, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        State::parse(&text, &path.display().to_string())
    }

    /// Write `path` atomically (temporary file, sync, rename).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        write_atomic(path, &self.to_text())
    }
}

/// Write `text` to `path` through a synced temporary file renamed over it.
pub fn write_atomic(path: &Path, text: &str) -> Result<(), String> {
    let tmp = path.with_extension("tmp");
    let err = |e: std::io::Error| format!("cannot write {}: {e}", tmp.display());
    let mut f = std::fs::File::create(&tmp).map_err(err)?;
    f.write_all(text.as_bytes()).map_err(err)?;
    f.sync_all().map_err(err)?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot rename onto {}: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_round_trip_keeps_every_bit() {
        let mut memo = BTreeMap::new();
        let mut l: Layout = [0; 20];
        l[1] = 3;
        memo.insert(l, Outcome::Ok([0.1 + 0.2, 1.0 / 3.0, f64::MIN_POSITIVE]));
        l[5] = 1;
        memo.insert(l, Outcome::Failed("diverged\nat t = 3 s".into()));
        let st = State {
            settings: vec![
                ("kind".into(), "active".into()),
                ("seed".into(), "7".into()),
            ],
            generation: 4,
            counters: Counters {
                requested: 10,
                hits: 3,
                evaluated: 7,
                failed: 1,
            },
            population: vec![Individual {
                x: vec![2.0, 18.0],
                f: vec![0.9421, 0.9043, 1.0656],
                rank: 0,
                crowding: f64::INFINITY,
            }],
            memo,
        };
        let back = State::parse(&st.to_text(), "t").unwrap();
        assert_eq!(back.population, st.population);
        assert_eq!(back.generation, 4);
        assert_eq!(back.counters, st.counters);
        assert_eq!(back.setting("seed"), Some("7"));
        assert_eq!(back.memo.len(), 2);
        assert_eq!(back.to_text(), st.to_text());
        assert!(State::parse("nonsense", "x")
            .unwrap_err()
            .starts_with("x:1:"));
        let e = State::parse("cosim-place-state 1\nmember 1,2 zz\n", "f").unwrap_err();
        assert!(e.starts_with("f:2:"), "{e}");
    }
}
