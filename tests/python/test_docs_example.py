"""The example of docs/python.md runs and prints what the document shows."""
import contextlib
import io
import os
import re


def test_the_python_md_example_prints_what_the_document_says(examples):
    document = (examples.parent.parent / "docs" / "python.md").read_text()
    code = re.search(r"```python\n(.*?)```", document, re.S).group(1)
    shown = re.search(r"```text\n(.*?)```", document, re.S).group(1)
    printed = io.StringIO()
    previous = os.getcwd()
    os.chdir(examples.parent.parent)  # the example names files relative to the repository root
    try:
        with contextlib.redirect_stdout(printed):
            exec(compile(code, "docs/python.md", "exec"), {})
    finally:
        os.chdir(previous)
    assert printed.getvalue() == shown
