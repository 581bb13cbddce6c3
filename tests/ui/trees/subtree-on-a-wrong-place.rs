use bt::bt;

struct Gripper;

impl Gripper {
    fn close(&mut self) {}
}

struct Wheels;

struct Agent {
    gripper: Gripper,
    wheels: Wheels,
}

bt! {
    tree Explorer(agent: Agent) {
        // The arm runs on the gripper, not on the wheels.
        subtree(Arm, agent.wheels)
    }
    tree Arm(arm: Gripper) {
        action(arm.close())
    }
}

fn main() {
    let mut agent = Agent { gripper: Gripper, wheels: Wheels };
    let _ = &agent.gripper;
    Explorer::new().tick(&mut agent);
}
