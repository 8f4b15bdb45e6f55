"""The plan editor: the paper's INSERT / EDIT / PLAY as a local web page.

``python -m offline.editor [FILE] [--port N]`` serves one page on 127.0.0.1 (standard library
`http.server`, the page's HTML, JavaScript and CSS shipped in ``static/``, no framework, no
network) that opens a plan or library file: view the plan (nodes, arrows, triangulation, the
interpolated plan), insert, move, edit and delete nodes with undo and redo, play simulated
dribbles (`offline.simulate`), replay a player ``--trace``, save with `plans.save_plan` /
`save_library`, and evolve one cell with `offline.build_plans`' cell evolution.
"""
from .server import EditorServer, serve

__all__ = ["EditorServer", "serve"]
