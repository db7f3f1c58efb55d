//! Symmetric banded matrices and their Cholesky factorisation `A = L Lᵀ`.
//!
//! Storage: the lower band, row by row. Row `i` holds `A[i][i-b] … A[i][i]` (entries left
//! of column 0 are zero padding), so `A[i][j]` (i ≥ j, i − j ≤ b) lives at
//! `i (b+1) + b − (i − j)`. The factor overwrites the same layout:
//!
//! ```text
//! L[i][j] = (A[i][j] - Σ_{k=max(i,j)-b}^{j-1} L[i][k] L[j][k]) / L[j][j],   j < i
//! L[i][i] = sqrt(A[i][i] - Σ_{k=i-b}^{i-1} L[i][k]²)
//! ```
//!
//! Both the factorisation and the solves run over each row's profile (its first nonzero
//! column onwards), which Cholesky does not fill in: cost about Σ_i p_i² / 2 multiply-adds to
//! factor and 2 Σ_i p_i per solve, p_i ≤ b the row's profile length (n = 291, b = 26 here).

use nalgebra::DMatrix;

/// A symmetric matrix stored by its lower band of half-bandwidth `b`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BandMatrix {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

/// The factorisation failed: the leading minor of order `row + 1` is not positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NotPositiveDefinite {
    pub row: usize,
}

impl std::fmt::Display for NotPositiveDefinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "matrix not positive definite at row {}", self.row)
    }
}

impl std::error::Error for NotPositiveDefinite {}

impl BandMatrix {
    pub fn zeros(n: usize, b: usize) -> Self {
        Self {
            n,
            b,
            data: vec![0.0; n * (b + 1)],
        }
    }

    pub fn size(&self) -> usize {
        self.n
    }

    pub fn half_bandwidth(&self) -> usize {
        self.b
    }

    fn index(&self, i: usize, j: usize) -> usize {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        assert!(i - j <= self.b, "({i}, {j}) outside the band {}", self.b);
        i * (self.b + 1) + self.b - (i - j)
    }

    /// `A[i][j]` (symmetric; zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i.abs_diff(j) > self.b {
            0.0
        } else {
            self.data[self.index(i, j)]
        }
    }

    /// Add `v` to `A[i][j]` (and so to `A[j][i]`); call once per symmetric pair.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let k = self.index(i, j);
        self.data[k] += v;
    }

    /// `self += s · other` (same shape).
    pub fn axpy_mut(&mut self, s: f64, other: &BandMatrix) {
        assert_eq!((self.n, self.b), (other.n, other.b));
        for (a, b) in self.data.iter_mut().zip(&other.data) {
            *a += s * b;
        }
    }

    /// `y = A x`.
    ///
    /// Row by row over the stored lower band: `y_i = Σ_{j<i} A_ij x_j + A_ii x_i` (in
    /// ascending j) and `y_j += A_ij x_i` for the upper triangle. Written on slices so
    /// that the loops run without bounds checks; the order of the additions is fixed
    /// (results do not depend on the vector width).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        let w = b + 1;
        let (x, y) = (&x[..n], &mut y[..n]);
        y.iter_mut().for_each(|v| *v = 0.0);
        for (i, row) in self.data.chunks_exact(w).enumerate() {
            let lo = i.saturating_sub(b);
            let xi = x[i];
            let band = &row[b - (i - lo)..b];
            let mut acc = y[i];
            for ((a, xj), yj) in band.iter().zip(&x[lo..i]).zip(&mut y[lo..i]) {
                acc += a * xj;
                *yj += a * xi;
            }
            y[i] = acc + row[b] * xi;
        }
    }

    pub fn to_dense(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.n, self.n, |i, j| self.get(i, j))
    }

    /// The nonzero entries of the whole (symmetric) matrix by rows, for products.
    pub fn to_sparse(&self) -> SparseRows {
        let (n, b) = (self.n, self.b);
        let rows: Vec<Vec<(u32, f64)>> = (0..n)
            .map(|i| {
                (i.saturating_sub(b)..(i + b + 1).min(n))
                    .map(|j| (j as u32, self.get(i, j)))
                    .filter(|&(_, a)| a != 0.0)
                    .collect()
            })
            .collect();
        let nonzeros = rows.iter().map(Vec::len).sum();
        // rows of about the same length side by side
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| rows[i].len());
        let (mut pairs, mut start, mut cols, mut vals) = (vec![], vec![0u32], vec![], vec![]);
        for pair in order.chunks(2) {
            let (ra, rb) = (pair[0], *pair.last().unwrap_or(&pair[0]));
            let len = rows[ra].len().max(rows[rb].len());
            // leading zeros on the row's first column (column 0 for an empty row)
            let padded = |r: usize| {
                let row = &rows[r];
                let j0 = row.first().map_or(0, |e| e.0);
                std::iter::repeat_n((j0, 0.0), len - row.len()).chain(row.iter().copied())
            };
            for ((ja, va), (jb, vb)) in padded(ra).zip(padded(rb)) {
                cols.push([ja, jb]);
                vals.push([va, vb]);
            }
            pairs.push([ra as u32, rb as u32]);
            start.push(cols.len() as u32);
        }
        SparseRows {
            n,
            pairs,
            start,
            cols,
            vals,
            nonzeros,
        }
    }
}

