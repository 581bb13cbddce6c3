#!/usr/bin/env bash
# What the 1,015-node benchmark tree costs rustc, in instructions: the
# compile of the crate `bench/compile_time.sh` sets up (the tree, its
# context and one caller), run under callgrind. Unlike build times on a
# shared machine, which vary by a fifth and more from run to run, the count
# repeats to within a tenth of a percent, so it can tell a change of a few
# percent. The count includes the macro itself (built unoptimised, as cargo
# builds proc macros by default).
#   bash bench/compile_cost.sh            # front end only (--emit=metadata): the macro,
#                                         #   name resolution, type and borrow checking,
#                                         #   constant evaluation (about 1.5 minutes)
#   bash bench/compile_cost.sh --debug    # the whole debug build, code generation too
#                                         #   (about 2.5 minutes)
#   bash bench/compile_cost.sh --release  # the whole release build (about 4 minutes)
#   bash bench/compile_cost.sh --optimised-macro  # with the macro built optimised, as a
#                                         #   project can ask (`build-override`); with
#                                         #   --debug or without
#   bash bench/compile_cost.sh --release --one-codegen-unit  # the release build in one
#                                         #   codegen unit (no ThinLTO), as a project
#                                         #   can ask for the crate holding its trees
#   bash bench/compile_cost.sh --release --phases  # and where rustc spends them (with
#                                         #   any of the above): the macro, type and
#                                         #   borrow checking, constant evaluation,
#                                         #   MIR and LLVM optimisation, ThinLTO,
#                                         #   machine code
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "compile_cost.sh needs valgrind" >&2; exit 1; }
emit=metadata setup=(--setup) profile=() what="front end" phases=false
for arg in "$@"; do
  case $arg in
    --debug) emit=link what="debug build" ;;
    --release) emit=link profile=(--release) what="release build" ;;
    --optimised-macro | --one-codegen-unit) setup+=("$arg") ;;
    --phases) phases=true ;;
    *) echo "compile_cost.sh: unknown argument $arg" >&2; exit 1 ;;
  esac
done
bash bench/compile_time.sh "${setup[@]}"
work=target/compile_time
crate=bt_compile_time # the package compile_time.sh writes
cd "$work"
CARGO_INCREMENTAL=0 CARGO_TARGET_DIR=target cargo build -q ${profile[@]+"${profile[@]}"}
touch src/lib.rs
# The crate's own rustc command, as cargo runs it.
cmd=$(CARGO_INCREMENTAL=0 CARGO_TARGET_DIR=target cargo build -v ${profile[@]+"${profile[@]}"} 2>&1 |
  sed -n "s/^ *Running \`\(.*--crate-name $crate.*\)\`\$/\1/p" | tail -1)
[ -n "$cmd" ] || { echo "compile_cost.sh: cargo did not rebuild the crate" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cmd=$(printf '%s' "$cmd" |
  sed "s/--emit=[^ ]*/--emit=$emit/; s/--error-format=json //; s/--json=[^ ]* //; s|--out-dir [^ ]*|--out-dir $out|")
# Cargo passes the manifest's folder in the environment: `bt_file!` reads it.
CARGO_MANIFEST_DIR=$(pwd) valgrind --tool=callgrind --cache-sim=no --trace-children=yes \
  --callgrind-out-file="$out/callgrind.%p" bash -c "$cmd" >/dev/null 2>"$out/valgrind.log" ||
  { tail -20 "$out/valgrind.log" >&2; exit 1; }
cat "$out"/callgrind.* | awk -v emit="$emit" -v what="$what" \
  '/^totals:/ { s += $2 } END { printf "rustc instructions, %s (--emit=%s): %.0f M\n", what, emit, s / 1e6 }'
if $phases; then
  # Each phase's instructions with all it calls, in rustc's own process (the
  # linker it starts has a file of its own), from the toolchain's function
  # names: "-" for a phase that did not run, or whose function a newer
  # toolchain renamed. rustc computes what a phase needs when it is first
  # asked for, so a phase can include work of a later one (type checking a
  # constant that borrow checking evaluates): the rows overlap and do not
  # add up to the total.
  command -v callgrind_annotate >/dev/null || { echo "--phases needs callgrind_annotate" >&2; exit 1; }
  rustc_file=$(grep -l -- "^cmd:.*--crate-name $crate" "$out"/callgrind.* | head -1 || true)
  [ -n "$rustc_file" ] || { echo "--phases: no callgrind file of rustc for $crate" >&2; exit 1; }
  # Its warnings (Perl's, on some toolchains' symbols) are shown only if it fails.
  callgrind_annotate --inclusive=yes --threshold=100 "$rustc_file" >"$out/annotated.txt" \
    2>"$out/annotate.log" || { cat "$out/annotate.log" >&2; exit 1; }
  grep -v "'2" "$out/annotated.txt" > "$out/inclusive.txt"
  while IFS='|' read -r name pattern; do
    n=$(grep -F -m1 "$pattern" "$out/inclusive.txt" | awk '{ gsub(",", "", $1); printf "%.0f M", $1 / 1e6 }' || true)
    printf '  %-44s %10s\n' "$name" "${n:--}"
  done <<'PHASES'
the macro (bt!, bt_file!)|BangProcMacro as rustc_expand::base::BangProcMacro>::expand
type checking|rustc_hir_typeck::typeck_with_inspect::{closure#0}
borrow checking|rustc_borrowck::mir_borrowck [
constant evaluation|eval_queries::eval_to_allocation_raw_provider
MIR optimisation|rustc_mir_transform::run_optimization_passes [
LLVM optimisation (ThinLTO's included)|rustc_codegen_llvm::back::write::llvm_optimize [
  of which ThinLTO|WriteBackendMethods>::optimize_thin
machine code|LLVMRustWriteOutputFile
PHASES
fi
