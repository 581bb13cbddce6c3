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

struct Gripper;

impl Gripper {
    fn close(&mut self) {}
}

bt! {
    tree Explorer(agent: Agent) {
        subtree(Arm)
    }
    tree Arm(arm: Gripper) {
        action(arm.close())
    }
}

fn main() {
    let mut agent = Agent { ready: true, fuel: 3 };
    let _ = agent.fuel;
    Explorer::new().tick(&mut agent);
}
