#!/usr/bin/env python3
"""The layering check (ctest `Layering`): every #include in the layer folders under ROOT
points to the same layer or one below it, and the GL-free layers include no GL, GLFW or
ImGui header. The layers and what each may include are in docs/architecture.md.

usage: check_layering.py ROOT
Prints one line per upward edge and exits 1 if there is any; exits 2 on bad usage or when
ROOT holds no layer folder (so a wrong path never passes)."""
import os
import re
import sys

ORDER = ["renderer", "io", "lod", "view", "ui", "app"]
# What each layer may include: itself and everything below it; bench sits beside app and
# uses the GL-free layers; app may call the bench.
ALLOWED = {layer: set(ORDER[: i + 1]) for i, layer in enumerate(ORDER)}
ALLOWED["bench"] = {"renderer", "io", "lod", "view", "bench"}
ALLOWED["app"] |= {"bench", "parallel"}
# parallel (the MPI ranks and the IceT compositor) sits beside app and uses the renderer only.
ALLOWED["parallel"] = {"renderer", "parallel"}
GL_FREE = {"renderer", "io", "lod", "view", "bench", "parallel"}
GL_ROOTS = {"GL", "GLFW", "EGL", "KHR"}  # <GL/gl.h>, <GLFW/glfw3.h>, ...
SOURCE_EXT = (".h", ".hpp", ".cpp", ".cc", ".c", ".inl")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def included_layer(root, source, name):
    """The layer an include names: the folder it resolves to next to the source (a relative
    path such as "../ui/x.h"), else its first path component."""
    local = os.path.normpath(os.path.join(os.path.dirname(source), name))
    rel = os.path.relpath(local, root)
    if os.path.exists(local) and not rel.startswith(".."):
        return rel.split(os.sep)[0]
    return os.path.normpath(name).split(os.sep)[0]


def is_gl(name):
    parts = os.path.normpath(name).split(os.sep)
    return parts[0] in GL_ROOTS or os.path.basename(name).lower().startswith("imgui")


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    layers = [d for d in ALLOWED if os.path.isdir(os.path.join(root, d))]
    if not layers:
        print(f"check_layering: no layer folder ({', '.join(ALLOWED)}) in '{root}'", file=sys.stderr)
        return 2
    errors, files, includes = [], 0, 0
    for layer in sorted(layers):
        for dirpath, _, names in os.walk(os.path.join(root, layer)):
            for n in sorted(names):
                if not n.endswith(SOURCE_EXT):
                    continue
                path = os.path.join(dirpath, n)
                files += 1
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        includes += 1
                        name = m.group(2)
                        where = f"{os.path.relpath(path, root)}:{lineno}"
                        target = included_layer(root, path, name)
                        if target in ALLOWED and target not in ALLOWED[layer]:
                            errors.append(f"{where}: {layer} includes '{name}' of layer {target} (upward)")
                        elif layer in GL_FREE and is_gl(name):
                            errors.append(f"{where}: {layer} includes '{name}' (GL, GLFW and ImGui belong to ui)")
    for e in errors:
        print(e)
    if errors:
        print(f"check_layering: {len(errors)} include(s) cross a layer upward")
        return 1
    print(f"check_layering: {files} files, {includes} includes, no upward edge")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
