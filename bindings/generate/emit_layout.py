"""tests/bindings/struct_layout.c: a program that prints every public struct's
layout as the C compiler sees it, for the bindings' layout tests.

The list of structs and fields comes from the headers' model, so a struct or
field added to a header is printed without a hand edit; the sizes and
offsets come from the compiler that builds the program, so they are the
truth the bindings are compared with.
"""

HEADER = '''/*
 * struct_layout: prints the size of every public struct and the offset and
 * size of each of its fields, as this C compiler lays them out.
 *
 * Generated from the public headers by bindings/generate/generate.py: do not
 * edit. The language bindings' layout tests run this program and compare, so
 * a field added, moved or mistyped in a binding fails a test instead of
 * corrupting memory. Output, one line each:
 *
 *   struct NAME SIZE ALIGN
 *   field NAME FIELD OFFSET SIZE
 */
#define PIDAIL_EXPERIMENTAL
#include <pidail/pidail.h>
#include <stddef.h>
#include <stdio.h>

/* The alignment of T, in C99: the offset of a T after one char. */
#define ALIGN_OF(T) \\
    offsetof(       \\
        struct {    \\
            char c; \\
            T t;    \\
        },          \\
        t)
#define STRUCT(T) printf("struct %s %zu %zu\\n", #T, sizeof(T), ALIGN_OF(T))
#define FIELD(T, f) printf("field %s %s %zu %zu\\n", #T, #f, offsetof(T, f), sizeof(((T*)0)->f))

int main(void) {
'''


def outputs(model):
    blocks = []
    for kind, name in model.order:
        if kind != "struct":
            continue
        lines = [f"    STRUCT({name});"] + [f"    FIELD({name}, {field});" for field, _ in model.structs[name]]
        blocks.append("\n".join(lines) + "\n")
    return {"tests/bindings/struct_layout.c": HEADER + "\n".join(blocks) + "    return 0;\n}\n"}
