# pre-commit install  (then ruff lints and formats every commit; mypy checks the public API)
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check
        entry: ruff check --fix
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format
        entry: ruff format
        language: system
        types: [python]
      - id: mypy
        name: mypy (public API)
        entry: mypy
        language: system
        pass_filenames: false
        types: [python]
