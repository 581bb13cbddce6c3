use bt::{Status, bt};

struct Agent {
    ready: bool,
}

impl Agent {
    fn go(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    pub(crate) tree Explorer(agent: Agent) {
        sequence {
            condition(agent.ready)
            + action(agent.go())
        }
    }
}

fn main() {
    // The grammar could not read the tree, but its header gives it a stub:
    // the only error is the `+`.
    let mut agent = Agent { ready: true };
    Explorer::new().tick(&mut agent);
    Explorer::default().halt(&mut agent);
}
