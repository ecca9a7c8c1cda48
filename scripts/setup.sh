# Shared by scripts/serve and scripts/test: installs what Reach needs on a Debian machine, each
# piece only when it is missing, and builds the web page. Source it; do not run it.
#
# Everything comes from Debian's packages, crates.io and the npm registry; nothing is fetched
# at run time or at test time.

set -euo pipefail

REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"

say() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }
fail() {
  printf '\033[1;31mFAILED: %s\033[0m\n' "$*" >&2
  exit 1
}

# Runs a command as root: directly when we are root, else through sudo.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo >/dev/null; then
    sudo "$@"
  else
    fail "installing system packages needs root or sudo: $*"
  fi
}

APT_UPDATED=0
# apt_install PACKAGE... : installs the Debian packages that are not installed yet.
apt_install() {
  local missing=()
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed' ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing Debian packages: ${missing[*]}"
  if [ "$APT_UPDATED" -eq 0 ]; then
    as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    APT_UPDATED=1
  fi
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

ensure_rust() {
  if ! command -v cargo >/dev/null && [ -f "$HOME/.cargo/env" ]; then
    # shellcheck disable=SC1091
    . "$HOME/.cargo/env"
  fi
  if ! command -v cargo >/dev/null; then
    apt_install curl ca-certificates build-essential
    say "installing Rust with rustup"
    curl --proto '=https' --tlsv1.2 -sSf https://sh.rustup.rs | sh -s -- -y --profile minimal ||
      fail "Rust is not installed and rustup could not be fetched; install it from https://rustup.rs"
    # shellcheck disable=SC1091
    . "$HOME/.cargo/env"
  fi
  local installed
  installed="$(rustup component list --installed 2>/dev/null || true)"
  for component in rustfmt clippy; do
    grep -q "^$component" <<<"$installed" || rustup component add "$component"
  done
  rustup target list --installed | grep -q '^wasm32-unknown-unknown$' ||
    rustup target add wasm32-unknown-unknown
}

# The wasm-bindgen version that Cargo.lock pins: the CLI must match it exactly.
wasm_bindgen_version() {
  awk '/^name = "wasm-bindgen"$/ { getline; gsub(/[^0-9.]/, ""); print; exit }' Cargo.lock
}

ensure_wasm_tools() {
  ensure_rust
  apt_install pkg-config libssl-dev
  if ! command -v wasm-pack >/dev/null; then
    say "installing wasm-pack (about 2 minutes)"
    cargo install wasm-pack --locked
  fi
  local wanted
  wanted="$(wasm_bindgen_version)"
  [ -n "$wanted" ] || fail "Cargo.lock names no wasm-bindgen version"
  if [ "$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $wanted" ]; then
    say "installing wasm-bindgen-cli $wanted (about 4 minutes)"
    # Not --locked: a dependency version it locks is missing from the registry (docs/toolchain.md).
    cargo install wasm-bindgen-cli --version "=$wanted" --force
  fi
}

ensure_browser() {
  apt_install chromium chromium-driver
}

# Firefox ESR, and Xvfb to run it headed (headless Firefox has no WebGL); Mesa gives it GL.
# Playwright drives it through the WebDriver BiDi server built into Firefox: no geckodriver.
ensure_firefox() {
  apt_install firefox-esr xvfb libgl1-mesa-dri
}

ensure_node() {
  command -v node >/dev/null && command -v npm >/dev/null || apt_install nodejs npm
}

# The size of FILE compressed with gzip -9, in bytes.
gzipped_size() {
  gzip -9 -c "$1" | wc -c
}

# The build tools: the npm packages of tools/package.json (binaryen's wasm-opt and terser,
# pinned), installed once from the lock file, and Debian's zopfli, a gzip compressor that packs
# tighter than gzip -9 (the files it writes are ordinary gzip).
ensure_build_tools() {
  ensure_node
  apt_install zopfli
  if [ ! -x tools/node_modules/.bin/wasm-opt ]; then
    say "installing the build tools' npm packages (binaryen)"
    npm ci --prefix tools --no-audit --no-fund --silent
  fi
}

# Builds the release page into dist/: index.html, bench.html, web/ and pkg/, with relative
# paths only, so the folder can be uploaded to any static web host as it is. The wasm is
# built for size (opt-level "z", one codegen unit, no debug info), then wasm-opt -Oz shrinks it
# further and terser minifies wasm-bindgen's JavaScript; every .wasm, .js, .css and .html also
# gets a gzip-compressed copy beside it (FILE.gz, by zopfli) for servers that send precompressed
# files (scripts/serve does). README.md's "Download size" gives what each step measured.
build_site() {
  ensure_wasm_tools
  ensure_build_tools
  say "building the release wasm bundle"
  rm -rf dist
  # The crates' source paths in the panic messages, from the crate's name on rather than from
  # the registry's folder on this machine: 171 of them, 0.6 kB as sent. Fetched first, so that
  # on a fresh machine the folder is there to name.
  cargo fetch --locked --quiet
  local registry="${CARGO_HOME:-$HOME/.cargo}/registry/src"
  local remap
  remap=$(for index in "$registry"/*/; do printf '"--remap-path-prefix=%s=",' "$index"; done)
  wasm-pack --quiet build --release --target web --no-typescript --no-pack --out-dir dist/pkg \
    -- --no-default-features --features render \
    --config 'profile.release.opt-level="z"' --config "build.rustflags=[${remap%,}]" >/dev/null
  rm -f dist/pkg/.gitignore
  say "optimising the wasm for size (wasm-opt -Oz): $(gzipped_size dist/pkg/reach_bg.wasm) bytes gzipped before"
  # --low-memory-unused: Rust's wasm places no data in the first kilobyte (the stack sits below
  # 1 MiB and grows down toward it, the data above), so loads and stores may fold their offsets.
  # --gufa-optimizing: Binaryen's whole-program flow analysis, about 1.3 kB less as sent for a
  # tenth more time in wasm-opt (the page's 1 MB budget: README, "Page size and speed").
  # --strip-producers --strip-target-features: the two custom sections only tools read
  # (which compiler built it, which features it uses: the flags here say), 0.2 kB as sent.
  tools/node_modules/.bin/wasm-opt -Oz --gufa-optimizing --converge --low-memory-unused \
    --strip-producers --strip-target-features --enable-bulk-memory \
    --enable-nontrapping-float-to-int --enable-sign-ext --enable-mutable-globals \
    --enable-reference-types --enable-multivalue \
    dist/pkg/reach_bg.wasm -o dist/pkg/reach_bg.wasm
  say "after wasm-opt: $(gzipped_size dist/pkg/reach_bg.wasm) bytes gzipped; minifying the JavaScript (terser)"
  tools/node_modules/.bin/terser dist/pkg/reach.js --module --compress --mangle -o dist/pkg/reach.js
  cp index.html bench.html dist/
  cp -r web dist/web
  # The page's own scripts, minified as the generated one is (their comments are for readers).
  for script in dist/web/*.js; do
    tools/node_modules/.bin/terser "$script" --module --compress --mangle -o "$script"
  done
  say "compressing the files the page loads (zopfli)"
  find dist -type f \( -name '*.wasm' -o -name '*.js' -o -name '*.css' -o -name '*.html' \) \
    -exec zopfli {} \;
  say "served: $(wc -c <dist/pkg/reach_bg.wasm.gz) bytes of wasm, gzip-compressed"
}
