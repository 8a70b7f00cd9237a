#!/usr/bin/env bash
# cosine-astar task runner.
#
#   ./tasks.sh setup   install the toolchain pieces (idempotent, seconds when done)
#   ./tasks.sh build   setup + release wasm for the page in www/pkg/, the page's bundle in www/dist/
#   ./tasks.sh demo    build + open www/index.html   (demo --serve [PORT]: serve www/ over HTTP)
#   ./tasks.sh test    every check and test: fmt, clippy, the core without features, cargo test, rustdoc (-D warnings),
#                      wasm-pack test, build, tsc, JS/browser tests
#   ./tasks.sh bench   setup (+ valgrind), cargo bench, benches/whole_process.sh, then node benches/*.mjs
#
# Everything a fresh machine needs is installed by `setup`; CI (.ci/run) calls `./tasks.sh test`.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"

# --- PATH -------------------------------------------------------------------------------------
# cargo/rustup (rustup's env file), cargo-installed tools (wasm-pack, wasm-bindgen), and the npm
# tools in node_modules/.bin -- wasm-pack picks up binaryen's `wasm-opt` from PATH, because its
# own download of wasm-opt cannot work on these machines.
if [[ -f "${CARGO_HOME:-$HOME/.cargo}/env" ]]; then
  # shellcheck disable=SC1091
  . "${CARGO_HOME:-$HOME/.cargo}/env"
fi
export PATH="$ROOT/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

WASM_TARGET=wasm32-unknown-unknown
WASM_PACK_VERSION=0.15.1          # installed only when wasm-pack is absent
PKG_DIR=www/pkg                   # wasm-pack --out-dir (relative to the crate root)
CRATE_FILE=cosine_astar           # wasm-pack's output file stem for crate "cosine-astar"

log() { printf '%s\n' "$*"; }
die() { printf 'ERROR: %s\n' "$*" >&2; exit 1; }
have() { command -v "$1" >/dev/null 2>&1; }

# Run as root directly, otherwise through sudo when there is one.
as_root() {
  if [[ $(id -u) -eq 0 ]]; then "$@"
  elif have sudo; then sudo "$@"
  else die "need root for: $*"; fi
}

