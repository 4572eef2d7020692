# The documentation site: `mkdocs build --strict` (CI) or `mkdocs serve`; `pip install -e ".[docs]"`.
# Pages under docs/ are hand-written except between <!-- NAME:start --> / <!-- NAME:end --> markers,
# which `python tools/update_docs.py` writes (the leaderboard pages, the environment reference, the
# measured tables), together with the leaderboard entries of the nav below.
site_name: tether-env
site_description: Flexible electrodynamic space-tether simulator, Gymnasium environment, reference controllers, bounds and agents
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.indexes
    - navigation.top
    - content.code.copy
    - search.highlight

# docs/ also holds the data the commands write; these Markdown files are data, shown on the pages
exclude_docs: |
  /benchmark/*.md
  /benchmark/remeasured/*.md
  /agents_benchmark.md
  /verification.md

validation:
  nav:
    omitted_files: info
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn

hooks:
  - tools/mkdocs_hooks.py

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: ["."]
          options:
            docstring_style: google
            # the docstrings name their parameters' units in words, not as annotations
            docstring_options: {warn_unknown_params: false, warn_missing_types: false}
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            filters: ["!^_"]
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: false
            show_if_no_docstring: false

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Physics:
      - The model: physics/model.md
      - The integrator: physics/integrator.md
      - Accuracy: physics/accuracy.md
      - Verification: physics/verification.md
      - Performance: physics/performance.md
  - Reproducing the paper: paper.md
  - Tasks: tasks.md
  - Benchmark:
      - Leaderboard: leaderboard/index.md
      # leaderboard-nav:start
      - stationkeeping: leaderboard/stationkeeping.md
      - deployment: leaderboard/deployment.md
      - retrieval: leaderboard/retrieval.md
      - electrodynamic: leaderboard/electrodynamic.md
      - robust_stationkeeping: leaderboard/robust_stationkeeping.md
      # leaderboard-nav:end
      - Controllers and the bound: controllers.md
      - Score your own controller: score-your-controller.md
  - Learning:
      - Training agents: training.md
      - What learning can and cannot do: learning.md
      - Scaling out: scaling.md
  - Reference:
      - Environment: environment.md
      - "API: simulators": api/simulator.md
      - "API: environment and tasks": api/environment.md
      - "API: benchmark harness": api/benchmark.md
      - "API: controllers and bounds": api/baselines.md
      - "API: agents": api/agents.md
  - Development: development.md
  - Appendix:
      - Hyperparameters, the full record: learning/record.md
      - Learning, the full record: appendix/learning-record.md
  - Changelog: changelog.md
