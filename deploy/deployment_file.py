"""Deployment files for the Python tools, read by the rule of the C++ loader (ConfigNode,
common/config): a top-level `base: PATH` (relative to the file) makes every map of the file a set of
changes to the same map of the base file, key by key; scalars and lists replace the base's value;
`key: ~` removes it. A relative path inside a file is relative to the file that sets it.

The stations, teleop-launch and every C++ tool validate the files; the Python tools (the PKI
documents, the test set-ups) only look values up, and write small files built on a base.
"""
import os

import yaml

MAX_BASE_DEPTH = 8  # as ConfigNode::kMaxBaseDepth


class DeploymentError(Exception):
    pass


def layers(path, map_path=lambda p: p):
    """[(file, document)] from `path` down its chain of bases; `map_path` maps a base's path
    before it is opened (tests read /opt/teleop/... from the repository)."""
    chain = []
    while path is not None:
        if len(chain) >= MAX_BASE_DEPTH or os.path.abspath(path) in (f for f, _ in chain):
            raise DeploymentError(f"{chain[-1][0]}: a chain of bases that loops or is longer than {MAX_BASE_DEPTH}")
        try:
            with open(path, encoding="utf-8") as f:
                doc = yaml.safe_load(f)
        except (OSError, yaml.YAMLError) as e:
            raise DeploymentError(f"{path}: cannot read: {e}") from e
        if not isinstance(doc, dict):
            raise DeploymentError(f"{path}: expected a YAML map")
        base = doc.pop("base", None)
        chain.append((os.path.abspath(path), doc))
        path = None if base is None else map_path(os.path.join(os.path.dirname(os.path.abspath(chain[-1][0])), base))
    return chain


def _merge(base, changes):
    if not isinstance(base, dict) or not isinstance(changes, dict):
        return changes
    merged = dict(base)
    for key, value in changes.items():
        if value is None:
            merged.pop(key, None)
        else:
            merged[key] = _merge(base.get(key), value)
    return merged


def load(path, map_path=lambda p: p):
    """The file with its bases applied, as one dict."""
    merged = {}
    for _, doc in reversed(layers(path, map_path)):
        merged = _merge(merged, doc)
    return merged


def lookup(path, keys, map_path=lambda p: p):
    """(value, file that sets it) of the scalar or list at the key path `keys` (e.g. ("transport", "profiles_file")), or
    (None, None) when no file of the chain sets it."""
    for file, doc in layers(path, map_path):
        node = doc
        for key in keys:
            if not isinstance(node, dict) or key not in node:
                node = KeyError
                break
            node = node[key]
        if node is None:
            return None, None  # removed here
        if node is not KeyError:
            return node, file
    return None, None


def resolve(path, keys, map_path=lambda p: p):
    """A path value as the stations use it: absolute, against the file that sets it."""
    value, file = lookup(path, keys, map_path)
    if value is None or os.path.isabs(value):
        return value
    return os.path.normpath(os.path.join(os.path.dirname(file), value))
