use bt::bt;

struct Agent;
impl Agent {
    fn go(&mut self) {}
}

bt! {
    tree Explorer(agent: Agent) {
        sequence {
            action(agent.go())
    }
}

fn main() {}
