#!/usr/bin/python3
"""Writes tests/data/cad/hostile/: malformed STEP and IGES files, one per way a file from a
stranger can be broken, each made from a real file of the corpus by one change (so every other
entity stays valid and the reader gets as far as the break). Run it again after changing it; the
files are committed. The tests (tests/io/CadHostileTests.cpp, tests/cli/cli_test.sh) read every
file here and require a clear refusal or a clean import, never a crash or a hang."""
import gzip
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, '..', 'tests', 'data', 'cad', 'corpus')
OUT = os.path.join(HERE, '..', 'tests', 'data', 'cad', 'hostile')


def read(name):
    with gzip.open(os.path.join(CORPUS, name + '.gz'), 'rb') as f:
        return f.read().decode('latin-1')


STEP = read('nozzle.stp')          # FEMAP via ST-Developer: B-splines, circles, one solid
IGES = read('sphere_Rhino3D_default.igs')  # Rhino: one rational B-spline surface (128)


def entities(text):
    """The DATA section's entities as (id, body) in file order, and the text around them."""
    start = text.index('DATA;') + len('DATA;')
    end = text.index('ENDSEC;', start)
    body = text[start:end]
    found = re.findall(r'(#\d+)\s*=\s*(.*?);\s*(?=#\d+\s*=|$)', body, re.S)
    return text[:start], found, text[end:]


def join(head, items, tail):
    return head + '\n' + ''.join(f'{i}={b};\n' for i, b in items) + tail


def first(items, kind):
    for k, (i, b) in enumerate(items):
        if re.match(r'\(?\s*' + kind + r'\s*\(', b) or ('\n' + kind + '(') in b or b.startswith(kind):
            return k
    raise KeyError(kind)


def edit(kind, change, occurrence=0):
    """STEP with the `occurrence`-th entity of `kind` changed by change(body) -> body."""
    head, items, tail = entities(STEP)
    hits = [k for k, (i, b) in enumerate(items) if re.search(r'(^|\n)\s*' + kind + r'\s*\(', b)]
    k = hits[occurrence]
    items[k] = (items[k][0], change(items[k][1]))
    return join(head, items, tail)


