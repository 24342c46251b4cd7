# shellcheck shell=bash
# Shared by scripts/run_example.sh, scripts/run_tests.sh and .ci/run; source it, don't run it.

# ensure_packages PKG...: install the Debian packages of the list that are missing (as root, or
# through sudo), with one `apt-get update` first. Nothing is done when all are installed.
ensure_packages() {
  local missing=() pkg
  for pkg in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$pkg")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  echo "== installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "error: missing packages (${missing[*]}) and not root; install them, then rerun" >&2
      return 1
    fi
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
}

# python_with_numpy: print the path of the first python3 (on PATH, then Debian's /usr/bin) that
# imports numpy and pytest, or nothing; the Python module is built for that interpreter, so that
# one without them earlier on PATH (a virtual environment, pyenv) does not leave it out.
python_with_numpy() {
  local py
  for py in python3 /usr/bin/python3; do
    if command -v "$py" >/dev/null 2>&1 && "$py" -c 'import numpy, pytest' >/dev/null 2>&1; then
      command -v "$py"
      return 0
    fi
  done
}
