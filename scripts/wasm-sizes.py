#!/usr/bin/env python3
"""Where the bytes of a wasm module go: its sections, and its largest functions by body size
(names from the name section, grouped by crate). Usage: wasm-sizes.py module.wasm [top]"""
import sys, re, zlib
from collections import defaultdict


def leb(b, i):
    r = s = 0
    while True:
        x = b[i]; i += 1
        r |= (x & 0x7f) << s; s += 7
        if x < 0x80:
            return r, i


def group(name):
    """Which part of the program a function belongs to, from its demangled name."""
    n = re.sub(r'\[[0-9a-f]+\]', '', name).lstrip('<')
    if re.search(r'flt2dec|fmt::float|num::bignum|diy_float|dec2flt', n):
        return 'core: float formatting (error messages)'
    if re.search(r'fmt::|Formatter|Display|Debug', n):
        return 'core: other formatting'
    if 'slice::sort' in n:
        return 'core: sorting'
    if '::' not in n:
        return 'exports (the core inlined into them)' if n else '(unnamed)'
    crate = n.split('::')[0].split(' ')[0]
    if crate == 'alloc' or crate.startswith('__rust') or crate == 'dlmalloc':
        return 'allocator and Vec (dlmalloc, alloc)'
    return crate


def main():
    data = open(sys.argv[1], 'rb').read()
    top = int(sys.argv[2]) if len(sys.argv) > 2 else 25
    i = 8
    sections, bodies, names, imported = [], [], {}, 0
    while i < len(data):
        sid = data[i]; i += 1
        size, i = leb(data, i)
        body = data[i:i + size]
        label = {0: 'custom', 1: 'type', 2: 'import', 3: 'function', 4: 'table', 5: 'memory', 6: 'global', 7: 'export',
                 8: 'start', 9: 'element', 10: 'code', 11: 'data', 12: 'datacount'}.get(sid, str(sid))
        if sid == 0:
            n, j = leb(body, 0)
            cname = body[j:j + n].decode()
            label = f'custom "{cname}"'
            if cname == 'name':
                k = j + n
                while k < len(body):
                    sub = body[k]; k += 1
                    ln, k = leb(body, k)
                    if sub == 1:
                        cnt, m = leb(body, k)
                        for _ in range(cnt):
                            idx, m = leb(body, m)
                            nl, m = leb(body, m)
                            names[idx] = body[m:m + nl].decode('utf8', 'replace'); m += nl
                    k += ln
        if sid == 2:
            cnt, j = leb(body, 0)
            for _ in range(cnt):
                for _ in range(2):
                    nl, j = leb(body, j); j += nl
                kind = body[j]; j += 1
                if kind == 0:
                    _, j = leb(body, j); imported += 1
                elif kind == 1:
                    j += 1; fl, j = leb(body, j); _, j = leb(body, j)
                    if fl & 1: _, j = leb(body, j)
                elif kind == 2:
                    fl, j = leb(body, j); _, j = leb(body, j)
                    if fl & 1: _, j = leb(body, j)
                elif kind == 3:
                    j += 2
        if sid == 10:
            cnt, j = leb(body, 0)
            for f in range(cnt):
                sz, j = leb(body, j)
                bodies.append((sz, f + imported)); j += sz
        if sid == 11:
            data_section = body
        sections.append((label, size))
        i += size
    total = len(data)
    print(f'{sys.argv[1]}: {total} B, gzip -9 {len(zlib.compress(data, 9))} B (zlib)')
    for label, size in sections:
        print(f'  section {label:24} {size:8} B')
    crates = defaultdict(int)
    for sz, idx in bodies:
        crates[group(names.get(idx, ''))] += sz
    print('  code by origin (function bodies):')
    for c, sz in sorted(crates.items(), key=lambda x: -x[1])[:15]:
        print(f'    {c:40} {sz:8} B')
    print(f'  largest {top} functions:')
    for sz, idx in sorted(bodies, reverse=True)[:top]:
        print(f'    {sz:8} B  {names.get(idx, idx)[:150]}')


main()
