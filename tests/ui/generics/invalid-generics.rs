use bt::bt;

bt! {
    tree Bad<B: >(b: B) where B: + {
        always_success
    }
}

fn main() {}
