"""The hand-written stub hdmm/_core.pyi against the runtime module hdmm._core (the independent
route: what pybind11 built, its names, members and the signatures it prints in the
docstrings), and the annotations of the pure-Python package. Any drift fails: a name, member or
parameter added, removed or renamed on one side only, a keyword-only marker or a default that
differs, an annotation naming something the stub does not define or import."""

import ast
import builtins
import importlib
import inspect
import pathlib
import re
import types
import typing

import pytest

import hdmm
import hdmm._core as core
import hdmm.distributed

from conftest import REPO

STUB_FILE = pathlib.Path(core.__file__).with_name("_core.pyi")  # the copy beside the module
STUB = ast.parse(STUB_FILE.read_text(encoding="utf-8"), filename=str(STUB_FILE))
# What pybind11 and Python put in every class's own __dict__, not part of its API.
CLASS_BOOKKEEPING = {"__doc__", "__module__", "__dict__", "__weakref__"}


class _NoDefault:
    def __repr__(self):
        return "<no default>"


NO_DEFAULT = _NoDefault()


def is_dunder(name):
    return re.fullmatch(r"__\w+__", name) is not None


def decorator_names(node):
    return {d.id if isinstance(d, ast.Name) else ast.unparse(d) for d in node.decorator_list}


def is_type_alias(node):
    """`_Name: TypeAlias = ...`: a name of the stub only."""
    return (isinstance(node, ast.AnnAssign) and isinstance(node.annotation, ast.Name)
            and node.annotation.id == "TypeAlias")


def stub_members(body):
    """The names a stub body defines, each with its kind and its function nodes (several for
    an @overload): {name: (kind, [FunctionDef])}, kind one of class, function, method,
    staticmethod, classmethod, property, attribute, alias."""
    out = {}
    for node in body:
        if isinstance(node, ast.ClassDef):
            out[node.name] = ("class", [node])
        elif isinstance(node, ast.FunctionDef):
            decorators = decorator_names(node)
            kind = next((k for k in ("staticmethod", "classmethod", "property")
                         if k in decorators), "function")
            previous = out.get(node.name, (kind, []))[1]
            out[node.name] = (kind, previous + [node])
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = ("alias" if is_type_alias(node) else "attribute", [])
        elif isinstance(node, ast.Assign):
            for target in node.targets:
                out[target.id] = ("attribute", [])
    return out


STUB_TOP = stub_members(STUB.body)
STUB_CLASSES = {name: node[0] for name, (kind, node) in STUB_TOP.items() if kind == "class"}


def runtime_kind(value):
    if isinstance(value, property):
        return "property"
    if isinstance(value, staticmethod):
        return "staticmethod"
    if isinstance(value, classmethod):
        return "classmethod"
    return "function" if callable(value) else "attribute"


def runtime_members(cls):
    """A class's own members by kind, without pybind11's constructor slot of a class that has
    none (a wrapper of pybind11_object's "No constructor defined!")."""
    return {name: runtime_kind(value) for name, value in vars(cls).items()
            if name not in CLASS_BOOKKEEPING
            and not (name == "__init__" and isinstance(value, types.WrapperDescriptorType))}


def test_the_stub_is_shipped_beside_the_module_as_written():
    assert STUB_FILE.read_bytes() == (REPO / "python" / "hdmm" / "_core.pyi").read_bytes()
    assert STUB_FILE.with_name("py.typed").is_file()  # PEP 561


def test_the_stub_names_every_public_name_of_the_module():
    runtime = {name for name in dir(core) if not is_dunder(name)}
    stub = {name for name, (kind, _) in STUB_TOP.items()
            if kind != "alias" and not is_dunder(name)}
    assert stub == runtime
    assert STUB_TOP["__version__"][0] == "attribute" and isinstance(core.__version__, str)


@pytest.mark.parametrize("name", sorted(STUB_CLASSES))
def test_a_class_has_the_members_and_bases_of_the_stub(name):
    cls = getattr(core, name)
    stub = {member: kind for member, (kind, _) in stub_members(STUB_CLASSES[name].body).items()}
    assert stub == runtime_members(cls)
    runtime_bases = [b.__name__ for b in cls.__bases__
                     if b is not object and b.__name__ != "pybind11_object"]
    assert [ast.unparse(b) for b in STUB_CLASSES[name].bases] == runtime_bases


def parameters_of(args):
    """An ast.arguments as [(name, kind, default)]: name None for a positional-only one (its
    name is not part of the API), the leading self left out."""
    positional = args.posonlyargs + args.args
    defaults = [NO_DEFAULT] * (len(positional) - len(args.defaults)) + [
        ast.literal_eval(d) for d in args.defaults]
    out = []
    for i, (a, default) in enumerate(zip(positional, defaults)):
        if i == 0 and a.arg == "self":
            continue
        # pybind11 prints arguments given no py::arg as arg0, arg1, ...: positional only.
        only = i < len(args.posonlyargs) or re.fullmatch(r"arg\d+", a.arg)
        out.append((None if only else a.arg, "positional_only" if only else "positional",
                    default))
    if args.vararg:
        out.append((args.vararg.arg, "var_positional", NO_DEFAULT))
    for a, d in zip(args.kwonlyargs, args.kw_defaults):
        out.append((a.arg, "keyword_only", NO_DEFAULT if d is None else ast.literal_eval(d)))
    if args.kwarg:
        out.append((args.kwarg.arg, "var_keyword", NO_DEFAULT))
    return out


