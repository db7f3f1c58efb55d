//! The standard output as a CSV sink that a reader may close early.
//!
//! `cosim run SYSTEM | head` closes the pipe after a few rows. Writing on then fails with
//! `BrokenPipe`; that is the reader's choice, not an error of the run: [`StdoutSink`]
//! drops the rest of the output quietly (the run still finishes and reports as usual).
//! Every other write error is passed on.

use std::io::{self, Write};

/// `std::io::stdout()` that discards everything after the reader closed the pipe.
#[derive(Debug)]
pub struct StdoutSink<W: Write = io::Stdout> {
    inner: W,
    closed: bool,
}

impl StdoutSink {
    /// The process's standard output.
    pub fn new() -> Self {
        Self::wrap(io::stdout())
    }
}

impl Default for StdoutSink {
    fn default() -> Self {
        Self::new()
    }
}

impl<W: Write> StdoutSink<W> {
    /// Any writer with the same rule (for tests).
    pub fn wrap(inner: W) -> Self {
        Self {
            inner,
            closed: false,
        }
    }

    /// True once the reader has closed the pipe.
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    fn absorb(&mut self, r: io::Result<()>) -> io::Result<()> {
        match r {
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(())
            }
            other => other,
        }
    }
}

impl<W: Write> Write for StdoutSink<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if self.closed {
            return Ok(buf.len());
        }
        match self.inner.write(buf) {
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                self.closed = true;
                Ok(buf.len())
            }
            other => other,
        }
    }

    fn flush(&mut self) -> io::Result<()> {
        if self.closed {
            return Ok(());
        }
        let r = self.inner.flush();
        self.absorb(r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Accepts `room` bytes, then fails with `kind`.
    struct Pipe {
        room: usize,
        kind: io::ErrorKind,
        got: Vec<u8>,
    }

    impl Write for Pipe {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.got.len() >= self.room {
                return Err(io::Error::new(self.kind, "pipe"));
            }
            let n = buf.len().min(self.room - self.got.len());
            self.got.extend_from_slice(&buf[..n]);
            Ok(n)
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_closed_pipe_drops_the_rest_quietly() {
        let pipe = Pipe {
            room: 10,
            kind: io::ErrorKind::BrokenPipe,
            got: Vec::new(),
        };
        let mut s = StdoutSink::wrap(pipe);
        for _ in 0..100 {
            s.write_all(b"t,x\n0,1\n").unwrap();
        }
        s.flush().unwrap();
        assert!(s.is_closed());
        assert_eq!(s.inner.got, b"t,x\n0,1\nt,");
    }

    #[test]
    fn other_write_errors_are_passed_on() {
        let pipe = Pipe {
            room: 4,
            kind: io::ErrorKind::StorageFull,
            got: Vec::new(),
        };
        let mut s = StdoutSink::wrap(pipe);
        let e = s.write_all(b"t,x\n0,1\n").unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::StorageFull);
        assert!(!s.is_closed());
    }
}
