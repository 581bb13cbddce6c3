//! The leaves a text may name, by their canonical text.

use crate::custom::{AsControl, AsDecorator, DynCustom};
use crate::leaf::{ActEntry, CondEntry};
use crate::place::{PlaceEntry, PlaceLoader};
use bt_grammar::leaf_key;
use bt_runtime::{Clock, Control, Decorator, IntoStatus, Task};
use std::collections::BTreeMap;
use std::fmt;
use std::sync::Arc;
use std::time::Duration;

// Callable as closures; each also builds the leaf a loaded tree ticks in
// place, which calls the closure by its own type (`leaf.rs`).
pub(crate) type CondFn<C> = Arc<dyn CondEntry<C>>;
pub(crate) type ActFn<C> = Arc<dyn ActEntry<C>>;
pub(crate) type ClockFn<C> = Arc<dyn Fn(&C) -> Duration + Send + Sync>;
pub(crate) type TaskFactory<C> = Arc<dyn Fn() -> Box<dyn Task<C>> + Send + Sync>;

/// A custom node's factory and the short name of the type it builds, which
/// the node's metadata shows when its text does not say.
pub(crate) struct CustomFactory<C: ?Sized> {
    pub make: Arc<dyn Fn() -> Box<dyn DynCustom<C>> + Send + Sync>,
    pub type_name: String,
}

impl<C: ?Sized> Clone for CustomFactory<C> {
    fn clone(&self) -> Self {
        CustomFactory {
            make: Arc::clone(&self.make),
            type_name: self.type_name.clone(),
        }
    }
}

/// How a `switch` picks its arm.
pub(crate) enum Selector<C: ?Sized> {
    /// The canonical text of the pattern that matched.
    Key(Arc<dyn Fn(&mut C) -> &'static str + Send + Sync>),
    /// The arm's position.
    Index(Arc<dyn Fn(&mut C) -> usize + Send + Sync>),
}

impl<C: ?Sized> Clone for Selector<C> {
    fn clone(&self) -> Self {
        match self {
            Selector::Key(f) => Selector::Key(Arc::clone(f)),
            Selector::Index(f) => Selector::Index(Arc::clone(f)),
        }
    }
}

/// What kind of entry a name was looked up as, for messages.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum Entry {
    Condition,
    Action,
    Task,
    Control,
    Decorator,
    Switch,
    Place,
}

impl Entry {
    pub(crate) const ALL: [Entry; 7] = [
        Entry::Condition,
        Entry::Action,
        Entry::Task,
        Entry::Control,
        Entry::Decorator,
        Entry::Switch,
        Entry::Place,
    ];

    /// The entry's name, with its article.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Entry::Condition => "a condition",
            Entry::Action => "an action",
            Entry::Task => "a task",
            Entry::Control => "a control",
            Entry::Decorator => "a decorator",
            Entry::Switch => "a switch selector",
            Entry::Place => "a place",
        }
    }

    /// The entry's name, without its article.
    pub(crate) fn noun(self) -> &'static str {
        let name = self.name();
        &name[name.find(' ').map_or(0, |i| i + 1)..]
    }

    /// The method that registers one.
    pub(crate) fn method(self) -> &'static str {
        match self {
            Entry::Condition => "condition",
            Entry::Action => "action",
            Entry::Task => "task",
            Entry::Control => "control",
            Entry::Decorator => "decorator",
            Entry::Switch => "switch",
            Entry::Place => "place",
        }
    }
}

pub(crate) struct Inner<C: ?Sized> {
    pub conditions: BTreeMap<String, CondFn<C>>,
    pub actions: BTreeMap<String, ActFn<C>>,
    pub tasks: BTreeMap<String, TaskFactory<C>>,
    pub controls: BTreeMap<String, CustomFactory<C>>,
    pub decorators: BTreeMap<String, CustomFactory<C>>,
    pub switches: BTreeMap<String, Selector<C>>,
    pub places: BTreeMap<String, Arc<dyn PlaceLoader<C>>>,
    pub clock: Option<ClockFn<C>>,
}

