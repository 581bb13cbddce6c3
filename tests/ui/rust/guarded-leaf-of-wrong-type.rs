//! A guarded leaf's body is evaluated apart from its events, and the
//! registry has another copy of it: a wrong type in it is still one error
//! each.
use bt::bt;

struct Agent {
    ready: bool,
    fuel: u32,
}

impl Agent {
    fn count(&mut self) -> i32 {
        1
    }
}

bt! {
    tree Explorer(agent: Agent) {
        sequence {
            #[skip_if(!agent.ready)]
            condition(agent.fuel)
            #[skip_if(!agent.ready)]
            action(agent.count())
        }
    }
}

fn main() {
    let mut agent = Agent { ready: true, fuel: 3 };
    Explorer::new().tick(&mut agent);
}
