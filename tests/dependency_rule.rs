//! The workspace's one dependency rule, read from `cargo metadata --format-version 1`:
//!
//! - the master library (`cosim-master`) depends on the FMI ABI types and general-purpose
//!   crates only: its dependency closure holds no domain crate (the physics and FMU crates under
//!   `fmus/` other than `fmi2-export`, `tsk-fuzzy`, `nsga2`, the studies, the CLI), no
//!   `nalgebra`, no plotting (`plotters`) and no CLI parser (`clap`);
//! - the physics crates (mr-damper, building, shear-building, ground-motion, controller,
//!   identifier, modal-identifier) depend on neither `fmi2-export`, the master, nor `clap`;
//! - the studies (`cosim-studies`) depend on the master; the CLI (`cosim-cli`) on both.
//!
//! Only normal and build dependencies count (dev-dependencies are test tools). The rule is a
//! function of a plain graph, so a hand-made graph with a violation shows that it fails.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Package name → its normal and build dependencies (names), plus the names of the workspace
/// packages whose manifest sits under `fmus/`.
struct Graph {
    deps: BTreeMap<String, BTreeSet<String>>,
    under_fmus: BTreeSet<String>,
}

const MASTER: &str = "cosim-master";
const STUDIES: &str = "cosim-studies";
const CLI: &str = "cosim-cli";
const PHYSICS: [&str; 7] = [
    "mr-damper",
    "building",
    "shear-building",
    "ground-motion",
    "controller",
    "identifier",
    "modal-identifier",
];

impl Graph {
    fn from_metadata(root: &Path) -> Graph {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let out = std::process::Command::new(cargo)
            .args(["metadata", "--format-version", "1", "--offline"])
            .current_dir(root)
            .output()
            .expect("run cargo metadata");
        assert!(
            out.status.success(),
            "cargo metadata: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let m: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metadata JSON");
        let mut names = BTreeMap::new();
        let mut under_fmus = BTreeSet::new();
        let fmus = root.join("fmus");
        for p in m["packages"].as_array().expect("packages") {
            let name = p["name"].as_str().expect("name").to_string();
            if Path::new(p["manifest_path"].as_str().expect("manifest_path")).starts_with(&fmus) {
                under_fmus.insert(name.clone());
            }
            names.insert(p["id"].as_str().expect("id").to_string(), name);
        }
        let mut deps = BTreeMap::new();
        for n in m["resolve"]["nodes"].as_array().expect("resolve.nodes") {
            let from = names[n["id"].as_str().expect("node id")].clone();
            let to: BTreeSet<String> = n["deps"]
                .as_array()
                .expect("deps")
                .iter()
                .filter(|d| {
                    d["dep_kinds"]
                        .as_array()
                        .expect("dep_kinds")
                        .iter()
                        .any(|k| k["kind"].as_str() != Some("dev"))
                })
                .map(|d| names[d["pkg"].as_str().expect("pkg")].clone())
                .collect();
            deps.entry(from).or_insert_with(BTreeSet::new).extend(to);
        }
        Graph { deps, under_fmus }
    }

    /// Every package `name` depends on, directly or not.
    fn closure(&self, name: &str) -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![name.to_string()];
        while let Some(n) = todo.pop() {
            for d in self.deps.get(&n).into_iter().flatten() {
                if seen.insert(d.clone()) {
                    todo.push(d.clone());
                }
            }
        }
        seen
    }

    fn direct(&self, from: &str, to: &str) -> bool {
        self.deps.get(from).is_some_and(|d| d.contains(to))
    }

    /// Every breach of the rule, one line each.
    fn violations(&self) -> Vec<String> {
        let mut v = Vec::new();
        for p in [MASTER, STUDIES, CLI].iter().chain(PHYSICS.iter()) {
            if !self.deps.contains_key(*p) {
                v.push(format!("package {p} is not in the workspace"));
            }
        }
        for d in self.closure(MASTER) {
            let domain = (self.under_fmus.contains(&d) && d != "fmi2-export")
                || ["tsk-fuzzy", "nsga2", STUDIES, CLI].contains(&d.as_str());
            let banned = ["nalgebra", "plotters", "clap"].contains(&d.as_str());
            if domain || banned {
                v.push(format!("{MASTER} depends on {d}"));
            }
        }
        for p in PHYSICS {
            for d in self.closure(p) {
                if ["fmi2-export", MASTER, "clap"].contains(&d.as_str()) {
                    v.push(format!("physics crate {p} depends on {d}"));
                }
            }
        }
        for (from, to) in [(STUDIES, MASTER), (CLI, MASTER), (CLI, STUDIES)] {
            if !self.direct(from, to) {
                v.push(format!("{from} does not depend on {to}"));
            }
        }
        v
    }
}

#[test]
fn the_workspace_keeps_the_dependency_rule() {
    let g = Graph::from_metadata(Path::new(env!("CARGO_MANIFEST_DIR")));
    let v = g.violations();
    assert!(
        v.is_empty(),
        "dependency rule broken:\n  {}",
        v.join("\n  ")
    );
    // the closure is read through the path crates: the master reaches the ABI types
    let c = g.closure(MASTER);
    assert!(
        c.contains("fmi2-export") && c.contains("fmi2-description"),
        "{c:?}"
    );
}

#[test]
fn a_forbidden_dependency_is_reported() {
    let g = Graph::from_metadata(Path::new(env!("CARGO_MANIFEST_DIR")));
    // each edit breaks the rule once; the report names it
    let cases: [(&str, &str, &str); 5] = [
        (MASTER, "plotters", "cosim-master depends on plotters"),
        (MASTER, "controller", "cosim-master depends on controller"),
        ("fmi2-description", "clap", "cosim-master depends on clap"),
        (
            "building",
            "fmi2-export",
            "physics crate building depends on fmi2-export",
        ),
        (
            "controller",
            MASTER,
            "physics crate controller depends on cosim-master",
        ),
    ];
    for (from, to, expected) in cases {
        let mut bad = Graph {
            deps: g.deps.clone(),
            under_fmus: g.under_fmus.clone(),
        };
        bad.deps.get_mut(from).expect(from).insert(to.to_string());
        let v = bad.violations();
        assert!(v.iter().any(|l| l == expected), "{from} -> {to}: {v:?}");
    }
    let mut bad = Graph {
        deps: g.deps.clone(),
        under_fmus: g.under_fmus.clone(),
    };
    bad.deps.get_mut(STUDIES).unwrap().remove(MASTER);
    assert!(bad
        .violations()
        .contains(&"cosim-studies does not depend on cosim-master".to_string()));
}