def pybind_signatures(name, doc):
    """The signatures pybind11 puts first in a function's docstring ("name(a: T, *, b: U = 1)
    -> R"; an overloaded function lists "1. name(...) -> R", ...), parsed as Python."""
    lines = doc.splitlines()
    overloaded = len(lines) > 1 and lines[1] == "Overloaded function."
    pattern = rf"\d+\. {re.escape(name)}\(.*\) -> .*" if overloaded else \
        rf"{re.escape(name)}\(.*\) -> .*"
    found = [line for line in (lines if overloaded else lines[:1])
             if re.fullmatch(pattern, line)]
    assert found, f"{name}: no pybind11 signature in its docstring: {doc!r}"
    out = []
    for line in found:
        text = line.split(". ", 1)[1] if overloaded else line
        # The return type too must be a Python expression (not a C++ type's name).
        tree = ast.parse(f"def {text}: pass", mode="exec")
        out.append(parameters_of(tree.body[0].args))
    return out


def python_parameters(fn):
    """inspect.signature of a Python function as parameters_of gives them."""
    kinds = {inspect.Parameter.POSITIONAL_ONLY: "positional_only",
             inspect.Parameter.POSITIONAL_OR_KEYWORD: "positional",
             inspect.Parameter.VAR_POSITIONAL: "var_positional",
             inspect.Parameter.KEYWORD_ONLY: "keyword_only",
             inspect.Parameter.VAR_KEYWORD: "var_keyword"}
    out = []
    for i, p in enumerate(inspect.signature(fn).parameters.values()):
        if i == 0 and p.name == "self":
            continue
        only = p.kind == inspect.Parameter.POSITIONAL_ONLY
        out.append((None if only else p.name, kinds[p.kind],
                    NO_DEFAULT if p.default is inspect.Parameter.empty else p.default))
    return out


def stub_functions():
    """Every function of the stub but properties: (qualified name, runtime object, nodes)."""
    for name, (kind, nodes) in STUB_TOP.items():
        if kind == "function":
            yield name, getattr(core, name, None), nodes
    for cls_name, cls_node in STUB_CLASSES.items():
        for name, (kind, nodes) in stub_members(cls_node.body).items():
            if kind in ("function", "staticmethod", "classmethod"):
                yield f"{cls_name}.{name}", getattr(getattr(core, cls_name), name, None), nodes


STUB_FUNCTIONS = list(stub_functions())


@pytest.mark.parametrize("qualname, runtime, nodes", STUB_FUNCTIONS,
                         ids=[name for name, _, _ in STUB_FUNCTIONS])
def test_a_function_has_the_parameters_of_the_stub(qualname, runtime, nodes):
    assert runtime is not None, qualname
    overloads = [n for n in nodes if "overload" in decorator_names(n)] or nodes
    stub = [parameters_of(n.args) for n in overloads]
    name = qualname.rsplit(".", 1)[-1]
    if isinstance(runtime, types.FunctionType):  # defined in Python (Config.__getattr__)
        assert stub == [python_parameters(runtime)]
    else:
        assert stub == pybind_signatures(name, runtime.__doc__)


def names_in(annotation):
    """The names an annotation uses: ("name", id) and ("attribute", "a.b.c") for dotted ones;
    a string is a forward reference, but not inside Literal[...]."""
    if isinstance(annotation, ast.Constant) and isinstance(annotation.value, str):
        yield from names_in(ast.parse(annotation.value, mode="eval").body)
        return
    if isinstance(annotation, ast.Subscript) and ast.unparse(annotation.value) == "Literal":
        return
    if isinstance(annotation, ast.Attribute):
        yield ("attribute", ast.unparse(annotation))
        return
    if isinstance(annotation, ast.Name):
        yield ("name", annotation.id)
        return
    for child in ast.iter_child_nodes(annotation):
        yield from names_in(child)


def stub_annotations():
    """Every annotation of the stub (and each alias's value and class base), with where it is."""
    for node in ast.walk(STUB):
        if isinstance(node, ast.FunctionDef):
            args = node.args
            every = args.posonlyargs + args.args + args.kwonlyargs + [
                a for a in (args.vararg, args.kwarg) if a]
            for i, a in enumerate(every):
                if i == 0 and a.arg == "self":
                    continue
                assert a.annotation is not None, f"{node.name}({a.arg}): no annotation"
                yield f"{node.name}({a.arg})", a.annotation
            assert node.returns is not None, f"{node.name}: no return annotation"
            yield f"{node.name} ->", node.returns
        elif isinstance(node, ast.AnnAssign):
            yield ast.unparse(node.target), node.annotation
            if is_type_alias(node):
                yield ast.unparse(node.target), node.value
        elif isinstance(node, ast.ClassDef):
            for base in node.bases:
                yield f"class {node.name}", base


