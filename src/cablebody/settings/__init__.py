"""Case-file sections that configure an analysis (one module per analysis)."""
