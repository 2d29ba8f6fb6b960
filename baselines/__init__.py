"""The papers' controllers as baseline policies (registry filled in by ``baselines.registry``)."""
