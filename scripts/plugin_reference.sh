#!/usr/bin/env bash
# Regenerates the "Command reference" of plugin/README.md from the plugin itself
# (`keyanim exec help` and `keyanim exec "help NAME"`), so the page cannot drift from the
# declarations. With --check, exits 1 (printing the diff) when the page is out of date
# instead of rewriting it: ctest `docs.plugin_reference` runs that.
#   scripts/plugin_reference.sh [--check] [KEYANIM]   (default KEYANIM: build/keyanim)
set -euo pipefail
cd "$(dirname "$0")/.."
CHECK=0
if [[ ${1:-} == --check ]]; then CHECK=1; shift; fi
KA=${1:-build/keyanim}
[[ -x $KA ]] || { echo "$0: $KA: no keyanim binary (build first)" >&2; exit 2; }
PAGE=plugin/README.md
MARK='### Scene commands'
grep -q "^$MARK\$" "$PAGE" || { echo "$0: $PAGE: no '$MARK' heading" >&2; exit 2; }

# "  NAME<2+ spaces>description" -> NAME (names may hold one space: "rig info").
mapfile -t NAMES < <("$KA" exec help | sed -n 's/^  \([^ ].*[^ ]\|[^ ]\)  .*/\1/p' | grep -v '^help$')
section() {  # section TITLE FILTER: FILTER is "ka" (scene) or "file"
  echo "$1"
  echo
  echo '```'
  local first=1 n
  for n in "${NAMES[@]}"; do
    if [[ $2 == ka && $n != ka* ]] || [[ $2 == file && $n == ka* ]]; then continue; fi
    ((first)) || echo
    first=0
    "$KA" exec "help $n" | sed -e 's/[[:space:]]*$//' -e '/^$/d'
  done
  echo '```'
}
new=$(mktemp)
trap 'rm -f "$new"' EXIT
{
  sed "/^$MARK\$/,\$d" "$PAGE"
  section "$MARK" ka
  echo
  section "### File commands (argv subcommands)" file
} >"$new"
if ((CHECK)); then
  if ! diff -u "$PAGE" "$new"; then
    echo "$PAGE: the command reference is out of date: run scripts/plugin_reference.sh" >&2
    exit 1
  fi
  echo "$PAGE: command reference matches the plugin (${#NAMES[@]} commands)"
else
  mv "$new" "$PAGE"
  trap - EXIT
  echo "rewrote the command reference of $PAGE (${#NAMES[@]} commands)"
fi
