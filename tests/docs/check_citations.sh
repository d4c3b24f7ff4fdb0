#!/usr/bin/env bash
# Every citation of a project document in the tree resolves (test docs_citations, tests/docs/CMakeLists.txt).
#
# A citation is any path ending in .md in a text file of the tree (code, CMake, scripts, scenes, documents),
# optionally with a Markdown anchor: docs/physics.md or docs/physics.md#wall-forces. It resolves when the file
# exists relative to the repository root or to the citing file's folder, and its anchor (if any) is the GitHub
# anchor of one of the cited file's headings (lower case, punctuation dropped, spaces as '-'; keep cited
# headings ASCII). In Markdown files a link to an anchor of the same file, ](#anchor), is checked too, and in
# docs/ every source path named in a code span must exist.
# Skipped: build folders (build*/), out/, .git, binary files, URLs.
#
# Usage: check_citations.sh SOURCE_DIR. Exit 0 when every citation resolves, 1 otherwise (each failure named as
# file:line).
set -uo pipefail

root=${1:?usage: check_citations.sh SOURCE_DIR}
cd "$root" || exit 2

# Documents another change generates into the tree; until they land a citation of them is allowed to be
# missing (once a file exists it is checked like any other). Remove an entry when its file is committed.
pending=()

# GitHub anchors of a Markdown file's headings, one per line.
anchors_of() {
  sed -n 's/^#\{1,6\}[[:space:]]\{1,\}//p' "$1" | sed 's/[[:space:]]*#*[[:space:]]*$//' |
    tr '[:upper:]' '[:lower:]' | LC_ALL=C sed 's/[^a-z0-9 _-]//g; s/ /-/g'
}

declare -A anchor_cache  # file -> its anchors, newline-separated
has_anchor() {           # FILE ANCHOR
  [[ -v anchor_cache[$1] ]] || anchor_cache[$1]=$'\n'$(anchors_of "$1")$'\n'
  [[ ${anchor_cache[$1]} == *$'\n'"$2"$'\n'* ]]
}

is_pending() {
  local p
  for p in "${pending[@]}"; do [[ $1 == "$p" ]] && return 0; done
  return 1
}

failures=0
checked=0
fail() {
  echo "$1"
  failures=$((failures + 1))
}

# file:line:token for every .md path (with its anchor) in every text file.
path_pattern='(?<![A-Za-z0-9_./:-])[A-Za-z0-9_./-]*[A-Za-z0-9_]\.md(?![A-Za-z0-9_])(#[A-Za-z0-9_-]+)?'
while IFS=: read -r file line token; do
  file=${file#./}
  [[ $token == //* ]] && continue  # part of a URL
  checked=$((checked + 1))
  path=${token%%#*}
  anchor=
  [[ $token == *#* ]] && anchor=${token#*#}
  dir=$(dirname "$file")
  target=
  if [[ -f $path ]]; then
    target=$path
  elif [[ -f $dir/$path ]]; then
    target=$dir/$path
  fi
  if [[ -z $target ]]; then
    is_pending "$path" || is_pending "$dir/$path" || is_pending "$(realpath -m --relative-to=. "$dir/$path")" ||
      fail "$file:$line: cites $token: no such file (relative to the repository root or to $dir/)"
    continue
  fi
  if [[ -n $anchor ]] && ! has_anchor "$target" "$anchor"; then
    fail "$file:$line: cites $token: $target has no heading with the anchor #$anchor"
  fi
done < <(grep -rIonP "$path_pattern" --exclude-dir=.git --exclude-dir='build*' --exclude-dir=out .)

# Same-file anchors in Markdown links.
while IFS=: read -r file line anchor; do
  file=${file#./}
  checked=$((checked + 1))
  has_anchor "$file" "$anchor" || fail "$file:$line: links to #$anchor: no such heading in $file"
done < <(grep -rIonP '\]\(#\K[A-Za-z0-9_-]+(?=\))' --include='*.md' --exclude-dir=.git --exclude-dir='build*' \
  --exclude-dir=out .)

# Source paths the documents name in code spans (`tests/hydro/test_nomoto.cpp`) exist, relative to the root.
while IFS=: read -r file line path; do
  checked=$((checked + 1))
  [[ -e $path ]] || fail "$file:$line: names $path: no such file"
done < <(grep -onP '`\K[A-Za-z0-9_.-]+/[A-Za-z0-9_./-]+\.(cpp|hpp|csv|sh|yaml|txt|cmake)(?=`)' docs/*.md)

if ((failures > 0)); then
  echo "docs_citations: $failures of $checked citations do not resolve"
  exit 1
fi
echo "docs_citations: all $checked citations resolve"
