//! The chromosome of the placement problem: one integer gene per device, each the storey
//! (1…20) the device acts in, so [2 18 2 2] is three devices in storey 2 and one in 18.
//! The layout of a chromosome is its devices per storey; the memo of evaluations is keyed by
//! the layout, so the 4!/3! = 4 orderings of [2 18 2 2] are one evaluation.

pub use crate::benchmark::systems::{parse_layout, Layout};
use nsga2::Var;

/// Storeys of the frame.
pub const STOREYS: usize = 20;

/// The genes of `n` devices: integers in 1…20.
pub fn vars(n: usize) -> Vec<Var> {
    vec![Var::int(1, STOREYS as i64); n]
}

/// Devices per storey of a chromosome (genes outside 1…20 are an error).
pub fn layout(genes: &[f64]) -> Result<Layout, String> {
    let mut l: Layout = [0; STOREYS];
    for &g in genes {
        if g.fract() != 0.0 || !(1.0..=STOREYS as f64).contains(&g) {
            return Err(format!("gene {g} is not a storey 1..{STOREYS}"));
        }
        l[g as usize - 1] += 1;
    }
    Ok(l)
}

/// The memo key and the `--layout` text of a layout: `2,0,…` (20 counts).
pub fn key(l: &Layout) -> String {
    l.iter().map(u32::to_string).collect::<Vec<_>>().join(",")
}

/// The sorted genes of a layout (one chromosome per layout, for reports).
pub fn genes_of(l: &Layout) -> Vec<u32> {
    l.iter()
        .enumerate()
        .flat_map(|(k, &n)| std::iter::repeat_n(k as u32 + 1, n as usize))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn permutations_are_one_layout() {
        let a = layout(&[2.0, 18.0, 2.0, 2.0]).unwrap();
        let b = layout(&[18.0, 2.0, 2.0, 2.0]).unwrap();
        assert_eq!(a, b);
        assert_eq!(a[1], 3);
        assert_eq!(a[17], 1);
        assert_eq!(a.iter().sum::<u32>(), 4);
        assert_eq!(genes_of(&a), vec![2, 2, 2, 18]);
        assert_eq!(parse_layout(&key(&a)), Ok(a));
        assert!(layout(&[0.0]).is_err());
        assert!(layout(&[2.5]).is_err());
    }
}
