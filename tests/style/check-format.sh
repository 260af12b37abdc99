#!/usr/bin/env bash
# Every C++ file under runtime/ editor/ tests/ packages/ follows the committed .clang-format.
#   check-format.sh [ROOT]    lists each file that is not formatted; exit 1 if any
set -uo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root" || exit 2
format=${CLANG_FORMAT:-clang-format}
command -v "$format" >/dev/null || { echo "style: $format not found"; exit 2; }
bad=()
while IFS= read -r -d '' file; do
    "$format" --dry-run -Werror "$file" >/dev/null 2>&1 || bad+=("$file")
done < <(find runtime editor tests packages -type f \( -name '*.h' -o -name '*.hpp' -o -name '*.cpp' -o -name '*.cc' \) \
             -not -path '*/fuzz-corpus/*' -not -path '*/corpus/*' -print0 2>/dev/null)
if [ ${#bad[@]} -gt 0 ]; then
    printf 'style: not clang-formatted (run clang-format -i): %s\n' "${bad[@]}"
    exit 1
fi
echo "style: every C++ file follows .clang-format"
