//! What the frame's yielding does to the criteria (`cosim accuracy yielding`): every system
//! and case through the monolithic reference with the benchmark frame and with frames whose
//! yield stresses are scaled by s (s = 10⁶: a frame that never yields; columns and beams by
//! their own factors with `CxB`), each normalised by the uncontrolled run *of the same
//! frame*:
//!
//! J_k(s) = r_k(controlled, s) / r_k(uncontrolled, s),
//!
//! so that a change of J2 with s is what yielding does to the ratio. The hinges' moment
//! capacities M_y = f_y · Z scale with f_y; the elastic stiffness (and with it the LQG's design
//! model, the modes and the Rayleigh damping) is the same for every s. The question it
//! answers: does the uncontrolled frame's yielding cap its own peak floor accelerations
//! (a yielding storey cannot pass more than its capacity to the floors above), so that a
//! controller that keeps the frame elastic raises J2 above 1 on the strong records?

use super::study::Table;
use super::{run_cases, Settings};
use crate::benchmark::systems::Variant;
use crate::benchmark::{Case, CaseResult};
use crate::evaluation::{normalisers_from, Criteria};

/// Factors on the yield stresses of the columns and of the beams.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YieldScale {
    /// Factor on `fy_column`.
    pub columns: f64,
    /// Factor on `fy_beam`.
    pub beams: f64,
}

impl YieldScale {
    /// `S` (both) or `CxB` (columns C, beams B), each a number > 0.
    pub fn parse(text: &str) -> Result<Self, String> {
        let t = text.trim();
        let num = |x: &str| -> Result<f64, String> {
            match x.trim().parse::<f64>() {
                Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
                _ => Err(format!(
                    "yield scale {t:?}: need a number > 0, or COLUMNSxBEAMS such as 1x1.4"
                )),
            }
        };
        match t.split_once('x') {
            Some((c, b)) => Ok(Self {
                columns: num(c)?,
                beams: num(b)?,
            }),
            None => {
                let v = num(t)?;
                Ok(Self {
                    columns: v,
                    beams: v,
                })
            }
        }
    }

    /// Both factors `s`.
    pub fn both(s: f64) -> Self {
        Self {
            columns: s,
            beams: s,
        }
    }
}

impl std::fmt::Display for YieldScale {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.columns == self.beams {
            write!(f, "{}", self.columns)
        } else {
            write!(f, "{}x{}", self.columns, self.beams)
        }
    }
}

/// The criteria reported per row.
const J: [usize; 6] = [0, 1, 2, 3, 4, 5];

fn f4(x: f64) -> String {
    format!("{x:.4}")
}

/// The rows of one yield scale: per case the uncontrolled responses and each system's J1–J6,
/// then the worst case over the cases.
fn rows_of_scale(
    scale: YieldScale,
    systems: &[Variant],
    cases: &[Case],
    s: &Settings,
    jobs: usize,
) -> Result<Vec<Vec<String>>, String> {
    let mut st = s.clone();
    st.frame.fy_column *= scale.columns;
    st.frame.fy_beam *= scale.beams;
    st.frame
        .validate()
        .map_err(|e| format!("yield scale {scale}: {e}"))?;
    let unc = run_cases(Variant::Uncontrolled, cases, &st, jobs)?;
    let norms: Vec<_> = unc.iter().map(|r| normalisers_from(&r.responses)).collect();
    let mut rows = Vec::new();
    let row =
        |case: &str, sys: &str, c: Option<&Criteria>, r: Option<(&CaseResult, &CaseResult)>| {
            let mut v = vec![scale.to_string(), case.to_string(), sys.to_string()];
            v.extend(J.iter().map(|&j| c.map_or("1.0000".into(), |c| f4(c[j]))));
            match r {
                Some((ctl, u)) => v.extend([
                    f4(ctl.responses.peak_accel),
                    f4(u.responses.peak_accel),
                    format!("{}", ctl.responses.damage.plastic_connections),
                    format!("{}", u.responses.damage.plastic_connections),
                    format!("{:.5}", u.responses.peak_drift_ratio),
                    f4(u.responses.peak_base_shear / 1e6),
                ]),
                None => v.extend((0..6).map(|_| String::new())),
            }
            v
        };
    for &v in systems {
        let res = run_cases(v, cases, &st, jobs)?;
        let crit: Vec<Criteria> = res.iter().zip(&norms).map(|(r, n)| r.criteria(n)).collect();
        for ((r, c), u) in res.iter().zip(&crit).zip(&unc) {
            rows.push(row(&r.case.id, v.name(), Some(c), Some((r, u))));
        }
        let worst = crate::evaluation::worst_case(&crit);
        rows.push(row("worst", v.name(), Some(&worst), None));
    }
    Ok(rows)
}

/// The table over every yield scale (`scales`; 1 = the benchmark frame).
pub fn yielding(
    systems: &[Variant],
    cases: &[Case],
    scales: &[YieldScale],
    s: &Settings,
    jobs: usize,
) -> Result<Table, String> {
    if scales.is_empty() {
        return Err("no yield scales".into());
    }
    let ok = |x: f64| x.is_finite() && x > 0.0;
    if let Some(x) = scales.iter().find(|x| !(ok(x.columns) && ok(x.beams))) {
        return Err(format!("yield scale {x}: must be > 0"));
    }
    let mut tab = Table {
        header: ["yield_scale", "case", "system"]
            .iter()
            .map(|x| x.to_string())
            .chain(J.iter().map(|j| format!("J{}", j + 1)))
            .chain(
                [
                    "peak_accel_m_s2",
                    "uncontrolled_peak_accel_m_s2",
                    "yielded_ends",
                    "uncontrolled_yielded_ends",
                    "uncontrolled_peak_drift_ratio",
                    "uncontrolled_peak_base_shear_MN",
                ]
                .iter()
                .map(|x| x.to_string()),
            )
            .collect(),
        rows: Vec::new(),
    };
    for &x in scales {
        tab.rows.extend(rows_of_scale(x, systems, cases, s, jobs)?);
    }
    Ok(tab)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_yield_scale_is_one_factor_or_columns_x_beams() {
        assert_eq!(YieldScale::parse("1.4"), Ok(YieldScale::both(1.4)));
        assert_eq!(YieldScale::parse("1e6"), Ok(YieldScale::both(1e6)));
        assert_eq!(
            YieldScale::parse(" 1x1.4 "),
            Ok(YieldScale {
                columns: 1.0,
                beams: 1.4
            })
        );
        assert_eq!(YieldScale::both(1.4).to_string(), "1.4");
        assert_eq!(YieldScale::both(1e6).to_string(), "1000000");
        assert_eq!(
            YieldScale::parse("1.15x1.37").unwrap().to_string(),
            "1.15x1.37"
        );
        for bad in ["0", "-1", "x1", "1x", "1x0", "nan", "inf", "a"] {
            let e = YieldScale::parse(bad).unwrap_err();
            assert!(e.contains("> 0"), "{bad}: {e}");
        }
    }
}
