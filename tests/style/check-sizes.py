#!/usr/bin/env python3
"""The product's files stay readable: no source file over 1,000 lines under runtime/ or editor/
and no function over 200 lines anywhere under runtime/, editor/ or packages/ (tests may hold
long tables of cases, not long functions either: they are checked too).

usage: check-sizes.py [ROOT]

Function bodies are found by braces: a '{' whose statement text (since the last ';', '{' or
'}') contains a ')' and does not start a namespace, class, struct, union, enum or an initialiser
opens a function; nested braces (blocks, lambdas) belong to it.
"""
import os
import re
import sys

MAX_FILE = 1000
MAX_FUNCTION = 200

root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', '..')
os.chdir(root)

STRIP = re.compile(r'//[^\n]*|/\*.*?\*/|R"(?P<d>[^(\s]*)\(.*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'',
                   re.S)


def blank(match):
    return re.sub(r'[^\n]', ' ', match.group(0))


def functions(text):
    """Yields (first line, line count, signature) of every function body in C++ text."""
    text = STRIP.sub(blank, text)
    text = re.sub(r'^[ \t]*#[^\n]*', blank_line, text, flags=re.M)
    stack = []  # per open brace: 'scope' (namespace/class), 'function', or 'block'
    statement_start = 0
    function_start = None
    line = 1
    for i, ch in enumerate(text):
        if ch == '\n':
            line += 1
        elif ch == '{':
            statement = text[statement_start:i]
            inside_function = 'function' in stack
            kind = 'block'
            if not inside_function:
                head = statement.strip()
                if re.match(r'(template\s*<.*>\s*)?(namespace|extern\s+""|class|struct|union|enum)\b',
                            head, re.S) and not re.search(r'\)\s*(const\s*)?$', head):
                    kind = 'scope'
                elif ')' in head and not re.search(r'=\s*$', head) and not head.endswith(']'):
                    kind = 'function'
                    function_start = (line, head.split('\n')[-1].strip() or head.strip())
                    start_line = line - head.count('\n')
                    function_start = (start_line, function_start[1])
            stack.append(kind)
            statement_start = i + 1
        elif ch == '}':
            kind = stack.pop() if stack else 'block'
            if kind == 'function' and 'function' not in stack and function_start:
                first, signature = function_start
                yield first, line - first + 1, signature
                function_start = None
            statement_start = i + 1
        elif ch == ';':
            statement_start = i + 1


def blank_line(match):
    return ' ' * len(match.group(0))


problems = []
for top in ('runtime', 'editor', 'packages', 'tests'):
    for base, dirs, files in os.walk(top):
        for name in sorted(files):
            if not name.endswith(('.h', '.hpp', '.cpp', '.cc')):
                continue
            path = os.path.join(base, name)
            text = open(path, encoding='utf-8', errors='replace').read()
            lines = text.count('\n') + (0 if text.endswith('\n') else 1)
            if top in ('runtime', 'editor') and lines > MAX_FILE:
                problems.append(f"{path}: {lines} lines (at most {MAX_FILE}: split it along its seams)")
            for first, count, signature in functions(text):
                if count > MAX_FUNCTION:
                    problems.append(f"{path}:{first}: a function of {count} lines (at most "
                                    f"{MAX_FUNCTION}): {signature[:70]}")
for p in problems:
    print('style: ' + p)
if problems:
    sys.exit(1)
print(f'style: no file over {MAX_FILE} lines, no function over {MAX_FUNCTION}')
