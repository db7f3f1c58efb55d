//! The names a 64-bit little-endian ELF shared library exports (defined, global or weak
//! symbols of `.dynsym`), read from its bytes without loading it: validation must not run
//! an FMU's code, and some binaries (pythonfmu) cannot even be loaded without libpython.

use crate::error::{Error, Result};

fn u16_at(b: &[u8], o: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(o..o + 2)?.try_into().ok()?))
}
fn u32_at(b: &[u8], o: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(o..o + 4)?.try_into().ok()?))
}
fn u64_at(b: &[u8], o: usize) -> Option<usize> {
    usize::try_from(u64::from_le_bytes(b.get(o..o + 8)?.try_into().ok()?)).ok()
}

/// Exported symbol names, or why the bytes are not a readable ELF64 LE shared object.
pub fn exported_symbols(b: &[u8]) -> Result<Vec<String>> {
    if b.get(0..4) != Some(b"\x7fELF") {
        return Err(Error::config("not an ELF file"));
    }
    if b.get(4) != Some(&2) || b.get(5) != Some(&1) {
        return Err(Error::config("not a 64-bit little-endian ELF file"));
    }
    let bad = || Error::config("truncated ELF headers");
    let shoff = u64_at(b, 0x28).ok_or_else(bad)?;
    let shentsize = u16_at(b, 0x3A).ok_or_else(bad)? as usize;
    let shnum = u16_at(b, 0x3C).ok_or_else(bad)? as usize;
    let section = |i: usize| -> Option<(u32, usize, usize, u32, usize)> {
        let o = shoff + i * shentsize;
        Some((
            u32_at(b, o + 4)?,
            u64_at(b, o + 0x18)?,
            u64_at(b, o + 0x20)?,
            u32_at(b, o + 0x28)?,
            u64_at(b, o + 0x38)?,
        ))
    };
    const SHT_DYNSYM: u32 = 11;
    let dynsym = (0..shnum)
        .filter_map(section)
        .find(|s| s.0 == SHT_DYNSYM)
        .ok_or_else(|| Error::config("the library has no dynamic symbol table"))?;
    let (_, off, size, link, entsize) = dynsym;
    let (_, str_off, str_size, _, _) = section(link as usize).ok_or_else(bad)?;
    let strtab = b.get(str_off..str_off + str_size).ok_or_else(bad)?;
    let mut names = Vec::new();
    for k in 0..size / entsize.max(1) {
        let o = off + k * entsize;
        let (Some(name), Some(&info), Some(shndx)) = (u32_at(b, o), b.get(o + 4), u16_at(b, o + 6))
        else {
            return Err(bad());
        };
        let bind = info >> 4;
        if shndx == 0 || !(bind == 1 || bind == 2) {
            continue; // undefined, or local
        }
        let s = strtab.get(name as usize..).ok_or_else(bad)?;
        let end = s.iter().position(|&c| c == 0).unwrap_or(s.len());
        names.push(String::from_utf8_lossy(&s[..end]).into_owned());
    }
    Ok(names)
}

#[cfg(test)]
mod tests {
    #[test]
    fn reads_this_test_binarys_libc_neighbour() {
        // Any shared library on the machine will do: the dynamic loader itself.
        let candidates = [
            "/lib64/ld-linux-x86-64.so.2",
            "/lib/x86_64-linux-gnu/libc.so.6",
        ];
        let path = candidates
            .iter()
            .find(|p| std::path::Path::new(p).exists())
            .expect("a system library");
        let names = super::exported_symbols(&std::fs::read(path).unwrap()).unwrap();
        assert!(!names.is_empty());
        assert!(super::exported_symbols(b"not elf").is_err());
    }
}
