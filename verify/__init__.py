"""verify: the front end of massera-check (CLI, orchestration, rendering, figures, file output)."""
