#!/usr/bin/env bash
# Configures and builds hdmm (Release, -O3) in build/: `scripts/build.sh` builds everything
# (library, CLI, Python package, tests, benchmarks); `scripts/build.sh TARGET...` only those
# targets and what they need (scripts/run-reference.sh builds hdmm_cli alone: the library and
# the CLI). Then makes `import hdmm` work for Debian's python3 (see below).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Debian's python3, the one its python3-numpy and pybind11 packages are for (another python3
# may come first on PATH).
python=/usr/bin/python3
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE="$python" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j"$(nproc)" "${targets[@]}"

# The package stays in build/python (a rebuild updates it); a .pth file in the site folder of
# Debian's python3 puts that folder on its path. Only a hdmm.pth that this script wrote (its
# first line) is replaced.
site=$("$python" -c 'import sysconfig; print(sysconfig.get_path("purelib"))')
# Debian's python3 lists this folder on its path; a fresh machine may not have made it yet.
[[ -d "$site" ]] || mkdir -p "$site" 2>/dev/null || true
pth="$site/hdmm.pth"
marker="# written by hdmm's scripts/build.sh: the Python package hdmm of this build"
if [[ -e "$pth" ]] && [[ "$(head -n 1 "$pth")" != "$marker" ]]; then
  echo "build.sh: $pth was not written by hdmm, left as it is (import hdmm: PYTHONPATH=$PWD/build/python)" >&2
elif [[ -d "$site" && -w "$site" ]]; then
  printf '%s\n%s\n' "$marker" "$PWD/build/python" >"$pth"
else
  echo "build.sh: cannot write $pth (import hdmm: PYTHONPATH=$PWD/build/python)" >&2
fi
