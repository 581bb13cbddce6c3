use bt::bt;

struct Agent;
impl Agent {
    fn go(&mut self) {}
}

bt! {
    tree Explorer(agent: Agent) {
        inverter {
            action(agent.go())
            action(agent.go())
        }
    }
}

fn main() {}
