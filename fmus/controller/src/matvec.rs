//! The matrix–vector products of every controller sample.
//!
//! `y = A x` by columns: `y = a_0 x_0`, then `y ← a_j x_j + y` for j = 1, 2, …. These are
//! the operations, in the same order, of nalgebra's `y.gemv(1.0, A, x, 0.0)` (each entry
//! `(1·a_ij)·x_j + 1·y_i`, where the products by 1 are exact), so the results are the same
//! bits; written over the contiguous columns of the column-major storage, the loop has no
//! stride arithmetic and no multiplications by α and β, and the compiler vectorises it.

use nalgebra::DMatrix;

/// `y = A x` by columns (see the module docs). Panics when the shapes do not agree.
pub fn mul_by_columns(y: &mut [f64], a: &DMatrix<f64>, x: &[f64]) {
    let m = a.nrows();
    assert!(
        y.len() == m && x.len() == a.ncols(),
        "mul_by_columns: A is {m}×{}, x has {}, y has {}",
        a.ncols(),
        x.len(),
        y.len()
    );
    if m == 0 {
        return;
    }
    let mut cols = a.as_slice().chunks_exact(m).zip(x);
    let Some((first, &x0)) = cols.next() else {
        y.fill(0.0);
        return;
    };
    for (yi, aij) in y.iter_mut().zip(first) {
        *yi = aij * x0;
    }
    for (col, &xj) in cols {
        for (yi, aij) in y.iter_mut().zip(col) {
            // y + a x is a x + y: IEEE addition is commutative, bit for bit
            *yi += aij * xj;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    /// Bit for bit nalgebra's `gemv(1.0, A, x, 0.0)`, on shapes of the controller's products
    /// (40 × 40, 40 × 5, 40 × 20, 7 × 40) and edge cases, with exact zeros of both signs.
    #[test]
    fn gives_the_bits_of_nalgebras_gemv() {
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        let mut rng = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            let u = (st >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            match st % 17 {
                0 => 0.0,
                1 => -0.0,
                _ => u * 10f64.powi((st % 9) as i32 - 4),
            }
        };
        for (m, n) in [(40, 40), (40, 5), (40, 20), (7, 40), (1, 1), (3, 0), (0, 4)] {
            let a = DMatrix::from_fn(m, n, |_, _| rng());
            let x = DVector::from_fn(n, |_, _| rng());
            let mut want = DVector::from_element(m, 7.0);
            want.gemv(1.0, &a, &x, 0.0);
            let mut got = vec![7.0; m];
            mul_by_columns(&mut got, &a, x.as_slice());
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&got), bits(want.as_slice()), "{m}×{n}");
        }
    }

    #[test]
    #[should_panic(expected = "mul_by_columns")]
    fn refuses_mismatched_shapes() {
        let a = DMatrix::<f64>::zeros(3, 2);
        mul_by_columns(&mut [0.0; 3], &a, &[1.0; 3]);
    }
}
