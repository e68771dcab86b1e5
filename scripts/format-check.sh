#!/usr/bin/env bash
# Checks that every tracked C++ file is formatted as .clang-format says (clang-format 14, the
# Debian 12 package); prints what differs and fails otherwise. To format: the same list of files
# through `clang-format-14 -i`.
set -euo pipefail
cd "$(dirname "$0")/.."
format="$(command -v clang-format-14 || command -v clang-format)"
git ls-files -z '*.cpp' '*.hpp' '*.h' | xargs -0 "$format" --dry-run -Werror
echo "format-check: $(git ls-files '*.cpp' '*.hpp' '*.h' | wc -l) files formatted"
