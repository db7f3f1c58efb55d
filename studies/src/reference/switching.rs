//! Where the semi-active peak floor accelerations come from (`cosim accuracy switching`),
//! from the monolithic reference (no coupling error):
//!
//! - **the device term of the floor acceleration.** The floor DOF i carries the lumped floor
//!   mass m_i (rotational DOFs are massless and condensed), so its equation of motion splits
//!   the absolute acceleration a_i = ü_i + a_g exactly into
//!
//!   ```text
//!   a_i = a_dev,i + a_frame,i,   a_dev,i = (F_{i+1} − F_i) / m_i   (F_21 = 0),
//!   a_frame,i = −(C u̇ + f_int(u))_i / m_i,
//!   ```
//!
//!   F_i the storey-i device force that loads the frame. a_frame depends on the frame's
//!   displacements and velocities only (it is continuous in time); a_dev follows the device
//!   forces, which the voltage switching moves within a few milliseconds. The split is taken
//!   at the peak (floor and instant of J2) and as the share of energy above 20 Hz of both
//!   terms on that floor;
//! - **the force jumps.** The largest change of a device's force within one control step
//!   and within one integration step (rate), the voltage switches per second, and the
//!   force delivered against the primary controller's demand: |F(t_k + T)|/|f_des(t_k)|, the
//!   force at the end of a control step over the demand its command answered, for the
//!   commands v(t_k) = v_max (and 0 V), |f_des| above 10 kN per device; all of it also per
//!   storey (`storeys-SYSTEM-CASE.csv`, with the share of control steps at v_max);
//! - **a time series around the peak** (`spike-SYSTEM-CASE.csv` and two PNGs): the peak
//!   floor's a, a_dev, a_frame and the forces, demands, commands and coil voltages u (the
//!   damper's first-order filter u̇ = −η(u − v)) of the two storeys that load that floor.

use super::study::Table;
use super::{run_observed, Settings};
use crate::benchmark::systems::Variant;
use crate::benchmark::Case;
use crate::plot::{loops_png, Series};
use building::geometry::N_FLOORS;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The per-step signals of one run.
#[derive(Debug, Default)]
struct Capture {
    t: Vec<f64>,
    a: Vec<[f64; N_FLOORS]>,
    /// Device loads on the frame (storey forces) \[N\].
    f: Vec<[f64; N_FLOORS]>,
    f_des: Vec<[f64; N_FLOORS]>,
    v_cmd: Vec<[f64; N_FLOORS]>,
    /// Coil (filtered) voltage of each storey's dampers \[V\].
    u: Vec<[f64; N_FLOORS]>,
}

fn quantile(mut x: Vec<f64>, q: f64) -> f64 {
    if x.is_empty() {
        return f64::NAN;
    }
    x.sort_by(f64::total_cmp);
    let k = ((x.len() - 1) as f64 * q).round() as usize;
    x[k]
}

/// The split of floor `i`'s acceleration at every sample: (a_dev, a_frame).
fn split(c: &Capture, i: usize, m: f64) -> (Vec<f64>, Vec<f64>) {
    let dev: Vec<f64> =
        c.f.iter()
            .map(|f| {
                let above = if i + 1 < N_FLOORS { f[i + 1] } else { 0.0 };
                (above - f[i]) / m
            })
            .collect();
    let frame = c.a.iter().zip(&dev).map(|(a, d)| a[i] - d).collect();
    (dev, frame)
}

fn fmt(x: f64, d: usize) -> String {
    if x.is_finite() {
        format!("{x:.d$}")
    } else {
        "n/a".into()
    }
}

