"""The type stubs (__init__.pyi) declare what the module has, with the same parameters."""

import ast
import inspect
import pathlib
import re

import homotopath

STUB = pathlib.Path(homotopath.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_definitions():
    return {node.name: node for node in stub_tree().body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}


def stub_parameters(function):
    a = function.args
    names = [p.arg for p in a.posonlyargs + a.args if p.arg != "self"]
    names += [p.arg for p in a.kwonlyargs]
    if a.vararg:
        names.append("*" + a.vararg.arg)
    if a.kwarg:
        names.append("**" + a.kwarg.arg)
    return names


def runtime_parameters(function):
    names = []
    for p in inspect.signature(function).parameters.values():
        if p.name == "self":
            continue
        prefix = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "")
        names.append(prefix + p.name)
    return names


def pybind_parameters(function):
    """The parameter names of pybind11's signature line, 'name(a: T, *, b: T = x) -> R'."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1 : line.rindex(") ->")]
    return [m.group(1) for m in re.finditer(r"(?:^|, )(\w+):", inside) if m.group(1) != "self"]


def test_every_public_name_has_a_stub():
    definitions = stub_definitions()
    assert set(homotopath.__all__) <= set(definitions), set(homotopath.__all__) - set(definitions)


def test_python_functions_match_their_stubs():
    definitions = stub_definitions()
    for name in ("plan", "check_path", "plot"):
        assert stub_parameters(definitions[name]) == runtime_parameters(getattr(homotopath, name)), name
    init = next(n for n in definitions["PreparedWorld"].body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    assert stub_parameters(init) == runtime_parameters(homotopath.PreparedWorld.__init__)
    from_dict = next(n for n in definitions["Map"].body if isinstance(n, ast.FunctionDef) and n.name == "from_dict")
    assert stub_parameters(from_dict) == runtime_parameters(homotopath.Map.from_dict)


def test_compiled_methods_match_their_stubs():
    definitions = stub_definitions()
    methods = {n.name: n for n in definitions["Map"].body if isinstance(n, ast.FunctionDef)}
    for name in ("load", "from_json", "from_occupancy"):
        assert stub_parameters(methods[name]) == pybind_parameters(getattr(homotopath.Map, name)), name
    world = {n.name: n for n in definitions["PreparedWorld"].body if isinstance(n, ast.FunctionDef)}
    assert stub_parameters(world["plan"]) == pybind_parameters(homotopath.PreparedWorld.plan)


def test_stub_properties_exist():
    for class_name in ("Map", "Result", "PreparedWorld"):
        node = stub_definitions()[class_name]
        for item in node.body:
            if isinstance(item, ast.FunctionDef) and not item.name.startswith("__"):
                assert hasattr(getattr(homotopath, class_name), item.name), f"{class_name}.{item.name}"
    for field in ("ok", "min_clearance", "message", "failing_segment", "closest_cell"):
        assert hasattr(homotopath.PathCheck, field)


def test_py_typed_is_shipped():
    assert STUB.with_name("py.typed").exists()
