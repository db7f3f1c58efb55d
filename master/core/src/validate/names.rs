//! The structured variable-name grammar of FMI 2.0 §2.2.9:
//!
//! ```text
//! name          = identifier | "der(" identifier ["," unsignedInteger] ")"
//! identifier    = B-name [arrayIndices] {"." B-name [arrayIndices]}
//! B-name        = nondigit {digit | nondigit} | Q-name
//! nondigit      = "_" | "a".."z" | "A".."Z"
//! Q-name        = "'" (Q-char | escape) {Q-char | escape} "'"
//! Q-char        = nondigit | digit | one of !#$%&()*+,-./:;<>=?@[]^{}|~ and space
//! escape        = "\'" | "\"" | "\?" | "\\" | "\a" | "\b" | "\f" | "\n" | "\r" | "\t" | "\v"
//! arrayIndices  = "[" unsignedInteger {"," unsignedInteger} "]"
//! ```

use crate::error::{Error, Result};

struct Cursor<'a> {
    s: &'a [u8],
    i: usize,
}

impl Cursor<'_> {
    fn peek(&self) -> Option<u8> {
        self.s.get(self.i).copied()
    }

    fn eat(&mut self, c: u8) -> bool {
        if self.peek() == Some(c) {
            self.i += 1;
            true
        } else {
            false
        }
    }

    fn unsigned(&mut self) -> Result<()> {
        let start = self.i;
        while self.peek().is_some_and(|c| c.is_ascii_digit()) {
            self.i += 1;
        }
        if self.i == start {
            Err(Error::config(format!(
                "expected an unsigned integer at position {}",
                start + 1
            )))
        } else {
            Ok(())
        }
    }

    fn b_name(&mut self) -> Result<()> {
        match self.peek() {
            Some(b'\'') => self.q_name(),
            Some(c) if c == b'_' || c.is_ascii_alphabetic() => {
                while self
                    .peek()
                    .is_some_and(|c| c == b'_' || c.is_ascii_alphanumeric())
                {
                    self.i += 1;
                }
                Ok(())
            }
            _ => Err(Error::config(format!(
                "expected a letter, '_' or a quoted name at position {}",
                self.i + 1
            ))),
        }
    }

    fn q_name(&mut self) -> Result<()> {
        let start = self.i;
        self.i += 1;
        let mut n = 0;
        loop {
            match self.peek() {
                None => {
                    return Err(Error::config(format!(
                        "the quoted name at position {} is not closed",
                        start + 1
                    )))
                }
                Some(b'\'') => {
                    self.i += 1;
                    break;
                }
                Some(b'\\') => {
                    self.i += 1;
                    match self.peek() {
                        Some(
                            b'\'' | b'"' | b'?' | b'\\' | b'a' | b'b' | b'f' | b'n' | b'r' | b't'
                            | b'v',
                        ) => self.i += 1,
                        _ => {
                            return Err(Error::config(format!("bad escape at position {}", self.i)))
                        }
                    }
                }
                Some(c)
                    if c.is_ascii_alphanumeric()
                        || b"_!#$%&()*+,-./:;<>=?@[]^{}|~ ".contains(&c) =>
                {
                    self.i += 1
                }
                Some(c) => {
                    return Err(Error::config(format!(
                        "character {:?} at position {} is not allowed in a quoted name",
                        c as char,
                        self.i + 1
                    )))
                }
            }
            n += 1;
        }
        if n == 0 {
            return Err(Error::config("empty quoted name"));
        }
        Ok(())
    }

    fn array_indices(&mut self) -> Result<()> {
        if self.eat(b'[') {
            self.unsigned()?;
            while self.eat(b',') {
                self.unsigned()?;
            }
            if !self.eat(b']') {
                return Err(Error::config(format!(
                    "expected ']' at position {}",
                    self.i + 1
                )));
            }
        }
        Ok(())
    }

    fn identifier(&mut self) -> Result<()> {
        self.b_name()?;
        self.array_indices()?;
        while self.eat(b'.') {
            self.b_name()?;
            self.array_indices()?;
        }
        Ok(())
    }
}

/// Check `name` against the structured-name grammar; Err says where it fails.
pub fn check_structured_name(name: &str) -> Result<()> {
    let mut c = Cursor {
        s: name.as_bytes(),
        i: 0,
    };
    if name.starts_with("der(") {
        c.i = 4;
        c.identifier()?;
        if c.eat(b',') {
            c.unsigned()?;
        }
        if !c.eat(b')') {
            return Err(Error::config(format!(
                "expected ')' at position {}",
                c.i + 1
            )));
        }
    } else {
        c.identifier()?;
    }
    if c.i != name.len() {
        return Err(Error::config(format!(
            "unexpected character at position {}",
            c.i + 1
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::check_structured_name as ok;

    #[test]
    fn legal_names() {
        for n in [
            "x",
            "a[1]",
            "a[1,2]",
            "body.x[3].y",
            "der(x)",
            "der(a.b[2],2)",
            "'quoted name'",
            "_u1",
        ] {
            assert!(ok(n).is_ok(), "{n}: {:?}", ok(n));
        }
    }

    #[test]
    fn illegal_names() {
        for n in [
            "", "1x", "a[]", "a[1", "a b", "a.", "der(x", "a[-1]", "''", "x-y", "a[1].", "f[01x]",
        ] {
            assert!(ok(n).is_err(), "{n} accepted");
        }
    }
}
