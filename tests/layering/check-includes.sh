#!/usr/bin/env bash
# Enforces the include levels of tests/layering/levels.txt (which folder may include which) and
# tests/layering/third-party.txt (each third-party library wrapped by one folder).
#   check-includes.sh [ROOT]    ROOT defaults to the repository; a test passes a scratch tree
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=${1:-$(cd "$here/../.." && pwd)}
cd "$root" || exit 2
qtcore=/usr/include/x86_64-linux-gnu/qt5/QtCore
exec python3 - "$here/levels.txt" "$here/third-party.txt" "$qtcore" <<'PY'
import os, re, sys
levels_file, third_file, qtcore = sys.argv[1:4]

def rows(path):
    for n, line in enumerate(open(path), 1):
        line = line.split('#', 1)[0].strip() if not line.lstrip().startswith('#') else ''
        if line:
            yield n, line.split()

allowed = {}
for _, cols in rows(levels_file):
    allowed[cols[0]] = set(cols[1:])
third = []
for n, cols in rows(third_file):
    third.append((re.compile(cols[0]), set(cols[1:])))

def folder_of(path):
    parts = path.split('/')
    if parts[0] in ('runtime', 'editor') and len(parts) > 2:
        return '/'.join(parts[:2])
    return parts[0]

include = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
problems = []
def refuse(path, n, what):
    problems.append(f"{path}:{n}: {what}")

for top in ('runtime', 'editor', 'packages', 'tests'):
    for base, dirs, files in os.walk(top):
        dirs[:] = [d for d in dirs if d not in ('build',)]
        for name in files:
            if not name.endswith(('.h', '.hpp', '.cpp', '.cc')):
                continue
            path = os.path.join(base, name)
            folder = folder_of(path)
            if folder not in allowed:
                refuse(path, 1, f"folder {folder} has no row in tests/layering/levels.txt")
                continue
            may = allowed[folder]
            anything = '*' in may
            for n, line in enumerate(open(path, encoding='utf-8', errors='replace'), 1):
                m = include.match(line)
                if not m:
                    continue
                header = m.group(2)
                target = folder_of(header) if header.startswith(('runtime/', 'editor/')) else None
                if target is not None:
                    if target != folder and not anything and target not in may:
                        refuse(path, n, f"{folder} may not include {target} ({header})")
                    continue
                for pattern, owners in third:
                    if pattern.match(header) and folder not in owners and folder != 'tests':
                        refuse(path, n, f"{header} belongs to {' '.join(sorted(owners))} only")
                if anything:
                    continue
                if re.match(r'(vtk[A-Za-z0-9_]*\.h|QVTK)', header):
                    if 'vtk' not in may:
                        refuse(path, n, f"{folder} may not include VTK ({header})")
                elif re.match(r'(Q[A-Z][A-Za-z]*$|Qt[A-Za-z]+/)', header):
                    if 'qt' in may:
                        pass
                    elif 'qt-core' in may:
                        core = header[len('QtCore/'):] if header.startswith('QtCore/') else header
                        if not os.path.exists(os.path.join(qtcore, core)):
                            refuse(path, n, f"{folder} may use QtCore only, not {header}")
                    else:
                        refuse(path, n, f"{folder} may not include Qt ({header})")
                elif header.startswith('GLFW/') and 'glfw' not in may:
                    refuse(path, n, f"{folder} may not include GLFW ({header})")

# CMake links mirror the table: a folder's CMakeLists.txt links only Kage targets of folders its
# row allows (kage_core is runtime/core, kage_studio_model editor/model, kage is runtime/app, …).
def folder_of_target(name):
    if name == 'kage':
        return 'runtime/app'
    if name == 'kage-studio':
        return 'editor/app'
    if name.startswith('kage_studio_'):
        part = name[len('kage_studio_'):].split('_')[0]
        return 'editor/' + part
    if name.startswith('kage_module_'):
        return 'packages'
    return 'runtime/' + name[len('kage_'):]

for folder in sorted(allowed):
    cmake = os.path.join(folder, 'CMakeLists.txt')
    if not folder.startswith(('runtime/', 'editor/')) or not os.path.exists(cmake):
        continue
    text = re.sub(r'#[^\n]*', '', open(cmake).read())
    for call in re.finditer(r'(kage_library|target_link_libraries)\s*\(([^)]*)\)', text):
        words = call.group(2).split()
        own = words[0]
        for word in words[1:]:
            if not re.fullmatch(r'kage_[a-z_]+', word) or word in ('kage_fuzzers',):
                continue
            target = folder_of_target(word)
            if word == own or target == folder:
                continue
            if target not in allowed[folder] and '*' not in allowed[folder]:
                refuse(cmake, 1, f"{own} links {word} ({target}), which {folder} may not use")

for p in problems:
    print("layering: " + p)
if problems:
    sys.exit(1)
print("layering: every include follows tests/layering/levels.txt")
PY
