#!/usr/bin/python3
"""make mutate: applies each one-line physics mutation of tests/mutations/*.tsv to a scratch
copy of the tracked sources, builds once per mutation and runs the test suite (or the
mutation's gtest filter); prints the survivors. Exit 0 only when every mutation is killed.

A mutation line: file <TAB> text <TAB> replacement <TAB> gtest filter ('*': the whole suite
binary). The text must occur in the file. Lines starting with '#' are comments.
Environment: MUTATIONS (a .tsv, default all of tests/mutations/), WORK (the scratch folder,
default a new one under /tmp), JOBS (build jobs, default nproc)."""
import glob
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def mutations():
    files = [os.environ["MUTATIONS"]] if os.environ.get("MUTATIONS") else sorted(
        glob.glob(os.path.join(ROOT, "tests", "mutations", "*.tsv")))
    for f in files:
        for n, line in enumerate(open(f, encoding="utf-8"), 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            parts = line.split("\t")
            if len(parts) != 4:
                sys.exit(f"{f}:{n}: expected 4 tab-separated fields, got {len(parts)}")
            yield f"{os.path.basename(f)}:{n}", parts


def run(cmd, cwd, log):
    with open(log, "w") as out:
        return subprocess.run(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT).returncode


def main():
    work = os.environ.get("WORK") or tempfile.mkdtemp(prefix="tdem_mutate.")
    jobs = os.environ.get("JOBS", str(os.cpu_count() or 2))
    tracked = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                             capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, tracked):  # the scratch copy of the tracked files
        dst = os.path.join(work, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(os.path.join(ROOT, rel), dst)
    log = os.path.join(work, "mutate.log")
    print(f"scratch copy in {work}; building it unchanged", flush=True)
    if run(["cmake", "--preset", "release"], work, log) or \
            run(["cmake", "--build", "--preset", "release", "-j", jobs], work, log):
        sys.exit(f"the unchanged copy does not build: {log}")
    tests = os.path.join(work, "build", "release", "tests", "tdem_tests")
    if run([tests], work, log):
        sys.exit(f"the unchanged copy fails its tests: {log}")
    survivors, count = [], 0
    for where, (rel, text, replacement, test_filter) in mutations():
        count += 1
        path = os.path.join(work, rel)
        original = open(path, encoding="utf-8").read()
        if text not in original:
            sys.exit(f"{where}: '{text}' is not in {rel}")
        open(path, "w", encoding="utf-8").write(original.replace(text, replacement, 1))
        try:
            if run(["cmake", "--build", "--preset", "release", "-j", jobs], work, log):
                verdict = "does not build"
                survivors.append(where)
            elif run([tests, f"--gtest_filter={test_filter}"], work, log):
                verdict = "killed"
            else:
                verdict = "SURVIVED"
                survivors.append(where)
        finally:
            open(path, "w", encoding="utf-8").write(original)
        print(f"{verdict:15} {where} {rel}: {text.strip()} -> {replacement.strip()}", flush=True)
    run(["cmake", "--build", "--preset", "release", "-j", jobs], work, log)
    print(f"{count - len(survivors)} of {count} mutations killed" +
          (f"; survivors: {', '.join(survivors)}" if survivors else ""))
    sys.exit(1 if survivors else 0)


if __name__ == "__main__":
    main()
