//! Compile-fail tests: every mistake is reported at the user's own tokens.
//! Regenerate the `.stderr` files with `TRYBUILD=overwrite cargo test --test ui`
//! and read the diff.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/syntax/*.rs");
    t.compile_fail("tests/ui/nodes/*.rs");
    t.compile_fail("tests/ui/files/*.rs");
    t.compile_fail("tests/ui/trees/*.rs");
    t.compile_fail("tests/ui/generics/*.rs");
    t.compile_fail("tests/ui/cascade/*.rs");
    t.compile_fail("tests/ui/rust/*.rs");
    t.compile_fail("tests/ui/lints/*.rs");
    t.pass("tests/ui/pass/*.rs");
}
