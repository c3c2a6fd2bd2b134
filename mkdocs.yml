site_name: symdesign
site_description: Symmetry-aware robot design (SARD, ICML 2023) as a plug-and-play library
# scripts that draw the figures live beside them but are not published with the site
exclude_docs: |
  *.py
theme:
  name: material
nav:
  - Home: index.md
  - Concepts: concepts.md
  - Symmetric designs: symmetric-designs.md
  - Adapters and search: adapters.md
  - Wrapping Transform2Act: transform2act.md
  - The symmetry search and its value estimators: search.md
  - One search over several n: multi-n.md
  - MuJoCo pipeline: mujoco.md
  - "Transform2Act's planar tasks": planar.md
  - Training and experiments: training.md
  - Scaling out: scaling.md
  - Architecture: architecture.md
  - API reference: api.md
  - "Results: the paper's claim tested": results.md
  - Errata: errata.md
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src, .]
          options:
            docstring_style: numpy
            show_source: false
            members_order: source
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - tables
  - pymdownx.superfences