/// A matrix by rows of its nonzero entries in ascending column order, two rows side by
/// side (rows of about the same length; the odd last row beside itself), the shorter one
/// led by zero entries (on its first column) to the other's length, so that the product
/// runs the two rows' sums in two lanes.
///
/// [`Self::mul_vec`] gives the same bits as [`BandMatrix::mul_vec`] of the band it came
/// from: that one also sums each `y_i` from +0 in ascending column order (the lower part
/// of row i, the diagonal, then the upper part collected from the later rows), and a
/// skipped term is `0 · x_j = ±0`, which leaves a sum that started at +0 unchanged
/// (`s + ±0 = s` for `s ≠ 0`, and `+0 + ±0 = +0`); the leading zeros are such terms too.
/// Only a non-finite `x_j` next to a zero entry would differ (NaN there); such an `x` makes
/// every caller fail anyway. Cost: one multiply-add per stored entry (here 2361 nonzeros of
/// the band's 14,841 entries for C).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SparseRows {
    n: usize,
    /// The two rows of each pair (< n).
    pairs: Vec<[u32; 2]>,
    /// Pair p's entries are `start[p]..start[p + 1]` of `cols` and `vals`.
    start: Vec<u32>,
    /// Column (< n) and value of an entry of each row of the pair.
    cols: Vec<[u32; 2]>,
    vals: Vec<[f64; 2]>,
    nonzeros: usize,
}

impl SparseRows {
    /// Number of nonzero entries.
    pub fn nonzeros(&self) -> usize {
        self.nonzeros
    }

    /// `y = A x`.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.n;
        let (x, y) = (&x[..n], &mut y[..n]);
        // SAFETY: every stored row and column is < n = x.len() = y.len() (built so by
        // `to_sparse`, the fields are private).
        let xj = |j: u32| unsafe { *x.get_unchecked(j as usize) };
        for (rows, w) in self.pairs.iter().zip(self.start.windows(2)) {
            let (w0, w1) = (w[0] as usize, w[1] as usize);
            let (cols, vals) = (&self.cols[w0..w1], &self.vals[w0..w1]);
            let (mut s0, mut s1) = (0.0, 0.0);
            for (j, a) in cols.iter().zip(vals) {
                s0 += a[0] * xj(j[0]);
                s1 += a[1] * xj(j[1]);
            }
            unsafe {
                *y.get_unchecked_mut(rows[0] as usize) = s0;
                *y.get_unchecked_mut(rows[1] as usize) = s1;
            }
        }
    }
}

