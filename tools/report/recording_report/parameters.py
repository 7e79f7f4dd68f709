"""Defaults of the configuration keys, from config/parameters.json (what `teleop-params --json`
prints from the one declaration of every key, common/config/src/parameter_table.cpp; the test
parameters_doc keeps the file current). $TELEOP_PARAMETERS_JSON names another copy."""
import json
import os

_HERE = os.path.dirname(os.path.realpath(__file__))
_DEFAULT_PATH = os.path.join(_HERE, "..", "..", "..", "config", "parameters.json")
_table = None


def parameters_path():
    return os.environ.get("TELEOP_PARAMETERS_JSON") or os.path.normpath(_DEFAULT_PATH)


def declaration(file, section, key):
    """The declaration of `key` in `section` of a `file` kind ("deployment", "mapper",
    "master_timeout_s"). Raises KeyError naming what is missing."""
    global _table
    if _table is None:
        with open(parameters_path(), encoding="utf-8") as f:
            _table = json.load(f)
    try:
        return _table[file][section][key]
    except KeyError:
        raise KeyError(f"{parameters_path()}: no key {file}:{section}.{key}") from None


def default_number(file, section, key):
    """A numeric key's declared default as a float."""
    return float(declaration(file, section, key)["default"])


def declared_bound(file, section, key, side):
    """A numeric key's declared bound as a float: side "min" or "max" (inclusive or not: see
    declaration(...)[side]["inclusive"]). Raises KeyError when the key has no such bound."""
    bound = declaration(file, section, key)[side]
    if bound is None:
        raise KeyError(f"{parameters_path()}: {file}:{section}.{key} has no declared {side}")
    return float(bound["value"])
