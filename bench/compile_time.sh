#!/usr/bin/env bash
# What the 1,015-node benchmark tree costs at compile time: lines of
# `btc expand` output per node, and the time rustc takes to build a crate
# holding only that tree (its context type, `bt_file!` and one function
# that ticks and halts it), in debug and in
# release, after the crate's dependencies are built. Each time is the best (in CPU seconds) of
# five builds after touching the crate's source, without incremental
# compilation (a touched file with the same text would otherwise reuse the
# previous build's work, which is not what a changed tree costs).
#   bash bench/compile_time.sh                   # as a new user's crate builds
#   bash bench/compile_time.sh --optimised-macro # with the macro itself optimised
#   bash bench/compile_time.sh --one-codegen-unit # the crate's release build in one
#                                                # codegen unit, so without ThinLTO
#   bash bench/compile_time.sh --setup           # only write the crate (in target/compile_time)
#                                                # (with either option above: that crate)
set -euo pipefail
optimised=false setup=false one_unit=false
for arg in "$@"; do
  case $arg in
    --optimised-macro) optimised=true ;;
    --one-codegen-unit) one_unit=true ;;
    --setup) setup=true ;;
    *) echo "compile_time.sh: unknown argument $arg" >&2; exit 1 ;;
  esac
done
cd "$(dirname "$0")/.."
root=$(pwd)
work=target/compile_time
mkdir -p "$work/src"
cp bench/trees/generated.bt "$work/generated.bt"
cat > "$work/Cargo.toml" <<TOML
[package]
name = "bt_compile_time"
version = "0.0.0"
edition = "2024"
publish = false

[dependencies]
bt = { package = "bt-compiled", path = "$root" }

[workspace]
TOML
if $optimised; then
  # Cargo builds proc macros unoptimised by default, in release builds too.
  printf '\n[profile.dev.build-override]\nopt-level = 3\n[profile.release.build-override]\nopt-level = 3\n' >> "$work/Cargo.toml"
fi
if $one_unit; then
  # rustc runs ThinLTO between a release build's codegen units, even when
  # the crate has only one; a single unit skips it.
  printf '\n[profile.release.package.bt_compile_time]\ncodegen-units = 1\n' >> "$work/Cargo.toml"
fi
{
  echo '//! Only the generated benchmark tree and its context.'
  sed -n '/^\/\/\/ The generated tree.s context/,/^bt::bt_file!/p' bench/src/generated.rs \
    | sed 's|bt::bt_file!("trees/generated.bt");|bt::bt_file!("generated.bt");|'
  # A caller, so that the tree's generic code is compiled in this crate.
  echo '/// One decision and a halt: what a game or robot calls.'
  echo 'pub fn decide(tree: &mut Generated, g: &mut Gen) -> bt::Status { let s = tree.tick(g); tree.halt(g); s }'
} > "$work/src/lib.rs"
# `--setup` only writes the crate, for `bench/compile_cost.sh`.
$setup && exit 0
cargo build -q --release -p bt-compiled-cli
lines=$(target/release/btc expand bench/trees/generated.bt | wc -l)
nodes=$(grep -cE '^\s*(sequence|fallback|reactive_sequence|reactive_fallback|sequence_with_memory|parallel|parallel_all|if_then_else|while_do_else|inverter|force_success|force_failure|retry|run_once|condition|action)\b' bench/trees/generated.bt)
best() { # profile flag... -> seconds
  local best=
  (cd "$work" && CARGO_INCREMENTAL=0 CARGO_TARGET_DIR=target cargo build -q "$@")
  for _ in 1 2 3 4 5; do
    touch "$work/src/lib.rs"
    local t
    # CPU seconds (user and system) of the build and its children: on a
    # shared machine they vary far less than the wall clock does.
    (cd "$work" && CARGO_INCREMENTAL=0 CARGO_TARGET_DIR=target \
      /usr/bin/time -f '%U %S' -o time.txt cargo build -q "$@")
    t=$(awk '{ printf "%.2f", $1 + $2 }' "$work/time.txt")
    if [ -z "$best" ] || awk -v t="$t" -v b="$best" 'BEGIN { exit !(t < b) }'; then best=$t; fi
  done
  echo "$best"
}
debug=$(best)
release=$(best --release)
awk -v l="$lines" -v n="$nodes" 'BEGIN { printf "btc expand: %d lines for %d nodes, %.1f lines per node\n", l, n, l / n }'
echo "build of a crate holding only that tree (CPU seconds): debug ${debug} s, release ${release} s"
