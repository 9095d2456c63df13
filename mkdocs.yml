site_name: GTD toolkit
site_description: Grasp Type Dataset toolkit - dataset format, synthetic data, multi-label segmentation, evaluation, export, annotation and grasp planning in MuJoCo
docs_dir: docs
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default

nav:
  - Home: index.md
  - Install: install.md
  - CLI conventions: cli.md
  - Data:
      - Dataset format: dataset.md
      - Synthetic data and objects: synthetic.md
      - Annotation: annotation.md
  - Models:
      - Models and export: models.md
      - Training: training.md
      - Evaluation: evaluation.md
  - Grasping:
      - Vision (saliency and Ω): vision.md
      - The grasping experiment: grasping.md
  - Results: results.md
  - History: history.md
  - Development: development.md
  - Design: design.md
  - API reference:
      - gtd: api/gtd.md
      - models: api/models.md
      - eval: api/eval.md
      - train: api/train.md
      - sim_check: api/sim_check.md
      - annotate: api/annotate.md

# stored outputs: their Markdown files render as pages outside the navigation
not_in_nav: |
  results/**

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.details

hooks:
  - mkdocs_hooks.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
            show_if_no_docstring: false
            heading_level: 2
