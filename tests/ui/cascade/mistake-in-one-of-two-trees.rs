use bt::{Status, bt};

struct Agent {
    ready: bool,
    fuel: u32,
}

impl Agent {
    fn go(&mut self) -> Status {
        Status::Running
    }
}

bt! {
    tree Scout(agent: Agent) {
        action(agent.go())
    }
    tree Explorer(agent: Agent) {
        reactive_sequense {
            subtree(Scout)
        }
    }
}

fn main() {
    let mut agent = Agent { ready: true, fuel: 3 };
    let _ = (agent.ready, agent.fuel);
    Scout::new().tick(&mut agent);
    Explorer::new().tick(&mut agent);
    Explorer::default().halt(&mut agent);
}
