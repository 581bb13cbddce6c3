use bt::bt;

struct Agent {
    fuel: u32,
}

bt! {
    tree Check(agent: Agent) {
        condition(agent.fuel)
    }
}

fn main() {
    Check::new().tick(&mut Agent { fuel: 1 });
}