/// The Cholesky factor of a [`BandMatrix`].
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct BandCholesky {
    l: BandMatrix,
    /// Per row i, the first column k ≥ i − b with `L[i][k] ≠ 0` (the row's profile; the
    /// entries left of it are ±0 because A's are, and Cholesky does not fill them in).
    first: Vec<usize>,
}

impl BandCholesky {
    /// Factor `a`; `Err` if it is not positive definite.
    ///
    /// Each row works on its profile only: left of row i's first nonzero entry A has zeros,
    /// and so has L (no fill-in outside the profile), so the sum for `L[i][j]` starts at
    /// `k0 = max(first[i], first[j])`. The terms it leaves out are products with a ±0 factor
    /// at the start of the sum; subtracting them from a nonzero value changes nothing, so
    /// the entries of L are those of the sums over the whole band (up to the sign of an
    /// exact zero), in the same order.
    pub fn new(a: BandMatrix) -> Result<Self, NotPositiveDefinite> {
        let mut l = a;
        let (n, b) = (l.n, l.b);
        let w = b + 1;
        let first: Vec<usize> = (0..n)
            .map(|i| {
                let lo = i.saturating_sub(b);
                let row = &l.data[i * w + b - (i - lo)..(i + 1) * w];
                lo + row.iter().position(|&x| x != 0.0).unwrap_or(i - lo)
            })
            .collect();
        let data = &mut l.data[..n * w];
        for i in 0..n {
            // rows before i (read) and row i (read and written)
            let (done, rest) = data.split_at_mut(i * w);
            let row_i = &mut rest[..w];
            // L[i][k] = row_i[b - i + k], L[j][k] = done[j w + b - j + k] (j < i)
            let at = |k: usize| b + k - i;
            let fi = first[i];
            for j in fi..i {
                let k0 = fi.max(first[j]);
                let rj = j * w + b - j;
                let lj = &done[rj + k0..rj + j + 1];
                let li = &row_i[at(k0)..at(j) + 1];
                let mut s = li[j - k0];
                for (x, y) in li[..j - k0].iter().zip(&lj[..j - k0]) {
                    s -= x * y;
                }
                row_i[at(j)] = s / lj[j - k0];
            }
            let li = &row_i[at(fi)..at(i) + 1];
            let mut s = li[i - fi];
            for x in &li[..i - fi] {
                s -= x * x;
            }
            if s <= 0.0 || !s.is_finite() {
                return Err(NotPositiveDefinite { row: i });
            }
            row_i[at(i)] = s.sqrt();
        }
        Ok(Self { l, first })
    }

    /// Solve `A x = rhs` in place.
    ///
    /// Each row's sums run over its profile only (`first[i]..i`): the skipped terms are
    /// `±0 · x_k`, and subtracting ±0 leaves a nonzero sum unchanged, so the results are
    /// the ones of the full band sums (up to the sign of an exact zero).
    pub fn solve_mut(&self, x: &mut [f64]) {
        let (n, b) = (self.l.n, self.l.b);
        let w = b + 1;
        let d = &self.l.data[..n * w];
        let x = &mut x[..n];
        assert_eq!(self.first.len(), n);
        // Row i of L: d[i w + b - i + k] = L[i][k] for k = first[i]..=i, first[i] ≤ i
        // (built so in `new`; the fields are private). The loops below index d and x
        // without bounds checks: every k is in first[i]..=i ⊂ 0..n, so the x index is < n
        // and the d index is in i w + b - i + (i - b..=i) ⊂ i w..(i + 1) w ⊂ 0..n w.
        let row = |i: usize| i * w + b - i;
        for i in 0..n {
            let lo = self.first[i];
            debug_assert!(lo <= i && i - lo <= b);
            let r = row(i);
            // SAFETY: see above.
            let (l, xk) = unsafe { (|k: usize| *d.get_unchecked(r + k), |k| *x.get_unchecked(k)) };
            // the plain ascending sequence of subtractions, four per loop trip
            let mut s = xk(i);
            let mut k = lo;
            while k + 4 <= i {
                s -= l(k) * xk(k);
                s -= l(k + 1) * xk(k + 1);
                s -= l(k + 2) * xk(k + 2);
                s -= l(k + 3) * xk(k + 3);
                k += 4;
            }
            if k + 2 <= i {
                s -= l(k) * xk(k);
                s -= l(k + 1) * xk(k + 1);
                k += 2;
            }
            if k < i {
                s -= l(k) * xk(k);
            }
            x[i] = s / l(i);
        }
        for i in (0..n).rev() {
            let lo = self.first[i];
            let r = row(i);
            // SAFETY: as above (k in lo..=i).
            unsafe {
                let xi = *x.get_unchecked(i) / *d.get_unchecked(r + i);
                *x.get_unchecked_mut(i) = xi;
                let mut k = lo;
                while k + 4 <= i {
                    for j in k..k + 4 {
                        *x.get_unchecked_mut(j) -= *d.get_unchecked(r + j) * xi;
                    }
                    k += 4;
                }
                if k + 2 <= i {
                    *x.get_unchecked_mut(k) -= *d.get_unchecked(r + k) * xi;
                    *x.get_unchecked_mut(k + 1) -= *d.get_unchecked(r + k + 1) * xi;
                    k += 2;
                }
                if k < i {
                    *x.get_unchecked_mut(k) -= *d.get_unchecked(r + k) * xi;
                }
            }
        }
    }