// By hand: a derive would ask `C: Clone`, and every field is shared.
impl<C: ?Sized> Clone for Inner<C> {
    fn clone(&self) -> Self {
        Inner {
            conditions: self.conditions.clone(),
            actions: self.actions.clone(),
            tasks: self.tasks.clone(),
            controls: self.controls.clone(),
            decorators: self.decorators.clone(),
            switches: self.switches.clone(),
            places: self.places.clone(),
            clock: self.clock.clone(),
        }
    }
}

impl<C: ?Sized> Inner<C> {
    /// The names registered as `entry`.
    pub(crate) fn names(&self, entry: Entry) -> Vec<&str> {
        fn keys<V>(m: &BTreeMap<String, V>) -> Vec<&str> {
            m.keys().map(String::as_str).collect()
        }
        match entry {
            Entry::Condition => keys(&self.conditions),
            Entry::Action => keys(&self.actions),
            Entry::Task => keys(&self.tasks),
            Entry::Control => keys(&self.controls),
            Entry::Decorator => keys(&self.decorators),
            Entry::Switch => keys(&self.switches),
            Entry::Place => keys(&self.places),
        }
    }
}

/// The leaves, custom nodes, switch selectors, places and clock that trees
/// loaded from text may use, each under the text that names it in a tree.
///
/// A name is the Rust fragment as a tree writes it (`s.run("a")` for
/// `action(s.run("a"))`), normalised by [`bt_grammar::leaf_key`]: spacing
/// and comments do not matter, so the text of a `.bt` file and the tokens
/// of a `bt!` block name the same entry. Registering a name again replaces
/// the entry.
///
/// The registry is built by value (`Registry::new().condition(..).action(..)`)
/// and shared: cloning it, and loading a tree from it, share its entries
/// (a [`DynTree`](crate::DynTree) keeps the registry it was loaded with, to
/// reload). Adding to a registry a tree already holds copies the entries
/// first, so the tree is not affected.
///
/// Closures are `Send + Sync + 'static`, so a registry can be built once and
/// used from any thread.
pub struct Registry<C: ?Sized> {
    pub(crate) inner: Arc<Inner<C>>,
}

impl<C: ?Sized> Clone for Registry<C> {
    fn clone(&self) -> Self {
        Registry {
            inner: Arc::clone(&self.inner),
        }
    }
}

impl<C: ?Sized + 'static> Default for Registry<C> {
    fn default() -> Self {
        Self::new()
    }
}

impl<C: ?Sized> fmt::Debug for Registry<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut d = f.debug_struct("Registry");
        for entry in Entry::ALL {
            d.field(entry.method(), &self.inner.names(entry));
        }
        d.field("clock", &self.inner.clock.is_some()).finish()
    }
}

