#!/usr/bin/env bash
# Every XML file shipped under projects/ and packages/ validates against the schema of its root
# element with xmllint (independently of Kage's own loader).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
fail=0 count=0
while IFS= read -r file; do
    rootElement=$(xmllint --xpath 'name(/*)' "$file" 2>/dev/null)
    schema=$(grep -l "<xs:element name=\"$rootElement\"" "$root"/schemas/*.xsd | head -n 1)
    if [ -z "$schema" ]; then
        echo "$file: no schema declares <$rootElement>"
        fail=1
        continue
    fi
    xmllint --noout --nonet --schema "$schema" "$file" 2>&1 | grep -v ' validates$' && fail=1
    count=$((count + 1))
done < <(find "$root/projects" "$root/packages" -type f \( -name '*.kproject' -o -name '*.kpackage' -o -name '*.kscene' \
          -o -name '*.ktemplate' -o -name '*.ssmap' -o -name '*.kmaterial' -o -name '*.kinputmap' -o -name '*.kinput' \) | sort)
echo "xmllint: $count shipped file(s) checked"
[ $count -gt 0 ] || fail=1
exit $fail
