# Clients of armd's API for scripts, each tested against `armd serve --sim` (docs/python-client.md).
add_subdirectory(python)
