# Shared by the packaging tests: failing with a message, and running a command as a user of an installed
# polywall would, from an empty folder with a bare environment (no build or source folder on any path).

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# user_env ROOT_PREFIX CMD...: runs CMD in a fresh empty folder with PATH and PYTHONPATH of the prefix only.
user_env() {
  local prefix=$1
  shift
  local home
  home=$(mktemp -d "$WORK/home.XXXX")
  (cd "$home" && env -i HOME="$home" LANG=C.UTF-8 PATH="$prefix/bin:/usr/bin:/bin" \
    PYTHONPATH="$prefix/lib/python3/dist-packages" PYTHONDONTWRITEBYTECODE=1 "$@")
}

# no_tree_paths FILE...: the files name neither the source nor the build tree (no path compiled in).
no_tree_paths() {
  local f
  for f in "$@"; do
    if grep -a -q -F -e "$SOURCE_DIR/" -e "$BUILD_DIR/" "$f"; then
      fail "$f names the source or build tree:" \
        "$(grep -a -o -F -e "$SOURCE_DIR/" -e "$BUILD_DIR/" "$f" | head -3)"
    fi
  done
}
