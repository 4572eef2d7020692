"""The former name of ``tools/update_docs.py``, which writes the generated parts of the README and
of the documentation pages under ``docs/``; the same options (``--no-run``, ``--check``).

    python tools/update_readme.py --no-run   # = python tools/update_docs.py --no-run
"""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

from update_docs import main  # noqa: E402

if __name__ == "__main__":
    raise SystemExit(main())
