"""``jacob report``: one self-contained, offline HTML page of what the other commands compute.

Layers: :mod:`.collect` runs the commands (inspect, svd, fd-check, check, diff) and returns
their records; :mod:`.figure` places the stick figure; :mod:`.document` turns the records into
the JSON the commands print (embedded in the page); :mod:`.svg`, :mod:`.tree_svg` and
:mod:`.page` draw it (hand-written SVG, and an inline canvas viewer in ``assets/``). Nothing
here is imported by another command.
"""
