"""The live browser view: ``magloc view`` and ``--view`` on run, replay and demo.

- :mod:`magloc.view.tap`: the latest-value slot the pipeline overwrites (its only hook).
- :mod:`magloc.view.model`: what the page is sent (the array once, then display frames; K magnets).
- :mod:`magloc.view.server`: the aiohttp server in its own thread (read-only, same-origin, capped).
- :mod:`magloc.view.attach`: the command-line options and starting the server beside a pipeline.
- ``static/``: the page; ``three.bundle.js`` is built from host/web (``make view-bundle``), committed.
"""