def test_every_annotation_of_the_stub_names_what_it_defines_or_imports():
    imported = {}  # name in the stub -> the object it is
    for node in STUB.body:
        if isinstance(node, ast.Import):
            for alias in node.names:  # import a.b binds a; import a.b as c binds a.b
                module = importlib.import_module(alias.name)
                top = importlib.import_module(alias.name.split(".")[0])
                imported[alias.asname or alias.name.split(".")[0]] = \
                    module if alias.asname else top
        elif isinstance(node, ast.ImportFrom):
            module = importlib.import_module(node.module)
            for alias in node.names:
                imported[alias.asname or alias.name] = getattr(module, alias.name)
    defined = set(STUB_TOP) | set(imported) | set(dir(builtins))
    for where, annotation in stub_annotations():
        for kind, name in names_in(annotation):
            root = name.split(".")[0]
            assert root in defined, f"{where}: {name} is neither defined nor imported"
            if kind == "attribute":
                assert root in imported, f"{where}: {name} is not of an imported module"
                value = imported[root]
                for part in name.split(".")[1:]:
                    assert hasattr(value, part), f"{where}: {name} does not exist"
                    value = getattr(value, part)


def test_every_item_of_the_stub_has_a_one_line_docstring():
    def check(body, where):
        for i, node in enumerate(body):
            if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
                if "overload" in decorator_names(node):
                    continue
                doc = ast.get_docstring(node)
                assert doc and "\n" not in doc, f"{where}{node.name}: {doc!r}"
                if isinstance(node, ast.ClassDef):
                    check(node.body, f"{node.name}.")
            elif isinstance(node, ast.AnnAssign) and not is_type_alias(node):
                after = body[i + 1] if i + 1 < len(body) else None
                ok = (isinstance(after, ast.Expr) and isinstance(after.value, ast.Constant)
                      and isinstance(after.value.value, str) and "\n" not in after.value.value)
                assert ok, f"{where}{ast.unparse(node.target)}: no one-line docstring after it"
    check(STUB.body, "")


def package_functions():
    """The public functions of hdmm and hdmm.distributed defined in Python, and the methods
    and property getters of their classes (dunders included, _private ones not), with the
    Python methods hdmm adds to the classes of hdmm._core (Config.__getattr__)."""
    for module in (hdmm, hdmm.distributed):
        for name, value in vars(module).items():
            if name.startswith("_") or getattr(value, "__module__", None) != module.__name__:
                continue
            if inspect.isfunction(value):
                yield f"{module.__name__}.{name}", value
            elif inspect.isclass(value):
                yield from class_functions(f"{module.__name__}.{name}", value, module.__name__)
    for name in dir(core):
        value = getattr(core, name)
        if inspect.isclass(value):
            yield from class_functions(f"hdmm._core.{name}", value, "hdmm")


def class_functions(qualname, cls, module_name):
    for name, value in vars(cls).items():
        if name.startswith("_") and not is_dunder(name):
            continue
        fn = value.fget if isinstance(value, property) else value
        if inspect.isfunction(fn) and fn.__module__ == module_name:
            yield f"{qualname}.{name}", fn


PACKAGE_FUNCTIONS = list(package_functions())


def test_the_package_functions_are_found():
    names = {name for name, _ in PACKAGE_FUNCTIONS}
    assert {"hdmm.study", "hdmm.kinematics", "hdmm.emla", "hdmm.select",
            "hdmm.evaluate_candidates", "hdmm.SelectionProblem.__init__",
            "hdmm.SelectionProblem.evaluate", "hdmm.SelectionProblem.payload_kg",
            "hdmm.ConfigView.to_python", "hdmm._core.Config.__getattr__",
            "hdmm.SelectionProblem.check", "hdmm.distributed.map_studies",
            "hdmm.distributed.map_candidates"} <= names


@pytest.mark.parametrize("name, fn", PACKAGE_FUNCTIONS, ids=[n for n, _ in PACKAGE_FUNCTIONS])
def test_a_package_function_annotates_every_parameter_and_its_return(name, fn):
    for f in [fn, *typing.get_overloads(fn)]:
        signature = inspect.signature(f)
        for i, p in enumerate(signature.parameters.values()):
            if i == 0 and p.name == "self":
                continue
            assert p.annotation is not inspect.Parameter.empty, f"{name}({p.name})"
        assert signature.return_annotation is not inspect.Signature.empty, name
        typing.get_type_hints(f)  # every annotation resolves