def step_cases():
    head, items, tail = entities(STEP)
    n = len(STEP)
    yield 'empty.stp', '', 'an empty file'
    yield 'header-only.stp', STEP[:STEP.index('DATA;')], 'a header and no DATA section'
    yield 'truncated-half.stp', STEP[: n // 2], 'cut off in the middle of the DATA section'
    yield 'truncated-in-string.stp', STEP[: STEP.index("'", STEP.index('DATA;')) + 1], 'cut off inside a string'
    yield 'no-endsec.stp', STEP.replace('ENDSEC;', '', 2), 'no ENDSEC after HEADER and DATA'
    yield 'no-iso-line.stp', STEP.replace('ISO-10303-21;', '', 1), 'no ISO-10303-21 line'
    yield 'empty-edge-loop.stp', edit('EDGE_LOOP', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'an EDGE_LOOP with no edges'
    yield 'empty-edge-loops-all.stp', re.sub(r"EDGE_LOOP\('([^']*)',\([^)]*\)\)", r"EDGE_LOOP('\1',())", STEP), 'every EDGE_LOOP empty'
    yield 'empty-closed-shell.stp', edit('CLOSED_SHELL', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'a CLOSED_SHELL with no faces'
    yield 'empty-shape-representation.stp', edit('ADVANCED_BREP_SHAPE_REPRESENTATION', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'a shape representation with no items'
    yield 'empty-shape-representation-plain.stp', edit('SHAPE_REPRESENTATION', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'a SHAPE_REPRESENTATION with no items'
    yield 'face-without-bounds.stp', edit('ADVANCED_FACE', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'an ADVANCED_FACE with no bounds'
    yield 'zero-pole-bspline-curve.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r'\(#[^)]*\)', '()', b, 1)), 'a B-spline curve with no control points'
    yield 'one-pole-bspline-curve.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r'\((#\d+),[^)]*\)', r'(\1)', b, 1)), 'a cubic B-spline curve with one control point (count - 1 underflow)'
    yield 'zero-pole-bspline-surface.stp', edit('B_SPLINE_SURFACE', lambda b: re.sub(r'\(\(#[^;]*?\)\)', '(())', b, 1)), 'a B-spline surface with no control points'
    yield 'bspline-degree-huge.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r"^('[^']*',)\d+", r'\g<1>1000000', b)), 'a B-spline curve of degree 1,000,000'
    yield 'bspline-degree-negative.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r"^('[^']*',)\d+", r'\g<1>-3', b)), 'a B-spline curve of degree -3'
    yield 'bspline-degree-zero.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r"^('[^']*',)\d+", r'\g<1>0', b)), 'a B-spline curve of degree 0'
    yield 'knot-multiplicities-short.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r'\.F\.,\((\d+),', '.F.,(', b, 1)), 'fewer knot multiplicities than knots'
    yield 'knots-all-equal.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r'\),\(([-\d.E+]+),[^)]*\),\.', lambda m: '),(' + ','.join([m.group(1)] * (m.group(0).count(',') - 1)) + '),.', b, 1)), 'zero-length knot spans: every knot the same'
    yield 'knots-decreasing.stp', edit('B_SPLINE_CURVE_WITH_KNOTS', lambda b: re.sub(r'\),\(([^)]*)\),\.', lambda m: '),(' + ','.join(reversed(m.group(1).split(','))) + '),.', b, 1)), 'knots decreasing'
    yield 'weights-short.stp', STEP.replace('RATIONAL_B_SPLINE_SURFACE(((1.,', 'RATIONAL_B_SPLINE_SURFACE(((', 1), 'a rational surface with a weight missing'
    yield 'weights-zero.stp', re.sub(r'RATIONAL_B_SPLINE_SURFACE\(\(\(1\.', 'RATIONAL_B_SPLINE_SURFACE(((0.', STEP, 1), 'a weight of 0'
    yield 'weights-negative.stp', re.sub(r'RATIONAL_B_SPLINE_SURFACE\(\(\(1\.', 'RATIONAL_B_SPLINE_SURFACE(((-1.', STEP, 1), 'a negative weight'
    yield 'dangling-reference.stp', edit('ADVANCED_FACE', lambda b: re.sub(r'\(#\d+', '(#999999', b, 1)), 'a face bound naming an entity that does not exist'
    yield 'dangling-surface.stp', edit('ADVANCED_FACE', lambda b: re.sub(r'\),#\d+,', '),#999998,', b, 1)), 'a face whose surface does not exist'
    yield 'dangling-shape-item.stp', edit('ADVANCED_BREP_SHAPE_REPRESENTATION', lambda b: re.sub(r'\(#\d+', '(#999997', b, 1)), 'a shape representation item that does not exist'
    k = first(items, 'ORIENTED_EDGE')
    cyc = list(items)
    cyc[k] = (cyc[k][0], re.sub(r'#\d+', cyc[k][0], cyc[k][1], 1))
    yield 'self-reference.stp', join(head, cyc, tail), 'an oriented edge whose edge is itself'
    a, b_ = first(items, 'EDGE_LOOP'), first(items, 'FACE_BOUND')
    cyc = list(items)
    cyc[a] = (cyc[a][0], re.sub(r'\(#\d+', '(' + cyc[b_][0], cyc[a][1], 1))
    cyc[b_] = (cyc[b_][0], re.sub(r'#\d+', cyc[a][0], cyc[b_][1], 1))
    yield 'cyclic-references.stp', join(head, cyc, tail), 'a loop and a bound naming each other'
    yield 'wrong-entity-type.stp', edit('VERTEX_POINT', lambda b: re.sub(r'#\d+', items[first(items, 'EDGE_LOOP')][0], b, 1)), 'a vertex whose point is an edge loop'
    yield 'duplicate-ids.stp', join(head, items + [items[first(items, 'CIRCLE')][0:1] + ("CARTESIAN_POINT('',(0.,0.,0.))",)], tail), 'one entity id given twice'
    yield 'too-few-parameters.stp', edit('CIRCLE', lambda b: re.sub(r",[-\d.E+]+\)$", ')', b)), 'a circle without its radius'
    yield 'too-many-parameters.stp', edit('CIRCLE', lambda b: b[:-1] + ',1.,2.,3.)'), 'a circle with three extra parameters'
    yield 'circle-radius-zero.stp', re.sub(r"CIRCLE\('([^']*)',(#\d+),[-\d.E+]+\)", r"CIRCLE('\1',\2,0.)", STEP), 'circles of radius 0'
    yield 'circle-radius-negative.stp', re.sub(r"CIRCLE\('([^']*)',(#\d+),([\d.E+]+)\)", r"CIRCLE('\1',\2,-\3)", STEP), 'circles of negative radius'
    yield 'direction-zero.stp', re.sub(r"DIRECTION\('([^']*)',\([^)]*\)\)", r"DIRECTION('\1',(0.,0.,0.))", STEP), 'every direction (0, 0, 0)'
    yield 'coordinates-huge.stp', re.sub(r"CARTESIAN_POINT\('([^']*)',\(([-\d.E+]+),", r"CARTESIAN_POINT('\1',(1.E300,", STEP), 'coordinates of 1e300'
    yield 'coordinates-overflow.stp', re.sub(r"CARTESIAN_POINT\('([^']*)',\(([-\d.E+]+),", r"CARTESIAN_POINT('\1',(1.E999,", STEP), 'coordinates past double (1e999: infinity)'
    yield 'coordinates-not-numbers.stp', re.sub(r"CARTESIAN_POINT\('([^']*)',\(([-\d.E+]+),", r"CARTESIAN_POINT('\1',(NAN,", STEP), 'coordinates written NAN'
    yield 'missing-units.stp', re.sub(r'GLOBAL_UNIT_ASSIGNED_CONTEXT\(\([^)]*\)\)\s*', '', STEP), 'no unit context'
    yield 'unknown-unit.stp', STEP.replace('SI_UNIT(.MILLI.,.METRE.)', 'SI_UNIT(.MILLI.,.FURLONG.)'), 'a length unit that does not exist'
    yield 'binary-garbage.stp', STEP[: n // 3] + ''.join(chr((i * 7919) % 256) for i in range(4000)) + STEP[n // 3:], 'binary bytes in the middle'
    yield 'nul-bytes.stp', STEP.replace(',', ',\0', 50), 'NUL bytes between parameters'
    yield 'bad-encoding-names.stp', re.sub(r"ADVANCED_FACE\('([^']*)'", lambda m: "ADVANCED_FACE('\xff\xfe\xc3\x28\\X2\\D800\\X0\\'", STEP), 'face names of invalid UTF-8 and an unpaired \\X2\\ surrogate'
    yield 'unterminated-string.stp', STEP.replace("CIRCLE('", "CIRCLE('never closed", 1).replace("CIRCLE('never closed',", "CIRCLE('never closed ", 1), 'a string that never ends'
    yield 'deep-nesting.stp', edit('CIRCLE', lambda b: b[:-1] + ',' + '(' * 20000 + ')' * 20000 + ')'), 'parameters nested 20,000 deep'
    yield 'long-line.stp', edit('CIRCLE', lambda b: b.replace("''", "'" + 'x' * 300_000 + "'", 1)), 'a 300 kB string'
    yield 'huge-entity-id.stp', re.sub(r'(?m)^#10=', '#99999999999999999999=', STEP, 1), 'an entity id past 64 bits'
    yield 'unknown-entity.stp', edit('CIRCLE', lambda b: 'NOT_AN_ENTITY' + b[b.index('('):]), 'an entity type no schema has'


def iges_cases():
    lines = IGES.splitlines(keepends=True)
    d = [k for k, l in enumerate(lines) if len(l) > 72 and l[72] == 'D']
    p = [k for k, l in enumerate(lines) if len(l) > 72 and l[72] == 'P']
    yield 'iges-truncated.igs', ''.join(lines[: p[0] + 2]), 'IGES cut off after its first parameter lines'
    yield 'iges-no-parameters.igs', ''.join(lines[: p[0]] + lines[-1:]), 'IGES with a directory and no parameter section'
    bad = list(lines)
    bad[-1] = 'S0000001G0000011D0000999P0000068' + bad[-1][32:]
    yield 'iges-wrong-counts.igs', ''.join(bad), 'an IGES terminate section with wrong counts'
    bad = list(lines)
    k = [i for i in d if lines[i].startswith('     128')][0]
    bad[k] = bad[k][:8] + '    9999' + bad[k][16:]
    yield 'iges-pointer-out-of-range.igs', ''.join(bad), 'a directory entry pointing past the parameter section'
    bad = list(lines)
    first128 = [i for i in p if lines[i].startswith('128,')][0]
    bad[first128] = re.sub(r'^128,\d+,\d+,\d+,\d+', '128,-1,-1,3,3', bad[first128])
    yield 'iges-bspline-negative-counts.igs', ''.join(bad), 'a B-spline surface (128) with upper indices -1'
    bad = list(lines)
    bad[first128] = re.sub(r'^128,(\d+),(\d+),\d+,\d+', r'128,\1,\2,99,99', bad[first128])
    yield 'iges-bspline-degree-huge.igs', ''.join(bad), 'a B-spline surface of degree 99 with too few poles'
    bad = list(lines)
    bad.insert(p[0] + 1, 'garbage ' * 9 + '\n')
    yield 'iges-garbage-line.igs', ''.join(bad), 'a line that is not IGES inside the parameter section'


def main():
    os.makedirs(OUT, exist_ok=True)
    for name in os.listdir(OUT):
        if name.endswith(('.stp', '.igs')):
            os.remove(os.path.join(OUT, name))
    table = []
    for name, text, what in list(step_cases()) + list(iges_cases()):
        with open(os.path.join(OUT, name), 'wb') as f:
            f.write(text.encode('latin-1'))
        table.append(f'| `{name}` | {what} |')
    with open(os.path.join(OUT, 'README.md'), 'w') as f:
        f.write('# Hostile CAD files (made by scripts/make-hostile-cad.py)\n\n'
                'Each is one real file of `../corpus/` (STEP: `nozzle.stp`, FEMAP; IGES:\n'
                '`sphere_Rhino3D_default.igs`, Rhino) broken one way. Importing any of them must\n'
                'end in a clear refusal naming the file, or in a clean import: never a crash, a\n'
                'hang or a lost document (tests/io/CadHostileTests.cpp).\n\n'
                '| file | what is wrong |\n|---|---|\n' + '\n'.join(table) + '\n')
    print(len(table), 'files')


main()
