"""The package's import graph: no module imports one that imports it back, directly or through
others, even lazily inside a function (the layers' contracts are checked by ``make
lint-imports``, pyproject.toml)."""

from __future__ import annotations

import grimp

def _circles(graph) -> list[set[str]]:
    """The strongly connected components of more than one module (Tarjan's algorithm)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.find_modules_directly_imported_by(v):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    for m in sorted(graph.modules):
        if m not in index:
            visit(m)
    return out


def test_no_module_imports_one_that_imports_it_back():
    graph = grimp.build_graph("tractor_ride", exclude_type_checking_imports=True)
    circles = _circles(graph)
    assert not circles, [sorted(c) for c in circles]


def test_the_circles_found_are_real():
    """The search finds a circle where there is one (a reference graph of three modules)."""

    class Graph:
        modules = {"a", "b", "c", "d"}
        edges = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}

        def find_modules_directly_imported_by(self, m):
            return self.edges.get(m, set())

    assert _circles(Graph()) == [{"a", "b", "c"}]
