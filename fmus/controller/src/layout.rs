//! Device layouts: how many MR dampers act in each storey 1…20 of the benchmark frame, the
//! layouts the studies use, and the parser of the comma-separated form `2,3,0,…` that the
//! `--layout` options of `cosim design` and `cosim benchmark` take.

use crate::design_model::N;

/// Devices per storey 1…20 (storey i at index i − 1).
pub type Layout = [u32; N];

/// The default layout: 25 devices over 16 storeys, the thesis's Table 3-4 ("Optimal MR
/// damper placements", trade-off scenario, 25 dampers), which chapter 4 uses for Figure 4.6.
/// See `results/benchmark/README.md` for how the row was read.
pub const DEFAULT_LAYOUT: Layout = [2, 3, 0, 2, 0, 2, 1, 0, 3, 2, 1, 1, 2, 1, 1, 0, 1, 1, 1, 1];

/// The earlier default (2 devices in storeys 1–9, 1 in 10–16), kept for comparisons.
pub const LOWER_STOREYS_LAYOUT: Layout =
    [2, 2, 2, 2, 2, 2, 2, 2, 2, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0];

/// Parse a layout `2,3,0,…`: 20 non-negative counts, storeys 1…20, separated by commas
/// (spaces around a count are allowed). The error names the count that does not parse, or
/// how many counts there were.
pub fn parse_layout(s: &str) -> Result<Layout, String> {
    let v: Vec<u32> = s
        .split(',')
        .map(|t| {
            t.trim()
                .parse::<u32>()
                .map_err(|e| format!("layout {t:?}: {e}"))
        })
        .collect::<Result<_, _>>()?;
    v.try_into()
        .map_err(|v: Vec<u32>| format!("layout needs {N} counts, got {}", v.len()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_twenty_counts_and_names_what_is_wrong() {
        let text = DEFAULT_LAYOUT.map(|n| n.to_string()).join(", ");
        assert_eq!(parse_layout(&text), Ok(DEFAULT_LAYOUT));
        assert_eq!(DEFAULT_LAYOUT.iter().sum::<u32>(), 25);
        assert_eq!(
            parse_layout("1,2"),
            Err("layout needs 20 counts, got 2".into())
        );
        let e = parse_layout(&["1"; 19].join(",").replace("1,1,1", "1,x,1")).unwrap_err();
        assert!(e.starts_with("layout \"x\": "), "{e}");
        assert!(parse_layout(&["-1"; 20].join(",")).is_err());
    }
}
