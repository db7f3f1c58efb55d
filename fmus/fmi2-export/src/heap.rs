//! Giving freed heap memory back to the operating system when the binary is unloaded.
//!
//! A model may allocate a lot for a short time (the controller's LQG design assembles the
//! frame's matrices: a few MB at instantiation). glibc's `malloc` serves large requests from
//! `mmap` at first, but freeing such a block raises its *dynamic* mmap threshold to the
//! block's size and the heap's trim threshold to twice that (mallopt(3), `M_MMAP_THRESHOLD`):
//! from then on the same requests come from the main heap, and up to that many MB of freed
//! memory stay at the heap's top, resident. The amount depends on where the host's own
//! allocations land, so a host that loads and unloads the library again and again sees its
//! resident set wander by megabytes although nothing leaks (measured for the controller with
//! fmpy: the in-use heap +0.03 MB over 200 loads, the resident set −0.4 … +2.9 MB).
//!
//! [`release_free_memory`] runs in the unload hook, after the model has freed its statics:
//! `malloc_trim(0)` returns the free memory at the top of the heap and in whole free pages
//! inside it to the system. It frees nothing that is in use and changes no allocator setting
//! of the host. Elsewhere than on glibc it does nothing.

/// Return the process's free heap memory to the operating system (glibc's `malloc_trim`);
/// a no-op on other C libraries.
pub fn release_free_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn malloc_trim(pad: usize) -> std::os::raw::c_int;
        }
        // SAFETY: malloc_trim only walks the allocator's own free lists; it is safe to call
        // wherever malloc is, including from a library finaliser.
        unsafe {
            malloc_trim(0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn releasing_keeps_live_allocations_intact() {
        let live: Vec<Vec<u8>> = (0..64).map(|i| vec![i as u8; 100_000]).collect();
        {
            let transient: Vec<Vec<u8>> = (0..64).map(|_| vec![7u8; 200_000]).collect();
            drop(transient);
        }
        release_free_memory();
        for (i, v) in live.iter().enumerate() {
            assert!(v.iter().all(|&b| b == i as u8));
        }
    }
}
