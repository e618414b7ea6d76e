#!/usr/bin/env bash
# The documentation stays honest, cheaply: every relative link in README.md and docs/*.md points to a file that
# exists (and, with a #anchor, to one of its headings or <a id> anchors), every repository path a page names in backquotes exists,
# README.md stays a front page (at most 300 lines) and shows docs/example_plan.cpp verbatim (the test
# readme_example_plan compiles and runs that file). Usage: check_docs.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/../..}"
export LC_ALL=C  # byte-wise: the anchors below are checked for headings written in ASCII
status=0
fail() {
  echo "docs: $*" >&2
  status=1
}

# A page without its fenced code blocks and inline code: what a reader sees as prose and tables.
prose() { awk '/^ *```/ { fence = !fence; next } !fence' "$1" | sed 's/``*[^`]*``*//g'; }

# GitHub's anchor of a heading: lower case, punctuation dropped, each space a dash; and every <a id="..."> (the
# rows of docs/benchmarks.md).
anchors() {
  awk '/^ *```/ { fence = !fence; next } !fence && /^#+ /' "$1" |
    sed -e 's/^#* *//' -e 's/`//g' | tr 'A-Z' 'a-z' | sed -e 's/[^a-z0-9 _-]//g' -e 's/ /-/g'
  prose "$1" | grep -o '<a id="[^"]*">' | sed -e 's/^<a id="//' -e 's/">$//' || true
}

lines=$(wc -l < README.md)
[ "$lines" -le 300 ] || fail "README.md has $lines lines: at most 300 (it is the front page; reference goes to docs/)"

example=$(cat docs/example_plan.cpp)
readme=$(cat README.md)
[[ "$readme" == *"$example"* ]] || fail "README.md does not show docs/example_plan.cpp verbatim"

for page in README.md docs/*.md; do
  folder=$(dirname "$page")
  # Links and images: ](target), the target up to the closing parenthesis.
  while IFS= read -r target; do
    case "$target" in http://* | https://* | mailto:*) continue ;; esac
    file=${target%%#*}
    anchor=${target#"$file"}
    anchor=${anchor#\#}
    [ -n "$file" ] && path="$folder/$file" || path="$page"
    if [ ! -e "$path" ]; then
      fail "$page links to '$target': $path does not exist"
    elif [ -n "$anchor" ] && ! anchors "$path" | grep -qxF -- "$anchor"; then
      fail "$page links to '$target': $path has no heading with that anchor"
    fi
  done < <(prose "$page" | grep -o '](\([^)]*\))' | sed -e 's/^](//' -e 's/)$//' || true)

  # Repository paths in backquotes (outside code blocks): `tests/cli/test_cli_errors.cpp`, `flexarm/planner.hpp`.
  while IFS= read -r name; do
    case "$name" in
      *'<'* | *'>'* | *'*'* | *…* | *' '*) continue ;;  # a pattern, not a path
      flexarm/*.hpp) [ -e "include/$name" ] || fail "$page names header '$name': include/$name does not exist" ;;
      include/* | src/* | tests/* | bench/* | fuzz/* | data/* | docs/* | scripts/* | cmake/* | .ci/* | .clang-tidy | \
        CMakeLists.txt | CMakePresets.json)
        [ -e "$name" ] || fail "$page names '$name', which does not exist" ;;
    esac
  done < <(awk '/^ *```/ { fence = !fence; next } !fence' "$page" | grep -o '`[^`]*`' | tr -d '`' || true)
done

[ "$status" -eq 0 ] && echo "docs: README.md ($lines lines) and $(ls docs/*.md | wc -l) pages in docs/ check out"
exit "$status"
