use bt::bt;

struct Agent {
    teammate_nearby: bool,
}

bt! {
    tree Check(agent: Agent) {
        condition(agent.teammate_near)
    }
}

fn main() {
    Check::new().tick(&mut Agent { teammate_nearby: true });
}
