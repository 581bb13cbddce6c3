use bt::{Status, Task, bt};

struct Wait<B>(core::marker::PhantomData<B>);

impl<B> Wait<B> {
    fn new() -> Self {
        Wait(core::marker::PhantomData)
    }
}

impl<B> Task<B> for Wait<B> {
    fn on_start(&mut self, _: &mut B) -> Status {
        Status::Running
    }
    fn on_running(&mut self, _: &mut B) -> Status {
        Status::Success
    }
}

bt! {
    tree Outer<B>(b: B) {
        sequence {
            task(Wait::<B>::new())
            subtree(Inner<B>)
        }
    }
    // Inner's struct is generic over `B`, through its task.
    tree Inner<B>(b: B) {
        task(Wait::<B>::new())
    }
}

fn main() {}
