use bt::bt;

struct Agent;
impl Agent {
    fn count(&mut self) -> i32 {
        3
    }
}

bt! {
    tree Counter(agent: Agent) {
        action(agent.count())
    }
}

fn main() {
    Counter::new().tick(&mut Agent);
}
