"""MkDocs hooks of the documentation site (``mkdocs.yml``: ``hooks``).

Pages that other commands write may not exist yet in a checkout: ``docs/learning/record.md``, the
hyperparameters' record. While such a page is missing, its nav entry is dropped and the links
to it become plain text, so that ``mkdocs build --strict`` still checks everything else.
"""
from __future__ import annotations

import logging
import os
import re

log = logging.getLogger("mkdocs.hooks.tether_env")

OPTIONAL_PAGES = ("learning/record.md",)  # relative to docs_dir


def missing_pages(docs_dir: str) -> set[str]:
    """The :data:`OPTIONAL_PAGES` that are not in ``docs_dir``."""
    return {p for p in OPTIONAL_PAGES if not os.path.exists(os.path.join(docs_dir, p))}


def _prune(nav, missing: set[str]):
    """``nav`` (the config's list of entries) without the entries that point to ``missing`` pages."""
    out = []
    for entry in nav:
        if isinstance(entry, dict):
            (title, target), = entry.items()
            if isinstance(target, list):
                target = _prune(target, missing)
                if not target:
                    continue
            elif target in missing:
                continue
            out.append({title: target})
        elif entry not in missing:
            out.append(entry)
    return out


def on_config(config, **kwargs):
    missing = missing_pages(config["docs_dir"])
    if missing and config.get("nav"):
        config["nav"] = _prune(config["nav"], missing)
        log.info("not written yet, left out of the nav: %s", ", ".join(sorted(missing)))
    return config


def on_page_markdown(markdown, page, config, files, **kwargs):
    missing = missing_pages(config["docs_dir"])
    for path in missing:
        name = re.escape(os.path.basename(path))
        markdown = re.sub(rf"\[([^\]]+)\]\(((?:\.\./)*(?:[\w-]+/)*{name})(#[^)]*)?\)",
                          lambda m: f"{m.group(1)} (`docs/{path}`, not written yet)", markdown)
    return markdown
