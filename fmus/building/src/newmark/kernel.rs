//! State determination of the elements: basic deformations `q = T_b u`, the hinge return map,
//! basic forces `p = [EA/L · q_0, M_a, M_b]` and the internal forces `f += T_bᵀ p`, on the
//! padded DOF map (a restrained end reads the entry n of `u`, which holds 0, and its force
//! goes to the dummy entry n of `f`).
//!
//! The reference arithmetic is the one of [`crate::element::Element::basic_deformations`]
//! and [`crate::element::Element::scatter_forces`]: `q_r = Σ_k t_rk u_k` summed from +0 in
//! ascending k, and for each end DOF k (in ascending k) `f_k += t_0k p_0 + t_1k p_1 + t_2k p_2`.
//! Vertical columns and horizontal beams have 10 of the 18 entries of `T_b` equal to ±0 and 4
//! equal to ±1. Their kernels leave out the ±0 terms and the multiplications by ±1, which
//! gives the same bits for finite inputs:
//!
//! - a product by ±1 is exact;
//! - a sum that starts at +0 is never −0 (`x + y = −0` needs `x = y = −0`), and adding ±0 to
//!   a value other than −0 leaves it unchanged; so `q_r` is the same number without the ±0
//!   terms (the first kept term is still added to +0, `0 + t u`);
//! - `f_k` also accumulates from +0; a dropped ±0 term of the three changes at most the sign
//!   of a zero `t·p` sum, and adding a zero (of either sign) to `f_k` leaves it unchanged.
//!
//! The scatters keep the ascending-k order where it matters, i.e. where two ends share a
//! DOF (the rigid floor's horizontal DOF at both ends of a beam); one kernel serves columns
//! and beams, with the DOFs in the order of their roles (see [`Shape`]). Any other element
//! shape goes through the general loop. A non-finite `u` can differ in where the NaN appears, but it makes the
//! residual non-finite and the step fail either way.

use super::ElementState;
use crate::element::Element;

/// Which kernel an element uses (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
enum Shape {
    /// An axis-aligned member: a column from bottom to top, `T_b` rows `[0, -1, 0, 0, 1, 0]`,
    /// `[c0, 0, 1, c1, 0, 0]`, `[c2, 0, 0, c3, 0, 1]`, or a beam from left to right,
    /// `[-1, 0, 0, 1, 0, 0]`, `[0, c0, 1, 0, c1, 0]`, `[0, c2, 0, 0, c3, 1]` (up to the signs
    /// of the zeros). Its DOFs are kept in the order axial, transverse, rotation at end a,
    /// the same at end b: the element order for a beam; for a column the axial and
    /// transverse DOF of an end swap places, which leaves the scatter's result unchanged
    /// when the two are different DOFs (checked when the kernel is built).
    Aligned,
    /// Anything else: the full 3 × 6 products, DOFs in element order.
    General,
}

/// The constant data of one element's kernel.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub(super) struct Kernel {
    shape: Shape,
    /// Global DOF of each end displacement (in the order of [`Shape`]), restrained ones
    /// padded to n.
    d: [u32; 6],
    /// The four transverse entries `c0…c3` of `T_b` (see [`Shape`]).
    c: [f64; 4],
}

/// The kernels of all elements of a frame, in element order.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub(super) struct Kernels {
    /// Number of DOFs; every padded DOF index is ≤ n.
    n: usize,
    list: Vec<Kernel>,
}

/// The kernel of an element with `T_b` = `t` and padded DOFs `d` (element order): its
/// shape, DOFs in the kernel's order and transverse entries.
fn kernel_of(t: &[[f64; 6]; 3], d: [u32; 6], dummy: u32) -> Kernel {
    let zero = |r: usize, ks: &[usize]| ks.iter().all(|&k| t[r][k] == 0.0);
    // two DOFs whose scatters may be swapped: different, or both the dummy
    let swappable = |a: u32, b: u32| a != b || a == dummy;
    if t[0] == [0.0, -1.0, 0.0, 0.0, 1.0, 0.0]
        && zero(1, &[1, 4, 5])
        && t[1][2] == 1.0
        && zero(2, &[1, 2, 4])
        && t[2][5] == 1.0
        && swappable(d[0], d[1])
        && swappable(d[3], d[4])
    {
        return Kernel {
            shape: Shape::Aligned,
            d: [d[1], d[0], d[2], d[4], d[3], d[5]],
            c: [t[1][0], t[1][3], t[2][0], t[2][3]],
        };
    }
    if t[0] == [-1.0, 0.0, 0.0, 1.0, 0.0, 0.0]
        && zero(1, &[0, 3, 5])
        && t[1][2] == 1.0
        && zero(2, &[0, 2, 3])
        && t[2][5] == 1.0
    {
        return Kernel {
            shape: Shape::Aligned,
            d,
            c: [t[1][1], t[1][4], t[2][1], t[2][4]],
        };
    }
    Kernel {
        shape: Shape::General,
        d,
        c: [0.0; 4],
    }
}

impl Kernels {
    pub(super) fn new(elements: &[Element], n: usize) -> Self {
        let n32 = u32::try_from(n).expect("DOF count fits u32");
        let list = elements
            .iter()
            .map(|e| {
                let d = e.dofs.map(|d| d.map_or(n32, |k| k as u32));
                assert!(d.iter().all(|&k| k <= n32), "DOF beyond the frame");
                kernel_of(&e.t, d, n32)
            })
            .collect();
        Self { n, list }
    }