impl<C: ?Sized + 'static> Registry<C> {
    /// An empty registry.
    pub fn new() -> Self {
        Registry {
            inner: Arc::new(Inner {
                conditions: BTreeMap::new(),
                actions: BTreeMap::new(),
                tasks: BTreeMap::new(),
                controls: BTreeMap::new(),
                decorators: BTreeMap::new(),
                switches: BTreeMap::new(),
                places: BTreeMap::new(),
                clock: None,
            }),
        }
    }

    fn edit(mut self, f: impl FnOnce(&mut Inner<C>)) -> Self {
        f(Arc::make_mut(&mut self.inner));
        self
    }

    /// `condition(NAME)` reads the context: true gives Success, false
    /// Failure (LEAF-1). Guards (`#[failure_if(NAME)]`, `#[while_(NAME)]`,
    /// ...) are conditions too.
    pub fn condition(self, name: &str, f: impl Fn(&C) -> bool + Send + Sync + 'static) -> Self {
        self.condition_mut(name, move |c: &mut C| f(c))
    }

    /// A condition that needs `&mut C`, as a compiled tree's conditions may
    /// (a scripted test context that records its calls).
    pub fn condition_mut(
        self,
        name: &str,
        f: impl Fn(&mut C) -> bool + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        self.edit(|r| {
            r.conditions.insert(key, Arc::new(f));
        })
    }

    /// `action(NAME)`: evaluated on every tick that reaches it, its value
    /// turned into a status (LEAF-2). Hooks (`#[on_success(NAME)]`,
    /// `#[on_halted(NAME)]`, ...) are actions too, their status ignored.
    pub fn action<S: IntoStatus>(
        self,
        name: &str,
        f: impl Fn(&mut C) -> S + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        let f: ActFn<C> = Arc::new(move |c: &mut C| f(c).into_status());
        self.edit(|r| {
            r.actions.insert(key, f);
        })
    }

    /// `task(NAME)`: a stateful action (LEAF-3). `make` builds one task
    /// object for each `task(NAME)` node when a tree is loaded, never while
    /// it ticks; the tree keeps it, as a compiled tree keeps its tasks.
    pub fn task<T: Task<C> + 'static>(
        self,
        name: &str,
        make: impl Fn() -> T + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        let make: TaskFactory<C> = Arc::new(move || Box::new(make()));
        self.edit(|r| {
            r.tasks.insert(key, make);
        })
    }

    /// `control(NAME) { .. }`: a control node of your own (CUSTOM-1),
    /// built once per node when a tree is loaded.
    pub fn control<T: Control<C> + 'static>(
        self,
        name: &str,
        make: impl Fn() -> T + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        let factory = CustomFactory {
            make: Arc::new(move || Box::new(AsControl(make())) as Box<dyn DynCustom<C>>),
            type_name: short_type_name::<T>(),
        };
        self.edit(|r| {
            r.controls.insert(key, factory);
        })
    }

    /// `decorator(NAME) { .. }`: a decorator of your own (CUSTOM-1), built
    /// once per node when a tree is loaded.
    pub fn decorator<T: Decorator<C> + 'static>(
        self,
        name: &str,
        make: impl Fn() -> T + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        let factory = CustomFactory {
            make: Arc::new(move || Box::new(AsDecorator(make())) as Box<dyn DynCustom<C>>),
            type_name: short_type_name::<T>(),
        };
        self.edit(|r| {
            r.decorators.insert(key, factory);
        })
    }

    /// The selector of `switch(NAME) { PATTERN => NODE .. }` (SW-1).
    ///
    /// An interpreter cannot match Rust patterns, so the selector does the
    /// matching: it returns the text of the pattern that matched, and the
    /// switch runs the first arm whose pattern is that text (compared as
    /// [`leaf_key`] writes both, so `"Mode::Idle"` picks `Mode :: Idle =>`).
    /// Failing that it runs its `_` arm, if it has one; with no arm to run
    /// it halts the arm that was running and fails.
    ///
    /// What a pattern binds is not seen by the arm's leaves, which are
    /// closures over the context: they read what they need from it.
    pub fn switch(
        self,
        name: &str,
        select: impl Fn(&mut C) -> &'static str + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        self.edit(|r| {
            r.switches.insert(key, Selector::Key(Arc::new(select)));
        })
    }

    /// A switch selector that returns the position of the arm to run (0 for
    /// the first); a position past the last arm runs no arm (not even `_`,
    /// which has a position of its own), which fails as
    /// [`switch`](Self::switch) says.
    pub fn switch_index(
        self,
        name: &str,
        select: impl Fn(&mut C) -> usize + Send + Sync + 'static,
    ) -> Self {
        let key = leaf_key(name);
        self.edit(|r| {
            r.switches.insert(key, Selector::Index(Arc::new(select)));
        })
    }

    /// The time `delay`, `timeout` and `sleep` read (DIV-4): loading a tree
    /// that has one of them fails without a clock.
    pub fn clock(self, now: impl Fn(&C) -> Duration + Send + Sync + 'static) -> Self {
        self.edit(|r| r.clock = Some(Arc::new(now)))
    }

    /// The context's own [`Clock`], as compiled trees read it.
    pub fn with_clock(self) -> Self
    where
        C: Clock,
    {
        self.clock(|c: &C| c.now())
    }

    /// The place of `subtree(Name, NAME)`: the subtree runs on the part of
    /// the context `project` returns, with the leaves of `registry` (SUB-1).
    ///
    /// ```
    /// use bt_dynamic::{DynTree, Registry};
    /// # use bt_runtime::Status;
    /// struct Robot { arm: Arm }
    /// struct Arm { gripped: bool }
    ///
    /// let arm = Registry::<Arm>::new().action("arm.grip()", |a: &mut Arm| a.gripped = true);
    /// let robot = Registry::<Robot>::new().place("r.arm", |r: &mut Robot| &mut r.arm, arm);
    /// let mut tree = DynTree::load(
    ///     "tree Main(r: Robot) { subtree(Grip, r.arm) }
    ///      tree Grip(arm: Arm) { action(arm.grip()) }",
    ///     &robot,
    /// )?;
    /// let mut r = Robot { arm: Arm { gripped: false } };
    /// assert_eq!(tree.tick(&mut r), Status::Success);
    /// assert!(r.arm.gripped);
    /// # Ok::<(), bt_dynamic::LoadError>(())
    /// ```
    pub fn place<P: ?Sized + 'static>(
        self,
        name: &str,
        project: impl Fn(&mut C) -> &mut P + Send + Sync + 'static,
        registry: Registry<P>,
    ) -> Self {
        let key = leaf_key(name);
        let entry: Arc<dyn PlaceLoader<C>> = Arc::new(PlaceEntry {
            project: Arc::new(project),
            registry,
        });
        self.edit(|r| {
            r.places.insert(key, entry);
        })
    }

    /// Every entry of `other` added to this registry, replacing those of
    /// the same name, and its clock where this one has none: how a tree's
    /// `registry()` takes in its subtrees'.
    pub fn merge(self, other: Registry<C>) -> Self {
        self.edit(|r| {
            let o = &other.inner;
            r.conditions
                .extend(o.conditions.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.actions
                .extend(o.actions.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.tasks
                .extend(o.tasks.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.controls
                .extend(o.controls.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.decorators
                .extend(o.decorators.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.switches
                .extend(o.switches.iter().map(|(k, v)| (k.clone(), v.clone())));
            r.places
                .extend(o.places.iter().map(|(k, v)| (k.clone(), v.clone())));
            if r.clock.is_none() {
                r.clock.clone_from(&o.clock);
            }
        })
    }

    /// Whether `name` is registered as a condition, an action, a task, a
    /// custom node, a switch selector or a place.
    pub fn contains(&self, name: &str) -> bool {
        let key = leaf_key(name);
        Entry::ALL
            .iter()
            .any(|&e| self.inner.names(e).contains(&key.as_str()))
    }
}

/// The last segment of a type's path, without generic arguments: what a
/// custom node's metadata shows (`RoundRobin`).
fn short_type_name<T: ?Sized>() -> String {
    let full = std::any::type_name::<T>();
    let path = full.split('<').next().unwrap_or(full);
    path.rsplit("::").next().unwrap_or(path).to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_keys() {
        let r = Registry::<u32>::new()
            .action("s . run (\"a\")", |_: &mut u32| ())
            .condition("x>3", |x: &u32| *x > 3);
        assert!(r.contains("s.run(\"a\")"));
        assert!(r.contains("x > 3"));
        assert!(!r.contains("x > 4"));
        assert_eq!(short_type_name::<Vec<u8>>(), "Vec");
    }

    #[test]
    fn a_shared_registry_is_copied_on_write() {
        let a = Registry::<u32>::new().action("a", |_: &mut u32| ());
        let b = a.clone().action("b", |_: &mut u32| ());
        assert!(a.contains("a") && !a.contains("b"));
        assert!(b.contains("a") && b.contains("b"));
    }
}
