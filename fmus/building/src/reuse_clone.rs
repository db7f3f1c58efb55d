//! `Clone` whose `clone_from` reuses the destination's allocations.
//!
//! A derived `Clone` implements `clone_from(&mut self, src)` as `*self = src.clone()`: every
//! `Vec` of the destination is freed and a new one allocated. An FMU state restore
//! (`fmi2SetFMUstate`) of the iterated exchange overwrites the same instance with the same
//! saved state several times per communication step, so the frame's model implements
//! `clone_from` field by field ([`crate::clone_by_fields!`]): a `Vec` of `Copy` elements becomes one
//! copy into the capacity it already has, an `Arc` a reference count. The values are those of
//! `clone`, bit for bit.
//!
//! Fields listed after `; scratch` are work buffers that every method overwrites before it
//! reads them (the frame step's trial element states and vectors): `clone` copies them,
//! `clone_from` only gives the destination a buffer of the source's length and leaves its
//! contents as they are, so a restore copies the state and not the scratch. What is read
//! afterwards is the same, so the results are the same bit for bit.

/// `impl Clone for $ty` with `clone` and `clone_from` field by field. Every field of the
/// struct must be listed: `clone` builds the value with a struct literal of the listed
/// fields, so a field added to the struct and not to the list does not compile.
/// With `; scratch { … }`, the listed `Vec` fields are copied by `clone` and only resized
/// (when their lengths differ) by `clone_from` (see the module docs).
#[macro_export]
macro_rules! clone_by_fields {
    ($ty:ty { $($field:ident),+ $(,)? }) => {
        $crate::clone_by_fields!($ty { $($field),+ }; scratch {});
    };
    ($ty:ty { $($field:ident),+ $(,)? }; scratch { $($work:ident),* $(,)? }) => {
        impl Clone for $ty {
            fn clone(&self) -> Self {
                Self { $($field: self.$field.clone(),)+ $($work: self.$work.clone(),)* }
            }
            fn clone_from(&mut self, src: &Self) {
                $(self.$field.clone_from(&src.$field);)+
                $($crate::reuse_clone::scratch_like(&mut self.$work, &src.$work);)*
            }
        }
    };
}

/// Give `work` the length of `like`: its buffer is kept (contents unspecified, see the
/// module docs) when the lengths agree, else it becomes a copy of `like`.
#[inline]
pub fn scratch_like<T: Clone>(work: &mut Vec<T>, like: &[T]) {
    if work.len() != like.len() {
        work.clear();
        work.extend_from_slice(like);
    }
}

#[cfg(test)]
mod tests {
    /// Shaped like the frame FMU's model: vectors, a scalar, a boxed optional part.
    struct Probe {
        a: Vec<f64>,
        b: f64,
        c: Option<Box<Inner>>,
    }
    struct Inner {
        v: Vec<u8>,
    }
    clone_by_fields!(Probe { a, b, c });
    clone_by_fields!(Inner { v });

    #[test]
    fn clone_from_copies_the_values_into_the_old_buffers() {
        let src = Probe {
            a: vec![1.0, -0.0, f64::NAN],
            b: 2.5,
            c: Some(Box::new(Inner { v: vec![1, 2, 3] })),
        };
        let mut dst = Probe {
            a: Vec::with_capacity(8),
            b: 0.0,
            c: Some(Box::new(Inner {
                v: Vec::with_capacity(8),
            })),
        };
        let inner = |p: &Probe| p.c.as_ref().map(|c| c.v.clone());
        let (pa, pc) = (dst.a.as_ptr(), dst.c.as_ref().unwrap().v.as_ptr());
        dst.clone_from(&src);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&dst.a), bits(&src.a));
        assert_eq!(dst.b, 2.5);
        assert_eq!(inner(&dst), inner(&src));
        // the same allocations as before
        assert_eq!(dst.a.as_ptr(), pa);
        assert_eq!(dst.c.as_ref().unwrap().v.as_ptr(), pc);
        let fresh = src.clone();
        assert_eq!(bits(&fresh.a), bits(&src.a));
        assert_eq!(inner(&fresh), inner(&src));
    }

    struct WithScratch {
        state: Vec<f64>,
        work: Vec<f64>,
    }
    clone_by_fields!(WithScratch { state }; scratch { work });

    #[test]
    fn scratch_is_copied_by_clone_and_only_sized_by_clone_from() {
        let src = WithScratch {
            state: vec![1.0, 2.0],
            work: vec![7.0, 8.0, 9.0],
        };
        let fresh = src.clone();
        assert_eq!(fresh.work, src.work);
        let mut dst = WithScratch {
            state: vec![0.0; 2],
            work: vec![-1.0; 3],
        };
        dst.clone_from(&src);
        assert_eq!(dst.state, src.state);
        assert_eq!(
            dst.work,
            vec![-1.0; 3],
            "same length: the buffer is left alone"
        );
        let mut short = WithScratch {
            state: vec![],
            work: vec![0.0],
        };
        short.clone_from(&src);
        assert_eq!(
            short.work.len(),
            3,
            "another length: resized to the source's"
        );
    }
}
