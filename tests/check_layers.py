#!/usr/bin/env python3
"""The host's layers (host/CMakeLists.txt): every #include "..." of a file under host/<layer>/
names a header of its own layer, of a layer below it (host_layers.txt, written by CMake: each
layer and the layers it links), common/, kernels/ or host/version.hpp; kernels/ and common/
include nothing of host/. And tests/ follows the tree: each folder of it is a layer of host/
(its tests), kernels/ (the kernel tests), fuzz/ or support/ (the shared helpers), with no C++ file
at its top. Prints each include in the wrong direction, each misplaced test file, and exits 1.

Usage: check_layers.py BUILD/host_layers.txt SOURCE_DIR
"""
import os
import re
import sys


def closure(direct):
    below = {}

    def reach(layer, path=()):
        if layer in path:
            sys.exit("check_layers: a cycle of layers: " + " -> ".join(path + (layer,)))
        if layer not in below:
            r = set()
            for d in direct[layer]:
                r |= {d} | reach(d, path + (layer,))
            below[layer] = r
        return below[layer]

    for layer in direct:
        reach(layer)
    return below


def main():
    table, src = sys.argv[1], sys.argv[2]
    direct = {}
    for line in open(table):
        name, _, deps = line.strip().partition(":")
        if name:
            direct[name] = deps.split()
    below = closure(direct)
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    errors = []
    host = os.path.join(src, "host")
    for entry in sorted(os.listdir(host)):
        path = os.path.join(host, entry)
        if os.path.isfile(path):
            if entry not in ("CMakeLists.txt", "version.hpp"):
                errors.append(f"host/{entry}: a host source outside the layers' folders")
            continue
        if entry not in direct:
            errors.append(f"host/{entry}/: a folder that is no layer of host/CMakeLists.txt")
            continue
        allowed = {entry} | below[entry]
        for name in sorted(os.listdir(path)):
            if not name.endswith((".cpp", ".hpp")):
                continue
            rel = f"host/{entry}/{name}"
            text = open(os.path.join(path, name), encoding="utf-8").read()
            for inc in include.findall(text):
                parts = inc.split("/")
                if parts[0] in ("common", "kernels") or inc == "host/version.hpp":
                    continue
                if parts[0] != "host" or len(parts) != 3:
                    errors.append(f'{rel}: #include "{inc}": name a host header by its path, host/<layer>/<file>')
                elif parts[1] not in allowed:
                    errors.append(f'{rel}: #include "{inc}": layer {entry} does not stand on {parts[1]} '
                                  f'(it links {", ".join(sorted(below[entry])) or "no layer"})')
                elif not os.path.isfile(os.path.join(src, inc)):
                    errors.append(f'{rel}: #include "{inc}": no such file')
    for top in ("kernels", "common"):
        for root, _, names in os.walk(os.path.join(src, top)):
            for name in names:
                if name.endswith((".cpp", ".hpp")):
                    text = open(os.path.join(root, name), encoding="utf-8").read()
                    for inc in include.findall(text):
                        if inc.startswith("host/"):
                            errors.append(f'{os.path.relpath(os.path.join(root, name), src)}: #include "{inc}": '
                                          f"{top}/ stands on no host layer")
    tests = os.path.join(src, "tests")
    for entry in sorted(os.listdir(tests)):
        path = os.path.join(tests, entry)
        if os.path.isdir(path):
            if entry.startswith((".", "__")):  # __pycache__ and the like
                continue
            if entry not in direct and entry not in ("kernels", "fuzz", "support"):
                errors.append(f"tests/{entry}/: a folder that is no layer of host/CMakeLists.txt "
                              "(nor kernels/, fuzz/, support/)")
        elif entry.endswith((".cpp", ".hpp")):
            errors.append(f"tests/{entry}: a C++ file at the top of tests/ (a test goes in its layer's folder, "
                          "a shared helper in tests/support/)")
    for e in errors:
        print(e)
    if errors:
        return 1
    print(f"check_layers: {len(direct)} layers, every include points down, the tests in the layers' folders")
    return 0


if __name__ == "__main__":
    sys.exit(main())
