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
    tree Explorer(agent: Agent) {
        #[on_halt(agent.go())]
        action(agent.go())
    }
}

fn main() {
    let mut agent = Agent { ready: true, fuel: 3 };
    let _ = agent.fuel;
    Explorer::new().tick(&mut agent);
}
