site_name: ogrit-sim
site_description: A closed-loop SUMO testbed for goal recognition under occlusion (OGRIT)
repo_name: ogrit-sim
docs_dir: docs
strict: true
exclude_docs: |
  data/
  hooks/
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    - scheme: default
      primary: indigo
plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: ["."]
          options:
            extensions:
              - docs/hooks/griffe_doctests.py:DoctestFences
            docstring_style: google
            docstring_options:
              warn_unknown_params: false
              warn_missing_types: false
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_submodules: false
            members_order: source
            heading_level: 2
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true
validation:
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - User guide:
      - Getting started: guide/getting-started.md
      - Scenarios and networks: guide/scenarios.md
      - Map and goals: guide/map-and-goals.md
      - Simulation and the environment: guide/simulation.md
      - Traffic: guide/traffic.md
      - Calibration: guide/calibration.md
      - Recordings and replay: guide/recordings.md
      - The recognizer and models: guide/recognizer.md
      - Your own model: guide/own-model.md
      - IGP2: guide/igp2.md
      - Verification: guide/verification.md
      - Experiments: guide/experiments.md
      - Closed loop: guide/closed-loop.md
      - Episode viewer: guide/viewer.md
      - Stress tests: guide/stress.md
      - Scale-out: guide/scale-out.md
      - Command line: guide/cli.md
  - Results: results.md
  - Performance: performance.md
  - Design: design.md
  - Limitations: limitations.md
  - Contributing: contributing.md
  - Heckstrasse analysis: heckstrasse_analysis.md
  - API:
      - Overview: api/index.md
      - recognizer: api/recognizer.md
      - recognizer.map: api/recognizer.map.md
      - recognizer.goals: api/recognizer.goals.md
      - recognizer.occlusion: api/recognizer.occlusion.md
      - recognizer.occlusion.kernels: api/recognizer.occlusion.kernels.md
      - recognizer.features: api/recognizer.features.md
      - recognizer.trees: api/recognizer.trees.md
      - recognizer.models: api/recognizer.models.md
      - recognizer.baselines: api/recognizer.baselines.md
      - recognizer.baselines.igp2: api/recognizer.baselines.igp2.md
      - recognizer.verification: api/recognizer.verification.md
      - recognizer.synthetic: api/recognizer.synthetic.md
      - recognizer.runtime: api/recognizer.runtime.md
      - ogrit_sim: api/ogrit_sim.md
      - ogrit_sim.bridge: api/ogrit_sim.bridge.md
      - ogrit_sim.demand: api/ogrit_sim.demand.md
      - ogrit_sim.traffic: api/ogrit_sim.traffic.md
      - ogrit_sim.networks: api/ogrit_sim.networks.md
      - ogrit_sim.env: api/ogrit_sim.env.md
      - ogrit_sim.recordings: api/ogrit_sim.recordings.md
      - ogrit_sim.replay: api/ogrit_sim.replay.md
      - ogrit_sim.viewer: api/ogrit_sim.viewer.md
      - ogrit_sim.commands: api/ogrit_sim.commands.md
      - experiments: api/experiments.md
      - experiments.data: api/experiments.data.md
      - experiments.evaluation: api/experiments.evaluation.md
      - experiments.runners: api/experiments.runners.md
      - experiments.realism: api/experiments.realism.md
      - experiments.stress: api/experiments.stress.md
      - experiments.realism: api/experiments.realism.md
      - experiments.closed_loop: api/experiments.closed_loop.md
      - experiments.calibration: api/experiments.calibration.md
  - Changelog: changelog.md
