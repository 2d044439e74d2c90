# issue 16: a grid value the scenario refuses (raw pydantic text before)
scenario: ../oloop1-elevator-block.yaml
grid:
  - {path: initial.trim.speed, values: [45, "fast"]}
