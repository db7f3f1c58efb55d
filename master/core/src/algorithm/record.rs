//! The recorded columns of a run: which value each observer column takes after a base step.
//!
//! - A Real output is read into the output caches with the connected ones (one
//!   `fmi2GetReal` batch per instance, after every step and, under the iterated exchange,
//!   every sweep) and the row copies it.
//! - An Integer or Boolean is read from its instance when the row is formed (once per base
//!   step).
//! - A *sparse* column ([`Execution::record_sparsely`]) is read from its instance only at
//!   rows k with k mod `every` = 0 and at the last row, and holds its last value in between:
//!   for outputs that are expensive to evaluate and needed at a coarse rate only (e.g. the
//!   building's tangent-frequency truth). Its value at row k is the one after the final
//!   sweep of step k, as for every other column; reading it changes no exchanged value.

use super::Execution;
use crate::error::{Error, Result};
use crate::model_description::VarType;
use crate::system::VarRef;

/// A recorded column.
pub(super) enum Column {
    /// A Real in the caches: (slave, cache position).
    Cached(usize, usize),
    /// An Integer or Boolean read at every row: (slave, type, value reference).
    Other(usize, VarType, u32),
    /// Read at every `every`-th row and the last: (slave, type, value reference, every).
    Sparse(usize, VarType, u32, u64),
}

impl Execution {
    /// Record the variables `names` (among those later passed to the run) only every
    /// `every` base steps (≥ 1) and at the last row, holding the value in between (see the
    /// module docs). Names not recorded by the run are ignored.
    pub fn record_sparsely<S: AsRef<str>>(&mut self, names: &[S], every: u64) {
        self.sparse
            .extend(names.iter().map(|n| (n.as_ref().to_string(), every.max(1))));
    }

    pub(super) fn resolve(&mut self, name: &str) -> Result<Column> {
        let r = VarRef::parse(name)?;
        let s = self
            .slaves
            .iter()
            .position(|s| s.name == r.instance)
            .ok_or_else(|| {
                Error::config(format!("record {name}: no instance \"{}\"", r.instance))
            })?;
        let v = self.slaves[s].variable(&r.variable)?;
        let (ty, vr) = (v.var_type.vr_space(), v.value_reference);
        if ty == VarType::String {
            return Err(Error::config(format!(
                "record {name}: a String cannot be recorded"
            )));
        }
        if let Some(&(_, every)) = self.sparse.iter().find(|(n, _)| n == name) {
            return Ok(Column::Sparse(s, ty, vr, every));
        }
        Ok(match ty {
            VarType::Real => Column::Cached(s, self.slaves[s].cache_pos(vr)),
            t => Column::Other(s, t, vr),
        })
    }

    /// The row after base step `step` (`last`: the final row) at time `t`; sparse columns
    /// not due keep the value `row` holds.
    pub(super) fn row(
        &mut self,
        cols: &[Column],
        t: f64,
        step: u64,
        last: bool,
        row: &mut [f64],
    ) -> Result<()> {
        row[0] = t;
        for (c, x) in cols.iter().zip(&mut row[1..]) {
            match *c {
                Column::Cached(s, p) => *x = self.caches[s][p],
                Column::Other(s, ty, vr) => *x = self.read(s, ty, vr)?,
                Column::Sparse(s, ty, vr, every) => {
                    if step.is_multiple_of(every) || last {
                        *x = self.read(s, ty, vr)?;
                    }
                }
            }
        }
        Ok(())
    }

    fn read(&mut self, s: usize, ty: VarType, vr: u32) -> Result<f64> {
        let inst = &mut self.slaves[s].inst;
        if ty == VarType::Real {
            let mut o = [0.0];
            inst.get_real(&[vr], &mut o)?;
            return Ok(o[0]);
        }
        let mut o = [0];
        match ty {
            VarType::Boolean => inst.get_boolean(&[vr], &mut o),
            _ => inst.get_integer(&[vr], &mut o),
        }?;
        Ok(f64::from(o[0]))
    }
}