    /// Trial states of all elements at `u` (length ≥ n + 1, `u[n] = 0`) from the committed
    /// states `old`, and their internal forces added into `f` (length ≥ n + 1).
    pub(super) fn determine(
        &self,
        elements: &[Element],
        old: &[ElementState],
        trial: &mut [ElementState],
        u: &[f64],
        f: &mut [f64],
    ) {
        let n = self.n;
        assert!(u.len() > n && f.len() > n);
        assert!(elements.len() == self.list.len() && old.len() == trial.len());
        // SAFETY (all unchecked accesses below): every index in `d` is ≤ n (checked in
        // `new`, the fields are private) and `u`, `f` have more than n entries (checked above).
        let get = |k: u32| unsafe { *u.get_unchecked(k as usize) };
        for (((ker, e), o), tr) in self
            .list
            .iter()
            .zip(elements)
            .zip(old)
            .zip(trial.iter_mut())
        {
            let d = ker.d;
            let c = ker.c;
            let q = if ker.shape == Shape::General {
                let ue = d.map(get);
                let mut q = [0.0; 3];
                for (k, uk) in ue.iter().enumerate() {
                    for (r, qr) in q.iter_mut().enumerate() {
                        *qr += e.t[r][k] * uk;
                    }
                }
                q
            } else {
                // d in role order: axial, transverse, rotation at end a, then at end b
                let (ax0, tr0, rot0) = (get(d[0]), get(d[1]), get(d[2]));
                let (ax1, tr1, rot1) = (get(d[3]), get(d[4]), get(d[5]));
                [
                    (0.0 - ax0) + ax1,
                    ((0.0 + c[0] * tr0) + rot0) + c[1] * tr1,
                    ((0.0 + c[2] * tr0) + c[3] * tr1) + rot1,
                ]
            };
            let hinge = e.hinge.trial([q[1], q[2]], o.hinge.theta_p);
            let p = [e.axial_stiffness * q[0], hinge.moment[0], hinge.moment[1]];
            let adds = if ker.shape == Shape::General {
                std::array::from_fn(|k| e.t[0][k] * p[0] + e.t[1][k] * p[1] + e.t[2][k] * p[2])
            } else {
                [
                    -p[0],
                    c[0] * p[1] + c[2] * p[2],
                    p[1],
                    p[0],
                    c[1] * p[1] + c[3] * p[2],
                    p[2],
                ]
            };
            for (&k, add) in d.iter().zip(adds) {
                unsafe { *f.get_unchecked_mut(k as usize) += add };
            }
            *tr = ElementState {
                deformation: q,
                axial: p[0],
                hinge,
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Frame, Params};

    /// The reference: the element's own general routines on the unpadded DOFs.
    fn reference(frame: &Frame, old: &[ElementState], u: &[f64]) -> (Vec<ElementState>, Vec<f64>) {
        let mut f = vec![0.0; u.len()];
        let states = frame
            .elements
            .iter()
            .zip(old)
            .map(|(e, o)| {
                let q = e.basic_deformations(u);
                let hinge = e.hinge.trial([q[1], q[2]], o.hinge.theta_p);
                let p = e.basic_forces(&q, &hinge);
                e.scatter_forces(&p, &mut f);
                ElementState {
                    deformation: q,
                    axial: p[0],
                    hinge,
                }
            })
            .collect();
        (states, f)
    }

    fn bits(x: &[f64]) -> Vec<u64> {
        x.iter().map(|v| v.to_bits()).collect()
    }

    /// Every element of the benchmark frame takes a specialised kernel, and the kernels give
    /// the bits of the general routines, elastic and yielding, also for exact zeros in u.
    #[test]
    fn specialised_kernels_give_the_bits_of_the_general_routines() {
        let frame = Frame::benchmark(Params::default());
        let n = frame.n_dofs();
        let k = Kernels::new(&frame.elements, n);
        assert!(k.list.iter().all(|k| k.shape == Shape::Aligned));
        let mut st = 0x9e37_79b9_7f4a_7c15u64;
        let mut rng = move || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let old = vec![ElementState::default(); frame.elements.len()];
        // amplitudes from elastic (1e-5) to far beyond yield (1e-1); every third entry an
        // exact zero of either sign
        for (trial_no, amp) in [0.0, 1e-5, 1e-3, 1e-2, 1e-1].into_iter().enumerate() {
            let mut u: Vec<f64> = (0..=n)
                .map(|i| match (i + trial_no) % 3 {
                    0 => 0.0,
                    1 if i % 2 == 0 => -0.0,
                    _ => amp * rng(),
                })
                .collect();
            u[n] = 0.0;
            let (want, fw) = reference(&frame, &old, &u[..n]);
            let mut got = old.clone();
            let mut f = vec![0.0; n + 1];
            k.determine(&frame.elements, &old, &mut got, &u, &mut f);
            assert_eq!(bits(&f[..n]), bits(&fw), "amplitude {amp}");
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(bits(&g.deformation), bits(&w.deformation));
                assert_eq!(g.axial.to_bits(), w.axial.to_bits());
                assert_eq!(g.hinge, w.hinge);
            }
            if amp >= 1e-2 {
                assert!(got.iter().any(|s| s.hinge.active != 0), "no hinge yields");
            }
        }
    }
}
