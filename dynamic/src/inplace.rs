//! Nodes ticked in place: plain leaves, and the sequences and fallbacks
//! (reactive or not, without guards or hooks) whose children are all
//! ticked in place too, up to [`MAX_DEPTH`] levels above the leaves. These
//! make up most of most trees, and ticking them needs no frame: each is an
//! object ([`Run`]) built when the tree is loaded, whose `tick` does what
//! the node's step (`tick.rs`) and the driver would do together, event for
//! event and call for call.
//!
//! A leaf's object knows its closure's type (`leaf.rs`), a group's holds
//! its children's objects and its cursor, so ticking them is one virtual
//! call a node and reads nothing else. A group calls its children's
//! `tick`, so the native stack grows by at most [`MAX_DEPTH`] calls,
//! however deep the tree: a deeper node is ticked in a frame, by the driver.
//!
//! Each object ticks unobserved (`tick`, what `DynTree::tick` runs, with no
//! observer to call) or observed (`tick_seen`): the same code, for the
//! engine's observer type ([`Ob`]): `NoObserver`, or any other as [`Seen`].

use crate::engine::{F, K, R, S};
use bt_runtime::{NoObserver, NodeId, Observer, Status};
use std::cell::Cell;

/// The most levels of in-place nodes above a plain leaf, the group whose
/// children are all leaves counting as the first.
pub(crate) const MAX_DEPTH: u8 = 4;

/// A node ticked in place.
pub(crate) trait Run<C: ?Sized> {
    /// Its tick, unobserved.
    fn tick(&self, ctx: &mut C) -> Status;
    /// Its tick, its events and its children's reported to `obs`.
    fn tick_seen(&self, ctx: &mut C, obs: &mut dyn Observer) -> Status;
    /// Halts it, which runs (HALT-1), unobserved.
    fn halt(&self, ctx: &mut C);
    /// Halts it, reporting the halts to `obs`.
    fn halt_seen(&self, ctx: &mut C, obs: &mut dyn Observer);
}

/// The engine's observer: it ticks and halts nodes in place unobserved if
/// it is `NoObserver`, observed otherwise.
pub(crate) trait Ob: Observer {
    /// Ticks `r`, reporting to this observer.
    fn tick<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C) -> Status;
    /// Halts `r`, reporting to this observer.
    fn halt<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C);
}

impl Ob for NoObserver {
    #[inline(always)]
    fn tick<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C) -> Status {
        r.tick(ctx)
    }

    #[inline(always)]
    fn halt<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C) {
        r.halt(ctx);
    }
}

/// Any observer but `NoObserver`, reached through `dyn`.
pub(crate) struct Seen<'a>(pub &'a mut dyn Observer);

impl Observer for Seen<'_> {
    #[inline(always)]
    fn on_tick(&mut self) {
        self.0.on_tick();
    }

    #[inline(always)]
    fn on_enter(&mut self, node: NodeId) {
        self.0.on_enter(node);
    }

    #[inline(always)]
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.0.on_result(node, status);
    }

    #[inline(always)]
    fn on_halt(&mut self, node: NodeId) {
        self.0.on_halt(node);
    }
}

impl Ob for Seen<'_> {
    #[inline(always)]
    fn tick<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C) -> Status {
        r.tick_seen(ctx, &mut *self.0)
    }

    #[inline(always)]
    fn halt<C: ?Sized>(&mut self, r: &dyn Run<C>, ctx: &mut C) {
        r.halt_seen(ctx, &mut *self.0);
    }
}

/// A sequence (`SEQ`) or fallback, reactive or not, without guards or
/// hooks, whose children are all ticked in place.
struct Group<K, const SEQ: bool, const REACTIVE: bool> {
    /// Its children's objects: an array for the common two to four, so
    /// that the loops over them unroll, or a boxed slice.
    kids: K,
    /// Its running child plus one, 0 when idle: the `State::a` its frame
    /// would keep.
    cursor: Cell<u32>,
    id: u32,
}

/// Group `id` over `kids`: a sequence (or a fallback), reactive or not.
pub(crate) fn group<C: ?Sized + 'static>(
    kids: Vec<Box<dyn Run<C>>>,
    id: u32,
    sequence: bool,
    reactive: bool,
) -> Box<dyn Run<C>> {
    let kids = match <[_; 2]>::try_from(kids) {
        Ok(kids) => return kind(kids, id, sequence, reactive),
        Err(kids) => kids,
    };
    let kids = match <[_; 3]>::try_from(kids) {
        Ok(kids) => return kind(kids, id, sequence, reactive),
        Err(kids) => kids,
    };
    match <[_; 4]>::try_from(kids) {
        Ok(kids) => kind(kids, id, sequence, reactive),
        Err(kids) => kind(kids.into_boxed_slice(), id, sequence, reactive),
    }
}

