"""The type stubs (swept/__init__.pyi) follow the module: every public
name of the module is in them and every name in them is in the module, and
each function and method takes the same arguments, in the same order, with
defaults in the same places."""

import ast
import pathlib
import re

import swept

STUB = pathlib.Path(swept.__file__).with_name("__init__.pyi")
SPECIAL = {"__init__", "__call__", "__len__", "__iter__", "__bool__", "__contains__", "__getitem__"}


def split_top(text):
    """Splits at commas outside brackets and quotes."""
    parts, depth, quote, start = [], 0, None, 0
    for i, ch in enumerate(text):
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    if text[start:].strip():
        parts.append(text[start:])
    return [p.strip() for p in parts]


def runtime_signatures(name, obj):
    """[(argument, has default)] of each signature pybind11 wrote in the docstring."""
    signatures = []
    for line in (obj.__doc__ or "").splitlines():
        m = re.match(r"^(?:\d+\. )?" + re.escape(name) + r"\((.*)\) ->", line.strip())
        if m and m.group(1) != "*args, **kwargs":
            args = []
            for part in split_top(m.group(1)):
                arg = part.split(":")[0].strip()
                if arg != "self":
                    args.append((arg, "=" in part))
            signatures.append(args)
    return signatures


def stub_signature(node):
    args = node.args
    names = [a.arg for a in args.posonlyargs + args.args]
    defaults = [False] * (len(names) - len(args.defaults)) + [True] * len(args.defaults)
    pairs = list(zip(names, defaults))
    decorators = {d.id for d in node.decorator_list if isinstance(d, ast.Name)}
    if pairs and pairs[0][0] == "self" or ("staticmethod" not in decorators and pairs and pairs[0][0] == "cls"):
        pairs = pairs[1:]
    return pairs


def stub_tree():
    tree = ast.parse(STUB.read_text())
    top, classes = {}, {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            members = {}
            for item in node.body:
                if isinstance(item, ast.FunctionDef):
                    members.setdefault(item.name, []).append(item)
                elif isinstance(item, ast.AnnAssign):
                    members[item.target.id] = []
            classes[node.name] = (node, members)
        elif isinstance(node, ast.FunctionDef):
            top.setdefault(node.name, []).append(node)
        elif isinstance(node, ast.AnnAssign):
            top[node.target.id] = []
    return top, classes


def test_every_public_name_is_in_the_stubs_and_back():
    top, classes = stub_tree()
    public = set(swept.__all__) | {"__version__"}
    assert public <= set(top) | set(classes), public - set(top) - set(classes)
    for name in set(top) | set(classes):
        if name in ("ArrayLike", "Array", "PathLike", "FrameKind", "Profile", "Renderable"):
            continue
        assert hasattr(swept, name), f"the stubs have {name}, the module has not"


def test_classes_have_their_members_with_their_arguments():
    top, classes = stub_tree()
    checked = 0
    for name, (node, members) in classes.items():
        cls = getattr(swept, name)
        runtime = {k: v for k, v in vars(cls).items() if not k.startswith("_") or k in SPECIAL}
        if name == "ModelError":
            continue  # a Python class: its attributes are set in __init__
        for member, value in runtime.items():
            if member == "__init__" and not runtime_signatures(member, value):
                continue  # no constructor from Python: pybind11's stand-in refuses
            assert member in members, f"{name}.{member} is missing from the stubs"
            if isinstance(value, property) or not members[member]:
                continue
            function = value.__func__ if isinstance(value, staticmethod) else value
            expected = runtime_signatures(member, function)
            if not expected:
                continue  # a constructor that takes nothing from Python
            got = [stub_signature(f) for f in members[member]]
            assert sorted(got) == sorted(expected), f"{name}.{member}: stubs {got}, module {expected}"
            checked += 1
        for member in members:
            assert member in runtime or hasattr(cls, member), f"the stubs have {name}.{member}, the module has not"
    for name, functions in top.items():
        if functions:
            assert [stub_signature(f) for f in functions] == runtime_signatures(name, getattr(swept, name)), name
            checked += 1
    assert checked > 40
