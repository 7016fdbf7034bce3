"""Readers of the JSON result files (test.json, evaluate and study tables).

Errors name the file and the field. `JsonWriter` writes a non-finite number
as null, so a null among the values a reader asks for is rejected as well as
a missing key or a NaN/Infinity literal.
"""
import json


class ResultFileError(Exception):
    """A result file that is missing, not JSON, or lacks a usable key; names the file."""


def _reject_constant(name):
    raise ValueError(f"non-finite number {name}")


def _check_keys(where, content, keys):
    if not isinstance(content, dict):
        raise ResultFileError(f"{where}: not a JSON object")
    missing = [k for k in keys if k not in content]
    if missing:
        raise ResultFileError(f"{where}: missing key(s) {', '.join(missing)}")
    for key in keys:
        value = content[key]
        if value is None or (isinstance(value, list) and None in value):
            raise ResultFileError(f"{where}: {key}: null (a non-finite number)")


def read_json(path, *keys):
    """The JSON object in `path`, which must hold every key in `keys`."""
    try:
        with open(path) as f:
            content = json.load(f, parse_constant=_reject_constant)
    except (OSError, ValueError) as error:
        raise ResultFileError(f"{path}: {error}") from error
    _check_keys(path, content, keys)
    return content


def read_rows(path, *keys):
    """The rows of an evaluate/study table in `path`; every row must hold `keys`."""
    rows = read_json(path, "rows")["rows"]
    if not isinstance(rows, list):
        raise ResultFileError(f"{path}: rows: not a list")
    for index, row in enumerate(rows):
        _check_keys(f"{path}: rows[{index}]", row, keys)
    return rows
