#!/usr/bin/python3
"""The case schema against the reader (Debian python3-jsonschema and python3-yaml, hence
/usr/bin/python3; scripts/install-deps.sh installs them).

  check_schema.py up-to-date GENERATOR SCHEMA
      the generator's output (from the reader's key tables) equals the committed schema;
  check_schema.py validate TMDFE SCHEMA ROOT
      every case file (ROOT/cases/**/*.yaml, the fuzz seed corpus, tests/cases, tests/study,
      tests/schema/bad) is read by `tmdfe check` and validated by the schema:
        - reader accepts                      -> the schema must accept;
        - reader reports an unknown or missing key -> the schema must reject;
        - reader rejects a value (a range, a reference, ...) -> not checked (the schema
          knows forms, not ranges or names);
      and every file of tests/schema/bad/ must be a bad-key file for both.
"""
import concurrent.futures
import glob
import json
import os
import re
import subprocess
import sys

import jsonschema
import yaml


class CaseLoader(yaml.SafeLoader):
    """YAML as tmdfe reads it (YAML 1.2 plain scalars, not PyYAML's 1.1): 210e9 is a number
    (1.1 wants 2.1e+11) and on/off/yes/no are text (`on: deck` is a key, not True)."""


CaseLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
CaseLoader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|false)$"), list("tf"))
CaseLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?$"),
    list("-+.0123456789"))

BAD_KEY = re.compile(r"unknown key|required key is missing|not allowed in an included file")


def up_to_date(generator, schema_path):
    generated = subprocess.run([generator], check=True, capture_output=True, text=True).stdout
    with open(schema_path, encoding="utf-8") as f:
        committed = f.read()
    if generated != committed:
        print(f"{schema_path} differs from the output of {generator}; regenerate it:\n"
              f"  {generator} > {schema_path}")
        return 1
    json.loads(committed)
    jsonschema.Draft202012Validator.check_schema(json.loads(committed))
    print(f"{schema_path}: up to date, a valid draft 2020-12 schema")
    return 0


def case_files(root):
    patterns = ["cases/**/*.yaml", "tests/fuzz/corpus/case/*.yaml", "tests/cases/*.yaml",
                "tests/study/*.yaml", "tests/schema/bad/*.yaml"]
    files = []
    for p in patterns:
        files += sorted(glob.glob(os.path.join(root, p), recursive=True))
    return files


def schema_errors(validator, path):
    with open(path, encoding="utf-8") as f:
        doc = yaml.load(f, Loader=CaseLoader)
    return sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))


def validate(tmdfe, schema_path, root):
    with open(schema_path, encoding="utf-8") as f:
        validator = jsonschema.Draft202012Validator(json.load(f))
    failures, counts = [], {"valid": 0, "bad key": 0, "bad value": 0}
    files = case_files(root)

    def check(path):
        return subprocess.run([tmdfe, "check", path], capture_output=True, text=True,
                              cwd=os.path.dirname(path))

    with concurrent.futures.ThreadPoolExecutor(max_workers=4) as pool:
        runs = list(pool.map(check, files))
    for path, run in zip(files, runs):
        n_failures = len(failures)
        rel = os.path.relpath(path, root)
        errors = schema_errors(validator, path)
        first = errors[0].message if errors else ""
        where = "/".join(str(p) for p in errors[0].absolute_path) if errors else ""
        if run.returncode == 0:
            counts["valid"] += 1
            if errors:
                failures.append(f"{rel}: the reader accepts it, the schema rejects it at "
                                f"'{where}': {first}")
        elif BAD_KEY.search(run.stderr):
            counts["bad key"] += 1
            if not errors:
                failures.append(f"{rel}: the reader reports a bad key, the schema accepts it: "
                                f"{run.stderr.strip()}")
        else:
            counts["bad value"] += 1
            if "/bad/" in path:
                failures.append(f"{rel}: expected a bad-key file; the reader says "
                                f"{run.stderr.strip()}")
        status = "ok" if len(failures) == n_failures else "FAIL"
        reader = "accepts" if run.returncode == 0 else run.stderr.strip().splitlines()[-1]
        print(f"{status:4} {rel}: schema {'accepts' if not errors else 'rejects at ' + repr(where)}"
              f"; reader: {reader}")
    print(f"{counts['valid']} valid, {counts['bad key']} bad-key, "
          f"{counts['bad value']} bad-value files")
    for f in failures:
        print("FAIL", f)
    return 1 if failures or counts["valid"] == 0 or counts["bad key"] == 0 else 0


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "up-to-date":
        sys.exit(up_to_date(sys.argv[2], sys.argv[3]))
    if len(sys.argv) == 5 and sys.argv[1] == "validate":
        sys.exit(validate(os.path.abspath(sys.argv[2]), sys.argv[3], os.path.abspath(sys.argv[4])))
    sys.exit(__doc__)
