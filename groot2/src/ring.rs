//! The recorded transitions: a ring the tick thread writes without locks or
//! allocation, and the server thread reads.
//!
//! One writer (the thread that ticks), one reader (the server). A slot is a
//! seqlock: the writer marks it torn, writes it, then stamps it with the
//! record's number; the reader keeps a record only if it saw the same stamp
//! before and after reading it, so a record overwritten under it (the
//! writer lapped the reader) is dropped, as BT.CPP drops its oldest.

use std::sync::atomic::{AtomicU64, Ordering, fence};

/// Slots in the ring: a power of two above the 1,000 records kept, so the
/// writer can run a little ahead of a read without tearing what it reads.
const SLOTS: usize = 1024;

/// How many records a request returns at most: BT.CPP keeps the latest 1,000.
pub(crate) const KEPT: u64 = 1000;

struct Slot {
    /// `(record number + 1) << 8 | status`, 0 while being written.
    stamp: AtomicU64,
    /// Microseconds (low 48 bits, as the wire has them) `<< 16 | uid`.
    word: AtomicU64,
}

/// The ring of transitions.
pub(crate) struct Ring {
    /// How many records were ever written.
    head: AtomicU64,
    slots: Box<[Slot]>,
}

impl Ring {
    pub fn new() -> Ring {
        Ring {
            head: AtomicU64::new(0),
            slots: (0..SLOTS)
                .map(|_| Slot {
                    stamp: AtomicU64::new(0),
                    word: AtomicU64::new(0),
                })
                .collect(),
        }
    }

    /// Appends one record. Only the ticking thread calls it.
    #[inline]
    pub fn push(&self, micros: u64, uid: u16, status: u8) {
        let n = self.head.load(Ordering::Relaxed);
        let slot = &self.slots[(n as usize) % SLOTS];
        slot.stamp.store(0, Ordering::Relaxed);
        fence(Ordering::Release);
        slot.word.store(
            ((micros & 0xFFFF_FFFF_FFFF) << 16) | u64::from(uid),
            Ordering::Relaxed,
        );
        slot.stamp
            .store(((n + 1) << 8) | u64::from(status), Ordering::Release);
        self.head.store(n + 1, Ordering::Release);
    }

    /// How many records were ever written: where a reader that wants only
    /// what comes next starts.
    pub fn head(&self) -> u64 {
        self.head.load(Ordering::Acquire)
    }

    /// Appends to `out` the 9-byte wire records numbered from `from` on (at
    /// most the latest [`KEPT`]) and returns where the next read starts.
    pub fn read_since(&self, from: u64, out: &mut Vec<u8>) -> u64 {
        let head = self.head();
        for n in from.max(head.saturating_sub(KEPT))..head {
            let slot = &self.slots[(n as usize) % SLOTS];
            let before = slot.stamp.load(Ordering::Acquire);
            let word = slot.word.load(Ordering::Relaxed);
            fence(Ordering::Acquire);
            let after = slot.stamp.load(Ordering::Relaxed);
            if before != after || before >> 8 != n + 1 {
                continue;
            }
            out.extend_from_slice(&(word >> 16).to_le_bytes()[..6]);
            out.extend_from_slice(&(word as u16).to_le_bytes());
            out.push(before as u8);
        }
        head
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_are_bt_cpp_wire_records() {
        let ring = Ring::new();
        ring.push(0x0102_0304_0506, 0x0708, 2);
        let mut out = Vec::new();
        assert_eq!(ring.read_since(0, &mut out), 1);
        assert_eq!(out, [6, 5, 4, 3, 2, 1, 8, 7, 2]);
        out.clear();
        assert_eq!(ring.read_since(1, &mut out), 1);
        assert!(out.is_empty(), "a record is read once");
    }

    #[test]
    fn only_the_latest_thousand_are_kept() {
        let ring = Ring::new();
        for i in 0..2500u64 {
            ring.push(i, i as u16, 1);
        }
        let mut out = Vec::new();
        ring.read_since(0, &mut out);
        assert_eq!(out.len(), 9000);
        // The first kept is record 1500.
        assert_eq!(u16::from_le_bytes([out[6], out[7]]), 1500);
        assert_eq!(u16::from_le_bytes([out[8991], out[8992]]), 2499);
    }

    #[test]
    fn a_reader_racing_the_writer_gets_only_whole_records() {
        let ring = std::sync::Arc::new(Ring::new());
        let writer = {
            let ring = ring.clone();
            std::thread::spawn(move || {
                for i in 0..200_000u64 {
                    // The time, the uid and the status agree in every record.
                    ring.push(i, i as u16, (i % 5) as u8);
                }
            })
        };
        let mut from = 0;
        let mut seen = 0usize;
        while !writer.is_finished() || from < ring.head() {
            let mut out = Vec::new();
            from = ring.read_since(from, &mut out);
            for r in out.chunks(9) {
                let mut t = [0u8; 8];
                t[..6].copy_from_slice(&r[..6]);
                let t = u64::from_le_bytes(t);
                assert_eq!(u16::from_le_bytes([r[6], r[7]]), t as u16);
                assert_eq!(u64::from(r[8]), t % 5);
                seen += 1;
            }
        }
        writer.join().unwrap();
        assert!(seen > 0);
    }
}