/// One row per system and case (see the module docs) and, per run, the time series around
/// the peak written into `out` (`spike-SYSTEM-CASE.csv`, `-accel.png`, `-force.png`).
pub fn switching(
    systems: &[Variant],
    cases: &[Case],
    s: &Settings,
    window: f64,
    out: &Path,
) -> Result<(Table, Vec<PathBuf>), String> {
    let header = [
        "system",
        "case",
        "h_s",
        "T_s",
        "peak_floor",
        "t_peak_s",
        "a_peak_m_s2",
        "a_dev_at_peak",
        "a_frame_at_peak",
        "peak_abs_a_frame_that_floor",
        "a_dev_above_20Hz_pct",
        "a_frame_above_20Hz_pct",
        "max_dF_per_control_step_kN",
        "max_dF_dt_MN_s",
        "switches_per_s",
        "F_over_fdes_at_vmax_median",
        "F_over_fdes_at_vmax_p90",
        "F_over_fdes_at_0V_median",
    ];
    let mut tab = Table {
        header: header.iter().map(|x| x.to_string()).collect(),
        rows: Vec::new(),
    };
    let mut files = Vec::new();
    let m_ctrl = s.control_multiple()? as usize;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    for &v in systems {
        for case in cases {
            let mut c = Capture::default();
            let mut floor_mass = [0.0; N_FLOORS];
            let mut v_max = 10.0;
            let mut has_dampers = false;
            let (_, _) = run_observed(v, case, s, &mut |p, ctrl| {
                floor_mass = p.sim.frame.floor_mass;
                c.t.push(p.sim.time);
                c.a.push(p.response.a);
                c.f.push(p.sim.forces);
                let mut u = [0.0; N_FLOORS];
                for (k, d) in p.dampers.iter().enumerate() {
                    if let Some(d) = d {
                        u[k] = d.state()[2];
                        v_max = d.params().v_max;
                        has_dampers = true;
                    }
                }
                c.u.push(u);
                c.v_cmd.push(p.voltage);
                c.f_des
                    .push(ctrl.map_or([0.0; N_FLOORS], |ctrl| ctrl.outputs().f_des));
            })?;
            let n_dev = s.layout;
            // the peak: floor and sample
            let (mut fi, mut k_pk, mut a_pk) = (0, 0, 0.0f64);
            for (k, a) in c.a.iter().enumerate() {
                for (i, x) in a.iter().enumerate() {
                    if x.abs() > a_pk {
                        (fi, k_pk, a_pk) = (i, k, x.abs());
                    }
                }
            }
            let (dev, frame) = split(&c, fi, floor_mass[fi]);
            let e_dev = super::diagnose::energy_above(&dev, s.h, 20.0);
            let e_frame = super::diagnose::energy_above(&frame, s.h, 20.0);
            let frame_peak = frame.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            // force jumps per device
            let (mut df_ctrl, mut df_dt, mut switches) = (0.0f64, 0.0f64, 0usize);
            let (mut at_max, mut at_zero) = (Vec::new(), Vec::new());
            let storeys: Vec<usize> = (0..N_FLOORS).filter(|&i| n_dev[i] > 0).collect();
            let duration = c.t.last().copied().unwrap_or(1.0).max(s.h);
            let mut per_storey = String::from(
                "storey,n_devices,switches_per_s,max_dF_per_control_step_kN,share_at_vmax,\
                 F_over_fdes_at_vmax_median,F_over_fdes_at_0V_median\n",
            );
            for &i in &storeys {
                let n = f64::from(n_dev[i]);
                let (mut sw_i, mut df_i) = (0usize, 0.0f64);
                for k in 1..c.f.len() {
                    df_dt = df_dt.max((c.f[k][i] - c.f[k - 1][i]).abs() / n / s.h);
                    if c.v_cmd[k][i] != c.v_cmd[k - 1][i] {
                        sw_i += 1;
                    }
                }
                for k in m_ctrl..c.f.len() {
                    df_i = df_i.max((c.f[k][i] - c.f[k - m_ctrl][i]).abs() / n);
                }
                // record k = m·j holds the force at the end of the hold that began at the
                // sample t_{j−1} and that sample's command and demand
                let (mut hi, mut lo, mut on, mut all) = (Vec::new(), Vec::new(), 0usize, 0usize);
                for k in (m_ctrl..c.f.len()).step_by(m_ctrl) {
                    all += 1;
                    if c.v_cmd[k][i] >= v_max {
                        on += 1;
                    }
                    let fd = c.f_des[k][i].abs();
                    if fd / n < 10e3 {
                        continue;
                    }
                    let r = c.f[k][i].abs() / fd;
                    if c.v_cmd[k][i] >= v_max {
                        hi.push(r);
                    } else if c.v_cmd[k][i] <= 0.0 {
                        lo.push(r);
                    }
                }
                let _ = writeln!(
                    per_storey,
                    "{},{},{:.2},{:.1},{:.3},{},{}",
                    i + 1,
                    n_dev[i],
                    sw_i as f64 / duration,
                    df_i / 1e3,
                    on as f64 / all.max(1) as f64,
                    fmt(quantile(hi.clone(), 0.5), 2),
                    fmt(quantile(lo.clone(), 0.5), 2)
                );
                switches += sw_i;
                df_ctrl = df_ctrl.max(df_i);
                at_max.extend(hi);
                at_zero.extend(lo);
            }
            let p_st = out.join(format!("storeys-{}-{}.csv", v.name(), case.id));
            std::fs::write(&p_st, per_storey).map_err(|e| format!("{}: {e}", p_st.display()))?;
            files.push(p_st);
            // the demand against the delivered force: semi-active systems only
            let controlled = has_dampers && c.f_des.iter().any(|f| f.iter().any(|x| *x != 0.0));
            tab.rows.push(vec![
                v.name().to_string(),
                case.id.clone(),
                s.h.to_string(),
                s.dt_control.to_string(),
                (fi + 1).to_string(),
                fmt(c.t[k_pk], 4),
                fmt(c.a[k_pk][fi], 3),
                fmt(dev[k_pk], 3),
                fmt(frame[k_pk], 3),
                fmt(frame_peak, 3),
                fmt(100.0 * e_dev, 2),
                fmt(100.0 * e_frame, 2),
                fmt(df_ctrl / 1e3, 1),
                fmt(df_dt / 1e6, 1),
                fmt(switches as f64 / storeys.len().max(1) as f64 / duration, 2),
                fmt(
                    if controlled {
                        quantile(at_max.clone(), 0.5)
                    } else {
                        f64::NAN
                    },
                    2,
                ),
                fmt(
                    if controlled {
                        quantile(at_max, 0.9)
                    } else {
                        f64::NAN
                    },
                    2,
                ),
                fmt(
                    if controlled {
                        quantile(at_zero, 0.5)
                    } else {
                        f64::NAN
                    },
                    2,
                ),
            ]);
            files.extend(spike_files(
                &c, v, case, fi, k_pk, &dev, &frame, window, out,
            )?);
        }
    }
    Ok((tab, files))
}

