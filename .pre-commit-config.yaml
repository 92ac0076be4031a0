# pre-commit (https://pre-commit.com): `pip install pre-commit && pre-commit install` runs these before every
# commit; the same checks run in `make lint` and in the test suite (tests/test_pipeline.py)
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff-check
      - id: ruff-format
  - repo: local
    hooks:
      - id: snakefmt
        name: snakefmt
        entry: .venv/bin/snakefmt
        language: system
        files: ^(Snakefile|rules/.*\.smk)$
