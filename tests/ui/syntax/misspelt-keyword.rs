use bt::bt;

struct Agent;
impl Agent {
    fn go(&mut self) {}
}

bt! {
    tree Explorer(agent: Agent) {
        sequense {
            action(agent.go())
        }
    }
}

fn main() {
    // The tree still exists as a stub: no second error here.
    let mut tree = Explorer::new();
    tree.tick(&mut Agent);
}