/// Group `id` over `kids`, of its kind.
fn kind<C, K>(kids: K, id: u32, sequence: bool, reactive: bool) -> Box<dyn Run<C>>
where
    C: ?Sized + 'static,
    K: Kids<C> + 'static,
{
    let cursor = Cell::new(0);
    match (sequence, reactive) {
        (true, false) => Box::new(Group::<K, true, false> { kids, cursor, id }),
        (false, false) => Box::new(Group::<K, false, false> { kids, cursor, id }),
        (true, true) => Box::new(Group::<K, true, true> { kids, cursor, id }),
        (false, true) => Box::new(Group::<K, false, true> { kids, cursor, id }),
    }
}

/// A group's children's objects.
trait Kids<C: ?Sized>: AsRef<[Box<dyn Run<C>>]> {}

impl<C: ?Sized, K: AsRef<[Box<dyn Run<C>>]>> Kids<C> for K {}

impl<K, const SEQ: bool, const REACTIVE: bool> Group<K, SEQ, REACTIVE> {
    /// The status that moves on to the next child.
    const GO: Status = if SEQ { S } else { F };

    /// Its whole tick: its events around its kind's code (the generator's
    /// `tick` and `guarded`, without guards or hooks).
    #[inline(always)]
    fn run<C: ?Sized, B: Ob>(&self, ctx: &mut C, b: &mut B) -> Status
    where
        K: Kids<C>,
    {
        b.on_enter(self.id as usize);
        let status = if REACTIVE {
            self.reactive(ctx, b)
        } else {
            self.sequence(ctx, b)
        };
        b.on_result(self.id as usize, status);
        status
    }

    /// SEQ-1 and FB-1 (`tick::sequence`): from the child the cursor names
    /// (the running child plus one, 0 when idle); `GO` moves on, anything
    /// else but Skipped stops.
    #[inline(always)]
    fn sequence<C: ?Sized, B: Ob>(&self, ctx: &mut C, b: &mut B) -> Status
    where
        K: Kids<C>,
    {
        let from = self.cursor.get() as usize;
        // A resumed sequence has seen its earlier children finish.
        let mut skipped = from <= 1;
        // The next child's place, which is the ticked child's plus one.
        let mut i = from.saturating_sub(1);
        while let Some(kid) = self.kids.as_ref().get(i) {
            i += 1;
            let status = b.tick(&**kid, ctx);
            if status == Self::GO {
                skipped = false;
            } else if status != K {
                self.cursor.set(if status == R { i as u32 } else { 0 });
                return status;
            }
        }
        self.cursor.set(0);
        if skipped { K } else { Self::GO }
    }

    /// RSEQ-1, RSEQ-2, RFB-1 (`tick::reactive`): from child 0 on every
    /// tick; a later child left running is halted once, after the child
    /// that stopped the node. The cursor is the running child plus one.
    #[inline(always)]
    fn reactive<C: ?Sized, B: Ob>(&self, ctx: &mut C, b: &mut B) -> Status
    where
        K: Kids<C>,
    {
        let mut running = self.cursor.get() as usize;
        let (mut skipped, mut i) = (true, 0);
        let mut status;
        // `i` ends as the child that stopped the node plus one, or 0.
        loop {
            let Some(kid) = self.kids.as_ref().get(i) else {
                (i, status) = (0, if skipped { K } else { Self::GO });
                break;
            };
            status = b.tick(&**kid, ctx);
            i += 1;
            if status == Self::GO {
                skipped = false;
            } else if status != K {
                break;
            }
            if running == i {
                running = 0;
            }
        }
        if running != 0
            && running != i
            && let Some(kid) = self.kids.as_ref().get(running - 1)
        {
            b.halt(&**kid, ctx);
        }
        self.cursor.set(if status == R { i as u32 } else { 0 });
        status
    }

    /// Its halt (HALT-1, `halt::halt_kind`): its running child, which the
    /// cursor names, then the cursor reset, then its event.
    #[inline(always)]
    fn stop<C: ?Sized, B: Ob>(&self, ctx: &mut C, b: &mut B)
    where
        K: Kids<C>,
    {
        let cursor = self.cursor.get() as usize;
        if let Some(kid) = cursor
            .checked_sub(1)
            .and_then(|i| self.kids.as_ref().get(i))
        {
            b.halt(&**kid, ctx);
        }
        self.cursor.set(0);
        b.on_halt(self.id as usize);
    }
}

impl<C: ?Sized, K: Kids<C>, const SEQ: bool, const REACTIVE: bool> Run<C>
    for Group<K, SEQ, REACTIVE>
{
    fn tick(&self, ctx: &mut C) -> Status {
        self.run(ctx, &mut NoObserver)
    }

    fn tick_seen(&self, ctx: &mut C, obs: &mut dyn Observer) -> Status {
        self.run(ctx, &mut Seen(obs))
    }

    fn halt(&self, ctx: &mut C) {
        self.stop(ctx, &mut NoObserver);
    }

    fn halt_seen(&self, ctx: &mut C, obs: &mut dyn Observer) {
        self.stop(ctx, &mut Seen(obs));
    }
}
