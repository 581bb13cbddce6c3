//! Generates the Rust for `trees/guard.bt` into `OUT_DIR`, as projects that
//! prefer generated code to a proc-macro do.

fn main() {
    let path = "trees/guard.bt";
    println!("cargo::rerun-if-changed={path}");
    let text = std::fs::read_to_string(path).expect("read the tree");
    let rust = match btc::expand(&text, path) {
        Ok(rust) => rust,
        Err(errors) => panic!("{errors}"),
    };
    let out = std::path::Path::new(&std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"))
        .join("trees.rs");
    std::fs::write(out, rust).expect("write the generated trees");
}