# Version of a package in Cargo.lock ("" when absent).
lock_version() {
  awk -v name="$1" '
    $0 == "name = \"" name "\"" { found = 1; next }
    found && /^version = / { gsub(/"/, "", $3); print $3; exit }
    /^\[\[package\]\]/ { found = 0 }
  ' Cargo.lock
}

# cargo_install CRATE VERSION [ARGS...]: install exactly that version. --locked first (the
# dependency versions the tool was released with); when the registry no longer serves one of
# them (seen for wasm-bindgen-cli 0.2.130: its locked webpki-roots 1.0.11 is not there), cargo
# fails within seconds and we resolve afresh.
cargo_install() {
  local crate="$1" version="$2"; shift 2
  cargo install "$crate" --version "=$version" --locked "$@" ||
    { log "setup: 'cargo install --locked $crate' failed, retrying without --locked"
      cargo install "$crate" --version "=$version" "$@"; }
}

# --- setup ------------------------------------------------------------------------------------
setup_item() { printf 'setup: %-28s %s\n' "$1" "$2"; }

setup_rust() {
  have cargo && have rustup || die "cargo/rustup not found (install Rust with rustup first)"
  if rustup target list --installed | grep -qx "$WASM_TARGET"; then
    setup_item "$WASM_TARGET target" "ok (present)"
  else
    rustup target add "$WASM_TARGET"
    setup_item "$WASM_TARGET target" "installed (rustup target add)"
  fi
  local comp missing=()
  for comp in rustfmt clippy; do
    if rustup component list --installed | grep -q "^${comp}\b"; then :; else missing+=("$comp"); fi
  done
  if ((${#missing[@]})); then
    rustup component add "${missing[@]}"
    setup_item "rustfmt, clippy" "installed (rustup component add ${missing[*]})"
  else
    setup_item "rustfmt, clippy" "ok (present)"
  fi
}

setup_wasm_pack() {
  if have wasm-pack; then
    setup_item "wasm-pack" "ok (present: $(wasm-pack --version 2>/dev/null))"
  else
    log "setup: installing wasm-pack $WASM_PACK_VERSION (cargo install), takes a few minutes..."
    cargo_install wasm-pack "$WASM_PACK_VERSION"
    setup_item "wasm-pack" "installed ($(wasm-pack --version))"
  fi
}

setup_wasm_bindgen() {
  local want have_v=""
  want="$(lock_version wasm-bindgen)"
  [[ -n $want ]] || die "wasm-bindgen not found in Cargo.lock"
  if have wasm-bindgen && have wasm-bindgen-test-runner; then
    have_v="$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')"
  fi
  if [[ $have_v == "$want" ]]; then
    setup_item "wasm-bindgen-cli $want" "ok (present)"
  else
    log "setup: installing wasm-bindgen-cli $want (Cargo.lock's wasm-bindgen; found '${have_v:-none}'), takes a few minutes..."
    cargo_install wasm-bindgen-cli "$want" --force
    have_v="$(wasm-bindgen --version | awk '{print $2}')"
    [[ $have_v == "$want" ]] || die "wasm-bindgen on PATH is '$have_v' after installing $want (PATH order?)"
    setup_item "wasm-bindgen-cli $want" "installed (cargo install wasm-bindgen-cli)"
  fi
}

setup_npm() {
  have node && have npm || die "node/npm not found"
  local stamp=node_modules/.cosine-astar-lock.sha256 sum
  sum="$(sha256sum package-lock.json | awk '{print $1}')"
  if [[ -d node_modules && -f $stamp && $(cat "$stamp") == "$sum" ]]; then
    setup_item "npm packages" "ok (present)"
  else
    npm ci --no-audit --no-fund --loglevel=error
    printf '%s\n' "$sum" >"$stamp"
    setup_item "npm packages" "installed (npm ci: $(node -p 'Object.keys(require("./package.json").devDependencies).join(", ")'))"
  fi
  [[ -x node_modules/.bin/wasm-opt ]] || die "node_modules/.bin/wasm-opt missing after npm ci (binaryen)"
}

setup_chromium() {
  if have chromium; then
    setup_item "chromium" "ok (present: $(command -v chromium))"
  else
    log "setup: installing Debian chromium (apt-get update + install)..."
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium
    have chromium || die "chromium still not on PATH after apt-get install"
    setup_item "chromium" "installed (apt-get install chromium)"
  fi
}

# valgrind: only `bench` needs it (instruction counts); a missing package is said, not fatal.
setup_valgrind() {
  if have valgrind; then
    setup_item "valgrind" "ok (present: $(command -v valgrind))"
  else
    log "bench: installing Debian valgrind for the instruction counts (apt-get install)..."
    # In a subshell: without root or sudo, as_root's die ends only the attempt.
    if (as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q valgrind) ||
      (as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q &&
        as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q valgrind); then
      setup_item "valgrind" "installed (apt-get install valgrind)"
    else
      log "bench: valgrind could not be installed; the instruction counts will be skipped"
    fi
  fi
}

cmd_setup() {
  setup_rust
  setup_wasm_pack
  setup_wasm_bindgen
  setup_npm
  setup_chromium
}

# --- build ------------------------------------------------------------------------------------
cmd_build() {
  cmd_setup
  local buildlog raw wasm b64js
  buildlog="$(mktemp)"
  log "build: wasm-pack build --release --target no-modules --out-dir $PKG_DIR"
  # wasm-pack reports on stderr; keep a copy to check that wasm-opt really ran.
  if ! wasm-pack build --release --target no-modules --out-dir "$PKG_DIR" 2>&1 | tee "$buildlog"; then
    rm -f "$buildlog"
    die "wasm-pack build failed"
  fi
  raw="$(cargo metadata --format-version 1 --no-deps | node -e \
    'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).target_directory))')"
  raw="$raw/$WASM_TARGET/release/$CRATE_FILE.wasm"
  wasm="$PKG_DIR/${CRATE_FILE}_bg.wasm"
  [[ -f $wasm ]] || die "$wasm was not produced"
  [[ -f $PKG_DIR/$CRATE_FILE.js && -f $PKG_DIR/$CRATE_FILE.d.ts ]] || die "$PKG_DIR/$CRATE_FILE.js / .d.ts missing"

  # wasm-opt must have run: wasm-pack says so, and the result is smaller than wasm-bindgen's own
  # output for the same rustc .wasm (regenerated here into a temp dir; it takes a moment).
  if ! grep -q 'Optimizing wasm binaries with `wasm-opt`' "$buildlog"; then
    rm -f "$buildlog"
    die "wasm-pack did not run wasm-opt (is node_modules/.bin/wasm-opt on PATH? run ./tasks.sh setup)"
  fi
  rm -f "$buildlog"
  local tmpd raw_size bg_size opt_size
  tmpd="$(mktemp -d)"
  wasm-bindgen --target no-modules --out-dir "$tmpd" "$raw"
  raw_size=$(stat -c %s "$raw")
  bg_size=$(stat -c %s "$tmpd/${CRATE_FILE}_bg.wasm")
  opt_size=$(stat -c %s "$wasm")
  rm -rf "$tmpd"
  ((opt_size < bg_size)) ||
    die "$wasm ($opt_size B) is not smaller than wasm-bindgen's unoptimised output ($bg_size B): wasm-opt did not take effect"

  # A classic script holding the wasm bytes, for pages opened from file:// (no fetch, no modules).
  b64js="$PKG_DIR/${CRATE_FILE}_wasm.js"
  node scripts/embed-wasm.mjs "$wasm" "$b64js"

  # The page's ES modules (www/src/) bundled into one classic script per page (www/dist/).
  node scripts/build-page.mjs

  log "build: wasm-opt ran ($(wasm-opt --version)): rustc $raw_size B -> wasm-bindgen $bg_size B -> wasm-opt $opt_size B"
  log "build: $wasm: $opt_size bytes"
  log "build: $b64js: $(stat -c %s "$b64js") bytes (base64 of the .wasm, global COSINE_ASTAR_WASM_BASE64)"
}

# --- demo -------------------------------------------------------------------------------------
cmd_demo() {
  local serve=0 port=8000
  if [[ ${1:-} == --serve ]]; then serve=1; port="${2:-8000}"; fi
  cmd_build
  local page="$ROOT/www/index.html"
  [[ -f $page ]] || die "www/index.html does not exist yet"
  if ((serve)); then
    log "demo: serving www/ at http://127.0.0.1:$port/ (Ctrl-C to stop)"
    cd www && exec python3 -m http.server "$port" --bind 127.0.0.1
  fi
  if [[ -n ${DISPLAY:-}${WAYLAND_DISPLAY:-} ]] && have xdg-open; then
    log "demo: opening file://$page"
    xdg-open "file://$page" >/dev/null 2>&1 &
  else
    log "demo: no display; open this in a browser:  file://$page"
    log "demo: or serve www/ over HTTP with:  ./tasks.sh demo --serve [PORT]   (http://127.0.0.1:8000/)"
  fi
}

# --- test -------------------------------------------------------------------------------------
STAGES=()
stage_summary() {
  local s
  log ""
  log "==== summary ===="
  for s in "${STAGES[@]}"; do log "$s"; done
}

# stage NAME CMD... : run one stage, stop everything at the first failure.
stage() {
  local name="$1"; shift
  local t0=$SECONDS rc
  log ""
  log "==== stage: $name: $* ===="
  # A subshell outside any `||`/`if` context, so that `set -e` still applies inside the stage.
  set +e
  (set -e; "$@")
  rc=$?
  set -e
  local dt=$((SECONDS - t0))
  if ((rc != 0)); then
    STAGES+=("$(printf 'FAIL  %-14s (%ss, exit %s)' "$name" "$dt" "$rc")")
    stage_summary
    log "FAILED: stage '$name' failed (exit $rc): $*"
    exit 1
  fi
  STAGES+=("$(printf 'ok    %-14s (%ss)' "$name" "$dt")")
}

js_tests() {
  local files=()
  if [[ -d tests/js ]]; then
    mapfile -t files < <(find tests/js -path tests/js/helpers -prune -o -type f \
      \( -name '*.test.mjs' -o -name '*.test.js' -o -name '*.test.cjs' \) -print | sort)
  fi
  if ((${#files[@]} == 0)); then
    log "js: no test files under tests/js/ (*.test.mjs), skipping"
    return 0
  fi
  node --test "${files[@]}"
}

# The planner core builds alone: without default features it pulls in neither the wasm stack
# nor the CLI's clap and libc, and every target that needs no feature compiles so.
check_features() {
  local tree bad
  tree="$(cargo tree -e normal --no-default-features --prefix none)"
  bad="$(grep -E '^(wasm-bindgen|js-sys|web-sys|serde-wasm-bindgen|tsify-next|clap|libc) ' <<<"$tree" || true)"
  if [[ -n $bad ]]; then
    log "cargo tree -e normal --no-default-features still has:"
    log "$bad"
    return 1
  fi
  log "features: the core alone depends on: $(awk '{print $1}' <<<"$tree" | sort -u | tr '\n' ' ')"
  cargo check --no-default-features --all-targets
}

cmd_test() {
  local t0=$SECONDS
  stage setup cmd_setup
  stage fmt cargo fmt --all -- --check
  stage clippy cargo clippy --all-targets -- -D warnings
  # The wasm32-only code of the façade (cfg(target_arch = "wasm32")) is linted only here.
  stage clippy-wasm cargo clippy --target "$WASM_TARGET" --lib --tests -- -D warnings
  stage features check_features
  stage cargo-test cargo test --all-targets
  stage doc-test cargo test --doc
  # Broken intra-doc links fail too (the API docs are part of what a newcomer reads).
  stage docs env RUSTDOCFLAGS="-D warnings" cargo doc --no-deps
  stage wasm-test wasm-pack test --node
  stage build cmd_build
  # The page's JavaScript, type-checked (JSDoc + checkJs) against wasm-bindgen's .d.ts.
  stage typecheck tsc -p www/tsconfig.json
  stage js-tests js_tests
  stage_summary
  log "all stages passed in $((SECONDS - t0))s"
}

# --- bench ------------------------------------------------------------------------------------
cmd_bench() {
  cmd_setup
  setup_valgrind
  cargo bench
  log "bench: benches/whole_process.sh (cosine-astar scen against the pathfinding crate, callgrind, growth)"
  bash benches/whole_process.sh
  local f benches=()
  shopt -s nullglob
  benches=(benches/*.mjs)
  shopt -u nullglob
  if ((${#benches[@]})); then
    cmd_build # JS benchmarks may load the wasm from www/pkg
    for f in "${benches[@]}"; do
      log "bench: node $f"
      node "$f"
    done
  else
    log "bench: no benches/*.mjs"
  fi
}

usage() {
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
}

case "${1:-}" in
  setup) cmd_setup ;;
  build) cmd_build ;;
  demo) shift; cmd_demo "$@" ;;
  test) cmd_test ;;
  bench) cmd_bench ;;
  -h | --help | help | "") usage ;;
  *) usage >&2; die "unknown task: $1" ;;
esac
