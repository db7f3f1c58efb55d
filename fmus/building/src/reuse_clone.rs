//! `Clone` whose `clone_from` reuses the destination's allocations.
//!
//! A derived `Clone` implements `clone_from(&mut self, src)` as `*self = src.clone()`: every
//! `Vec` of the destination is freed and a new one allocated. An FMU state restore
//! (`fmi2SetFMUstate`) of the iterated exchange overwrites the same instance with the same
//! saved state several times per communication step, so the frame's model implements
//! `clone_from` field by field ([`crate::clone_by_fields!`]): a `Vec` of `Copy` elements becomes one
//! copy into the capacity it already has, an `Arc` a reference count. The values are those of
//! `clone`, bit for bit.

/// `impl Clone for $ty` with `clone` and `clone_from` field by field. Every field of the
/// struct must be listed: `clone` builds the value with a struct literal of the listed
/// fields, so a field added to the struct and not to the list does not compile.
#[macro_export]
macro_rules! clone_by_fields {
    ($ty:ty { $($field:ident),+ $(,)? }) => {
        impl Clone for $ty {
            fn clone(&self) -> Self {
                Self { $($field: self.$field.clone()),+ }
            }
            fn clone_from(&mut self, src: &Self) {
                $(self.$field.clone_from(&src.$field);)+
            }
        }
    };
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
}