/// The time series around the peak sample `k_pk` of floor `fi`: CSV and two PNGs.
#[allow(clippy::too_many_arguments)]
fn spike_files(
    c: &Capture,
    v: Variant,
    case: &Case,
    fi: usize,
    k_pk: usize,
    dev: &[f64],
    frame: &[f64],
    window: f64,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    let t_pk = c.t[k_pk];
    let ks: Vec<usize> = (0..c.t.len())
        .filter(|&k| (c.t[k] - t_pk).abs() <= window)
        .collect();
    // the storeys that load floor fi: storey fi (its own) and storey fi + 1 (above)
    let above = (fi + 1 < N_FLOORS).then_some(fi + 1);
    let name = format!("spike-{}-{}", v.name(), case.id);
    let mut csv = format!(
        "t_s,a_floor{f}_m_s2,a_dev_m_s2,a_frame_m_s2,F_storey{f}_kN,fdes_storey{f}_kN,\
         vcmd_storey{f}_V,u_storey{f}_V",
        f = fi + 1
    );
    if let Some(j) = above {
        let _ = write!(
            csv,
            ",F_storey{s}_kN,fdes_storey{s}_kN,vcmd_storey{s}_V,u_storey{s}_V",
            s = j + 1
        );
    }
    csv.push('\n');
    for &k in &ks {
        let _ = write!(
            csv,
            "{:.5},{:.4},{:.4},{:.4},{:.2},{:.2},{:.2},{:.4}",
            c.t[k],
            c.a[k][fi],
            dev[k],
            frame[k],
            c.f[k][fi] / 1e3,
            c.f_des[k][fi] / 1e3,
            c.v_cmd[k][fi],
            c.u[k][fi]
        );
        if let Some(j) = above {
            let _ = write!(
                csv,
                ",{:.2},{:.2},{:.2},{:.4}",
                c.f[k][j] / 1e3,
                c.f_des[k][j] / 1e3,
                c.v_cmd[k][j],
                c.u[k][j]
            );
        }
        csv.push('\n');
    }
    let p_csv = out.join(format!("{name}.csv"));
    std::fs::write(&p_csv, csv).map_err(|e| format!("{}: {e}", p_csv.display()))?;
    let series = |label: String, y: &dyn Fn(usize) -> f64| Series {
        label,
        points: ks.iter().map(|&k| (c.t[k], y(k))).collect(),
    };
    let f = fi + 1;
    let p_a = out.join(format!("{name}-accel.png"));
    loops_png(
        &p_a,
        &format!(
            "{} {}: floor {f} acceleration at its peak",
            v.name(),
            case.id
        ),
        "t [s]",
        "[m/s²]",
        &[
            series(format!("a (floor {f})"), &|k| c.a[k][fi]),
            series("device term (F_above − F_own)/m".into(), &|k| dev[k]),
            series("frame term".into(), &|k| frame[k]),
        ],
    )?;
    let p_f = out.join(format!("{name}-force.png"));
    let mut fs = vec![
        series(format!("F storey {f}"), &|k| c.f[k][fi] / 1e3),
        series(format!("f_des storey {f}"), &|k| c.f_des[k][fi] / 1e3),
        series(format!("100 kN x u storey {f} [V]"), &|k| {
            100.0 * c.u[k][fi]
        }),
    ];
    if let Some(j) = above {
        fs.push(series(format!("F storey {}", j + 1), &|k| c.f[k][j] / 1e3));
        fs.push(series(format!("f_des storey {}", j + 1), &|k| {
            c.f_des[k][j] / 1e3
        }));
    }
    loops_png(
        &p_f,
        &format!("{} {}: device forces around the peak", v.name(), case.id),
        "t [s]",
        "[kN]",
        &fs,
    )?;
    Ok(vec![p_csv, p_a, p_f])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Floor i carries −F_i of its own storey and +F_{i+1} of the storey above; the roof
    /// has no storey above.
    #[test]
    fn device_term_takes_the_storey_above_minus_the_own() {
        let mut f = [0.0; N_FLOORS];
        f[1] = 2.0e5; // storey 2
        f[2] = 5.0e4; // storey 3
        f[19] = 1.0e5; // storey 20
        let mut a = [0.0; N_FLOORS];
        a[1] = 1.0;
        a[19] = -2.0;
        let c = Capture {
            t: vec![0.0],
            a: vec![a],
            f: vec![f],
            f_des: vec![[0.0; N_FLOORS]],
            v_cmd: vec![[0.0; N_FLOORS]],
            u: vec![[0.0; N_FLOORS]],
        };
        let (dev, frame) = split(&c, 1, 1.0e5);
        assert!((dev[0] - (5.0e4 - 2.0e5) / 1.0e5).abs() < 1e-15);
        assert!((frame[0] - (1.0 + 1.5)).abs() < 1e-15);
        let (dev, frame) = split(&c, 19, 2.0e5);
        assert!((dev[0] + 0.5).abs() < 1e-15);
        assert!((frame[0] + 1.5).abs() < 1e-15);
    }

    #[test]
    fn quantile_picks_the_nearest_rank() {
        assert_eq!(quantile(vec![3.0, 1.0, 2.0], 0.5), 2.0);
        assert_eq!(quantile(vec![1.0, 2.0, 3.0, 4.0, 5.0], 0.9), 5.0);
        assert!(quantile(Vec::new(), 0.5).is_nan());
    }
}