    /// Allocating variant of [`Self::solve_mut`].
    #[must_use = "Did you mean to use solve_mut()?"]
    pub fn solve(&self, rhs: &[f64]) -> Vec<f64> {
        let mut x = rhs.to_vec();
        self.solve_mut(&mut x);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    /// A seeded xorshift so the test needs no extra crate.
    fn rng(state: &mut u64) -> f64 {
        *state ^= *state << 13;
        *state ^= *state >> 7;
        *state ^= *state << 17;
        (*state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    #[test]
    fn matches_a_dense_nalgebra_solve() {
        let mut st = 0x9e37_79b9_7f4a_7c15;
        for (n, b) in [(1, 0), (7, 2), (40, 5), (120, 26)] {
            let mut a = BandMatrix::zeros(n, b);
            for i in 0..n {
                // some rows start right of the band (a profile inside the band)
                let lo = if i % 4 == 1 {
                    i.saturating_sub(b / 2)
                } else {
                    i.saturating_sub(b)
                };
                for j in lo..i {
                    a.add(i, j, rng(&mut st));
                }
                a.add(i, i, 2.0 * b as f64 + 1.0 + rng(&mut st));
            }
            let dense = a.to_dense();
            let rhs: Vec<f64> = (0..n).map(|_| rng(&mut st)).collect();
            let x = BandCholesky::new(a.clone()).unwrap().solve(&rhs);
            let xd = dense
                .clone()
                .cholesky()
                .unwrap()
                .solve(&DVector::from_column_slice(&rhs));
            for i in 0..n {
                assert!(
                    (x[i] - xd[i]).abs() < 1e-12 * (1.0 + xd[i].abs()),
                    "n={n} b={b}"
                );
            }
            let mut y = vec![0.0; n];
            a.mul_vec(&x, &mut y);
            let mut ys = vec![1.0; n];
            a.to_sparse().mul_vec(&x, &mut ys);
            assert_eq!(
                y.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                ys.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
            );
            let yd = &dense * DVector::from_column_slice(&x);
            for i in 0..n {
                assert!((y[i] - yd[i]).abs() < 1e-12 * (1.0 + yd[i].abs()));
                assert!((y[i] - rhs[i]).abs() < 1e-10);
            }
        }
    }

    /// The plain row-oriented band substitutions (over the whole band).
    #[allow(clippy::needless_range_loop)]
    fn reference_solve(f: &BandCholesky, x: &mut [f64]) {
        let (n, b) = (f.l.n, f.l.b);
        let l = |i: usize, k: usize| f.l.data[i * (b + 1) + b - (i - k)];
        for i in 0..n {
            let mut s = x[i];
            for k in i.saturating_sub(b)..i {
                s -= l(i, k) * x[k];
            }
            x[i] = s / l(i, i);
        }
        for i in (0..n).rev() {
            x[i] /= l(i, i);
            for k in i.saturating_sub(b)..i {
                x[k] -= l(i, k) * x[i];
            }
        }
    }

    #[test]
    fn profile_solves_give_the_bits_of_the_band_solve() {
        let mut st = 0x2545_f491_4f6c_dd1d;
        for (n, b) in [(1, 0), (5, 1), (9, 3), (60, 7), (291, 25), (293, 25)] {
            let mut a = BandMatrix::zeros(n, b);
            for i in 0..n {
                // profiles starting at the band's edge, inside it and at the diagonal
                let lo = match i % 7 {
                    1 => i.saturating_sub(b / 3),
                    3 => i,
                    4 => i.saturating_sub(1),
                    6 => i.saturating_sub(2),
                    _ => i.saturating_sub(b),
                };
                for j in lo..i {
                    a.add(i, j, rng(&mut st));
                }
                a.add(i, i, 2.0 * b as f64 + 1.0 + rng(&mut st));
            }
            let f = BandCholesky::new(a).unwrap();
            let rhs: Vec<f64> = (0..n).map(|_| rng(&mut st)).collect();
            let (mut x, mut y) = (rhs.clone(), rhs);
            f.solve_mut(&mut x);
            reference_solve(&f, &mut y);
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&x), bits(&y), "n={n} b={b}");
        }
    }

    /// The plain row-oriented band Cholesky (sums over the whole band).
    fn reference_factor(a: &BandMatrix) -> Vec<f64> {
        let (n, b) = (a.n, a.b);
        let w = b + 1;
        let mut d = a.data.clone();
        for i in 0..n {
            let lo = i.saturating_sub(b);
            for j in lo..=i {
                let k0 = lo.max(j.saturating_sub(b));
                let (ri, rj) = (i * w + b - i, j * w + b - j);
                let mut s = d[ri + j];
                for k in k0..j {
                    s -= d[ri + k] * d[rj + k];
                }
                d[ri + j] = if i == j { s.sqrt() } else { s / d[rj + j] };
            }
        }
        d
    }

    /// The profile factorisation gives the entries of the whole-band one: the same bits
    /// where they are nonzero, zeros (of either sign) where they are zero.
    #[test]
    fn profile_factor_gives_the_entries_of_the_band_factor() {
        let mut st = 0x853c_49e6_748f_ea9b;
        for (n, b) in [(1, 0), (5, 1), (9, 3), (60, 7), (291, 25)] {
            let mut a = BandMatrix::zeros(n, b);
            for i in 0..n {
                let lo = match i % 5 {
                    1 => i.saturating_sub(b / 3),
                    2 => i,
                    4 => i.saturating_sub(b.min(2)),
                    _ => i.saturating_sub(b),
                };
                for j in lo..i {
                    // an exact zero inside some profiles
                    let v = if (i + j) % 11 == 0 { 0.0 } else { rng(&mut st) };
                    a.add(i, j, v);
                }
                a.add(i, i, 2.0 * b as f64 + 1.0 + rng(&mut st));
            }
            let want = reference_factor(&a);
            let got = BandCholesky::new(a).unwrap();
            for (g, w) in got.l.data.iter().zip(&want) {
                if *w == 0.0 {
                    assert_eq!(*g, 0.0, "n={n} b={b}");
                } else {
                    assert_eq!(g.to_bits(), w.to_bits(), "n={n} b={b}");
                }
            }
        }
    }

    #[test]
    fn rejects_an_indefinite_matrix() {
        let mut a = BandMatrix::zeros(3, 1);
        a.add(0, 0, 1.0);
        a.add(1, 0, 2.0);
        a.add(1, 1, 1.0);
        a.add(2, 2, 1.0);
        assert_eq!(
            BandCholesky::new(a).unwrap_err(),
            NotPositiveDefinite { row: 1 }
        );
    }
}
