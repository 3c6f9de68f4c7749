#!/usr/bin/env python3
"""Writes the hand-made malformed geometry specs of this folder (NAME.json, NAME.json.expect with
a substring the one-line error must contain, NAME.json.args with extra CLI arguments). The large
or binary ones are easier to read here than as files. Run from this folder: python3 make_specs.py
tests/cli/malformed_inputs_test.cpp runs them all (exit 2, one line naming the file)."""

SPHERE = '{"sphere": {"radius": 1}}'


def right_chain(n):
    # union [s, union [s, ... union [s, base]]]: n unions keep n + 1 values on the evaluator's stack
    s = '{"sphere": {"center": [0, 0, 0.5], "radius": 1}}'
    for i in range(n):
        s = '{"union": [{"sphere": {"center": [%g, 0, 0], "radius": 1}}, %s]}' % (0.125 * (i + 1), s)
    return '{"geometry": %s}\n' % s


def geometry(g, extra=""):
    return '{%s"geometry": %s}\n' % (extra, g)


SPECS = {
    # the evaluator's fixed stack (HS_GEOM_MAX_STACK = 32): 33 values wrote past it, 40 crashed
    "stack-33.json": (right_chain(32), "values on the evaluator's stack"),
    "stack-40.json": (right_chain(39), "values on the evaluator's stack"),
    # nesting that overflowed the C stack in the recursive descent and in json::dump
    "nesting-10000-lists.json": ('{"geometry": ' + "[" * 10000 + "]" * 10000 + "}\n",
                                 "nested more than 100 levels"),
    "nesting-5000-unions.json": ('{"geometry": ' + '{"union": [' * 5000 + SPHERE + "]}" * 5000
                                 + "}\n", "nested more than 100 levels"),
    # a claimed volume must not shrink the memory estimate (1e-9 made --cells 600 die of bad_alloc)
    "volume-claimed-tiny.json": (geometry(SPHERE, '"volume": 1e-9, '), "would need about",
                                 "--cells 1200"),
    "cell-size-1e-300.json": (geometry(SPHERE), "cells along an axis", "--cell-size 1e-300"),
    # numbers
    "number-1e999.json": (geometry('{"sphere": {"radius": 1e999}}'),
                          "/geometry/sphere/radius: number out of range"),
    "number-1e999-in-list.json": (geometry('{"sphere": {"center": [0, -1e999, 0], "radius": 1}}'),
                                  "/geometry/sphere/center/1: number out of range"),
    "coordinate-1e300.json": (geometry('{"sphere": {"center": [1e300, 0, 0], "radius": 1}}'),
                              "/geometry/sphere/center/0: out of range"),
    "radius-zero.json": (geometry('{"sphere": {"radius": 0}}'),
                         "/geometry/sphere/radius: must be positive"),
    "height-negative.json": (geometry('{"cylinder": {"radius": 1, "height": -2}}'),
                             "/geometry/cylinder/height: must be positive"),
    "radius-1e-200.json": (geometry('{"sphere": {"radius": 1e-200}}'),
                           "/geometry/sphere/radius: too small"),
    "radius-string.json": (geometry('{"sphere": {"radius": "1"}}'),
                           "/geometry/sphere/radius: expected a number, found the string"),
    "radius-huge-list.json": (geometry('{"sphere": {"radius": [%s]}}'
                                       % ", ".join(["1"] * 20000)),
                              "/geometry/sphere/radius: expected a number, found a list of 20000"),
    "nan-literal.json": (geometry('{"sphere": {"radius": NaN}}'), "malformed JSON"),
    "center-2-vector.json": (geometry('{"sphere": {"center": [1, 2], "radius": 1}}'),
                             "/geometry/sphere/center: expected [x, y, z], found a list of 2"),
    "translate-4-vector.json": (geometry('{"sphere": {"radius": 1}, "translate": [1, 2, 3, 4]}'),
                                "/geometry/translate: expected [x, y, z]"),
    "scales-multiply-to-1e-20.json": (geometry(
        '{"union": [{"sphere": {"radius": 1}, "scale": 1e-10}, %s], "scale": 1e-10}' % SPHERE),
        "/geometry/union/0/sphere: the transforms scale it by 1e-20"),
    "far-from-origin.json": (geometry('{"sphere": {"center": [1e11, 0, 0], "radius": 1e-3}}'),
                             "too small for its distance from the origin"),
    # keys
    "duplicate-key.json": (geometry('{"sphere": {"radius": 1, "radius": 2}}'),
                           "/geometry/sphere: duplicate key 'radius'"),
    "duplicate-top-key.json": ('{"geometry": %s, "geometry": {"box": {"size": [1, 1, 1]}}}\n'
                               % SPHERE, "duplicate key 'geometry'"),
    "unknown-key.json": (geometry('{"sphere": {"radius": 1, "colour": "red"}}'),
                         "/geometry/sphere: unknown key 'colour' for sphere"),
    "unknown-top-key.json": ('{"shape": %s}\n' % SPHERE, "unknown key 'shape'"),
    "key-with-line-break.json": (geometry('{"sphere": {"radius": 1, "a\\nb": 2}}'),
                                 "unknown key 'a?b' for sphere"),
    "name-number.json": (geometry(SPHERE, '"name": 5, '), "/name: expected a string, found 5"),
    "two-shapes-in-one-node.json": (geometry('{"sphere": {"radius": 1}, "box": {"size": [1, 1, 1]}}'),
                                    "in one node"),
    "surfaces-wrong-count.json": (geometry('{"box": {"size": [1, 1, 1]}, "surfaces": ["a", "b"]}'),
                                  "'surfaces' must list that many names"),
    # documents that are not a spec
    "not-an-object.json": ("[1, 2, 3]\n", "expected an object with a \"geometry\", found a list of 3"),
    "empty.json": ("", "malformed JSON"),
    "truncated.json": ('{"geometry": {"sphere": {"radius": 1\n', "malformed JSON"),
    "binary.json": (b"\x7fELF\x02\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x03\x00>\x00\xff\xfe",
                    "malformed JSON"),
    "not-utf8.json": (b'{"name": "caf\xe9", "geometry": {"sphere": {"radius": 1}}}\n',
                      "malformed JSON"),
    # empty or degenerate geometry
    "box-zero-size.json": (geometry('{"box": {"size": [1, 0, 1]}}'),
                           "/geometry/box/size/1: must be positive"),
    "rotate-zero-axis.json": (geometry(
        '{"box": {"size": [1, 1, 1]}, "rotate": {"axis": [0, 0, 0], "degrees": 30}}'),
        "/geometry/rotate/axis: the vector must not be zero"),
    "rotate-axis-squares-underflow.json": (geometry(
        '{"box": {"size": [1, 1, 1]}, "rotate": {"axis": [1e-200, 1e-200, 0], "degrees": 30}}'),
        "/geometry/rotate/axis: too short to give a direction"),
    "halfspaces-only.json": (geometry(
        '{"intersection": [{"halfspace": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, '
        '{"halfspace": {"point": [0, 0, 0], "normal": [1, 0, 0]}}]}'), "unbounded"),
    "disjoint-intersection.json": (geometry(
        '{"intersection": [%s, {"sphere": {"center": [5, 0, 0], "radius": 1}}]}' % SPHERE),
        "the volume is empty"),
    "torus-minor-not-smaller.json": (geometry(
        '{"torus": {"major_radius": 1, "minor_radius": 1}}'), "minor_radius must be smaller"),
    "union-of-one.json": (geometry('{"union": [%s]}' % SPHERE), "at least two shapes"),
    "primitives-1001.json": (geometry('{"union": [%s]}' % ", ".join([SPHERE] * 1001)),
                             "more than 1000 primitives"),
}

for name, spec in SPECS.items():
    text, expect = spec[0], spec[1]
    with open(name, "wb") as f:
        f.write(text if isinstance(text, bytes) else text.encode())
    with open(name + ".expect", "w") as f:
        f.write(expect + "\n")
    if len(spec) > 2:
        with open(name + ".args", "w") as f:
            f.write(spec[2] + "\n")
