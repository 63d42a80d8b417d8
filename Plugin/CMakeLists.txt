# The engine-facing plugin (see Plugin/README.md).
