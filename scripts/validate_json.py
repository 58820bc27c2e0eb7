#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Validates JSON documents rvr wrote against their JSON Schema (docs/schemas/).

    scripts/validate_json.py SCHEMA FILE...

Each FILE is parsed strictly (Infinity and NaN, which JSON does not have, are refused) and
checked against SCHEMA, whose references to the other schemas beside it
(common.schema.json) resolve from its folder. Prints one line per file, and every error
with where in the document it lies; exits 0 when all are valid, 1 when one is not, 2 when
the check cannot run (Debian's python3-jsonschema missing: scripts/setup.sh installs it).
"""
import json
import pathlib
import sys
import warnings


def strict_constant(name):
    raise ValueError(f"{name} is not JSON (rvr writes null and a field saying why)")


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        import jsonschema
    except ImportError:
        print("validate_json: python3-jsonschema is missing (scripts/setup.sh installs it)",
              file=sys.stderr)
        return 2
    schema_path = pathlib.Path(argv[1]).resolve()
    schema = json.loads(schema_path.read_text())
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    with warnings.catch_warnings():
        # RefResolver is deprecated in later jsonschema releases, and still works there.
        warnings.simplefilter("ignore", DeprecationWarning)
        resolver = jsonschema.RefResolver(base_uri=schema_path.as_uri(), referrer=schema)
    validator = validator_class(schema, resolver=resolver)
    status = 0
    for name in argv[2:]:
        try:
            document = json.loads(pathlib.Path(name).read_text(), parse_constant=strict_constant)
        except (OSError, ValueError) as e:
            print(f"{name}: not valid JSON: {e}")
            status = 1
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
        if not errors:
            print(f"{name}: valid against {schema_path.name}")
            continue
        status = 1
        print(f"{name}: {len(errors)} errors against {schema_path.name}")
        for e in errors:
            where = "/".join(str(p) for p in e.absolute_path) or "(top)"
            print(f"  {where}: {e.message}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
