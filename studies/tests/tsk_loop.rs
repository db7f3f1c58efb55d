//! The loop-aware inverse model (`cosim tsk train --case inverse-loop`, shipped as the
//! controller's `tskinv-inverse.json`) against the previous open-loop `inverse-controller`
//! model: the chain inverse → damper, run as the controller runs it, on a closed-loop
//! segment no training run used (COC with the primary LQG on the synthetic motion at 1.5,
//! monolithic reference), must track the LQG demand clearly better.

use cosim_studies::benchmark::synthetic_cases;
use cosim_studies::tsk_loop::{chain, data};
use std::path::Path;
use tsk_fuzzy::model::TskModel;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

#[test]
fn loop_aware_model_tracks_better_on_held_out_closed_loop() {
    let old = TskModel::load(&root().join("results/tsk/inverse-controller/model.json")).unwrap();
    let new =
        TskModel::load(&root().join("fmus/controller-fmu/resources/tskinv-inverse.json")).unwrap();
    assert_eq!(
        new.meta["case"], "inverse-loop",
        "the controller ships the loop-aware model"
    );
    let case = synthetic_cases()[2].clone();
    assert_eq!(case.id, "synthetic-1.5");
    let mut held = data::closed_loop(2, &case, None).unwrap();
    // a segment: the first 20 s of every storey with devices
    for r in &mut held {
        let n = (20.0 / data::DT) as usize;
        r.x.truncate(n);
        r.v.truncate(n);
        r.a.truncate(n);
        r.volt.truncate(n);
        r.force.truncate(n);
        r.fd.truncate(n);
    }
    let e_old = chain::chain_tracking(&old, &held).unwrap();
    let e_new = chain::chain_tracking(&new, &held).unwrap();
    eprintln!("held-out chain tracking: old {e_old:.3}, new {e_new:.3}");
    assert!(e_new.is_finite() && e_old.is_finite());
    assert!(
        e_new < 0.7 * e_old,
        "loop-aware model {e_new:.3} not clearly better than the open-loop one {e_old:.3}"
    );
}
