//! Static pushover (issue 3, verification item "first yield and the mechanism"), checked
//! against figures computed independently in the test:
//! - the initial slope equals the static lateral stiffness of the pattern, 1 / (K⁻¹ P)_roof,
//!   with K the dense elastic stiffness solved here by nalgebra (LU);
//! - first yield equals the linear moment demand: from the dense linear solution, end
//!   moments recomputed here from the end rotations and chord rotations of each member,
//!   λ_y = min M_y / |M|, at the same end;
//! - the curve is monotone (hardening hinges, no P-Δ), bilinear-ish: the post-mechanism
//!   tangent is a few percent of the initial one and the number of hinges only grows.

use building::element::Member;
use building::geometry::N_FLOORS;
use building::pushover::{self, Pattern};
use building::{Frame, Params};
use nalgebra::DVector;

fn elastic_demand(frame: &Frame, pattern: &[f64; N_FLOORS]) -> (DVector<f64>, Vec<[f64; 2]>) {
    let lm = frame.linear_model((0.0, 0.0));
    let n = frame.n_dofs();
    let mut p = DVector::zeros(n);
    for (i, &f) in pattern.iter().enumerate() {
        p[lm.floor_dofs[i]] = f;
    }
    let u = lm.k.clone().lu().solve(&p).expect("K regular");
    let get = |d: Option<usize>| d.map_or(0.0, |d| u[d]);
    let moments = frame
        .elements
        .iter()
        .map(|e| {
            let d: Vec<f64> = e.dofs.iter().map(|&d| get(d)).collect();
            // chord rotation from the end translations; columns are vertical (i below j),
            // beams horizontal (i left of j)
            let psi = match e.member {
                Member::Column { .. } => -(d[3] - d[0]) / e.length,
                Member::Beam { .. } => (d[4] - d[1]) / e.length,
            };
            let (ta, tb) = (d[2] - psi, d[5] - psi);
            let k = e.ei / e.length;
            [k * (4.0 * ta + 2.0 * tb), k * (2.0 * ta + 4.0 * tb)]
        })
        .collect();
    (u, moments)
}

#[test]
fn pushover_first_yield_and_mechanism() {
    let frame = Frame::benchmark(Params::default());
    let h_roof = pushover::roof_height();
    for pattern in [Pattern::InvertedTriangular, Pattern::FirstMode] {
        let po = pushover::run(&frame, pattern, 0.03 * h_roof, 300).unwrap();
        let pf = po.pattern;
        assert!((pf.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        assert!(pf.iter().all(|&f| f > 0.0), "{pattern:?}: {pf:?}");

        // initial slope vs the independently solved static stiffness
        let (u1, moments) = elastic_demand(&frame, &pf);
        let roof = frame.floor_dofs[N_FLOORS - 1];
        let k_static = 1.0 / u1[roof];
        let k0 = po.initial_stiffness();
        let e = (k0 / k_static - 1.0).abs();
        println!("{pattern:?}: initial slope {k0:.6e} N/m, static K {k_static:.6e} N/m, rel diff {e:.2e}");
        assert!(e < 1e-9, "initial slope {k0} vs {k_static}");

        // first yield vs the linear moment demand
        let (mut ratio, mut at) = (f64::INFINITY, (0, 0));
        for (j, (el, m)) in frame.elements.iter().zip(&moments).enumerate() {
            for (end, mend) in m.iter().enumerate() {
                let r = el.hinge.my / mend.abs();
                if r < ratio {
                    (ratio, at) = (r, (j, end));
                }
            }
        }
        let fy = po.first_yield;
        println!(
            "{pattern:?}: first yield {:?} end {} at roof drift {:.4} %, base shear {:.1} kN (linear: {:.1} kN)",
            fy.member,
            fy.end,
            100.0 * fy.roof_drift,
            fy.base_shear / 1e3,
            ratio / 1e3
        );
        assert_eq!((fy.element, fy.end), at, "first-yield end");
        assert!(
            (fy.base_shear / ratio - 1.0).abs() < 1e-8,
            "{} vs {ratio}",
            fy.base_shear
        );
        assert!((fy.roof / (ratio * u1[roof]) - 1.0).abs() < 1e-8);
        // the first hinge recorded by the pushover is that end
        assert_eq!(
            (po.yielded[0].element, po.yielded[0].end),
            at,
            "first hinge of the run"
        );

        // monotone, hinges only accumulate, equilibrium iterations converge quickly
        for w in po.points.windows(2) {
            assert!(w[1].base_shear > w[0].base_shear, "not monotone: {w:?}");
            assert!(w[1].plastic_ends >= w[0].plastic_ends);
            assert!(w[1].iterations <= 30, "{w:?}");
        }
        // bilinear-ish: far beyond yield the tangent is a small fraction of the initial slope
        let kt = po.final_tangent(20);
        let last = po.points.last().unwrap();
        println!(
            "{pattern:?}: at roof drift {:.2} %: V = {:.1} kN, {} plastic ends, tangent/initial = {:.4}, max storey drift {:.2} %",
            100.0 * last.roof_drift,
            last.base_shear / 1e3,
            last.plastic_ends,
            kt / k0,
            100.0 * last.max_storey_drift
        );
        assert!(kt > 0.0 && kt / k0 < 0.15, "tangent ratio {}", kt / k0);
        assert!(last.base_shear > fy.base_shear * 1.3);
        assert!(last.plastic_ends > 50);
    }
}
